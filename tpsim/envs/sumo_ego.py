"""``tpsim/Crossroad-v0``: an ego vehicle driven through the SUMO crossroad by the agent.

One env step is 0.5 s (five SUMO steps of 0.1 s). The ego follows a random route through the
junction (straight or turning); the agent commands only its acceleration (``Box([-1], [1])``,
see ``tpsim.envs.road_users.action_to_accel``). SUMO's safety checks are off for the ego
(speed mode 32: no safe speed, no acceleration limits, no right of way, no red lights, so what
the agent commands is what happens); every other car, bus, truck, bicycle and pedestrian is
driven by SUMO, whose collision detection stays on (``--collision.action warn``,
``--collision.check-junctions``, ``--collision.mingap-factor 0``). The simulation is built by
the library (``tpsim.simulators.sumo``): its default demand (``DemandConfig``) at ``density``
between fringe edges, its vehicle types (made deterministic) and its command line.

Reward per step: ``progress / (v_ref * dt) - 0.1 * (a / a_lim)^2 - 10 * collision`` where
``progress`` [m] is the distance the ego covered along its route, ``a`` the commanded
acceleration and ``a_lim`` the limit on its side (``A_MIN`` or ``A_MAX``).
Terminated on a collision involving the ego or on arrival; truncated after ``duration`` s.

libsumo holds one simulation per process and is not thread-safe: one ``CrossroadEnv`` may be
running per process (a second one raises on ``reset``). Use
``gymnasium.make_vec(..., vectorization_mode="async")`` for several.
"""

from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Annotated, Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from tpsim.config import Range, from_table, to_table
from tpsim.envs.ego import ego_observation, ego_reward, ego_space
from tpsim.envs.road_users import RoadUsers, action_to_accel, resample_path
from tpsim.errors import TpsimError
from tpsim.format.tracks import FRAME_DT, AgentType
from tpsim.simulators.base import DENSITY_RANGE
from tpsim.simulators.lifetime import GuardedScratch
from tpsim.simulators.sumo.config import (
    VCLASS,
    DemandConfig,
    SumoScenario,
    VTypeConfig,
    default_vtypes,
)
from tpsim.simulators.sumo.convert import object_type_of_vclass
from tpsim.simulators.sumo.tools import sumo_messages

EGO = "ego"
SPEED_MODE_MANUAL = 32  # bits 0-4 off (no safe speed, accel/decel limits, right of way, red lights); bit 5 on
EPISODE_SLACK = 60.0  # [s] demand and SUMO's --end beyond warm-up + duration (ego insertion, lookahead)
# on top of the library's command line: collisions checked on junctions too and at zero gap;
# saved states (the lookahead) carry the random number generators and the persons, and the
# oracle's save / load must not round positions to 1 cm
ENV_OPTIONS = ("--collision.check-junctions", "true", "--collision.mingap-factor", "0",
               "--save-state.rng", "true", "--save-state.transportables", "true", "--save-state.precision", "6")
_ACTIVE: CrossroadEnv | None = None  # the env owning this process's libsumo simulation


Speed = Annotated[float, Range(0, 100, lo_open=True)]  # [m/s]
Weight = Annotated[float, Range(0, 1000)]


