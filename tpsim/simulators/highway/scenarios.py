"""hw-intersection, hw-roundabout, hw-highway, hw-merge: highway-env environments with mixed traffic.

Each scenario is a subclass of a highway-env environment (``IntersectionEnv``, ``RoundaboutEnv``,
``HighwayEnv``, ``MergeEnv``) with ``MixedTrafficMixin`` in front: the road is highway-env's,
vehicles are highway-env's IDM/MOBIL models (``vehicles.py``: cars, trucks, buses, bicycles),
and tpsim adds a continuous vehicle/bicycle flow, pedestrians on sidewalks and crosswalks
(``pedestrian.py``) and yielding (``road.py``). Configuration is highway-env style:
``default_config()`` (highway-env's keys plus tpsim's, ``TPSIM_DEFAULTS``) merged with the
scenario table; unknown keys are errors. Coordinates inside are highway-env's (y down);
``road_users`` converts to tpsim's right-handed frame.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

import numpy as np
from highway_env.envs.common.abstract import AbstractEnv
from highway_env.envs.highway_env import HighwayEnv
from highway_env.envs.intersection_env import IntersectionEnv
from highway_env.envs.merge_env import MergeEnv
from highway_env.envs.roundabout_env import RoundaboutEnv
from highway_env.road.lane import AbstractLane

from tpsim.errors import TpsimError
from tpsim.format.tracks import FRAME_DT
from tpsim.simulators.highway.pedestrian import Crosswalk, Pedestrian, PedestrianRoute, keep_right
from tpsim.simulators.highway.road import make_mixed
from tpsim.simulators.highway.vehicles import VEHICLE_CLASSES, Bicycle, Car, MixedVehicle

CAR_PATH = "tpsim.simulators.highway.vehicles.Car"
LaneIndex = tuple[str, str, int]

# Keys tpsim adds to every highway-env config (units in comments). Nested tables are closed:
# their keys are checked too.
TPSIM_DEFAULTS: dict[str, Any] = {
    "env": "",  # which highway-env environment: intersection | roundabout | highway | merge
    "seed": None,  # default seed of `tpsim generate` (--seed wins)
    "duration": 60.0,  # [s] simulated time written by `tpsim generate`
    "simulation_frequency": 10,  # [Hz] integration steps; a multiple of policy_frequency
    "policy_frequency": 2,  # [Hz] one env step = one 0.5 s frame (fixed)
    "other_vehicles_type": CAR_PATH,
    # highway-env >= 1.12: IDM also sees leaders on the next/previous lane segment, without
    # which followers run into vehicles just past a segment boundary (roundabout entries)
    "neighbour_vehicles_connected_lanes": True,
    "ego_policy": "idm",  # "idm": the ego is one more IDM car; "agent": env.step(action) drives it
    "spawn_probability": 0.6,  # [1/s] chance per second that a new vehicle enters
    "initial_flow_vehicles": 0,  # vehicles placed along the entry roads at reset (on top of highway-env's)
    "vehicle_mix": {"car": 0.8, "truck": 0.1, "bus": 0.1},  # shares of new vehicles
    "desired_speed": {  # [m/s] range each new road user draws its cruising speed from
        "car": [8.0, 10.0], "truck": [6.0, 8.0], "bus": [6.0, 8.0], "bicycle": [4.0, 6.0],
    },
    "bicycles_per_minute": 4.0,  # [1/min] mean bicycle arrivals
    "pedestrians_per_minute": 10.0,  # [1/min] mean pedestrian arrivals
    "pedestrian_speed": [1.35, 0.12],  # [m/s] mean and standard deviation of walking speed
    "sidewalk_offset": 6.5,  # [m] sidewalk centre line from the road axis (2.5 m beyond the kerb)
    "sidewalk_length": 60.0,  # [m] how far out pedestrians start and end their walk
    "crosswalk_distance": 13.5,  # [m] crosswalk centre from the junction centre (junctions only)
}
_CLOSED_TABLES = ("vehicle_mix", "desired_speed")
SCALED_BY_DENSITY = ("spawn_probability", "initial_flow_vehicles", "bicycles_per_minute", "pedestrians_per_minute",
                     "vehicles_count", "initial_vehicle_count")
# the rates that the per-class multipliers (``pedestrians``, ``bicycles``) scale on top of density
CLASS_RATES = {"pedestrians_per_minute": "pedestrians", "bicycles_per_minute": "bicycles"}


@contextmanager
def _class_attrs_restored(cls: type) -> Iterator[None]:
    """highway-env tunes ``other_vehicles_type``'s class attributes in place; undo that after."""
    saved = dict(cls.__dict__)
    try:
        yield
    finally:
        for k in [k for k in cls.__dict__ if k not in saved]:
            delattr(cls, k)
        for k, v in saved.items():
            if k not in ("__dict__", "__weakref__") and cls.__dict__.get(k) is not v:
                setattr(cls, k, v)


