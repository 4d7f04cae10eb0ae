"""The vectorised shortcuts of the highway-env road (``lanes.py``, ``road.MixedRoadMixin``) against
highway-env's own one-at-a-time answers, on a busy junction and a roundabout frame by frame."""

from __future__ import annotations

import numpy as np
import pytest
from highway_env.road.lane import CircularLane, StraightLane
from highway_env.road.regulation import RegulatedRoad
from highway_env.road.road import RoadNetwork
from highway_env.vehicle.objects import Landmark

from tpsim.simulators.highway import make_env
from tpsim.simulators.highway.lanes import on_lane_candidates
from tpsim.simulators.highway.road import _RoadUsers, conflicting_pairs


def _reference_neighbours(road, vehicle, lane_index):
    """The search before it was vectorised: every road user on every searched lane."""
    lane = road.network.get_lane(lane_index)
    s = lane.local_coordinates(vehicle.position)[0]
    s_front = s_rear = v_front = v_rear = None
    for v in road.vehicles + road.objects:
        if v is vehicle or isinstance(v, Landmark):
            continue
        for search_lane, offset in road._searched_lanes(lane_index):
            s_v, lat_v = search_lane.local_coordinates(v.position)
            if not search_lane.on_lane(v.position, s_v, lat_v, margin=1):
                continue
            s_v += offset
            if s <= s_v and (s_front is None or s_v <= s_front):
                s_front, v_front = s_v, v
            if s_v < s and (s_rear is None or s_v > s_rear):
                s_rear, v_rear = s_v, v
            break
    return v_front, v_rear


@pytest.mark.parametrize("name", ["hw-intersection", "hw-roundabout"])
def test_fast_searches_answer_as_highway_env(name):
    env = make_env(name, density=2.0, seed=5)
    road = env.unwrapped.road
    checked = conflicts = 0
    for _ in range(30):
        env.unwrapped.advance()
        shared = _RoadUsers(road)
        vehicles = road.vehicles
        for v in vehicles:
            for index in {v.lane_index, v.target_lane_index}:
                ref = _reference_neighbours(road, v, index)
                assert road.neighbour_vehicles(v, index) == ref
                road._users = (
                    shared  # as while the vehicles decide: the users per lane kept for the step
                )
                assert road.neighbour_vehicles(v, index) == ref
                road._users = None
            assert road.network.get_closest_lane_index(
                v.position, v.heading
            ) == RoadNetwork.get_closest_lane_index(road.network, v.position, v.heading)
            assert road.network.get_closest_lane_index(
                v.position
            ) == RoadNetwork.get_closest_lane_index(road.network, v.position)
            checked += 1
        if isinstance(road, RegulatedRoad):  # the junction's regulation (the roundabout has none)
            pairs = [
                (i, j)
                for i in range(len(vehicles) - 1)
                for j in range(i + 1, len(vehicles))
                if RegulatedRoad.is_conflict_possible(vehicles[i], vehicles[j])
            ]
            assert conflicting_pairs(vehicles) == pairs
            conflicts += len(pairs)
    env.close()
    assert checked > 300 and (conflicts > 0 or name != "hw-intersection")


def test_lane_candidates_never_miss_a_position_on_the_lane():
    rng = np.random.default_rng(0)
    lanes = [
        StraightLane([0.0, 0.0], [30.0, 10.0]),
        CircularLane([5.0, -3.0], 12.0, 0.3, 2.5),
        CircularLane([0.0, 0.0], 8.0, np.pi / 2, -np.pi, clockwise=False),
    ]
    pos = rng.uniform(-40, 40, (4000, 2))
    for lane in lanes:
        pos_on = np.array(
            [
                lane.position(s, lat)
                for s, lat in zip(
                    rng.uniform(-6, lane.length + 6, 500), rng.uniform(-3.1, 3.1, 500), strict=True
                )
            ]
        )
        p = np.vstack([pos, pos_on])
        exact = np.array([lane.on_lane(q, *lane.local_coordinates(q), margin=1) for q in p])
        maybe = on_lane_candidates(lane, p, 1.0)
        assert exact.sum() > 100
        assert not (exact & ~maybe).any()  # never misses one
        assert maybe.sum() < exact.sum() + 20  # and tests little more
