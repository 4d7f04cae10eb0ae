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

Observation ``[4]``, reward, termination and ``info`` are every ego env's
(``tpsim.envs.episode``); the road users are read with the recorder's own reader
(``tpsim.simulators.sumo.frames``). ``scenario_family`` picks what the ego is asked to do
(``FAMILIES``): ``mixed`` (a random route, the default) or ``left_turn`` (an unprotected left
turn across oncoming traffic).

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
from tpsim.envs.episode import EgoEpisode, EpisodeRules, ego_space
from tpsim.envs.road_users import RoadUsers, action_to_accel
from tpsim.envs.route import sumo_route
from tpsim.errors import TpsimError
from tpsim.format.tracks import FRAME_DT
from tpsim.simulators.base import DENSITY_RANGE
from tpsim.simulators.lifetime import GuardedScratch
from tpsim.simulators.sumo.config import (
    DemandConfig,
    SumoScenario,
    VTypeConfig,
    default_vtypes,
)
from tpsim.simulators.sumo.tools import sumo_messages

EGO = "ego"
SPEED_MODE_MANUAL = (
    32  # bits 0-4 off (no safe speed, accel/decel limits, right of way, red lights); bit 5 on
)
EPISODE_SLACK = (
    60.0  # [s] demand and SUMO's --end beyond warm-up + duration (ego insertion, lookahead)
)
# on top of the library's command line: collisions checked on junctions too and at zero gap;
# saved states (the lookahead) carry the random number generators and the persons, and the
# oracle's save / load must not round positions to 1 cm
ENV_OPTIONS = (
    "--collision.check-junctions",
    "true",
    "--collision.mingap-factor",
    "0",
    "--save-state.rng",
    "true",
    "--save-state.transportables",
    "true",
    "--save-state.precision",
    "6",
)
_ACTIVE: CrossroadEnv | None = None  # the env owning this process's libsumo simulation


Speed = Annotated[float, Range(0, 100, lo_open=True)]  # [m/s]
Weight = Annotated[float, Range(0, 1000)]


@dataclass(frozen=True)
class CrossroadFamily:
    """What a scenario family asks of the ego and of the traffic around it.

    ``turn``: the ego's routes (``""`` any, ``"l"`` left turns only, by sumolib's connection
    direction); ``vehicles_per_hour`` [veh/h] at density 1 (``None``: the library's default);
    ``through_weight``: weight of the straight origin-destination pairs against the turning ones
    (1: the library's uniform pairs), so that oncoming traffic runs straight on.
    """

    turn: str = ""
    vehicles_per_hour: float | None = None
    through_weight: float = 1.0


FAMILIES: dict[str, CrossroadFamily] = {
    # a random route through the junction, the library's demand
    "mixed": CrossroadFamily(),
    # an unprotected left turn: the signal gives left turns and oncoming through traffic green
    # together (netconvert's permissive 'g'), the ego has no right of way to lean on (speed mode
    # 32), and the oncoming cars and bicycles keep coming. Whether the gap in front of the
    # next oncoming car is long enough is a forecast of where that car will be in 2-3 s (and of
    # the walkers on the crossing the ego turns into): a forecast too slow sends the ego into
    # the car, one too fast or too jumpy keeps it waiting for the whole green.
    "left_turn": CrossroadFamily(turn="l", vehicles_per_hour=900.0, through_weight=3.0),
}


@dataclass(frozen=True)
class CrossroadConfig:
    """Settings of the SUMO ego env (``default_config()`` merged with the user's dict)."""

    network: str = "crossroad"  # sumo_nets/<name>.net.xml or a path
    scenario_family: str = "mixed"  # a FAMILIES key
    density: Annotated[float, DENSITY_RANGE] = (
        1.0  # multiplies every demand rate of the SUMO DemandConfig
    )
    duration: Annotated[float, Range(0, 3600, lo_open=True)] = (
        80.0  # [s] time limit (truncation): a 90 s signal cycle may hold the ego 45 s
    )
    warmup: Annotated[float, Range(0, 3600)] = (
        40.0  # [s] simulated before the ego enters, so the junction is busy
    )
    step_length: Annotated[float, Range(0, 0.5, lo_open=True)] = 0.1  # [s] SUMO step
    ego_speed: Annotated[float, Range(0, 100)] = 8.0  # [m/s] speed at which the ego enters
    v_ref: Speed = 11.11  # [m/s] the speed the progress reward is normalised by (the limit)
    v_max: Speed = 15.0  # [m/s] the ego never goes faster
    path_ahead: Annotated[float, Range(1, 1000)] = 100.0  # [m] of route given to the planner
    collision_penalty: Weight = 10.0
    comfort_weight: Weight = 0.1

    def check(self, source: str) -> None:
        if abs(FRAME_DT / self.step_length - round(FRAME_DT / self.step_length)) > 1e-9:
            raise TpsimError(
                f"{source}: step_length must divide {FRAME_DT} s, not {self.step_length}"
            )
        if self.scenario_family not in FAMILIES:
            raise TpsimError(
                f"{source}: scenario_family: {self.scenario_family!r} is not one of {', '.join(FAMILIES)}"
            )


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
    return replace(
        vt, speed_dev=0.0, sigma=0.0, desired_max_speed=vt.max_speed, lane_change_model="LC2013"
    )


