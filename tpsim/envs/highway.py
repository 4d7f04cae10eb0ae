"""``tpsim/HighwayPredict-v0`` and ``tpsim/IntersectionPredict-v0``: an agent-driven ego in tpsim's
mixed-traffic highway-env scenarios (``tpsim.simulators.highway.envs``: cars, trucks,
buses, bicycles, pedestrians).

The ego keeps highway-env's lane and route following (steering) and the agent commands its
acceleration only (``Box([-1], [1])``, ``tpsim.envs.road_users.action_to_accel``), exactly as
in the SUMO env; one env step is 0.5 s. Observation ``[4]`` and reward as
``tpsim.envs.ego``. Terminated on a collision of the ego (with a vehicle, bicycle or
pedestrian) or on arrival (``route_length`` metres driven on the highway; the exit reached at
the intersection); truncated after ``duration`` seconds.

``lookahead`` (the ``oracle``) steps a deep copy of the env with the ego holding its speed;
the copy draws the same random numbers, so the forecast is exact whenever the ego then holds
its speed, and otherwise differs only where other road users react to the ego.
"""

from __future__ import annotations

import copy
from typing import Any

import numpy as np
from highway_env.vehicle.controller import MDPVehicle
from highway_env.vehicle.kinematics import Vehicle

from tpsim.config import Range
from tpsim.envs.ego import ego_observation, ego_reward, ego_space
from tpsim.envs.road_users import RoadUsers, action_to_accel, resample_path
from tpsim.errors import TpsimError
from tpsim.format.tracks import FRAME_DT, AgentType
from tpsim.simulators.highway.config import merge_config, scaled
from tpsim.simulators.highway.envs import HwHighwayEnv, HwIntersectionEnv
from tpsim.simulators.highway.records import road_users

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
}
# their bounds: the SUMO ego env's (``CrossroadConfig``), so both refuse v_ref 0 (a division in step())
EGO_RANGES: dict[str, Range] = {
    "episode_duration": Range(0, 3600, lo_open=True),  # [s]
    "route_length": Range(1, 100_000),  # [m]
    "v_ref": Range(0, 100, lo_open=True),  # [m/s]
    "v_max": Range(0, 100, lo_open=True),  # [m/s]
    "path_ahead": Range(1, 1000),  # [m]
    "comfort_weight": Range(0, 1000),
    "collision_penalty": Range(0, 1000),
}


class _AccelVehicle(MDPVehicle):
    """highway-env's route-following ego, but the longitudinal command is an acceleration."""

    commanded_accel = 0.0  # [m/s^2]
    sim_dt = 0.1  # [s]

    def act(self, action: Any = None) -> None:
        self.follow_road()
        steering = float(np.clip(self.steering_control(self.target_lane_index), -self.MAX_STEERING_ANGLE, self.MAX_STEERING_ANGLE))
        # never reverse: stop exactly at zero speed
        accel = max(self.commanded_accel, -self.speed / self.sim_dt)
        Vehicle.act(self, {"steering": steering, "acceleration": accel})


