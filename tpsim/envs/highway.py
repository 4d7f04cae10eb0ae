"""``tpsim/HighwayPredict-v0`` and ``tpsim/IntersectionPredict-v0``: an agent-driven ego in tpsim's
mixed-traffic highway-env scenarios (``tpsim.simulators.highway.scenario_envs``: cars, trucks,
buses, bicycles, pedestrians).

The ego keeps highway-env's lane and route following (steering) and the agent commands its
acceleration only (``Box([-1], [1])``, ``tpsim.envs.road_users.action_to_accel``), exactly as
in the SUMO env; one env step is 0.5 s. Observation ``[4]`` and reward as
``tpsim.envs.episode``. Terminated on a collision of the ego (with a vehicle, bicycle or
pedestrian) or on arrival (``route_length`` metres driven on the highway; the exit reached at
the intersection); truncated after ``duration`` seconds.

``lookahead`` (the ``oracle``) steps a deep copy of the env with the ego holding its speed;
the copy draws the same random numbers, so the forecast is exact whenever the ego then holds
its speed, and otherwise differs only where other road users react to the ego.
"""

from __future__ import annotations

import copy
from typing import TYPE_CHECKING, Any

import numpy as np
from highway_env.vehicle.controller import MDPVehicle
from highway_env.vehicle.kinematics import Vehicle

from tpsim.config import Range
from tpsim.envs.episode import EgoEpisode, EpisodeRules, ego_space
from tpsim.envs.road_users import RoadUsers, action_to_accel, resample_path
from tpsim.errors import TpsimError
from tpsim.format.tracks import AgentType
from tpsim.simulators.highway.config import merge_config, scaled
from tpsim.simulators.highway.records import road_users
from tpsim.simulators.highway.scenario_envs import HwHighwayEnv, HwIntersectionEnv

# tpsim's keys on top of the scenario's (units in comments)
EGO_DEFAULTS: dict[str, Any] = {
    "ego_policy": "agent",
    "episode_duration": 30.0,  # [s] truncation
    "route_length": 300.0,  # [m] highway: arrival after this distance
    "v_ref": 25.0,  # [m/s] progress normalisation
    "v_max": 35.0,  # [m/s]
    "path_ahead": 100.0,  # [m] of route given to the planner
    "comfort_weight": 0.1,
    "collision_penalty": 10.0,
    "scenario_family": "",  # the env's FAMILIES key ("" = its first)
}
# their bounds: the SUMO ego env's (``CrossroadConfig``), so both refuse v_ref 0 (a division
# in step())
EGO_RANGES: dict[str, Range] = {
    "episode_duration": Range(0, 3600, lo_open=True),  # [s]
    "route_length": Range(1, 100_000),  # [m]
    "v_ref": Range(0, 100, lo_open=True),  # [m/s]
    "v_max": Range(0, 100, lo_open=True),  # [m/s]
    "path_ahead": Range(1, 1000),  # [m]
    "comfort_weight": Range(0, 1000),
    "collision_penalty": Range(0, 1000),
}


def route_from_here(route: list[tuple] | None, lane_index: tuple) -> list[tuple]:
    """The lanes of ``route`` from the ego's ``lane_index`` on, that lane first.

    highway-env's route entries may leave the lane id ``None`` (any lane of that road) and are
    dropped only as the ego leaves them, so an entry is the ego's lane when its road (``from``,
    ``to``) is, and the entries up to it are behind the ego. Comparing whole indices instead put
    the ego's lane in front of its own route entry, so the path ran on through the same lane
    again, back behind the ego, once the lane ended (the planner then checked a path the ego
    was not on). Off the route, the ego's lane comes first, then the route.
    """
    route = list(route or [])
    here = [i for i, r in enumerate(route) if tuple(r[:2]) == tuple(lane_index[:2])]
    return [lane_index, *route[here[0] + 1 :]] if here else [lane_index, *route]