@dataclass(frozen=True)
class Entry:
    """Where new vehicles enter: a lane, a longitudinal position [m] and possible destinations."""

    lane: LaneIndex
    longitudinal: float
    destinations: tuple[str, ...] = ()


class MixedTrafficMixin:
    """What tpsim adds to a highway-env environment (put it first among the bases)."""

    ENV = ""
    SCENARIO_DEFAULTS: dict[str, Any] = {}

    # -- configuration ---------------------------------------------------------------------
    @classmethod
    def default_config(cls) -> dict:
        config = super().default_config()  # type: ignore[misc]
        config.update(_deep_copy(TPSIM_DEFAULTS))
        _merge(config, _deep_copy(cls.SCENARIO_DEFAULTS), where="scenario defaults", check=True)
        config["env"] = cls.ENV
        return config

    # -- reset -----------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None) -> Any:
        if seed is not None or not hasattr(self, "_seed_seq"):
            self._seed_seq = np.random.SeedSequence(seed)
        # Pedestrians and bicycles draw from tpsim's own stream; highway-env's stays its own.
        self.tpsim_rng = np.random.default_rng(self._seed_seq.spawn(1)[0])
        self.spawned = {k: 0 for k in ("car", "truck", "bus", "bicycle", "pedestrian")}
        return super().reset(seed=seed, options=options)  # type: ignore[misc]

    def _make_road(self) -> None:
        super()._make_road()  # type: ignore[misc]
        make_mixed(self.road, self._crosswalks())

    def _create_road(self) -> None:  # HighwayEnv's name for _make_road
        super()._create_road()  # type: ignore[misc]
        make_mixed(self.road, self._crosswalks())

    def _reset(self) -> None:
        with _class_attrs_restored(Car):
            super()._reset()  # type: ignore[misc]
        self._populate()

    def _populate(self) -> None:
        """Give highway-env's vehicles kinds and speeds, set the ego up, add bicycles and walkers."""
        road = self.road
        ego = self.vehicle
        for i, v in enumerate(list(road.vehicles)):
            if v is ego or not isinstance(v, MixedVehicle):
                continue
            kind = self._draw_kind()
            if kind != "car":
                heavy = VEHICLE_CLASSES[kind].create_from(v)
                if self._free(heavy, ignore=v):
                    road.vehicles[i] = v = heavy
                else:
                    kind = "car"
            self._set_speed(v, kind, self.np_random)
            self.spawned[kind] += 1
        if self.config["ego_policy"] == "idm" and ego is not None and not isinstance(ego, MixedVehicle):
            idm_ego = Car.create_from(ego)
            road.vehicles[road.vehicles.index(ego)] = idm_ego
            self.controlled_vehicles[self.controlled_vehicles.index(ego)] = idm_ego
            self._set_speed(idm_ego, "car", self.np_random)
            self.spawned["car"] += 1
        for _ in range(self.config["initial_flow_vehicles"]):
            self._spawn_vehicle_flow(spread=self.INITIAL_VEHICLE_SPREAD)
        rng = self.tpsim_rng
        for _ in range(rng.poisson(self.config["bicycles_per_minute"] * self.INITIAL_BICYCLE_MINUTES)):
            self._spawn_bicycle(initial=True, tries=10)
        for _ in range(rng.poisson(self.config["pedestrians_per_minute"] * self.INITIAL_PEDESTRIAN_MINUTES)):
            self._spawn_pedestrian(initial=True)

    TOW_AFTER = 5.0  # [s] a crashed vehicle stays this long
    INITIAL_BICYCLE_MINUTES = 0.3  # [min] of arrivals already on the road at reset
    INITIAL_PEDESTRIAN_MINUTES = 0.6  # [min]

    def _draw_kind(self) -> str:
        mix = self.config["vehicle_mix"]
        kinds = sorted(mix)
        p = np.array([mix[k] for k in kinds], dtype=float)
        return kinds[int(self.np_random.choice(len(kinds), p=p / p.sum()))]

    def _set_speed(self, v: MixedVehicle, kind: str, rng: np.random.Generator) -> None:
        lo, hi = self.config["desired_speed"][kind]
        v.set_desired_speed(rng.uniform(lo, hi))

    # -- stepping --------------------------------------------------------------------------
    def step(self, action: Any) -> tuple:
        # AbstractEnv's step, not the intersection's: our _simulate already spawns and clears.
        return AbstractEnv.step(self, action)  # type: ignore[arg-type]

    def _simulate(self, action: Any = None) -> None:
        AbstractEnv._simulate(self, action)  # type: ignore[arg-type]
        self._after_frame()

    def advance(self) -> None:
        """One 0.5 s frame with no agent action (every vehicle on its own model)."""
        self.time += 1 / self.config["policy_frequency"]
        self._simulate(None)

    def _after_frame(self) -> None:
        dt = 1 / self.config["policy_frequency"]
        self._clear()
        self._regulate()
        if self._entries() and self.np_random.uniform() < min(1.0, self.config["spawn_probability"] * dt):
            self._spawn_vehicle_flow()
        rng = self.tpsim_rng
        for _ in range(rng.poisson(self.config["bicycles_per_minute"] / 60 * dt)):
            self._spawn_bicycle()
        for _ in range(rng.poisson(self.config["pedestrians_per_minute"] / 60 * dt)):
            self._spawn_pedestrian()

    def _clear(self) -> None:
        road = self.road
        keep = self.controlled_vehicles if self.config["ego_policy"] == "agent" else []
        for v in road.vehicles:
            if v.crashed and not hasattr(v, "crashed_at"):
                v.crashed_at = self.time
        # Crashed vehicles are towed away after a while, or they pile the whole queue up.
        road.vehicles = [
            v for v in road.vehicles
            if v in keep or not (self._leaving(v) or self.time - getattr(v, "crashed_at", self.time) > self.TOW_AFTER)
        ]
        for p in [p for p in road.pedestrians if p.finished or self._pedestrian_gone(p)]:
            road.remove_pedestrian(p)

    # -- spawning --------------------------------------------------------------------------
    def _spawn_vehicle_flow(self, spread: float = 0.0) -> MixedVehicle | None:
        """One new vehicle at the first free entry (in random order), ``spread`` [m] down its lane.

        The kind is drawn first and kept across entries, so long vehicles, which need bigger
        gaps, are not under-represented on busy roads.
        """
        rng = self.np_random
        entries = self._entries()
        kind = self._draw_kind()
        for i in rng.permutation(len(entries)):
            entry = entries[int(i)]
            speed = self.SPAWN_SPEED + rng.normal() * 1.0
            s = entry.longitudinal + rng.normal() + (rng.uniform(0, spread) if spread else 0.0)
            v = self._spawn_on(entry, kind, s, speed, rng)
            if v is not None:
                return v
        return None

    INITIAL_VEHICLE_SPREAD = 100.0  # [m]

    SPAWN_SPEED = 8.0  # [m/s]

    def _spawn_bicycle(self, initial: bool = False, tries: int = 5) -> MixedVehicle | None:
        rng = self.tpsim_rng
        for _ in range(tries):
            entries = self._bicycle_entries()
            if not entries:
                return None
            entry = entries[int(rng.integers(len(entries)))]
            s = entry.longitudinal + (rng.uniform(0, self.INITIAL_BICYCLE_SPREAD) if initial else 0.0)
            lo, hi = self.config["desired_speed"]["bicycle"]
            bike = self._spawn_on(entry, "bicycle", s, rng.uniform(lo, hi), rng)
            if bike is not None:
                return bike
        return None

    INITIAL_BICYCLE_SPREAD = 70.0  # [m] along the entry lane

    def _spawn_on(self, entry: Entry, kind: str, s: float, speed: float,
                  rng: np.random.Generator) -> MixedVehicle | None:
        cls = VEHICLE_CLASSES[kind]
        lane = self.road.network.get_lane(entry.lane)
        s = min(max(s, 0.0), lane.length - 1.0)
        lateral = cls.LANE_OFFSET
        v = cls(self.road, lane.position(s, lateral), lane.heading_at(s), max(speed, 0.0))
        if not self._free(v):
            return None
        if entry.destinations:
            v.plan_route_to(entry.destinations[int(rng.integers(len(entry.destinations)))])
        v.randomize_behavior()
        self._set_speed(v, kind, rng)
        v.speed = min(v.speed, v.desired_speed)
        self.road.vehicles.append(v)
        self.spawned[kind] += 1
        return v

    def _free(self, v: MixedVehicle, ignore: Any = None) -> bool:
        """No vehicle too close to ``v``, and none behind it in its lane that could not stop."""
        lane = v.lane
        s, _ = lane.local_coordinates(v.position)
        for o in self.road.vehicles:
            if o is ignore:
                continue
            if np.linalg.norm(o.position - v.position) < 8.0 + (o.LENGTH + v.LENGTH) / 2:
                return False
            s_o, lat_o = lane.local_coordinates(o.position)
            if not lane.on_lane(o.position, s_o, lat_o):
                continue
            rear, front = (o, v) if s_o < s else (v, o)
            gap = abs(s - s_o) - (o.LENGTH + v.LENGTH) / 2
            closing = max(rear.speed - front.speed, 0.0)
            if gap < closing * closing / (2 * 3.0) + rear.speed * 0.5 + 5.0:
                return False
        return True

    def _spawn_pedestrian(self, initial: bool = False) -> Pedestrian | None:
        rng = self.tpsim_rng
        route = self._pedestrian_route(rng)
        if route is None:
            return None
        mean, std = self.config["pedestrian_speed"]
        speed = float(np.clip(rng.normal(mean, std), 0.6 * mean, 1.5 * mean))
        route = PedestrianRoute(keep_right(route.waypoints, rng.uniform(0.1, 0.4)), route.crossings)
        position = None
        if initial:  # somewhere along the first (never a crossing) segment
            a, b = route.waypoints[0], route.waypoints[1]
            position = a + rng.uniform(0, 1) * (b - a)
        p = Pedestrian(self.road, route, speed, position=position)
        for o in self.road.pedestrians:
            if np.linalg.norm(o.position - p.position) < 1.0:
                return None
        self.road.pedestrians.append(p)
        self.spawned["pedestrian"] += 1
        return p

    # -- what each scenario defines ----------------------------------------------------------
    def _regulate(self) -> None:
        """Right-of-way rules beyond highway-env's own, refreshed every frame."""
    def _entries(self) -> list[Entry]:
        return []

    def _bicycle_entries(self) -> list[Entry]:
        return self._entries()

    def _leaving(self, v: Any) -> bool:
        return False

    def _pedestrian_gone(self, p: Pedestrian) -> bool:
        return False

    def _crosswalks(self) -> list[Crosswalk]:
        return []

    def _pedestrian_route(self, rng: np.random.Generator) -> PedestrianRoute | None:
        return None

    # -- output ----------------------------------------------------------------------------
    def road_users(self) -> list[RoadUser]:
        """Every vehicle, bicycle and pedestrian now, in tpsim's right-handed frame."""
        return road_users(self)


