"""``MixedTrafficMixin``: what tpsim adds to a highway-env environment.

The road is highway-env's, vehicles are highway-env's IDM/MOBIL models (``vehicles.py``: cars,
trucks, buses, bicycles), and the mixin adds a continuous vehicle/bicycle flow, pedestrians on
sidewalks and crosswalks (``pedestrian.py``) and yielding (``road.py``). A scenario
(``scenario_envs.py``) is a subclass of a highway-env environment with the mixin in front and
overrides the hooks at the end (entries, crosswalks, pedestrian routes, ...). Coordinates inside are
highway-env's (y down); ``records.road_users`` converts to tpsim's right-handed frame.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from highway_env.envs.common.abstract import AbstractEnv

from tpsim.config import deep_copy
from tpsim.simulators.highway.config import TPSIM_DEFAULTS, merge_config
from tpsim.simulators.highway.pedestrian import (
    Crosswalk,
    Pedestrian,
    PedestrianRoute,
    Wander,
    keep_right,
)
from tpsim.simulators.highway.road import make_mixed
from tpsim.simulators.highway.vehicles import VEHICLE_CLASSES, Car, MixedVehicle

LaneIndex = tuple[str, str, int]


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
    # Set by the highway-env ``AbstractEnv`` this is mixed into (declared for the type checker only:
    # highway-env ships no types, so its objects are Any)
    road: Any
    vehicle: Any
    controlled_vehicles: list[Any]
    config: dict[str, Any]
    np_random: np.random.Generator
    time: float

    if TYPE_CHECKING:  # the constructor of the AbstractEnv this is mixed into

        def __init__(
            self, config: dict[str, Any] | None = None, render_mode: str | None = None
        ) -> None: ...

    # -- configuration ---------------------------------------------------------------------
    @classmethod
    def default_config(cls) -> dict:
        config = super().default_config()  # type: ignore[misc]
        config.update(deep_copy(TPSIM_DEFAULTS))
        config = merge_config(config, cls.SCENARIO_DEFAULTS, f"{cls.__name__}.SCENARIO_DEFAULTS")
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
        """Give highway-env's vehicles kinds and speeds, set the ego up, add bicycles and
        walkers."""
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
        if (
            self.config["ego_policy"] == "idm"
            and ego is not None
            and not isinstance(ego, MixedVehicle)
        ):
            idm_ego = Car.create_from(ego)
            road.vehicles[road.vehicles.index(ego)] = idm_ego
            self.controlled_vehicles[self.controlled_vehicles.index(ego)] = idm_ego
            self._set_speed(idm_ego, "car", self.np_random)
            self.spawned["car"] += 1
        for _ in range(self.config["initial_flow_vehicles"]):
            self._spawn_vehicle_flow(spread=self.INITIAL_VEHICLE_SPREAD)
        rng = self.tpsim_rng
        for _ in range(
            rng.poisson(self.config["bicycles_per_minute"] * self.INITIAL_BICYCLE_MINUTES)
        ):
            self._spawn_bicycle(initial=True, tries=10)
        for _ in range(
            rng.poisson(self.config["pedestrians_per_minute"] * self.INITIAL_PEDESTRIAN_MINUTES)
        ):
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
        params = self.config["idm"].get(kind)
        if (
            params
        ):  # the scenario's behaviour of this kind (vehicles.BEHAVIOUR_KEYS); none: the kind's own
            v.set_behaviour(params, self.tpsim_rng)

    # -- stepping --------------------------------------------------------------------------
    def step(self, action: Any) -> tuple:
        # AbstractEnv's step, not the intersection's: our _simulate already spawns and clears.
        return AbstractEnv.step(self, action)

    def _simulate(self, action: Any = None) -> None:
        AbstractEnv._simulate(self, action)
        self._after_frame()

    def advance(self) -> None:
        """One 0.5 s frame with no agent action (every vehicle on its own model)."""
        self.time += 1 / self.config["policy_frequency"]
        self._simulate(None)

    def _after_frame(self) -> None:
        dt = 1 / self.config["policy_frequency"]
        self._clear()
        self._regulate()
        if self._entries() and self.np_random.uniform() < min(
            1.0, self.config["spawn_probability"] * dt
        ):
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
            v
            for v in road.vehicles
            if v in keep
            or not (
                self._leaving(v) or self.time - getattr(v, "crashed_at", self.time) > self.TOW_AFTER
            )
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
            s = entry.longitudinal + (
                rng.uniform(0, self.INITIAL_BICYCLE_SPREAD) if initial else 0.0
            )
            lo, hi = self.config["desired_speed"]["bicycle"]
            bike = self._spawn_on(entry, "bicycle", s, rng.uniform(lo, hi), rng)
            if bike is not None:
                return bike
        return None

    INITIAL_BICYCLE_SPREAD = 70.0  # [m] along the entry lane

    def _spawn_on(
        self, entry: Entry, kind: str, s: float, speed: float, rng: np.random.Generator
    ) -> MixedVehicle | None:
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
        sigma, tau = self.config["pedestrian_wander"]
        wander = Wander(sigma=float(sigma), tau=float(tau)) if sigma > 0 else None
        share, mean_pause = self.config["pedestrian_pause"]
        pause = None
        if share > 0:  # from a stream of its own, so that walkers' other draws stay as they were
            prng = rng.spawn(1)[0]
            length = float(np.sum(np.linalg.norm(np.diff(route.waypoints, axis=0), axis=1)))
            if prng.uniform() < share:
                pause = (
                    float(prng.uniform(0.1, 0.6)) * length,
                    float(prng.exponential(mean_pause)),
                )
        # spawn() derives a stream without drawing from this one: with sigma = 0 nothing changes
        p = Pedestrian(
            self.road,
            route,
            speed,
            position=position,
            wander=wander,
            rng=rng.spawn(1)[0] if wander is not None else None,
            pause=pause,
        )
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
