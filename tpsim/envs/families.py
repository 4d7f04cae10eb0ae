"""Scenario families that need prediction, on tpsim's highway-env traffic: ``tpsim/MergePredict-v0``
(``dense_merge``, ``cyclist_merge``) and ``tpsim/StreetPredict-v0`` (``pedestrian_stepout``).

The ego is the agent-driven ego of ``tpsim.envs.highway`` (acceleration only, highway-env's lane
following); every other road user is tpsim's mixed highway-env traffic. Each family is a dict of
config keys (``FAMILIES``) plus the few hooks below, and its doc says why a wrong forecast costs
there. The crossroad's ``left_turn`` (``tpsim.envs.sumo_ego``) and the junction's
(``tpsim.envs.highway``) are the unprotected left turns.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from highway_env.road.lane import AbstractLane
from highway_env.vehicle.kinematics import Vehicle

from tpsim.envs.highway import EgoAccelMixin, _AccelVehicle
from tpsim.format.tracks import AgentType
from tpsim.simulators.highway.mixin import Entry
from tpsim.simulators.highway.pedestrian import Crosswalk, Pedestrian, PedestrianRoute
from tpsim.simulators.highway.scenario_envs import HwHighwayEnv, HwMergeEnv
from tpsim.simulators.highway.vehicles import Bicycle, Car, MixedVehicle

# [Hz] integration: three steps per 0.5 s frame (tpsim's scenarios use 10) keep vehicles within
# ~2 m a step at these urban speeds, so no contact is stepped over, at 60 % of the cost (the ladder
# runs thousands of episodes)
SIM_HZ = 6
URBAN_SPEEDS = {
    "car": [11.0, 14.0],
    "truck": [9.0, 12.0],
    "bus": [9.0, 12.0],
    "bicycle": [4.0, 6.0],
}


class MergingBicycle(Bicycle):
    """A rider who merges off an ending bike lane as long as the vehicle behind can brake at
    5 m/s^2 for it (tpsim's ``Bicycle`` waits until 1 m/s^2 will do): it cuts in, and the ego
    must see it coming."""

    LANE_CHANGE_MIN_ACC_GAIN = 0.2  # [m/s2]
    LANE_CHANGE_MAX_BRAKING_IMPOSED = 5.0  # [m/s2]
    LANE_CHANGE_DELAY = 1.0  # [s]


class MergingCar(Car):
    """A driver coming off the ramp, slower than the main road (8-11 m/s), who zips in as long as
    the vehicle behind can brake at 4.5 m/s^2 (highway-env's MOBIL default: 2)."""

    LANE_CHANGE_MAX_BRAKING_IMPOSED = 4.5  # [m/s2]
    POLITENESS = 0.0
    RAMP_SPEED = (8.0, 11.0)  # [m/s]


class MergePredictEnv(EgoAccelMixin, HwMergeEnv):
    """highway-env's merge (a two-lane road and an on-ramp whose lane ends in an obstacle) at urban
    speeds; the ego drives the main road's right lane, into which the ramp merges.

    ``dense_merge``: cars, trucks and buses come off the ramp in a dense flow (twice a main lane's)
    at 8-11 m/s and zipper into the ego's lane by MOBIL, taking any gap the ego could brake for at
    4.5 m/s^2. A forecast that misses a
    cut-in (a ramp car held to its lane) runs the ego into the car's rear; one that sees
    phantom cut-ins (noisy lateral velocities of cars beside it) brakes for nothing.

    ``cyclist_merge``: the ramp is a bike lane that ends; cyclists (4-6 m/s) merge into the ego's
    lane (13 m/s) as soon as the ego could brake for them at 5 m/s^2. A late forecast means a hard
    stop behind a rider or hitting one; a jumpy one, a ride of needless braking.
    """

    EGO_SCENARIO = {"route_length": 250.0, "v_ref": 13.0, "v_max": 18.0, "episode_duration": 35.0}
    EGO_X = 110.0  # [m] where the ego starts on the main road (the merge zone begins at 230 m)
    SPAWN_SPEED = 12.0  # [m/s]
    INITIAL_BICYCLE_SPREAD = 180.0  # [m] along the ramp at reset
    FAMILIES: dict[str, dict[str, Any]] = {
        "dense_merge": {
            "simulation_frequency": SIM_HZ,
            "desired_speed": URBAN_SPEEDS,
            "spawn_probability": 1.6,
            "initial_flow_vehicles": 10,
            "bicycles_per_minute": 0.0,
            "pedestrians_per_minute": 2.0,
        },
        "cyclist_merge": {
            "simulation_frequency": SIM_HZ,
            "desired_speed": URBAN_SPEEDS,
            "spawn_probability": 0.5,
            "initial_flow_vehicles": 4,
            "bicycles_per_minute": 10.0,
            "pedestrians_per_minute": 2.0,
        },
    }
    RAMP = ("j", "k", 0)

    def _entries(self) -> list[Entry]:
        main = [Entry(("a", "b", 0), 5.0), Entry(("a", "b", 1), 5.0)]
        if self.config["scenario_family"] == "dense_merge":
            return [*main, Entry(self.RAMP, 5.0), Entry(self.RAMP, 5.0)]
        return main

    def _bicycle_entries(self) -> list[Entry]:
        return [Entry(self.RAMP, 5.0)] if self.config["scenario_family"] == "cyclist_merge" else []

    def _spawn_on(
        self, entry: Entry, kind: str, s: float, speed: float, rng: np.random.Generator
    ) -> MixedVehicle | None:
        v = super()._spawn_on(entry, kind, s, speed, rng)
        if isinstance(v, Bicycle):
            v.__class__ = MergingBicycle
        elif type(v) is Car and entry.lane == self.RAMP:
            v.__class__ = MergingCar
            v.set_desired_speed(float(rng.uniform(*MergingCar.RAMP_SPEED)))
            v.speed = min(v.speed, v.desired_speed)
        return v

    def _make_vehicles(self) -> None:
        """The ego ``EGO_X`` down the main road's right lane; the traffic is the mixin's flow."""
        road = self.road
        lane = road.network.get_lane(("a", "b", 1))
        ego = self.action_type.vehicle_class(
            road, lane.position(self.EGO_X, 0.0), speed=0.8 * self.config["v_ref"]
        )
        road.vehicles.append(ego)
        self.vehicle = ego
        self.controlled_vehicles = [ego]


class ParkedCar(Vehicle):
    """A car standing in the parking lane: it never moves, and tpsim's traffic does not touch it.

    It checks no collisions itself (a moving vehicle's check still finds it), so highway-env's
    pairwise collision loop skips the pairs of parked cars, and it has no kinematics to step."""

    TPSIM_TYPE = int(AgentType.SMALL_VEHICLE)
    KIND = "car"
    HEIGHT = 1.5  # [m]
    STATIC = True  # the oracle's lookahead shares it instead of copying it

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.check_collisions = False

    def act(self, action: Any = None) -> None:
        self.action = {"steering": 0.0, "acceleration": 0.0}

    def step(self, dt: float) -> None:
        """Standing still: nothing changes."""


class StreetPredictEnv(EgoAccelMixin, HwHighwayEnv):
    """A straight urban street: the ego's lane beside a parking lane, sidewalks on both sides, and
    mid-block crossings in gaps between parked cars (two standing cars on either side of each).

    ``pedestrian_stepout``: walkers come along the sidewalk and step out between the parked cars
    to cross; half of them are hasty (they go when the ego could still stop at 4.5 m/s^2, not at
    tpsim's 2.5). A walker standing at the kerb is still; one that steps out is in the ego's lane
    within 3 s, about the time the ego needs to stop from its cruising speed: a forecast that
    holds walkers where they are (or lags) sends the ego into them, one that extrapolates noisy
    positions of waiting walkers into the lane stops it for nobody.
    """

    EGO_SCENARIO = {"route_length": 280.0, "v_ref": 10.0, "v_max": 14.0, "episode_duration": 45.0}
    FAMILIES: dict[str, dict[str, Any]] = {
        "pedestrian_stepout": {
            "simulation_frequency": SIM_HZ,
            "lanes_count": 2,
            "vehicles_count": 3,
            "spawn_probability": 0.0,
            "bicycles_per_minute": 0.0,
            "pedestrians_per_minute": 16.0,
            "sidewalk_length": 30.0,
            "desired_speed": {**URBAN_SPEEDS, "car": [8.0, 10.0]},
        },
    }
    EGO_X = 40.0  # [m] where the ego starts
    CROSSINGS = tuple(range(75, 360, 35))  # [m] x of the crossings (gaps in the parked cars)
    PARKED_PER_SIDE = 2
    HASTY_SHARE = 0.5
    HASTY_BRAKE = 4.5  # [m/s2]
    INITIAL_PEDESTRIAN_MINUTES = 0.3

    def _geometry(self) -> tuple[float, float, float]:
        """(parking lane centre y, right sidewalk y, left sidewalk y) [m], highway-env's frame."""
        w = AbstractLane.DEFAULT_WIDTH
        return w, w + w / 2 + 1.5, -w / 2 - 1.5

    def _crosswalks(self) -> list[Crosswalk]:
        park, right, left = self._geometry()
        return [
            Crosswalk(
                centre=np.array([float(x), (right + left) / 2]),
                across=np.array([0.0, 1.0]),
                half_length=(right - left) / 2 - 1.0,
            )
            for x in self.CROSSINGS
        ]

    def _create_vehicles(self) -> None:
        """The ego in lane 0, a few cars ahead of it in the same lane, cars parked in lane 1."""
        road, rng = self.road, self.np_random
        lane0 = road.network.get_lane(("0", "1", 0))
        ego = self.action_type.vehicle_class(
            road, lane0.position(self.EGO_X, 0.0), speed=0.8 * self.config["v_ref"]
        )
        road.vehicles.append(ego)
        self.controlled_vehicles = [ego]
        x = self.EGO_X
        for _ in range(self.config["vehicles_count"]):
            x += float(rng.uniform(40.0, 90.0))
            car = Car(road, lane0.position(x, 0.0), 0.0, 8.0)
            car.enable_lane_change = False
            road.vehicles.append(car)
        park, _, _ = self._geometry()
        for c in self.CROSSINGS:  # two parked cars on each side of each crossing's gap
            for side in (-1, 1):
                x = c + side * (3.5 + Car.LENGTH / 2)
                for _ in range(self.PARKED_PER_SIDE):
                    road.vehicles.append(ParkedCar(road, np.array([x, park]), 0.0, 0.0))
                    x += side * (Car.LENGTH + float(rng.uniform(0.8, 2.0)))

    def _populate(self) -> None:
        super()._populate()
        for v in self.road.vehicles:
            if isinstance(v, MixedVehicle):
                v.enable_lane_change = False  # the moving cars keep to the driving lane

    def _pedestrian_route(self, rng: np.random.Generator) -> PedestrianRoute:
        """Along a sidewalk to a crossing (mostly from the parking side), across, and away."""
        _, right, left = self._geometry()
        k = int(rng.integers(len(self.CROSSINGS)))
        cw = self.road.crosswalks[k]
        side = 1 if rng.uniform() < 0.8 else -1  # +1: from the parking side (highway-env's y down)
        y0, y1 = (right, left) if side > 0 else (left, right)
        x = float(self.CROSSINGS[k])
        far = self.config["sidewalk_length"]
        start = x + float(rng.choice([-1, 1])) * float(rng.uniform(5.0, far))
        end = x + float(rng.choice([-1, 1])) * float(rng.uniform(5.0, far))
        pts = [[start, y0], [x, y0], cw.kerb(side), cw.kerb(-side), [x, y1], [end, y1]]
        return PedestrianRoute(np.array(pts, dtype=float), {2: cw})

    def _spawn_pedestrian(self, initial: bool = False) -> Pedestrian | None:
        p = super()._spawn_pedestrian(initial)
        if p is not None and self.tpsim_rng.uniform() < self.HASTY_SHARE:
            p.accept_brake = self.HASTY_BRAKE
        return p

    def _bicycle_entries(self) -> list[Entry]:
        return []

    def _leaving(self, v: Any) -> bool:
        return isinstance(v, MixedVehicle) and v.position[0] > self.CROSSINGS[-1] + 200.0

    def _pedestrian_gone(self, p: Pedestrian) -> bool:
        return False


__all__ = ["MergePredictEnv", "MergingBicycle", "ParkedCar", "StreetPredictEnv", "_AccelVehicle"]