def _turns(net: Any, edges: list[str]) -> str:
    """sumolib's direction letters (``s``, ``l``, ``r``, ...) of the connections along ``edges``."""
    out = ""
    for a, b in zip(edges, edges[1:], strict=False):
        conns = net.getEdge(a).getOutgoing().get(net.getEdge(b), [])
        out += conns[0].getDirection().lower() if conns else "?"
    return out


class CrossroadEnv(gym.Env):
    """The ego drives one route through the crossroad; observation ``[4]``: speed [m/s],
    last acceleration [m/s^2], route progress [0-1], time left [s]."""

    metadata = {"render_modes": []}
    observation_space: spaces.Box  # ego_space's; gym.Env declares any Space

    def __init__(
        self, config: dict[str, Any] | None = None, render_mode: str | None = None
    ) -> None:
        if render_mode is not None:
            raise TpsimError(f"Crossroad: render mode {render_mode!r} is not supported (none are)")
        self.config = make_config(config)
        self.family = FAMILIES[self.config.scenario_family]
        self.render_mode = None
        c = self.config
        self.dt = FRAME_DT
        self.substeps = round(FRAME_DT / c.step_length)
        self.action_space = spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float32)
        self.observation_space = ego_space(c.v_max, c.duration)
        self.rules = EpisodeRules(
            v_ref=c.v_ref,
            duration=c.duration,
            comfort_weight=c.comfort_weight,
            collision_penalty=c.collision_penalty,
        )
        from tpsim.simulators.sumo.demand import auto_od_pairs, read_net
        from tpsim.simulators.sumo.tools import resolve_network

        self.net_file = resolve_network(c.network)
        self._net = read_net(self.net_file)
        # the ego's routes: the library's fringe-to-fringe pairs for cars, as edge lists
        pairs = auto_od_pairs(
            self._net, "passenger", DemandConfig().max_od_pairs, np.random.default_rng(0)
        )
        routes = [self._edges(a, b) for a, b, _ in pairs]
        self._od = [
            (a, b, self.family.through_weight if set(_turns(self._net, r)) <= {"s"} else 1.0)
            for (a, b, _), r in zip(pairs, routes, strict=True)
        ]
        self._routes = [
            r for r in routes if not self.family.turn or self.family.turn in _turns(self._net, r)
        ]
        if not self._routes:
            raise TpsimError(
                f"Crossroad: network {self.net_file.name} has no route for the ego in family "
                f"{c.scenario_family!r}"
            )
        self._scratch: GuardedScratch | None = (
            None  # demand and statistics files, removed however the process ends
        )
        self._tmp: str | None = None
        self._started = False
        self._reader: Any = None

    @property
    def scenario_family(self) -> str:
        """The ``FAMILIES`` key this env runs."""
        return self.config.scenario_family

    def _edges(self, a: str, b: str) -> list[str]:
        path, _ = self._net.getShortestPath(
            self._net.getEdge(a), self._net.getEdge(b), vClass="passenger"
        )
        return [e.getID() for e in path]

    # -- the libsumo simulation -------------------------------------------------------
    def scenario(self, seed: int) -> SumoScenario:
        """The SUMO scenario of an episode: the library's default demand at ``density`` (or the
        family's), its vehicle types made deterministic, and no sublanes or teleports.

        Drivers are deterministic (sigma 0, no speed deviation): SUMO's saved state does not
        replay Krauss dawdling or per-agent speed factors, and the oracle's lookahead must match
        what then happens.
        """
        c, fam = self.config, self.family
        vtypes = {k: _deterministic(vt, k) for k, vt in default_vtypes().items()}
        demand = DemandConfig()
        if fam.vehicles_per_hour is not None or fam.through_weight != 1.0:
            demand = replace(
                demand,
                vehicles_per_hour=fam.vehicles_per_hour or demand.vehicles_per_hour,
                od=list(self._od),
            )
        return SumoScenario(
            network=c.network,
            duration=c.duration + EPISODE_SLACK,
            warmup=c.warmup,
            step_length=c.step_length,
            seed=seed,
            lateral_resolution=0.0,
            collision_action="warn",
            time_to_teleport=-1.0,
            vtypes=vtypes,
            demand=demand,
        )

    def _start(self, seed: int) -> None:
        global _ACTIVE
        import libsumo

        from tpsim.simulators.sumo.demand import write_demand
        from tpsim.simulators.sumo.frames import FrameReader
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
        ego = replace(
            scen.vtypes["car"], max_speed=self.config.v_max, desired_max_speed=self.config.v_max
        )
        info = write_demand(
            scen,
            self.net_file,
            Path(self._tmp),
            density=self.config.density,
            source="Crossroad",
            net=self._net,
            extra_vtypes={EGO: ("passenger", ego)},
        )
        args = sumo_command(
            scen,
            self.net_file,
            info.route_file,
            Path(self._tmp) / "statistics.xml",
            extra=ENV_OPTIONS,
        )
        with sumo_messages(
            Path(self._tmp) / "sumo.log"
        ) as explain:  # SUMO's error lines into the error, not the terminal
            try:
                if self._started and libsumo.simulation.isLoaded():
                    libsumo.load(args[1:])
                else:
                    libsumo.start(args)
            except libsumo.TraCIException as exc:
                raise TpsimError(
                    f"Crossroad: SUMO could not load the episode: {explain(exc)}"
                ) from None
        self._reader = FrameReader(libsumo, speed=True)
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
        libsumo.vehicle.add(
            EGO,
            "r_ego",
            typeID=EGO,
            depart="now",
            departLane="best",
            departPos="5",
            departSpeed=str(c.ego_speed),
        )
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
        self.route = sumo_route(libsumo, EGO)
        fr = self._reader.read()
        e = fr.ids.index(EGO)
        self._s = self._s0 = self.route.project(
            np.array([fr.x[e], fr.y[e]]), 0.0, len(self.route.s)
        )
        self._last_users = None
        self._last_users = self.road_users()
        self.episode = EgoEpisode(self.rules, self.route.length - self._s0, self._last_users)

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
        return self._obs(), self.episode.info()

    def step(self, action: np.ndarray):
        import libsumo

        if not self._started or _ACTIVE is not self:
            raise TpsimError("Crossroad: step() needs reset() first (the env is new or closed)")
        c = self.config
        a = action_to_accel(action)  # before anything moves: a bad action leaves the env as it was
        s_before = self._s
        collided, other, arrived = False, -1, False
        done = self.episode.done
        v = float(self._last_users.ego_speed) if self._last_users else 0.0
        types = self._reader.types
        for _ in range(self.substeps):
            if done:
                break
            v = float(np.clip(v + a * c.step_length, 0.0, c.v_max))
            libsumo.vehicle.setSpeed(EGO, v)
            libsumo.simulationStep()
            for col in libsumo.simulation.getCollisions():
                if EGO in (col.collider, col.victim) and not collided:
                    collided = True
                    other = int(
                        types(col.victimType if col.collider == EGO else col.colliderType)[0]
                    )
            if EGO not in libsumo.vehicle.getIDList():
                arrived, done = not collided, True
            done = done or collided
        if arrived:
            self._s = self._s0 + self.episode.route_length
        users = self._last_users = self.road_users()  # projects the ego onto its route
        progress = self._s - s_before
        reward, terminated, truncated = self.episode.advance(
            progress, a, collided, other, arrived, users
        )
        return self._obs(), float(reward), terminated, truncated, self.episode.info(progress)

    def _obs(self) -> np.ndarray:
        # the users step() or reset() just read (road_users() is cached per instant)
        return self.episode.observation(self.observation_space, self.road_users().ego_speed)

    # -- tpsim.envs.road_users protocol ---------------------------------------------
    def road_users(self) -> RoadUsers:
        """Every vehicle and person now (ego excluded), box centres, right-handed frame; a fresh
        read also moves the ego's route position (``_s``, never backwards) to where it is."""
        import libsumo

        now = float(libsumo.simulation.getTime())
        if self._last_users is not None and self._last_users.time == now:
            return (
                self._last_users
            )  # step() just read this instant (the prediction wrapper asks again)
        fr = self._reader.read()
        try:
            e = fr.ids.index(EGO)
        except ValueError:
            if self._last_users is None:
                raise TpsimError("Crossroad: no ego in the simulation") from None
            return self._last_users  # arrived or gone: the last pose stands
        others = np.ones(len(fr), dtype=bool)
        others[e] = False
        o = fr.select(others)
        ego_xy = np.array([fr.x[e], fr.y[e]])
        self._s = s = self.route.project(
            ego_xy, self._s
        )  # progress along the route never goes back
        return RoadUsers(
            time=now,
            keys=tuple(o.ids),
            object_type=o.object_type,
            xy=np.stack([o.x, o.y], axis=1),
            heading=o.heading,
            velocity=o.speed[:, None] * np.stack([np.cos(o.heading), np.sin(o.heading)], axis=1),
            length=o.length,
            width=o.width,
            ego_xy=ego_xy,
            ego_heading=float(fr.heading[e]),
            ego_speed=float(fr.speed[e]),
            ego_length=float(fr.length[e]),
            ego_width=float(fr.width[e]),
            ego_path=self.route.ahead(s, 1.0, int(self.config.path_ahead) + 1),
            stop_distance=self._stop_distance(),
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
                self._last_users = self.road_users()
            out.append(self.road_users())  # that read, or the last pose once the ego is gone
        return out

    def _load_state(self, state: str, ego_speed: float) -> None:
        """Load a saved state and restore the ego's TraCI overrides (they live outside it)."""
        import libsumo

        libsumo.simulation.loadState(state)
        self._reader.forget()
        libsumo.vehicle.setSpeedMode(EGO, SPEED_MODE_MANUAL)
        libsumo.vehicle.setLaneChangeMode(EGO, 0)
        libsumo.vehicle.setSpeed(EGO, ego_speed)
