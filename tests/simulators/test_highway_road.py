"""tpsim's highway-env road: who a vehicle follows, and whom it waits for at a crosswalk."""

from __future__ import annotations

import numpy as np
import pytest
from highway_env.road.road import Road

from tpsim.simulators.highway import make_env
from tpsim.simulators.highway.pedestrian import Pedestrian, PedestrianRoute
from tpsim.simulators.highway.vehicles import Car


@pytest.fixture()
def road():
    """An empty hw-intersection road (its own vehicles and walkers removed)."""
    env = make_env(
        "hw-intersection", {"pedestrians_per_minute": 0.0, "bicycles_per_minute": 0.0}, seed=0
    )
    env.reset(seed=0)
    r = env.unwrapped.road
    r.vehicles.clear()
    r.pedestrians.clear()
    yield r
    env.close()


def _car(road, lane_index: tuple, s: float, speed: float = 8.0) -> Car:
    car = Car.make_on_lane(road, lane_index, s, speed)
    road.vehicles.append(car)
    return car


def test_an_exit_queue_does_not_follow_the_entry_lane_of_its_arm(road) -> None:
    leaving = _car(road, ("il1", "o1", 0), 90.0)
    _car(road, ("o1", "ir1", 0), 5.0)  # just spawned on the same arm, going the other way
    # highway-env's own search (connected lanes on) takes it for the leader: the gridlock's cause
    assert Road.neighbour_vehicles(road, leaving)[0] is not None
    assert road.neighbour_vehicles(leaving)[0] is None
    ahead = _car(road, ("il1", "o1", 0), 97.0)
    assert road.neighbour_vehicles(leaving)[0] is ahead


def _walker_on(road, cw, at: float, direction: int) -> Pedestrian:
    """A committed walker ``at`` metres from the crosswalk's centre, walking towards
    ``direction``."""
    start, end = (
        cw.centre - direction * cw.half_length * cw.across,
        cw.centre + direction * cw.half_length * cw.across,
    )
    route = PedestrianRoute(waypoints=np.array([start, end]), crossings={0: cw})
    p = Pedestrian(road, route, speed=1.3, position=cw.centre + at * cw.across)
    p.committed, p.speed = True, 1.3
    p.heading = float(np.arctan2(*(direction * cw.across)[::-1]))
    cw.users.add(id(p))
    road.pedestrians.append(p)
    return p


def test_a_driver_waits_only_for_walkers_on_or_heading_into_its_lane(road) -> None:
    cw, (lane_index, s_centre) = next((c, c.lanes[0]) for c in road.crosswalks if c.lanes)
    lane = road.network.get_lane(lane_index)
    car = _car(road, lane_index, max(s_centre - 25.0, 0.0))
    side = float(
        np.sign(np.dot(lane.position(s_centre, 0.0) - cw.centre, cw.across))
    )  # the car's half
    assert road.crosswalk_acceleration(car) is None
    far = _walker_on(road, cw, -side * (cw.half_length - 0.5), -int(side))  # far kerb, walking away
    assert road.crosswalk_acceleration(car) is None
    cw.users.discard(id(far))
    _walker_on(
        road, cw, -side * 1.0, int(side)
    )  # just past the centre line, walking into the car's lane
    acc = road.crosswalk_acceleration(car)
    assert acc is not None and acc < 0