@dataclass(frozen=True)
class RoadUser:
    """One road user at one instant, in tpsim's frame (x east, y north, heading CCW from +x)."""

    tpsim_id: int
    object_type: int  # AgentType value
    kind: str  # car | truck | bus | bicycle | pedestrian | obstacle
    x: float  # [m] box centre
    y: float  # [m]
    length: float  # [m]
    width: float  # [m]
    height: float  # [m]
    heading: float  # [rad]
    speed: float  # [m/s]
    obj: Any  # the highway-env object itself


def road_users(env: Any) -> list[RoadUser]:
    """All road users of a tpsim highway-env env, ids attached on first sight.

    highway-env's y axis points down, so y and heading change sign; positions are already box
    centres. Vehicles come first (in highway-env's order), then pedestrians.
    """
    road = env.unwrapped.road
    out = []
    for obj in [*road.vehicles, *road.pedestrians]:
        out.append(RoadUser(
            tpsim_id=road.uid(obj),
            object_type=int(getattr(obj, "TPSIM_TYPE", 1)),
            kind=getattr(obj, "KIND", "car"),
            x=float(obj.position[0]),
            y=-float(obj.position[1]),
            length=float(obj.LENGTH),
            width=float(obj.WIDTH),
            height=float(getattr(obj, "HEIGHT", 1.5)),
            heading=-float(obj.heading),
            speed=float(obj.speed),
            obj=obj,
        ))
    return out


