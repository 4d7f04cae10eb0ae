from __future__ import annotations

import numpy as np
import pytest

from tpsim.datasets import Scene, load_split
from tpsim.metrics import evaluate_tracks
from tpsim.models import make_predictor
from tpsim.models.predictors.physics import velocity


def _scene(positions: np.ndarray, present: np.ndarray | None = None, types=None) -> Scene:
    present = ~np.isnan(positions[..., 0]) if present is None else present
    n = positions.shape[0]
    return Scene(
        positions=positions,
        present=present,
        object_type=np.array(types or [1] * n),
        object_id=np.arange(n),
        heading=np.full(present.shape, np.nan),
    )


def test_velocity_uses_last_two_points_across_gaps() -> None:
    p = np.array([[[0, 0], [np.nan, np.nan], [2, 0], [np.nan, np.nan], [4, 4]]], dtype=float)
    s = _scene(p)
    assert velocity(s, window=False)[0] == pytest.approx([2.0, 4.0])  # (4,4)-(2,0) over 1 s
    assert velocity(s, window=True)[0] == pytest.approx([2.0, 2.0])  # (4,4)-(0,0) over 2 s


def test_single_point_and_absent_agents() -> None:
    p = np.array([[[np.nan, np.nan], [1, 1]], [[0, 0], [np.nan, np.nan]]], dtype=float)
    pr = make_predictor("cv").predict(_scene(p), 3)
    assert np.allclose(pr.mean[0], 1.0)  # one point: stands still
    assert np.isnan(pr.mean[1]).all()  # gone at the last observed frame


def test_cv_window_and_kalman_on_constant_velocity() -> None:
    t = np.arange(4)[:, None]
    p = np.concatenate([t * [1.0, 0.5]], axis=0)[None]
    for name in ("cv", "cv-window", "kalman"):
        pr = make_predictor(name).predict(_scene(p.copy()), 2)
        assert pr.mean[0] == pytest.approx(np.array([[4.0, 2.0], [5.0, 2.5]]), abs=0.05), name
    g = make_predictor("kalman").predict(_scene(p.copy()), 2).gaussian
    assert g.shape == (1, 2, 5) and (g[0, 1, 2:4] > g[0, 0, 2:4]).all()  # uncertainty grows


def test_unknown_model_lists_known() -> None:
    from tpsim.errors import TpsimError

    with pytest.raises(TpsimError, match="known: .*cv"):
        make_predictor("nope")


def test_baselines_on_real_test_split(real_train) -> None:
    test = load_split(real_train, "test")
    scores = {
        m: evaluate_tracks(make_predictor(m), test, 6, 6).wsade
        for m in ("still", "cv", "cv-window", "kalman")
    }
    # moving agents make standing still clearly worse than any velocity model
    assert scores["cv"] < 0.8 * scores["still"]
    assert scores["kalman"] < scores["still"] and scores["cv-window"] < scores["still"]
    assert 0.3 < scores["cv"] < 5.0