@dataclass(frozen=True)
class CrossroadConfig:
    """Settings of the SUMO ego env (``default_config()`` merged with the user's dict)."""

    network: str = "crossroad"  # sumo_nets/<name>.net.xml or a path
    density: Annotated[float, DENSITY_RANGE] = 1.0  # multiplies every demand rate of the SUMO DemandConfig
    duration: Annotated[float, Range(0, 3600, lo_open=True)] = 80.0  # [s] time limit (truncation): a 90 s signal cycle may hold the ego 45 s
    warmup: Annotated[float, Range(0, 3600)] = 40.0  # [s] simulated before the ego enters, so the junction is busy
    step_length: Annotated[float, Range(0, 0.5, lo_open=True)] = 0.1  # [s] SUMO step
    ego_speed: Annotated[float, Range(0, 100)] = 8.0  # [m/s] speed at which the ego enters
    v_ref: Speed = 11.11  # [m/s] the speed the progress reward is normalised by (the limit)
    v_max: Speed = 15.0  # [m/s] the ego never goes faster
    path_ahead: Annotated[float, Range(1, 1000)] = 100.0  # [m] of route given to the planner
    collision_penalty: Weight = 10.0
    comfort_weight: Weight = 0.1

    def check(self, source: str) -> None:
        if abs(FRAME_DT / self.step_length - round(FRAME_DT / self.step_length)) > 1e-9:
            raise TpsimError(f"{source}: step_length must divide {FRAME_DT} s, not {self.step_length}")


def default_config() -> dict[str, Any]:
    """Every key of ``CrossroadConfig`` with its default."""
    return to_table(CrossroadConfig())


def make_config(config: dict[str, Any] | None) -> CrossroadConfig:
    """Merge ``config`` into the defaults; unknown keys and out-of-range values are errors naming the key."""
    return from_table(CrossroadConfig, dict(config or {}), "Crossroad config")


def _deterministic(vt: VTypeConfig, name: str) -> VTypeConfig:
    """``vt`` without driver randomness (see ``CrossroadEnv.scenario``)."""
    if name == "pedestrian":
        return replace(vt, speed_dev=0.0, desired_max_speed=vt.max_speed)
    # LC2013: SL2015 is the sublane model, and the env runs without sublanes
    return replace(vt, speed_dev=0.0, sigma=0.0, desired_max_speed=vt.max_speed, lane_change_model="LC2013")