# -- the four scenarios ------------------------------------------------------------------------
def _arm_frame(k: int) -> tuple[np.ndarray, np.ndarray]:
    """Unit vector out along arm ``k`` (highway-env's corner k) and its left normal."""
    a = np.radians(90 * k)
    u = np.array([-np.sin(a), np.cos(a)])  # corner 0 is +y (south in highway-env's y-down frame)
    return u, np.array([-u[1], u[0]])


class HwIntersectionEnv(MixedTrafficMixin, IntersectionEnv):
    """A four-way junction (highway-env intersection-v0) with crosswalks on every arm."""

    ENV = "intersection"
    SCENARIO_DEFAULTS = {"initial_vehicle_count": 10, "spawn_probability": 0.6,
                         "crosswalk_distance": 13.5}
    CORNER = AbstractLane.DEFAULT_WIDTH + 5 + AbstractLane.DEFAULT_WIDTH / 2  # [m] highway-env's outer_distance

    def _entries(self) -> list[Entry]:
        return [Entry((f"o{k}", f"ir{k}", 0), 5.0, tuple(f"o{j}" for j in range(4) if j != k))
                for k in range(4)]

    def _leaving(self, v: Any) -> bool:
        return ("il" in v.lane_index[0] and "o" in v.lane_index[1]
                and v.lane.local_coordinates(v.position)[0] >= v.lane.length - 4 * Car.LENGTH)

    def _crosswalks(self) -> list[Crosswalk]:
        off, r = self.config["sidewalk_offset"], self.config["crosswalk_distance"]
        out = []
        for k in range(4):
            u, n = _arm_frame(k)
            out.append(Crosswalk(centre=r * u, across=n, half_length=off))
        return out

    def _pedestrian_route(self, rng: np.random.Generator) -> PedestrianRoute:
        """In along one arm, across it, round the corner, maybe across the next arm, out."""
        off, far = self.config["sidewalk_offset"], self.config["sidewalk_length"]
        c = self.CORNER
        cws = self.road.crosswalks
        a, s = int(rng.integers(4)), int(rng.choice([-1, 1]))
        u, n = _arm_frame(a)
        pts = [far * u + s * off * n]
        crossings = {}
        if rng.uniform() < 0.8:  # cross arm a first
            pts.append(cws[a].kerb(s))
            crossings[len(pts) - 1] = cws[a]
            pts.append(cws[a].kerb(-s))
            s = -s
        # round the corner on side s of arm a, onto arm b
        centre, radius = c * u + c * s * n, c - off
        for t in np.linspace(0, np.pi / 2, 5):
            pts.append(centre - radius * (np.cos(t) * s * n + np.sin(t) * u))
        b = next(j for j in range(4) if np.allclose(_arm_frame(j)[0], s * n))
        ub, nb = _arm_frame(b)
        sb = int(round(float(np.dot(nb, u))))
        if rng.uniform() < 0.4:  # and across arm b
            pts.append(cws[b].kerb(sb))
            crossings[len(pts) - 1] = cws[b]
            pts.append(cws[b].kerb(-sb))
            sb = -sb
        pts.append(far * ub + sb * off * nb)
        return PedestrianRoute(np.array(pts, dtype=float), crossings)


