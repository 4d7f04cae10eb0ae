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
from tpsim.simulators.highway.envs import HwHighwayEnv, HwMergeEnv
from tpsim.simulators.highway.mixin import Entry
from tpsim.simulators.highway.pedestrian import Crosswalk, Pedestrian, PedestrianRoute
from tpsim.simulators.highway.vehicles import Bicycle, Car, MixedVehicle

URBAN_SPEEDS = {"car": [11.0, 14.0], "truck": [9.0, 12.0], "bus": [9.0, 12.0], "bicycle": [4.0, 6.0]}


class MergingBicycle(Bicycle):
    """A rider who merges off an ending bike lane when the vehicle behind can brake at 3 m/s^2
    (tpsim's ``Bicycle`` waits for 1 m/s^2): it cuts in, and the ego must see it coming."""

    LANE_CHANGE_MIN_ACC_GAIN = 0.2  # [m/s2]
    LANE_CHANGE_MAX_BRAKING_IMPOSED = 3.0  # [m/s2]
    LANE_CHANGE_DELAY = 1.0  # [s]


class MergePredictEnv(EgoAccelMixin, HwMergeEnv):
    """highway-env's merge (a two-lane road and an on-ramp whose lane ends in an obstacle) at urban
    speeds; the ego drives the main road's right lane, into which the ramp merges.

    ``dense_merge``: cars, trucks and buses come off the ramp in a dense flow (twice a main lane's)
    and zipper into the ego's lane by MOBIL, taking gaps in front of it. A forecast that misses a
    cut-in (a ramp car held to its lane) runs the ego into the car's rear; one that sees
    phantom cut-ins (noisy lateral velocities of cars beside it) brakes for nothing.

    ``cyclist_merge``: the ramp is a bike lane that ends; cyclists (4-6 m/s) merge into the ego's
    lane (13 m/s) as soon as the ego could brake for them at 3 m/s^2. A late forecast means a hard
    stop behind a rider or hitting one; a jumpy one, a ride of needless braking.
    """

    EGO_SCENARIO = {"route_length": 330.0, "v_ref": 13.0, "v_max": 18.0, "episode_duration": 40.0}
    SPAWN_SPEED = 12.0  # [m/s]
    INITIAL_BICYCLE_SPREAD = 180.0  # [m] along the ramp at reset
    FAMILIES: dict[str, dict[str, Any]] = {
        "dense_merge": {"desired_speed": URBAN_SPEEDS, "spawn_probability": 1.6, "initial_flow_vehicles": 10,
                        "bicycles_per_minute": 0.0, "pedestrians_per_minute": 2.0},
        "cyclist_merge": {"desired_speed": URBAN_SPEEDS, "spawn_probability": 0.5, "initial_flow_vehicles": 4,
                          "bicycles_per_minute": 10.0, "pedestrians_per_minute": 2.0},
    }
    RAMP = ("j", "k", 0)

    def _entries(self) -> list[Entry]:
        main = [Entry(("a", "b", 0), 5.0), Entry(("a", "b", 1), 5.0)]
        if self.config["scenario_family"] == "dense_merge":
            return [*main, Entry(self.RAMP, 5.0), Entry(self.RAMP, 5.0)]
        return main

    def _bicycle_entries(self) -> list[Entry]:
        return [Entry(self.RAMP, 5.0)] if self.config["scenario_family"] == "cyclist_merge" else []

    def _spawn_on(self, entry: Entry, kind: str, s: float, speed: float, rng: np.random.Generator) -> MixedVehicle | None:
        v = super()._spawn_on(entry, kind, s, speed, rng)
        if isinstance(v, Bicycle):
            v.__class__ = MergingBicycle
        return v

    def _make_vehicles(self) -> None:
        """The ego 30 m down the main road's right lane; the traffic is the mixin's flow."""
        road = self.road
        lane = road.network.get_lane(("a", "b", 1))
        ego = self.action_type.vehicle_class(road, lane.position(30.0, 0.0), speed=0.8 * self.config["v_ref"])
        road.vehicles.append(ego)
        self.vehicle = ego
        self.controlled_vehicles = [ego]