class _AccelVehicle(MDPVehicle):
    """highway-env's route-following ego, but the longitudinal command is an acceleration."""

    commanded_accel = 0.0  # [m/s^2]
    sim_dt = 0.1  # [s]

    def act(self, action: Any = None) -> None:
        self.follow_road()
        steering = float(
            np.clip(
                self.steering_control(self.target_lane_index),
                -self.MAX_STEERING_ANGLE,
                self.MAX_STEERING_ANGLE,
            )
        )
        # never reverse: stop exactly at zero speed
        accel = max(self.commanded_accel, -self.speed / self.sim_dt)
        Vehicle.act(self, {"steering": steering, "acceleration": accel})


class EgoAccelMixin:
    """Turns a tpsim highway-env scenario into an ego env (put it first among the bases)."""

    metadata = {"render_modes": ["rgb_array"]}
    # Set by the highway-env ``AbstractEnv`` this is mixed into (declared for the type checker only:
    # highway-env ships no types, so its objects are Any)
    config: dict[str, Any]
    vehicle: Any
    road: Any
    time: float

    if TYPE_CHECKING:  # AbstractEnv's (through tpsim's MixedTrafficMixin): one simulation frame

        def _simulate(self, action: Any = None) -> None: ...

    @classmethod
    def default_config(cls) -> dict:
        config = super().default_config()  # type: ignore[misc]
        config.update(copy.deepcopy(EGO_DEFAULTS))
        config.update(copy.deepcopy(getattr(cls, "EGO_SCENARIO", {})))
        return config

    def __init__(
        self, config: dict | None = None, render_mode: str | None = None, density: float = 1.0
    ) -> None:
        where = f"{type(self).__name__} config"
        merged = merge_config(self.default_config(), dict(config or {}), where)
        families = getattr(type(self), "FAMILIES", {"mixed": {}})
        family = merged["scenario_family"] or next(iter(families))
        if family not in families:
            raise TpsimError(
                f"{where}: scenario_family: {family!r} is not one of {', '.join(families)}"
            )
        # a family's settings sit between the env's defaults and the user's own keys
        merged = merge_config(
            merge_config(
                self.default_config(), {**families[family], "scenario_family": family}, where
            ),
            dict(config or {}) | {"scenario_family": family},
            where,
            ranges=EGO_RANGES,
        )
        super().__init__(  # type: ignore[call-arg]
            scaled(merged, density, where), render_mode=render_mode
        )
        self.density = density

    @property
    def scenario_family(self) -> str:
        """The ``FAMILIES`` key this env runs."""
        return str(self.config["scenario_family"])

    def define_spaces(self) -> None:
        super().define_spaces()  # type: ignore[misc]
        from gymnasium import spaces

        self.action_space = spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float32)
        self.observation_space = ego_space(self.config["v_max"], self.config["episode_duration"])

    def reset(
        self, *, seed: int | None = None, options: dict | None = None
    ) -> tuple[np.ndarray, dict]:
        super().reset(seed=seed, options=options)  # type: ignore[misc]
        ego = self.vehicle
        ego.__class__ = _AccelVehicle  # keep highway-env's vehicle, swap its controller
        ego.sim_dt = 1.0 / self.config["simulation_frequency"]
        ego.commanded_accel = 0.0
        c = self.config
        rules = EpisodeRules(
            v_ref=c["v_ref"],
            duration=c["episode_duration"],
            comfort_weight=c["comfort_weight"],
            collision_penalty=c["collision_penalty"],
        )
        self._ped_hits = set(self.road.collision_pairs["vehicle_pedestrian"])
        self._users: RoadUsers | None = None
        self._after_reset()
        self.episode = EgoEpisode(rules, self._route_total(), self.road_users())
        self._ready = True
        return self._ego_obs(), self.episode.info()

    def _after_reset(self) -> None:
        """What a scenario family sets up once the ego is on the road (nothing by default)."""

    def close(self) -> None:
        self._ready = False
        super().close()  # type: ignore[misc]

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict]:
        if not getattr(self, "_ready", False):
            raise TpsimError(
                f"{type(self).__name__}: step() needs reset() first (the env is new or closed)"
            )
        a = action_to_accel(action)  # before anything moves: a bad action leaves the env as it was
        ego = self.vehicle
        ego.commanded_accel = a
        before = np.array(ego.position, dtype=np.float64)
        self.time += 1 / self.config["policy_frequency"]
        self._simulate(None)
        step = float(np.linalg.norm(np.asarray(ego.position) - before))
        collided, other = self._collision()
        arrived = not collided and self._has_arrived(self.episode.progress + step)
        reward, terminated, truncated = self.episode.advance(
            step, a, collided, other, arrived, self.road_users()
        )
        return self._ego_obs(), reward, terminated, truncated, self.episode.info(step)

    # -- episode bookkeeping ----------------------------------------------------------------
    def _collision(self) -> tuple[bool, int]:
        """Whether the ego collided in the last step, and the AgentType of the other party."""
        ego = self.vehicle
        hits = self.road.collision_pairs["vehicle_pedestrian"]
        uid = self.road.uid(ego)
        new_ped = any(uid in pair for pair in hits - self._ped_hits)
        self._ped_hits = set(hits)
        if new_ped:
            return True, int(AgentType.PEDESTRIAN)
        if ego.crashed and not self.episode.collided:
            others = [v for v in self.road.vehicles if v is not ego and v.crashed]
            if others:
                near = min(others, key=lambda v: float(np.linalg.norm(v.position - ego.position)))
                return True, int(getattr(near, "TPSIM_TYPE", AgentType.SMALL_VEHICLE))
            return True, int(AgentType.OTHER)
        return False, -1

    def _route_total(self) -> float:
        return float(self.config["route_length"])

    def _has_arrived(self, progress: float) -> bool:
        return progress >= self.episode.route_length

    def _ego_obs(self) -> np.ndarray:
        return self.episode.observation(self.observation_space, self.vehicle.speed)

    # -- tpsim.envs.road_users protocol -----------------------------------------------------
    def road_users(self) -> RoadUsers:
        """Every road user but the ego, right-handed frame (highway-env's y axis flipped); read
        once per instant (the episode and the prediction wrapper share it)."""
        cached = getattr(self, "_users", None)
        if cached is not None and cached.time == float(self.time):
            return cached
        self._users = self._read_users()
        return self._users

    def _read_users(self) -> RoadUsers:
        ego = self.vehicle
        users = [u for u in road_users(self) if u.obj is not ego]
        n = len(users)
        heading = np.array([u.heading for u in users], dtype=np.float64)
        speed = np.array([u.speed for u in users], dtype=np.float64)
        eh = -float(ego.heading)
        return RoadUsers(
            time=float(self.time),
            keys=tuple(u.tpsim_id for u in users),
            object_type=np.array([u.object_type for u in users], dtype=np.int64),
            xy=np.array([[u.x, u.y] for u in users], dtype=np.float64).reshape(n, 2),
            heading=heading,
            velocity=(
                speed[:, None] * np.stack([np.cos(heading), np.sin(heading)], axis=1)
            ).reshape(n, 2),
            length=np.array([u.length for u in users], dtype=np.float64),
            width=np.array([u.width for u in users], dtype=np.float64),
            ego_xy=np.array([ego.position[0], -ego.position[1]], dtype=np.float64),
            ego_heading=eh,
            ego_speed=float(ego.speed),
            ego_length=float(ego.LENGTH),
            ego_width=float(ego.WIDTH),
            ego_path=self._ego_path(),
        )

    def _ego_path(self) -> np.ndarray:
        """``[M, 2]`` the ego's lane centre ahead along its route, 1 m apart, right-handed frame."""
        ego = self.vehicle
        net = self.road.network
        route = route_from_here(ego.route, ego.lane_index)
        s0 = float(ego.lane.local_coordinates(ego.position)[0])
        pts = [
            net.position_heading_along_route(route, s0 + d, 0.0, ego.lane_index)[0]
            for d in np.arange(0.0, self.config["path_ahead"] + 1.0, 5.0)
        ]
        p = np.array(pts, dtype=np.float64) * np.array([1.0, -1.0])
        p[0] = [ego.position[0], -ego.position[1]]
        return resample_path(p, 0.0, 1.0, int(self.config["path_ahead"]) + 1)

    def lookahead(self, steps: int, ego_accel: np.ndarray | None = None) -> list[RoadUsers]:
        """Snapshots after each of the next ``steps`` env steps of a deep copy, the ego driving
        ``ego_accel`` ``[steps]`` [m/s^2] (holding its speed if ``None``)."""
        # the road network and the renderer never change in a lookahead: share them
        memo: dict[int, Any] = {
            id(self.road.network): self.road.network,
            id(getattr(self, "viewer", None)): None,
        }
        for v in self.road.vehicles:  # road users that never change (parked cars) are shared too
            if getattr(v, "STATIC", False):
                memo[id(v)] = v
        sim = copy.deepcopy(self, memo)
        # tpsim's MixedVehicle copies keep pointing at the original road (cheap copies for
        # highway-env's own predictions): point them at the copy's road and road users
        for v in [*sim.road.vehicles, *getattr(sim.road, "pedestrians", [])]:
            if getattr(v, "road", None) is not None:
                v.road = sim.road
            passing = getattr(v, "_passing", None)
            if passing is not None:
                v._passing = memo.get(id(passing), passing)
        out = []
        for k in range(steps):
            sim.vehicle.commanded_accel = 0.0 if ego_accel is None else float(ego_accel[k])
            sim.time += 1 / sim.config["policy_frequency"]
            sim._simulate(None)
            out.append(sim.road_users())
        return out