class HwRoundaboutEnv(MixedTrafficMixin, RoundaboutEnv):
    """highway-env's roundabout-v0 with a flow on all four access roads and crosswalks on them."""

    ENV = "roundabout"
    SCENARIO_DEFAULTS = {
        "spawn_probability": 0.35, "initial_flow_vehicles": 8, "crosswalk_distance": 55.0, "sidewalk_length": 110.0,
        "desired_speed": {"car": [12.0, 16.0], "truck": [9.0, 12.0], "bus": [9.0, 12.0],
                          "bicycle": [4.0, 6.0]},
    }
    SPAWN_SPEED = 12.0  # [m/s]
    EXITS = ("exr", "sxr", "nxr", "wxr")
    SIDES = ("s", "e", "n", "w")
    RING = ("se", "ex", "ee", "nx", "ne", "wx", "we", "sx")
    GIVE_WAY_TIME = 3.5  # [s] an entering vehicle waits for ring traffic closer than this
    GIVE_WAY_DISTANCE = 10.0  # [m] ... or closer than this to the entry point

    def _regulate(self) -> None:
        # highway-env's roundabout has no right of way at all; entering traffic yields to the ring.
        road = self.road
        road.give_way.clear()
        ring = [v for v in road.vehicles if v.lane_index[0] in self.RING and v.lane_index[1] in self.RING]
        for v in road.vehicles:
            idx = v.lane_index
            if idx[1] not in self.RING or idx[0] in self.RING:
                continue
            lane = v.lane
            gap = lane.length - lane.local_coordinates(v.position)[0] - v.LENGTH / 2
            if gap < max(v.speed, 0.0) ** 2 / (2 * 4.0):
                continue  # too late to stop: go
            merge = lane.position(lane.length, 0)
            theta_m = np.arctan2(merge[1], merge[0])
            for o in ring:
                r = float(np.linalg.norm(o.position))
                # ring traffic turns towards decreasing angle in highway-env's frame
                upstream = ((np.arctan2(o.position[1], o.position[0]) - theta_m) % (2 * np.pi)) * r
                near = np.linalg.norm(o.position - merge) < self.GIVE_WAY_DISTANCE + o.LENGTH / 2
                if near or upstream < max(o.speed, 0.1) * self.GIVE_WAY_TIME:
                    road.give_way[id(v)] = (idx, lane.length)
                    break

    def _entries(self) -> list[Entry]:
        return [Entry((f"{d}er", f"{d}es", 0), 5.0, self.EXITS) for d in self.SIDES]

    def _leaving(self, v: Any) -> bool:
        return v.lane_index[1] in self.EXITS and v.lane.local_coordinates(v.position)[0] >= v.lane.length - 10

    def _arms(self) -> list[tuple[np.ndarray, np.ndarray]]:
        # access roads run along +y (south), +x (east), -y (north), -x (west) in highway-env's frame
        us = [np.array([0.0, 1.0]), np.array([1.0, 0.0]), np.array([0.0, -1.0]), np.array([-1.0, 0.0])]
        return [(u, np.array([-u[1], u[0]])) for u in us]

    def _crosswalks(self) -> list[Crosswalk]:
        off, r = self.config["sidewalk_offset"], self.config["crosswalk_distance"]
        return [Crosswalk(centre=r * u, across=n, half_length=off) for u, n in self._arms()]

    def _pedestrian_route(self, rng: np.random.Generator) -> PedestrianRoute:
        """Along an access road's side, crossing it at its crosswalk (mostly)."""
        off, far = self.config["sidewalk_offset"], self.config["sidewalk_length"]
        near = self.config["crosswalk_distance"] - 8.0
        a, s = int(rng.integers(4)), int(rng.choice([-1, 1]))
        u, n = self._arms()[a]
        cw = self.road.crosswalks[a]
        if rng.uniform() < 0.75:
            pts = [far * u + s * off * n, cw.kerb(s), cw.kerb(-s), far * u - s * off * n]
            return PedestrianRoute(np.array(pts), {1: cw})
        ends = [far * u + s * off * n, near * u + s * off * n]
        if rng.uniform() < 0.5:
            ends.reverse()
        return PedestrianRoute(np.array(ends), {})


