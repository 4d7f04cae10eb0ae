from __future__ import annotations

import json

import numpy as np
import pytest

from tpsim.datasets import cut_windows
from tpsim.format import Tracks
from tpsim.metrics import evaluate_windows, predictions_to_tracks
from tpsim.models import Predictor, make_predictor


def _straight(n_frames: int = 10) -> Tracks:
    f = np.arange(n_frames)
    rows = dict(
        frame=np.r_[f, f],
        object_id=np.r_[np.full(n_frames, 1), np.full(n_frames, 2)],
        object_type=np.r_[np.full(n_frames, 1), np.full(n_frames, 3)],
        x=np.r_[2.0 * f, np.zeros(n_frames)],
        y=np.r_[np.zeros(n_frames), 0.5 * f],
    )
    return Tracks.from_columns(**rows, length=np.ones(2 * n_frames), source="straight.txt")


def test_cv_is_exact_on_straight_lines_and_still_is_not() -> None:
    ws = cut_windows(_straight(), obs=4, pred=6)
    cv = evaluate_windows(make_predictor("cv"), ws)
    still = evaluate_windows(make_predictor("still"), ws)
    assert cv.groups["total"]["ade"] == pytest.approx(0.0, abs=1e-12)
    # car at 4 m/s: errors 2, 4, ..., 12 m -> ADE 7, FDE 12
    assert still.groups["vehicle"]["ade"] == pytest.approx(7.0)
    assert still.groups["vehicle"]["fde"] == pytest.approx(12.0)
    assert still.groups["pedestrian"]["fde"] == pytest.approx(3.0)
    assert still.wsade == pytest.approx((0.2 * 7.0 + 0.58 * 1.75) / 0.78)


def test_report_serialises_and_best_of_k() -> None:
    ws = cut_windows(_straight(), obs=4, pred=6)
    r = evaluate_windows(make_predictor("kalman"), ws, samples=5, seed=0)
    d = json.loads(json.dumps(r.to_dict()))
    assert d["samples"] == 5 and d["best_of"]["total"]["count"] == 2
    assert "WSADE" in r.to_markdown()
    again = evaluate_windows(make_predictor("kalman"), ws, samples=5, seed=0)
    assert again.to_dict() == r.to_dict()


def test_predictions_export_layout() -> None:
    ws = cut_windows(_straight(), obs=4, pred=6)
    preds: list = []
    evaluate_windows(make_predictor("cv"), ws, predictions=preds)
    (t,) = predictions_to_tracks(ws, preds)
    assert not t.has_box and len(t) == 2 * 6
    assert t.frame.min() == 4 and t.frame.max() == 9
    car = t.select(t.object_id == 1)
    assert np.allclose(car.x, 2.0 * np.arange(4, 10))


class _TwoGuesses(Predictor):
    """Mean is stand-still; samples are stand-still and the exact constant-velocity future."""

    name = "two-guesses"

    def predict(self, scene, pred):
        return make_predictor("still").predict(scene, pred)

    def sample(self, scene, pred, k, rng):
        exact = make_predictor("cv").predict(scene, pred).mean
        return np.stack([self.predict(scene, pred).mean, exact])


def test_best_of_k_picks_the_closest_sample() -> None:
    ws = cut_windows(_straight(), obs=4, pred=6)
    r = evaluate_windows(_TwoGuesses(), ws, samples=2)
    assert r.groups["vehicle"]["ade"] == pytest.approx(7.0)  # the mean stands still
    assert r.best_of["total"]["ade"] == pytest.approx(0.0, abs=1e-12)
    assert r.best_of["total"]["fde"] == pytest.approx(0.0, abs=1e-12)


def test_metrics_run_by_name_and_a_metric_needing_samples_waits_for_them(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    from tpsim.metrics.displacement import DisplacementScore
    from tpsim.metrics.registry import METRICS, make_metrics

    ws = cut_windows(_straight(), obs=4, pred=6)
    only = evaluate_windows(make_predictor("kalman"), ws, samples=3, metrics=["best_of"])
    assert [o.metric.name for o in only.outputs] == ["best_of"] and only.header()[
        1
    ] == "minADE@3 [m]"
    assert [m.name for m in make_metrics(6, 0)] == ["displacement"]  # best_of needs samples
    with pytest.raises(ValueError, match="unknown metric 'nope'"):
        make_metrics(6, 0, ["nope"])

    class NeedsOdd(DisplacementScore):
        needs = frozenset({"mean", "lidar"})

    monkeypatch.setitem(METRICS, "odd", NeedsOdd)
    with pytest.raises(
        ValueError, match="metric 'odd' needs lidar; a metric can need mean, samples"
    ):
        make_metrics(6, 0)


def test_the_report_columns_are_the_metrics_columns() -> None:
    ws = cut_windows(_straight(), obs=4, pred=6)
    r = evaluate_windows(make_predictor("kalman"), ws, samples=2)
    assert r.header() == ["category"] + [c.header for o in r.outputs for c in o.metric.columns()]
    assert r.header()[-2:] == ["minADE@2 [m]", "minFDE@2 [m]"]
    assert all(len(row) == len(r.header()) for row in r.rows())
    assert set(r.to_dict()) >= {
        "groups",
        "best_of",
        "wsade",
        "wsfde",
        "wsade_norm",
        "wsfde_norm",
        "samples",
        "best_of_wsade",
        "best_of_wsfde",
    }
