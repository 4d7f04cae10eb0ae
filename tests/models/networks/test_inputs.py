"""``inputs = "xy+heading+size"``: the box heading and size reach the networks, in the agent's
frame."""

from __future__ import annotations

import numpy as np
import pytest

from tests.models.networks.test_trafficpredict import _predictor, _scene
from tpsim.datasets.windows import Scene
from tpsim.errors import TpsimError
from tpsim.models.networks.zoo import build_model
from tpsim.models.training.checkpoint import load_model, make_header, save_checkpoint

RICH = {"inputs": "xy+heading+size"}


def _with(
    s: Scene, heading: np.ndarray | None = None, box: np.ndarray | None = None, turn: float = 0.0
) -> Scene:
    rot = np.array([[np.cos(turn), -np.sin(turn)], [np.sin(turn), np.cos(turn)]])
    return Scene(
        positions=s.positions @ rot.T,
        present=s.present,
        object_type=s.object_type,
        object_id=s.object_id,
        heading=(s.heading if heading is None else heading) + turn,
        box=s.box if box is None else box,
    )


@pytest.mark.parametrize("kind", ["trafficpredict", "ed", "sl"])
def test_heading_and_size_change_the_prediction_only_with_the_option(kind: str) -> None:
    s = _scene()
    other = _with(s, heading=s.heading + 1.0, box=s.box * 2)
    cur = s.current
    rich, plain = _predictor(kind, **RICH), _predictor(kind)
    assert not np.allclose(
        rich.predict(s, 6).mean[cur], rich.predict(other, 6).mean[cur], atol=1e-4
    )
    np.testing.assert_array_equal(plain.predict(s, 6).mean[cur], plain.predict(other, 6).mean[cur])


def test_rich_inputs_keep_rotation_equivariance() -> None:
    s = _scene()
    a = 0.7
    rot = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    pr = _predictor("trafficpredict", **RICH)
    cur = s.current
    np.testing.assert_allclose(
        pr.predict(s, 6).mean[cur] @ rot.T, pr.predict(_with(s, turn=a), 6).mean[cur], atol=1e-3
    )


def test_inputs_round_trip_and_unknown_inputs(tmp_path) -> None:
    model = build_model("ed", {"hidden": 8, "embed": 8, **RICH})
    save_checkpoint(tmp_path / "m.safetensors", model, make_header(model, 4, 6))
    back, header = load_model(tmp_path / "m.safetensors")
    assert header["inputs"] == "xy+heading+size" and back.config.inputs == "xy+heading+size"
    with pytest.raises(TpsimError, match="unknown inputs 'xyz'"):
        build_model("ed", {"inputs": "xyz"})