class HighwayPredictEnv(EgoAccelMixin, HwHighwayEnv):
    """tpsim's hw-highway scenario with an agent-driven ego."""

    FAMILIES: dict[str, dict[str, Any]] = {"mixed": {}}

    EGO_SCENARIO = {"route_length": 300.0, "v_ref": 25.0}


class IntersectionPredictEnv(EgoAccelMixin, HwIntersectionEnv):
    """tpsim's hw-intersection scenario with an agent-driven ego turning left (highway-env's
    default destination ``o1``).

    With ``yield_to_ego`` (the default) the junction traffic yields to the ego in every conflict
    highway-env's regulation detects (``tpsim.envs.yielding``); ``False`` gives highway-env's
    own regulation, which never makes anyone yield to an agent-driven ego.
    """

    EGO_SCENARIO = {"v_ref": 9.0, "v_max": 15.0, "episode_duration": 25.0, "yield_to_ego": True}
    FAMILIES: dict[str, dict[str, Any]] = {
        # highway-env's ego turns left (its default destination o1), and the junction traffic
        # yields to it (tpsim.envs.yielding): the env as it was before families
        "yielding": {},
        # the same left turn across the oncoming arm, but nobody yields to the ego (highway-env's
        # own regulation, and the ego's turn lane has the lower priority): it must judge the gap in
        # front of each oncoming car from its forecast; a forecast too slow sends it into the car
        "left_turn": {"yield_to_ego": False, "episode_duration": 30.0},
    }

    def _after_reset(self) -> None:
        if self.config["yield_to_ego"]:
            from tpsim.envs.yielding import yield_to_ego

            yield_to_ego(self.road, self.vehicle)

    def _route_total(self) -> float:
        ego, net = self.vehicle, self.road.network
        route = route_from_here(ego.route, ego.lane_index)
        s0 = float(ego.lane.local_coordinates(ego.position)[0])
        total = sum(net.get_lane(li).length for li in route[:-1]) if len(route) > 1 else 0.0
        return float(total - s0 + 25.0)  # highway-env's has_arrived: 25 m into the exit lane

    def _has_arrived(self, progress: float) -> bool:
        return bool(self.has_arrived(self.vehicle))
