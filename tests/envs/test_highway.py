"""The highway-env ego envs' own keys: bounded like the SUMO ego env's, refused at construction."""

from __future__ import annotations

import numpy as np
import pytest

from tpsim.config import from_table
from tpsim.envs.highway import (
    EGO_DEFAULTS,
    EGO_RANGES,
    HighwayPredictEnv,
    IntersectionPredictEnv,
    route_from_here,
)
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


def test_route_from_here_drops_the_lanes_behind_and_matches_a_none_lane_id() -> None:
    route = [("o0", "ir0", 0), ("ir0", "il1", None), ("il1", "o1", None)]
    assert route_from_here(route, ("ir0", "il1", 0)) == [("ir0", "il1", 0), ("il1", "o1", None)]
    assert route_from_here(route, ("o0", "ir0", 0)) == [("o0", "ir0", 0), *route[1:]]
    assert route_from_here(None, ("a", "b", 1)) == [("a", "b", 1)]
    assert route_from_here(route[1:], ("x", "y", 0)) == [("x", "y", 0), *route[1:]]


def test_the_intersection_ego_path_leads_away_from_the_ego_through_the_turn() -> None:
    # the path once ran back through the turn lane behind the ego after the lane's end (the
    # lane's route entry has no lane id), and the planner checked a path the ego was not on
    env = IntersectionPredictEnv(config={"scenario_family": "left_turn"})
    env.reset(seed=24)
    turned = False
    for _ in range(16):
        users = env.road_users()
        path = users.ego_path - users.ego_xy
        dist = np.linalg.norm(path, axis=1)
        assert (np.diff(dist) > 0).all(), f"path turns back on {env.vehicle.lane_index}"
        turned |= env.vehicle.lane_index[:2] == ("ir0", "il1")
        env.step(np.array([0.3], dtype=np.float32))
    assert turned  # the ego went through the turn lane
    env.close()
