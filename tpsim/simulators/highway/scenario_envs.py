"""hw-intersection, hw-roundabout, hw-highway, hw-merge: highway-env environments with mixed
traffic.

Each scenario is a subclass of a highway-env environment (``IntersectionEnv``, ``RoundaboutEnv``,
``HighwayEnv``, ``MergeEnv``) with ``MixedTrafficMixin`` (``mixin.py``) in front; ``ENVS`` is the
registry by environment name and ``resolve_config`` builds a scenario's full config from its table.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from highway_env.envs.highway_env import HighwayEnv
from highway_env.envs.intersection_env import IntersectionEnv
from highway_env.envs.merge_env import MergeEnv
from highway_env.envs.roundabout_env import RoundaboutEnv
from highway_env.road.lane import AbstractLane

from tpsim.errors import TpsimError
from tpsim.simulators.highway.config import merge_config, validate
from tpsim.simulators.highway.mixin import Entry, MixedTrafficMixin
from tpsim.simulators.highway.pedestrian import Crosswalk, Pedestrian, PedestrianRoute
from tpsim.simulators.highway.vehicles import Bicycle, Car


def _arm_frame(k: int) -> tuple[np.ndarray, np.ndarray]:
    """Unit vector out along arm ``k`` (highway-env's corner k) and its left normal."""
    a = np.radians(90 * k)
    u = np.array([-np.sin(a), np.cos(a)])  # corner 0 is +y (south in highway-env's y-down frame)
    return u, np.array([-u[1], u[0]])


class HwIntersectionEnv(MixedTrafficMixin, IntersectionEnv):
    """A four-way junction (highway-env intersection-v0) with crosswalks on every arm."""

    ENV = "intersection"
    SCENARIO_DEFAULTS = {
        "initial_vehicle_count": 10,
        "spawn_probability": 0.6,
        "crosswalk_distance": 13.5,
    }
    CORNER = (
        AbstractLane.DEFAULT_WIDTH + 5 + AbstractLane.DEFAULT_WIDTH / 2
    )  # [m] highway-env's outer_distance

    def _entries(self) -> list[Entry]:
        return [
            Entry((f"o{k}", f"ir{k}", 0), 5.0, tuple(f"o{j}" for j in range(4) if j != k))
            for k in range(4)
        ]

    def _leaving(self, v: Any) -> bool:
        return (
            "il" in v.lane_index[0]
            and "o" in v.lane_index[1]
            and v.lane.local_coordinates(v.position)[0] >= v.lane.length - 4 * Car.LENGTH
        )

    # [m] beyond the crosswalk, where jaywalkers cross an arm (config pedestrian_jaywalk)
    JAYWALK_DISTANCES = (8.0, 16.0, 24.0, 32.0)

    def _crosswalks(self) -> list[Crosswalk]:
        """The four crosswalks (index = arm), then, with jaywalkers, the unmarked crossing points
        of every arm (arm k's at ``4 + k * len(JAYWALK_DISTANCES) + j``)."""
        off, r = self.config["sidewalk_offset"], self.config["crosswalk_distance"]
        out = []
        for k in range(4):
            u, n = _arm_frame(k)
            out.append(Crosswalk(centre=r * u, across=n, half_length=off))
        if self.config["pedestrian_jaywalk"] > 0:
            for k in range(4):
                u, n = _arm_frame(k)
                out += [
                    Crosswalk(centre=(r + d) * u, across=n, half_length=off, marked=False)
                    for d in self.JAYWALK_DISTANCES
                    if r + d < self.config["sidewalk_length"] - 2.0
                ]
        return out

    def _crossing_of(self, arm: int, rng: np.random.Generator) -> Crosswalk:
        """Where a walker crosses ``arm``: its crosswalk, or (a jaywalker) an unmarked point on
        it."""
        cws = self.road.crosswalks
        share = self.config["pedestrian_jaywalk"]
        if share > 0 and rng.uniform() < share:
            unmarked = [
                cw
                for cw in cws[4:]
                if np.dot(cw.centre, _arm_frame(arm)[0]) > 0
                and abs(float(np.dot(cw.centre, _arm_frame(arm)[1]))) < 1e-6
            ]
            if unmarked:
                return unmarked[int(rng.integers(len(unmarked)))]
        return cws[arm]

    def _pedestrian_route(self, rng: np.random.Generator) -> PedestrianRoute:
        """In along one arm, across it, round the corner, maybe across the next arm, out."""
        off, far = self.config["sidewalk_offset"], self.config["sidewalk_length"]
        c = self.CORNER
        a, s = int(rng.integers(4)), int(rng.choice([-1, 1]))
        u, n = _arm_frame(a)
        pts = [far * u + s * off * n]
        crossings = {}
        if rng.uniform() < 0.8:  # cross arm a first
            cw = self._crossing_of(a, rng)
            pts.append(cw.kerb(s))
            crossings[len(pts) - 1] = cw
            pts.append(cw.kerb(-s))
            s = -s
        # round the corner on side s of arm a, onto arm b
        centre, radius = c * u + c * s * n, c - off
        for t in np.linspace(0, np.pi / 2, 5):
            pts.append(centre - radius * (np.cos(t) * s * n + np.sin(t) * u))
        b = next(j for j in range(4) if np.allclose(_arm_frame(j)[0], s * n))
        ub, nb = _arm_frame(b)
        sb = int(round(float(np.dot(nb, u))))
        if rng.uniform() < 0.4:  # and across arm b
            cw = self._crossing_of(b, rng)
            pts.append(cw.kerb(sb))
            crossings[len(pts) - 1] = cw
            pts.append(cw.kerb(-sb))
            sb = -sb
        pts.append(far * ub + sb * off * nb)
        return PedestrianRoute(np.array(pts, dtype=float), crossings)


class HwRoundaboutEnv(MixedTrafficMixin, RoundaboutEnv):
    """highway-env's roundabout-v0 with a flow on all four access roads and crosswalks on them."""

    ENV = "roundabout"
    SCENARIO_DEFAULTS = {
        "spawn_probability": 0.35,
        "initial_flow_vehicles": 8,
        "crosswalk_distance": 55.0,
        "sidewalk_length": 110.0,
        "desired_speed": {
            "car": [12.0, 16.0],
            "truck": [9.0, 12.0],
            "bus": [9.0, 12.0],
            "bicycle": [4.0, 6.0],
        },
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
        ring = [
            v
            for v in road.vehicles
            if v.lane_index[0] in self.RING and v.lane_index[1] in self.RING
        ]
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
        return (
            v.lane_index[1] in self.EXITS
            and v.lane.local_coordinates(v.position)[0] >= v.lane.length - 10
        )

    def _arms(self) -> list[tuple[np.ndarray, np.ndarray]]:
        # access roads run along +y (south), +x (east), -y (north), -x (west) in highway-env's frame
        us = [
            np.array([0.0, 1.0]),
            np.array([1.0, 0.0]),
            np.array([0.0, -1.0]),
            np.array([-1.0, 0.0]),
        ]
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
    """highway-v0: a straight multi-lane motorway, bicycles in the right lane, walkers on the
    verge."""

    ENV = "highway"
    SCENARIO_DEFAULTS = {
        "lanes_count": 3,
        "vehicles_count": 30,
        "spawn_probability": 0.0,
        "bicycles_per_minute": 3.0,
        "pedestrians_per_minute": 4.0,
        "sidewalk_length": 80.0,
        "desired_speed": {
            "car": [22.0, 30.0],
            "truck": [20.0, 24.0],
            "bus": [20.0, 24.0],
            "bicycle": [4.0, 6.0],
        },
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
        return [
            (-edge, lo, hi + 100.0),
            ((self.config["lanes_count"] - 1) * w + edge, lo, hi + 100.0),
        ]


class HwMergeEnv(_StraightRoadMixin, MergeEnv):
    """merge-v0: a two-lane road with an on-ramp, a continuous flow on both, walkers beside it."""

    ENV = "merge"
    SCENARIO_DEFAULTS = {
        "spawn_probability": 0.7,
        "initial_flow_vehicles": 6,
        "bicycles_per_minute": 6.0,
        "pedestrians_per_minute": 6.0,
        "sidewalk_length": 80.0,
        "desired_speed": {
            "car": [22.0, 28.0],
            "truck": [18.0, 22.0],
            "bus": [18.0, 22.0],
            "bicycle": [4.0, 6.0],
        },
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
        return (
            v.lane_index[:2] == self.END
            and v.lane.local_coordinates(v.position)[0] >= v.lane.length - 10
        )

    def _sidewalks(self) -> list[tuple[float, float, float]]:
        w = AbstractLane.DEFAULT_WIDTH
        end = self.road.network.get_lane(("c", "d", 0)).end[0]
        start_cd = self.road.network.get_lane(("c", "d", 0)).start[0]
        return [(-w / 2 - 1.5, 0.0, float(end)), (w + w / 2 + 1.5, float(start_cd), float(end))]


ENVS: dict[str, type[MixedTrafficMixin]] = {
    c.ENV: c for c in (HwIntersectionEnv, HwRoundaboutEnv, HwHighwayEnv, HwMergeEnv)
}
SCENARIO_ENVS = {f"hw-{k}": k for k in ENVS}


def resolve_config(table: dict[str, Any], name: str = "", source: str = "") -> dict[str, Any]:
    """highway-env's ``default_config()`` for the scenario's env merged with ``table``.

    ``table`` holds the scenario's highway-env keys (tpsim's and highway-env's own); its ``env``
    key (or a ``hw-<env>`` name) picks the environment. Raises ``TpsimError`` naming the source
    and an unknown key or a bad value.
    """
    where = source or f"scenario {name!r}"
    env = table.get("env") or SCENARIO_ENVS.get(name, "")
    if env not in ENVS:
        raise TpsimError(f"{where}: env: must be one of {', '.join(sorted(ENVS))}, not {env!r}")
    config = merge_config(ENVS[env].default_config(), dict(table), where)
    config["env"] = env
    validate(config, where)
    return config