class _StraightRoadMixin(MixedTrafficMixin):
    """Sidewalks parallel to a straight road along x (no crosswalks): highway and merge."""

    def _sidewalks(self) -> list[tuple[float, float, float]]:
        """(y, x_min, x_max) [m] of each sidewalk centre line (highway-env frame)."""
        raise NotImplementedError

    def _pedestrian_route(self, rng: np.random.Generator) -> PedestrianRoute | None:
        walks = [w for w in self._sidewalks() if w[2] - w[1] > 10.0]
        if not walks:
            return None
        y, x0, x1 = walks[int(rng.integers(len(walks)))]
        start = rng.uniform(x0, x1)
        length = rng.uniform(0.5, 1.0) * self.config["sidewalk_length"] * 2
        end = float(np.clip(start + rng.choice([-1, 1]) * length, x0, x1))
        if abs(end - start) < 5.0:
            end = x1 if start - x0 < x1 - start else x0
        return PedestrianRoute(np.array([[start, y], [end, y]]), {})


class HwHighwayEnv(_StraightRoadMixin, HighwayEnv):
    """highway-v0: a straight multi-lane motorway, bicycles in the right lane, walkers on the verge."""

    ENV = "highway"
    SCENARIO_DEFAULTS = {
        "lanes_count": 3, "vehicles_count": 30, "spawn_probability": 0.0,
        "bicycles_per_minute": 3.0, "pedestrians_per_minute": 4.0, "sidewalk_length": 80.0,
        "desired_speed": {"car": [22.0, 30.0], "truck": [20.0, 24.0], "bus": [20.0, 24.0],
                          "bicycle": [4.0, 6.0]},
    }
    INITIAL_PEDESTRIAN_MINUTES = 1.0

    def _extent(self) -> tuple[float, float]:
        xs = [v.position[0] for v in self.road.vehicles if not isinstance(v, Bicycle)] or [0.0]
        return float(min(xs)), float(max(xs))

    def _bicycle_entries(self) -> list[Entry]:
        # Ahead of the traffic, in the right lane: the cars catch up and overtake (MOBIL).
        _, hi = self._extent()
        lane = self.config["lanes_count"] - 1
        return [Entry(("0", "1", lane), hi + float(self.tpsim_rng.uniform(100.0, 250.0)))]

    INITIAL_BICYCLE_SPREAD = 0.0
    INITIAL_BICYCLE_MINUTES = 1.0

    def _leaving(self, v: Any) -> bool:
        return isinstance(v, Bicycle) and v.position[0] < self._extent()[0] - 150.0

    def _pedestrian_gone(self, p: Pedestrian) -> bool:
        return p.position[0] < self._extent()[0] - 150.0

    def _sidewalks(self) -> list[tuple[float, float, float]]:
        lo, hi = self._extent()
        w = AbstractLane.DEFAULT_WIDTH
        edge = 1.5 + w / 2
        return [(-edge, lo, hi + 100.0), ((self.config["lanes_count"] - 1) * w + edge, lo, hi + 100.0)]