class EgoAccelMixin:
    """Turns a tpsim highway-env scenario into an ego env (put it first among the bases)."""

    metadata = {"render_modes": ["rgb_array"]}

    @classmethod
    def default_config(cls) -> dict:
        config = super().default_config()  # type: ignore[misc]
        config.update(copy.deepcopy(EGO_DEFAULTS))
        config.update(copy.deepcopy(getattr(cls, "EGO_SCENARIO", {})))
        return config

    def __init__(self, config: dict | None = None, render_mode: str | None = None, density: float = 1.0) -> None:
        where = f"{type(self).__name__} config"
        merged = merge_config(self.default_config(), dict(config or {}), where, ranges=EGO_RANGES)
        super().__init__(scaled(merged, density, where), render_mode=render_mode)  # type: ignore[call-arg]
        self.density = density

    def define_spaces(self) -> None:
        super().define_spaces()  # type: ignore[misc]
        from gymnasium import spaces

        self.action_space = spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float32)
        self.observation_space = ego_space(self.config["v_max"], self.config["episode_duration"])

    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple[np.ndarray, dict]:
        super().reset(seed=seed, options=options)  # type: ignore[misc]
        ego = self.vehicle
        ego.__class__ = _AccelVehicle  # keep highway-env's vehicle, swap its controller
        ego.sim_dt = 1.0 / self.config["simulation_frequency"]
        ego.commanded_accel = 0.0
        self._accel, self._progress, self._elapsed = 0.0, 0.0, 0.0
        self._collided, self._other, self._arrived = False, -1, False
        self._route_length = self._route_total()
        self._ped_hits = set(self.road.collision_pairs["vehicle_pedestrian"])
        self._ready = True
        return self._ego_obs(), self._ego_info(0.0)

    def close(self) -> None:
        self._ready = False
        super().close()  # type: ignore[misc]

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict]:
        if not getattr(self, "_ready", False):
            raise TpsimError(f"{type(self).__name__}: step() needs reset() first (the env is new or closed)")
        a = action_to_accel(action)  # before anything moves: a bad action leaves the env as it was
        ego = self.vehicle
        ego.commanded_accel = a
        before = np.array(ego.position, dtype=np.float64)
        self.time += 1 / self.config["policy_frequency"]
        self._simulate(None)
        step = float(np.linalg.norm(np.asarray(ego.position) - before))
        self._progress += step
        self._elapsed += FRAME_DT
        self._accel = a
        self._check_collision()
        self._arrived = not self._collided and self._has_arrived()
        c = self.config
        reward = ego_reward(step, a, self._collided, c["v_ref"], FRAME_DT, c["comfort_weight"], c["collision_penalty"])
        terminated = bool(self._collided or self._arrived)
        truncated = bool(not terminated and self._elapsed >= c["episode_duration"] - 1e-6)
        return self._ego_obs(), reward, terminated, truncated, self._ego_info(step)

    # -- episode bookkeeping ----------------------------------------------------------------
    def _check_collision(self) -> None:
        ego = self.vehicle
        hits = self.road.collision_pairs["vehicle_pedestrian"]
        uid = self.road.uid(ego)
        if any(uid in pair for pair in hits - self._ped_hits):
            self._collided, self._other = True, int(AgentType.PEDESTRIAN)
        self._ped_hits = set(hits)
        if ego.crashed and not self._collided:
            self._collided = True
            others = [v for v in self.road.vehicles if v is not ego and v.crashed]
            if others:
                near = min(others, key=lambda v: float(np.linalg.norm(v.position - ego.position)))
                self._other = int(getattr(near, "TPSIM_TYPE", AgentType.SMALL_VEHICLE))
            else:
                self._other = int(AgentType.OTHER)

    def _route_total(self) -> float:
        return float(self.config["route_length"])

    def _has_arrived(self) -> bool:
        return self._progress >= self._route_length

    def _ego_obs(self) -> np.ndarray:
        frac = self._progress / max(self._route_length, 1e-6)
        return ego_observation(self.observation_space, self.vehicle.speed, self._accel, frac,
                               self.config["episode_duration"] - self._elapsed)

    def _ego_info(self, step: float) -> dict[str, Any]:
        return {"collision": bool(self._collided), "collision_type": int(self._other), "arrived": bool(self._arrived),
                "progress": float(self._progress), "step_progress": float(step),
                "route_length": float(self._route_length), "accel": float(self._accel)}

    # -- tpsim.envs.road_users protocol -----------------------------------------------------
    def road_users(self) -> RoadUsers:
        """Every road user but the ego, right-handed frame (highway-env's y axis flipped)."""
        ego = self.vehicle
        users = [u for u in road_users(self) if u.obj is not ego]
        n = len(users)
        heading = np.array([u.heading for u in users], dtype=np.float64)
        speed = np.array([u.speed for u in users], dtype=np.float64)
        eh = -float(ego.heading)
        return RoadUsers(
            time=float(self.time), keys=tuple(u.tpsim_id for u in users),
            object_type=np.array([u.object_type for u in users], dtype=np.int64),
            xy=np.array([[u.x, u.y] for u in users], dtype=np.float64).reshape(n, 2), heading=heading,
            velocity=(speed[:, None] * np.stack([np.cos(heading), np.sin(heading)], axis=1)).reshape(n, 2),
            length=np.array([u.length for u in users], dtype=np.float64),
            width=np.array([u.width for u in users], dtype=np.float64),
            ego_xy=np.array([ego.position[0], -ego.position[1]], dtype=np.float64), ego_heading=eh,
            ego_speed=float(ego.speed), ego_length=float(ego.LENGTH), ego_width=float(ego.WIDTH),
            ego_path=self._ego_path(),
        )

    def _ego_path(self) -> np.ndarray:
        """``[M, 2]`` the ego's lane centre ahead along its route, 1 m apart, right-handed frame."""
        ego = self.vehicle
        net = self.road.network
        route = ego.route or [ego.lane_index]
        if route[0] != ego.lane_index:
            route = [ego.lane_index, *[r for r in route if r != ego.lane_index]]
        s0 = float(ego.lane.local_coordinates(ego.position)[0])
        pts = [net.position_heading_along_route(route, s0 + d, 0.0, ego.lane_index)[0]
               for d in np.arange(0.0, self.config["path_ahead"] + 1.0, 5.0)]
        p = np.array(pts, dtype=np.float64) * np.array([1.0, -1.0])
        p[0] = [ego.position[0], -ego.position[1]]
        return resample_path(p, 0.0, 1.0, int(self.config["path_ahead"]) + 1)

    def lookahead(self, steps: int, ego_accel: np.ndarray | None = None) -> list[RoadUsers]:
        """Snapshots after each of the next ``steps`` env steps of a deep copy, the ego driving
        ``ego_accel`` ``[steps]`` [m/s^2] (holding its speed if ``None``)."""
        # the road network and the renderer never change in a lookahead: share them
        memo: dict[int, Any] = {id(self.road.network): self.road.network, id(getattr(self, "viewer", None)): None}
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

    EGO_SCENARIO = {"route_length": 300.0, "v_ref": 25.0}


class IntersectionPredictEnv(EgoAccelMixin, HwIntersectionEnv):
    """tpsim's hw-intersection scenario with an agent-driven ego (highway-env picks its exit).

    With ``yield_to_ego`` (the default) the junction traffic yields to the ego in every conflict
    highway-env's regulation detects (``tpsim.envs.yielding``); ``False`` gives highway-env's
    own regulation, which never makes anyone yield to an agent-driven ego.
    """

    EGO_SCENARIO = {"v_ref": 9.0, "v_max": 15.0, "episode_duration": 25.0, "yield_to_ego": True}

    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple[np.ndarray, dict]:
        out = super().reset(seed=seed, options=options)
        if self.config["yield_to_ego"]:
            from tpsim.envs.yielding import yield_to_ego

            yield_to_ego(self.road, self.vehicle)
        return out

    def _route_total(self) -> float:
        ego, net = self.vehicle, self.road.network
        route = ego.route or [ego.lane_index]
        s0 = float(ego.lane.local_coordinates(ego.position)[0])
        total = sum(net.get_lane(li).length for li in route[:-1]) if len(route) > 1 else 0.0
        return float(total - s0 + 25.0)  # highway-env's has_arrived: 25 m into the exit lane

    def _has_arrived(self) -> bool:
        return bool(self.has_arrived(self.vehicle))
