from __future__ import annotations

import numpy as np
import pytest

from tpsim.errors import TpsimError
from tpsim.format.tracks import Tracks
from tpsim.models.predictors.base import Prediction, Predictor
from tpsim.models.predictors.forecast import forecast_tracks
from tpsim.models.predictors.physics import ConstantVelocity


def _test_file(seqs: int = 3, obs: int = 6, gap: int = 6) -> Tracks:
    """A challenge-like test file: ``seqs`` runs of ``obs`` frames, ``gap`` frames apart; agent 9
    leaves before the last frame of the first run, agent 7 (type 5) is there throughout."""
    rows = []
    for k in range(seqs):
        f0 = 100 + k * (obs + gap)
        for t in range(obs):
            rows.append((f0 + t, 1, 1, 2.0 * t, 0.0))
            rows.append((f0 + t, 7, 5, 0.0, 1.0 * t))
            if k == 0 and t < obs - 1:
                rows.append((f0 + t, 9, 3, 5.0, 5.0))
    a = np.array(rows)
    return Tracks.from_columns(
        frame=a[:, 0], object_id=a[:, 1], object_type=a[:, 2], x=a[:, 3], y=a[:, 4], source="t.txt"
    )


def test_forecast_continues_each_sequence_for_its_last_frame_agents() -> None:
    r = forecast_tracks(ConstantVelocity(), _test_file(), obs=6, pred=6)
    assert list(r.frames) == [f for k in range(3) for f in range(106 + 12 * k, 112 + 12 * k)]
    first = r.select(r.frame == 106)
    assert list(first.object_id) == [1, 7] and list(first.object_type) == [
        1,
        5,
    ]  # 9 left before frame 105
    car = r.select(r.object_id == 1)
    np.testing.assert_allclose(car.x[:6], 10.0 + 2.0 * np.arange(1, 7))
    assert not r.has_box


def test_forecast_refuses_sequences_too_close_together() -> None:
    with pytest.raises(TpsimError, match="overlap the next sequence"):
        forecast_tracks(ConstantVelocity(), _test_file(gap=3), obs=6, pred=6)


class _Broken(Predictor):
    name = "broken"

    def predict(self, scene, pred):  # noqa: ANN001, ANN201
        return Prediction(mean=np.full((scene.n_agents, pred, 2), np.nan))


def test_forecast_refuses_missing_predictions() -> None:
    with pytest.raises(
        TpsimError, match="broken gave no finite forecast for object 1 after frame 105"
    ):
        forecast_tracks(_Broken(), _test_file(), obs=6, pred=6)
