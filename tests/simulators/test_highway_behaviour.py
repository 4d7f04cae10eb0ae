"""highway-env behaviour keys: the ``idm`` table per vehicle kind (with its drifts) and
jaywalkers."""

from __future__ import annotations

import numpy as np
import pytest

from tpsim.errors import TpsimError
from tpsim.simulators.highway import make_env
from tpsim.simulators.highway.roadmap import highway_roadmap
from tpsim.simulators.highway.scenario_envs import resolve_config
from tpsim.simulators.highway.vehicles import Bicycle, Car


@pytest.mark.parametrize(
    ("table", "key"),
    [
        ({"idm": {"cars": {}}}, "idm.cars"),
        ({"idm": {"car": {"time_wanted": 0.0}}}, r"idm.car.time_wanted: must be in \[0.1, 5\]"),
        ({"idm": {"car": {"colour": 1.0}}}, "idm.car.colour: unknown key"),
        (
            {"idm": {"bicycle": {"accel_noise": "much"}}},
            "idm.bicycle.accel_noise: expected a number",
        ),
        ({"pedestrian_jaywalk": 1.5}, "pedestrian_jaywalk"),
    ],
)
def test_bad_behaviour_keys_name_the_key(table: dict, key: str) -> None:
    with pytest.raises(TpsimError, match=key):
        resolve_config(table, "hw-intersection")


def test_jaywalking_needs_crossings_to_jaywalk_beside() -> None:
    with pytest.raises(TpsimError, match="pedestrian_jaywalk: only intersection"):
        resolve_config({"pedestrian_jaywalk": 0.2}, "hw-roundabout")


def _speeds(table: dict, frames: int = 24) -> tuple[dict[int, list[float]], object]:
    env = make_env("hw-intersection", table, seed=5)
    speeds: dict[int, list[float]] = {}
    for _ in range(frames):
        env.unwrapped.advance()
        for v in env.unwrapped.road.vehicles:
            if isinstance(v, Car):
                speeds.setdefault(env.unwrapped.road.uid(v), []).append(float(v.speed))
    return speeds, env


def test_idm_table_sets_the_kind_and_its_drifts_move_the_speed() -> None:
    _, env = _speeds(
        {
            "idm": {
                "car": {"time_wanted": 0.9, "accel_noise": 0.8, "accel_noise_tau": 1.0},
                "bicycle": {"lateral_wander": 0.5, "lane_offset": 0.8},
            }
        },
        frames=2,
    )
    cars = [v for v in env.unwrapped.road.vehicles if type(v) is Car]
    bikes = [v for v in env.unwrapped.road.vehicles if type(v) is Bicycle]
    assert cars and all(v.TIME_WANTED == 0.9 and v.ACCEL_NOISE == 0.8 for v in cars)
    assert Car.TIME_WANTED == 1.5 and Car.ACCEL_NOISE == 0.0  # the class is left alone
    assert all(b.LANE_OFFSET == 0.8 for b in bikes) and Bicycle.LANE_OFFSET == 1.2
    plain, _ = _speeds({})
    noisy, _ = _speeds({"idm": {"car": {"accel_noise": 1.0, "accel_noise_tau": 1.0}}})
    again, _ = _speeds({"idm": {"car": {"accel_noise": 1.0, "accel_noise_tau": 1.0}}})
    assert noisy == again  # seeded

    def change(s: dict[int, list[float]]) -> float:
        return float(np.median([np.mean(np.abs(np.diff(v))) for v in s.values() if len(v) > 4]))

    assert change(noisy) > change(plain)


def test_jaywalkers_cross_at_unmarked_points_that_are_not_drawn() -> None:
    env = make_env("hw-intersection", {"pedestrian_jaywalk": 1.0}, seed=1).unwrapped
    cws = env.road.crosswalks
    unmarked = [cw for cw in cws if not cw.marked]
    assert len(cws) == 4 + len(unmarked) and len(unmarked) == 4 * len(env.JAYWALK_DISTANCES)
    assert all(cw.lanes for cw in unmarked)  # vehicles see them (and yield to walkers on them)
    rng = np.random.default_rng(0)
    crossed = [cw for _ in range(50) for cw in env._pedestrian_route(rng).crossings.values()]
    assert crossed and all(not cw.marked for cw in crossed)
    areas = [kind for kind, _ in highway_roadmap(env).areas]
    assert areas.count("crossing") == 4
    plain = make_env("hw-intersection", {}, seed=1).unwrapped
    assert len(plain.road.crosswalks) == 4