class HwMergeEnv(_StraightRoadMixin, MergeEnv):
    """merge-v0: a two-lane road with an on-ramp, a continuous flow on both, walkers beside it."""

    ENV = "merge"
    SCENARIO_DEFAULTS = {
        "spawn_probability": 0.7, "initial_flow_vehicles": 6, "bicycles_per_minute": 6.0,
        "pedestrians_per_minute": 6.0,
        "sidewalk_length": 80.0,
        "desired_speed": {"car": [22.0, 28.0], "truck": [18.0, 22.0], "bus": [18.0, 22.0],
                          "bicycle": [4.0, 6.0]},
    }
    SPAWN_SPEED = 20.0  # [m/s]
    END = ("c", "d")

    def _entries(self) -> list[Entry]:
        return [Entry(("a", "b", 0), 5.0), Entry(("a", "b", 1), 5.0), Entry(("j", "k", 0), 5.0)]

    def _bicycle_entries(self) -> list[Entry]:
        return [Entry(("a", "b", 1), 5.0)]

    INITIAL_BICYCLE_SPREAD = 220.0
    INITIAL_BICYCLE_MINUTES = 1.0

    def _leaving(self, v: Any) -> bool:
        return v.lane_index[:2] == self.END and v.lane.local_coordinates(v.position)[0] >= v.lane.length - 10

    def _sidewalks(self) -> list[tuple[float, float, float]]:
        w = AbstractLane.DEFAULT_WIDTH
        end = self.road.network.get_lane(("c", "d", 0)).end[0]
        start_cd = self.road.network.get_lane(("c", "d", 0)).start[0]
        return [(-w / 2 - 1.5, 0.0, float(end)), (w + w / 2 + 1.5, float(start_cd), float(end))]


ENVS: dict[str, type[MixedTrafficMixin]] = {
    c.ENV: c for c in (HwIntersectionEnv, HwRoundaboutEnv, HwHighwayEnv, HwMergeEnv)
}
SCENARIO_ENVS = {f"hw-{k}": k for k in ENVS}


# -- configuration from a scenario table ---------------------------------------------------------
def resolve_config(table: dict[str, Any], name: str = "") -> dict[str, Any]:
    """highway-env's ``default_config()`` for the scenario's env merged with ``table``.

    ``table`` is the scenario TOML minus ``simulator``; its ``env`` key (or a ``hw-<env>`` name)
    picks the environment. Raises ``TpsimError`` naming an unknown key or a bad value.
    """
    env = table.get("env") or SCENARIO_ENVS.get(name, "")
    if env not in ENVS:
        raise TpsimError(
            f"scenario {name!r}: env must be one of {', '.join(sorted(ENVS))}, not {env!r}"
        )
    config = ENVS[env].default_config()
    _merge(config, _deep_copy(dict(table)), where=f"scenario {name!r}", check=True)
    config["env"] = env
    _validate(config, name)
    return config


def scaled(config: dict[str, Any], density: float, pedestrians: float = 1.0, bicycles: float = 1.0) -> dict[str, Any]:
    """``config`` with vehicle spawning and pedestrian/bicycle rates multiplied by ``density``,
    and the pedestrian / bicycle rates further by ``pedestrians`` / ``bicycles``."""
    factors = {"density": density, "pedestrians": pedestrians, "bicycles": bicycles}
    for name, value in factors.items():
        if not (value >= 0 and math.isfinite(value)):
            raise TpsimError(f"--{name} must be a non-negative number, not {value}")
    out = _deep_copy(config)
    for key in SCALED_BY_DENSITY:
        if key in out:
            v = out[key] * density * (factors[CLASS_RATES[key]] if key in CLASS_RATES else 1.0)
            out[key] = int(round(v)) if isinstance(config[key], int) else float(v)
    return out


