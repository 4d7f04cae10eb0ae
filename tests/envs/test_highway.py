"""The highway-env ego envs' own keys: bounded like the SUMO ego env's, refused at construction."""

from __future__ import annotations

import pytest

from tpsim.config import from_table
from tpsim.envs.highway import EGO_DEFAULTS, EGO_RANGES, HighwayPredictEnv, IntersectionPredictEnv
from tpsim.envs.sumo_ego import CrossroadConfig
from tpsim.errors import TpsimError


@pytest.mark.parametrize("cls", [HighwayPredictEnv, IntersectionPredictEnv])
@pytest.mark.parametrize(
    ("key", "value", "message"),
    [
        (
            "v_ref",
            0.0,
            r"v_ref: must be in \(0, 100\]",
        ),  # was accepted, then step() divided by zero
        ("v_ref", -5.0, r"v_ref: must be in \(0, 100\]"),
        ("v_max", 1e9, r"v_max: must be in \(0, 100\]"),
        ("episode_duration", 0.0, r"episode_duration: must be in \(0, 3600\]"),
        ("path_ahead", 0.0, r"path_ahead: must be in \[1, 1000\]"),
    ],
)
def test_ego_keys_are_refused_at_construction(
    cls: type, key: str, value: float, message: str
) -> None:
    with pytest.raises(TpsimError, match=f"{cls.__name__} config: {message}"):
        cls(config={key: value})


def test_the_sumo_env_refuses_the_same_values() -> None:
    assert set(EGO_RANGES) == set(EGO_DEFAULTS) - {"ego_policy", "scenario_family"}  # not numbers
    for key in ("v_ref", "v_max", "path_ahead"):
        with pytest.raises(TpsimError, match=f"{key}: must be in"):
            from_table(CrossroadConfig, {key: 0.0}, "c")