class ParkedCar(Vehicle):
    """A car standing in the parking lane: it never moves, and tpsim's traffic does not touch it."""

    TPSIM_TYPE = int(AgentType.SMALL_VEHICLE)
    KIND = "car"
    HEIGHT = 1.5  # [m]

    def act(self, action: Any = None) -> None:
        self.action = {"steering": 0.0, "acceleration": 0.0}


class StreetPredictEnv(EgoAccelMixin, HwHighwayEnv):
    """A straight urban street: the ego's lane beside a parking lane of standing cars, sidewalks on
    both sides, crossings in the gaps between parked cars.

    ``pedestrian_stepout``: walkers come along the sidewalk and step out between the parked cars
    to cross; half of them are hasty (they go when the ego could still stop at 4.5 m/s^2, not at
    tpsim's 2.5). A walker standing at the kerb is still; one that steps out is in the ego's lane
    within 3 s, about the time the ego needs to stop from its cruising speed: a forecast that
    holds walkers where they are (or lags) sends the ego into them, one that extrapolates noisy
    positions of waiting walkers into the lane stops it for nobody.
    """

    EGO_SCENARIO = {"route_length": 280.0, "v_ref": 10.0, "v_max": 14.0, "episode_duration": 45.0}
    FAMILIES: dict[str, dict[str, Any]] = {
        "pedestrian_stepout": {"lanes_count": 2, "vehicles_count": 3, "spawn_probability": 0.0,
                               "bicycles_per_minute": 0.0, "pedestrians_per_minute": 16.0, "sidewalk_length": 30.0,
                               "desired_speed": {**URBAN_SPEEDS, "car": [8.0, 10.0]}},
    }
    EGO_X = 40.0  # [m] where the ego starts
    CROSSINGS = tuple(range(75, 360, 35))  # [m] x of the crossings (gaps in the parked cars)
    HASTY_SHARE = 0.5
    HASTY_BRAKE = 4.5  # [m/s2]
    INITIAL_PEDESTRIAN_MINUTES = 0.3

    def _geometry(self) -> tuple[float, float, float]:
        """(parking lane centre y, right sidewalk y, left sidewalk y) [m], highway-env's frame."""
        w = AbstractLane.DEFAULT_WIDTH
        return w, w + w / 2 + 1.5, -w / 2 - 1.5

    def _crosswalks(self) -> list[Crosswalk]:
        park, right, left = self._geometry()
        return [Crosswalk(centre=np.array([float(x), (right + left) / 2]), across=np.array([0.0, 1.0]),
                          half_length=(right - left) / 2 - 1.0) for x in self.CROSSINGS]

    def _create_vehicles(self) -> None:
        """The ego in lane 0, a few cars ahead of it in the same lane, cars parked in lane 1."""
        road, rng = self.road, self.np_random
        lane0 = road.network.get_lane(("0", "1", 0))
        ego = self.action_type.vehicle_class(road, lane0.position(self.EGO_X, 0.0), speed=0.8 * self.config["v_ref"])
        road.vehicles.append(ego)
        self.controlled_vehicles = [ego]
        x = self.EGO_X
        for _ in range(self.config["vehicles_count"]):
            x += float(rng.uniform(40.0, 90.0))
            car = Car(road, lane0.position(x, 0.0), 0.0, 8.0)
            car.enable_lane_change = False
            road.vehicles.append(car)
        park, _, _ = self._geometry()
        gaps = [(c - 3.5, c + 3.5) for c in self.CROSSINGS]  # [m] free around each crossing
        x = 10.0
        while x < self.CROSSINGS[-1] + 60.0:
            length = Car.LENGTH
            if not any(lo - length / 2 < x < hi + length / 2 for lo, hi in gaps):
                road.vehicles.append(ParkedCar(road, np.array([x, park]), 0.0, 0.0))
                x += length + float(rng.uniform(0.8, 2.5))
            else:
                x += 1.0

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