class CrossroadEnv(gym.Env):
    """The ego drives one route through the crossroad; observation ``[4]``: speed [m/s],
    last acceleration [m/s^2], route progress [0-1], time left [s]."""

    metadata = {"render_modes": []}

    def __init__(self, config: dict[str, Any] | None = None, render_mode: str | None = None) -> None:
        if render_mode is not None:
            raise TpsimError(f"Crossroad: render mode {render_mode!r} is not supported (none are)")
        self.config = make_config(config)
        self.render_mode = None
        c = self.config
        self.dt = FRAME_DT
        self.substeps = round(FRAME_DT / c.step_length)
        self.action_space = spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float32)
        self.observation_space = ego_space(c.v_max, c.duration)
        from tpsim.simulators.sumo.demand import auto_od_pairs, read_net
        from tpsim.simulators.sumo.tools import resolve_network

        self.net_file = resolve_network(c.network)
        self._net = read_net(self.net_file)
        # the ego's routes: the library's fringe-to-fringe pairs for cars, as edge lists
        pairs = auto_od_pairs(self._net, "passenger", DemandConfig().max_od_pairs, np.random.default_rng(0))
        self._routes = [self._edges(a, b) for a, b, _ in pairs]
        if not self._routes:
            raise TpsimError(f"Crossroad: network {self.net_file.name} has no route for the ego")
        self._scratch: GuardedScratch | None = None  # demand and statistics files, removed however the process ends
        self._tmp: str | None = None
        self._started = False
        self._types: dict[str, tuple[int, float, float]] = {}  # SUMO vType id -> (AgentType, length, width)

    def _edges(self, a: str, b: str) -> list[str]:
        path, _ = self._net.getShortestPath(self._net.getEdge(a), self._net.getEdge(b), vClass="passenger")
        return [e.getID() for e in path]

    # -- the libsumo simulation -------------------------------------------------------
    def scenario(self, seed: int) -> SumoScenario:
        """The SUMO scenario of an episode: the library's default demand at ``density``, its
        vehicle types made deterministic, and no sublanes or teleports.

        Drivers are deterministic (sigma 0, no speed deviation): SUMO's saved state does not
        replay Krauss dawdling or per-agent speed factors, and the oracle's lookahead must match
        what then happens.
        """
        c = self.config
        vtypes = {k: _deterministic(vt, k) for k, vt in default_vtypes().items()}
        return SumoScenario(
            network=c.network, duration=c.duration + EPISODE_SLACK, warmup=c.warmup, step_length=c.step_length,
            seed=seed, lateral_resolution=0.0, collision_action="warn", time_to_teleport=-1.0, vtypes=vtypes,
        )

    def _start(self, seed: int) -> None:
        global _ACTIVE
        import libsumo

        from tpsim.simulators.sumo.demand import write_demand
        from tpsim.simulators.sumo.runner import sumo_command

        if _ACTIVE is not None and _ACTIVE is not self:
            raise TpsimError(
                "libsumo runs one simulation per process and another CrossroadEnv holds it: close it, "
                "or use gymnasium.make_vec(..., vectorization_mode='async')"
            )
        if self._tmp is None:
            self._scratch = GuardedScratch("crossroad")
            self._tmp = str(self._scratch.path)
        scen = self.scenario(seed)
        # the ego's type lives in the route file too: a loaded state (the lookahead) keeps only
        # what the input files define
        ego = replace(scen.vtypes["car"], max_speed=self.config.v_max, desired_max_speed=self.config.v_max)
        info = write_demand(scen, self.net_file, Path(self._tmp), density=self.config.density, source="Crossroad",
                            net=self._net, extra_vtypes={EGO: ("passenger", ego)})
        self._types = {name: (object_type_of_vclass(VCLASS[name]), vt.length, vt.width) for name, vt in scen.vtypes.items()}
        self._types[EGO] = (object_type_of_vclass("passenger"), ego.length, ego.width)
        args = sumo_command(scen, self.net_file, info.route_file, Path(self._tmp) / "statistics.xml", extra=ENV_OPTIONS)
        with sumo_messages(Path(self._tmp) / "sumo.log") as explain:  # SUMO's error lines into the error, not the terminal
            try:
                if self._started and libsumo.simulation.isLoaded():
                    libsumo.load(args[1:])
                else:
                    libsumo.start(args)
            except libsumo.TraCIException as exc:
                raise TpsimError(f"Crossroad: SUMO could not load the episode: {explain(exc)}") from None
        _ACTIVE, self._started = self, True

    def close(self) -> None:
        global _ACTIVE
        if _ACTIVE is self:
            import libsumo

            libsumo.close()
            _ACTIVE = None
        self._started = False
        if self._scratch is not None:
            self._scratch.cleanup()
            self._scratch = None
        self._tmp = None

    # -- the ego ----------------------------------------------------------------------
    def _insert_ego(self, rng: np.random.Generator) -> None:
        import libsumo

        c = self.config
        libsumo.route.add("r_ego", self._routes[int(rng.integers(len(self._routes)))])
        libsumo.vehicle.add(EGO, "r_ego", typeID=EGO, depart="now", departLane="best", departPos="5",
                            departSpeed=str(c.ego_speed))
        for _ in range(round(20.0 / c.step_length)):
            libsumo.simulationStep()
            if EGO in libsumo.vehicle.getIDList():
                break
        else:
            raise TpsimError("Crossroad: the ego could not enter the network within 20 s")
        # a state saved in the step the ego was inserted loads it frozen at its departure
        # position (the oracle's lookahead saves and loads one at once): let it drive one step
        libsumo.simulationStep()
        libsumo.vehicle.setSpeedMode(EGO, SPEED_MODE_MANUAL)
        libsumo.vehicle.setLaneChangeMode(EGO, 0)
        self._path = self._route_polyline()
        self._s = self._project(self._ego_centre()[0], 0.0, len(self._path_s))
        self._s0 = self._s
        self._route_length = float(self._path_s[-1] - self._s0)

    def _route_polyline(self) -> np.ndarray:
        """``[P, 2]`` lane centre lines the ego will drive (its lanes and the junction's internal lanes)."""
        import libsumo

        edges = libsumo.vehicle.getRoute(EGO)
        lane = libsumo.vehicle.getLaneID(EGO)
        pts = list(libsumo.lane.getShape(lane))
        for nxt in edges[1:]:
            links = [lk for lk in libsumo.lane.getLinks(lane) if libsumo.lane.getEdgeID(lk[0]) == nxt]
            if not links:
                break
            via, lane = links[0][4], links[0][0]
            # a connection with an internal junction (a turn that waits inside the junction)
            # runs over several internal lanes: follow them all, or the path cuts the corner
            while via:
                pts += list(libsumo.lane.getShape(via))
                inner = libsumo.lane.getLinks(via)
                via = inner[0][4] if inner else ""
            pts += list(libsumo.lane.getShape(lane))
        p = np.array(pts, dtype=np.float64)
        keep = np.concatenate([[True], np.linalg.norm(np.diff(p, axis=0), axis=1) > 1e-6])
        p = p[keep]
        self._path_s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(p, axis=0), axis=1))])
        return p

    def _project(self, xy: np.ndarray, s_prev: float, window: int = 12) -> float:
        """Arc length [m] of the point of the route closest to ``xy``, searching forward from ``s_prev``."""
        p, s = self._path, self._path_s
        i0 = max(int(np.searchsorted(s, s_prev)) - 1, 0)
        i1 = min(i0 + window, len(p) - 1)
        best, best_d = s_prev, np.inf
        for i in range(i0, max(i1, i0 + 1)):
            if i + 1 >= len(p):
                break
            a, b = p[i], p[i + 1]
            ab = b - a
            u = float(np.clip(np.dot(xy - a, ab) / max(np.dot(ab, ab), 1e-12), 0.0, 1.0))
            d = float(np.linalg.norm(a + u * ab - xy))
            if d < best_d:
                best, best_d = s[i] + u * (s[i + 1] - s[i]), d
        return max(best, s_prev)

    def _ego_centre(self) -> tuple[np.ndarray, float]:
        import libsumo

        from tpsim.simulators.sumo.convert import sumo_to_centre

        x, y = libsumo.vehicle.getPosition(EGO)
        cx, cy, h = sumo_to_centre(np.array([x]), np.array([y]), np.array([libsumo.vehicle.getAngle(EGO)]),
                                   np.array([self._types["ego"][1]]))
        return np.array([cx[0], cy[0]]), float(h[0])

    # -- gymnasium API --------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        import libsumo

        rng = self.np_random
        self._start(int(rng.integers(2**31 - 1)))
        c = self.config
        for _ in range(round(c.warmup / c.step_length)):
            libsumo.simulationStep()
        self._insert_ego(rng)
        self._t0 = libsumo.simulation.getTime()
        self._accel = 0.0
        self._collided = False
        self._other: int = -1
        self._arrived = False
        self._last_users: RoadUsers | None = None
        self._last_users = self.road_users()
        return self._obs(), self._info(0.0)

    def step(self, action: np.ndarray):
        import libsumo

        if not self._started or _ACTIVE is not self:
            raise TpsimError("Crossroad: step() needs reset() first (the env is new or closed)")
        c = self.config
        a = action_to_accel(action)  # before anything moves: a bad action leaves the env as it was
        s_before = self._s
        done = self._collided or self._arrived
        v = float(self._last_users.ego_speed) if self._last_users else 0.0
        for _ in range(self.substeps):
            if done:
                break
            v = float(np.clip(v + a * c.step_length, 0.0, c.v_max))
            libsumo.vehicle.setSpeed(EGO, v)
            libsumo.simulationStep()
            for col in libsumo.simulation.getCollisions():
                if EGO in (col.collider, col.victim):
                    self._collided = True
                    other_type = col.victimType if col.collider == EGO else col.colliderType
                    self._other = int(self._types.get(other_type, (AgentType.OTHER,))[0])
            if EGO not in libsumo.vehicle.getIDList():
                self._arrived = not self._collided
                done = True
            done = done or self._collided
        self._accel = a
        if EGO in libsumo.vehicle.getIDList():
            self._s = self._project(self._ego_centre()[0], self._s)
        elif self._arrived:
            self._s = self._s0 + self._route_length
        self._last_users = self.road_users()
        progress = self._s - s_before
        reward = ego_reward(progress, a, self._collided, c.v_ref, self.dt, c.comfort_weight, c.collision_penalty)
        terminated = bool(self._collided or self._arrived)
        truncated = bool(not terminated and self._elapsed() >= c.duration - 1e-6)
        return self._obs(), float(reward), terminated, truncated, self._info(progress)

    def _elapsed(self) -> float:
        import libsumo

        return float(libsumo.simulation.getTime() - self._t0)

    def _obs(self) -> np.ndarray:
        frac = (self._s - self._s0) / max(self._route_length, 1e-6)
        return ego_observation(self.observation_space, self._last_users.ego_speed, self._accel, frac,
                               self.config.duration - self._elapsed())

    def _info(self, progress: float) -> dict[str, Any]:
        return {
            "collision": bool(self._collided), "collision_type": int(self._other), "arrived": bool(self._arrived),
            "progress": float(self._s - self._s0), "step_progress": float(progress),
            "route_length": float(self._route_length), "accel": float(self._accel),
        }

    # -- tpsim.envs.road_users protocol ---------------------------------------------
    def road_users(self) -> RoadUsers:
        """Every vehicle and person now (ego excluded), box centres, right-handed frame."""
        import libsumo

        from tpsim.simulators.sumo.convert import sumo_to_centre

        if self._last_users is not None and self._last_users.time == float(libsumo.simulation.getTime()):
            return self._last_users  # step() just read this instant (the prediction wrapper asks again)
        if EGO not in libsumo.vehicle.getIDList():
            if self._last_users is None:
                raise TpsimError("Crossroad: no ego in the simulation")
            return self._last_users  # arrived or gone: the last pose stands
        keys: list[str] = []
        rows: list[tuple[float, float, float, float, float, float, int, bool]] = []
        for vid in libsumo.vehicle.getIDList():
            if vid == EGO:
                continue
            ty, ln, wd = self._types.get(libsumo.vehicle.getTypeID(vid), (int(AgentType.OTHER), 4.5, 1.8))
            x, y = libsumo.vehicle.getPosition(vid)
            rows.append((x, y, libsumo.vehicle.getAngle(vid), libsumo.vehicle.getSpeed(vid), ln, wd, ty, True))
            keys.append(vid)
        for pid in libsumo.person.getIDList():
            ty, ln, wd = self._types["pedestrian"]
            x, y = libsumo.person.getPosition(pid)
            rows.append((x, y, libsumo.person.getAngle(pid), libsumo.person.getSpeed(pid), ln, wd, ty, False))
            keys.append(pid)
        arr = np.array([r[:6] for r in rows], dtype=np.float64).reshape(-1, 6)
        cx, cy, heading = sumo_to_centre(arr[:, 0], arr[:, 1], arr[:, 2], arr[:, 4], np.array([r[7] for r in rows], dtype=bool))
        speed = arr[:, 3]
        ego_xy, ego_h = self._ego_centre()
        ahead = resample_path(self._path, self._s, 1.0, int(self.config.path_ahead) + 1)
        return RoadUsers(
            time=float(libsumo.simulation.getTime()), keys=tuple(keys),
            object_type=np.array([r[6] for r in rows], dtype=np.int64), xy=np.stack([cx, cy], axis=1),
            heading=heading, velocity=speed[:, None] * np.stack([np.cos(heading), np.sin(heading)], axis=1),
            length=arr[:, 4], width=arr[:, 5], ego_xy=ego_xy, ego_heading=ego_h,
            ego_speed=float(libsumo.vehicle.getSpeed(EGO)), ego_length=self._types["ego"][1],
            ego_width=self._types["ego"][2], ego_path=ahead, stop_distance=self._stop_distance(),
        )

    def _stop_distance(self) -> float:
        """[m] to the next red or yellow signal on the ego's route (inf if none)."""
        import libsumo

        for _tls, _idx, dist, state in libsumo.vehicle.getNextTLS(EGO):
            if state in "rRyYu":
                return float(dist)
        return float("inf")

    def lookahead(self, steps: int, ego_accel: np.ndarray | None = None) -> list[RoadUsers]:
        """Snapshots after each of the next ``steps`` env steps with the ego driving ``ego_accel``
        ``[steps]`` [m/s^2] (one per env step, applied as in ``step``), holding its speed if ``None``.

        Where the platform can fork (``tpsim.envs.forked``), a forked copy of the process runs
        the simulation forward, so the episode is left exactly as it was and the forecast is
        exact. Elsewhere the state (with its random number generators) is saved, run forward
        and loaded back; SUMO's loaded state lacks the vehicles' junction entry times
        (eclipse-sumo/sumo#18248), so the episode may then differ from one without lookahead.
        """
        import libsumo

        from tpsim.envs.forked import can_fork, run_forked

        if EGO not in libsumo.vehicle.getIDList():
            return [self.road_users() for _ in range(steps)]
        if can_fork():
            return run_forked(lambda: self._run_ahead(steps, ego_accel), "Crossroad")
        state = os.path.join(self._tmp or tempfile.gettempdir(), "lookahead.xml")
        libsumo.simulation.saveState(state)
        saved = (self._s, self._last_users)
        v_now = libsumo.vehicle.getSpeed(EGO)
        # the real run continues from the loaded state, which lacks what SUMO does not save:
        # start the lookahead from it too
        self._load_state(state, v_now)
        out = self._run_ahead(steps, ego_accel)
        # loadState leaves the vehicles that entered a junction during the lookahead registered
        # on its internal lanes (SUMO 1.28), and real vehicles entering there later freeze:
        # remove every vehicle and let one step deregister them before loading
        for vid in libsumo.vehicle.getIDList():
            libsumo.vehicle.remove(vid)
        libsumo.simulationStep()
        self._load_state(state, v_now)
        self._s, self._last_users = saved
        return out

    def _run_ahead(self, steps: int, ego_accel: np.ndarray | None) -> list[RoadUsers]:
        """Step the simulation ``steps`` env steps with the ego driving ``ego_accel``; the snapshots."""
        import libsumo

        v = libsumo.vehicle.getSpeed(EGO)
        out: list[RoadUsers] = []
        for k in range(steps):
            a = 0.0 if ego_accel is None else float(ego_accel[k])
            for _ in range(self.substeps):
                v = float(np.clip(v + a * self.config.step_length, 0.0, self.config.v_max))
                if EGO in libsumo.vehicle.getIDList():
                    libsumo.vehicle.setSpeed(EGO, v)
                libsumo.simulationStep()
            if EGO in libsumo.vehicle.getIDList():
                self._s = self._project(self._ego_centre()[0], self._s)
                self._last_users = self.road_users()
            out.append(self._last_users)
        return out

    def _load_state(self, state: str, ego_speed: float) -> None:
        """Load a saved state and restore the ego's TraCI overrides (they live outside it)."""
        import libsumo

        libsumo.simulation.loadState(state)
        libsumo.vehicle.setSpeedMode(EGO, SPEED_MODE_MANUAL)
        libsumo.vehicle.setLaneChangeMode(EGO, 0)
        libsumo.vehicle.setSpeed(EGO, ego_speed)