def _merge(base: dict, update: dict, where: str, check: bool, prefix: str = "") -> None:
    for key, value in update.items():
        full = f"{prefix}{key}"
        if key not in base:
            known = ", ".join(sorted(base))
            raise TpsimError(f"{where}: unknown key {full!r} (known: {known})")
        default = base[key]
        if isinstance(default, dict):
            if not isinstance(value, dict):
                raise TpsimError(f"{where}: {full} must be a table")
            if full in _CLOSED_TABLES:
                _merge(default, value, where, check, prefix=f"{full}.")
            else:
                default.update(value)
            continue
        if default is not None and not _same_kind(default, value):
            raise TpsimError(
                f"{where}: {full} must be {type(default).__name__}, not {type(value).__name__} ({value!r})"
            )
        base[key] = float(value) if isinstance(default, float) and not isinstance(value, bool) else value


def _same_kind(default: Any, value: Any) -> bool:
    if isinstance(default, bool) or isinstance(value, bool):
        return isinstance(default, bool) and isinstance(value, bool)
    if isinstance(default, int | float):
        return isinstance(value, int | float) and (isinstance(default, float) or isinstance(value, int))
    return isinstance(value, type(default))


def _validate(c: dict[str, Any], name: str) -> None:
    where = f"scenario {name!r}"
    if c["policy_frequency"] != 2:
        raise TpsimError(f"{where}: policy_frequency must be 2 (frames are {FRAME_DT} s apart)")
    if c["simulation_frequency"] <= 0 or c["simulation_frequency"] % c["policy_frequency"]:
        raise TpsimError(f"{where}: simulation_frequency must be a positive multiple of 2")
    if not c["duration"] > 0:
        raise TpsimError(f"{where}: duration must be positive, not {c['duration']}")
    if c["seed"] is not None and (isinstance(c["seed"], bool) or not isinstance(c["seed"], int) or c["seed"] < 0):
        raise TpsimError(f"{where}: seed must be a non-negative integer, not {c['seed']!r}")
    if c["ego_policy"] not in ("idm", "agent"):
        raise TpsimError(f"{where}: ego_policy must be 'idm' or 'agent', not {c['ego_policy']!r}")
    mix = c["vehicle_mix"]
    if any(v < 0 for v in mix.values()) or sum(mix.values()) <= 0:
        raise TpsimError(f"{where}: vehicle_mix shares must be >= 0 and not all zero")
    for kind, rng in c["desired_speed"].items():
        if len(rng) != 2 or not 0 < rng[0] <= rng[1]:
            raise TpsimError(f"{where}: desired_speed.{kind} must be [low, high] with 0 < low <= high")
    for key in ("spawn_probability", "bicycles_per_minute", "pedestrians_per_minute"):
        if c[key] < 0:
            raise TpsimError(f"{where}: {key} must be >= 0, not {c[key]}")
    ps = c["pedestrian_speed"]
    if len(ps) != 2 or ps[0] <= 0 or ps[1] < 0:
        raise TpsimError(f"{where}: pedestrian_speed must be [mean > 0, std >= 0]")


def _deep_copy(d: dict) -> dict:
    return {k: _deep_copy(v) if isinstance(v, dict) else (list(v) if isinstance(v, list) else v)
            for k, v in d.items()}


def to_toml(config: dict[str, Any]) -> str:
    """The resolved config as TOML text (keys sorted; ``None`` values, which TOML lacks, left out)."""
    lines: list[str] = []
    tables = []
    for k in sorted(config):
        v = config[k]
        if v is None:
            continue
        if isinstance(v, dict):
            tables.append((k, v))
        else:
            lines.append(f"{k} = {_toml_value(v)}")
    for k, v in tables:
        lines.append("")
        lines.append(f"[{k}]")
        lines.extend(f"{kk} = {_toml_value(vv)}" for kk, vv in sorted(v.items()) if vv is not None
                     and not isinstance(vv, dict))
        for kk, vv in sorted(v.items()):
            if isinstance(vv, dict):
                lines.append(f"{kk} = {{ " + ", ".join(f"{a} = {_toml_value(b)}" for a, b in sorted(vv.items())) + " }")
    return "\n".join(lines) + "\n"


def _toml_value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int | float | np.integer | np.floating):
        return repr(float(v)) if isinstance(v, float | np.floating) else str(int(v))
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, list | tuple):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TpsimError(f"cannot write {v!r} to TOML")
