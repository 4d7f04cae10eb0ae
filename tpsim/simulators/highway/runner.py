"""Run a tpsim highway-env scenario frame by frame and record every road user at 2 Hz."""

from __future__ import annotations

from typing import Any

from tpsim.format.tracks import Tracks
from tpsim.simulators.recording import TrackRecorder


def make_env(
    name: str,
    table: dict[str, Any] | None = None,
    density: float = 1.0,
    seed: int | None = None,
    source: str = "",
) -> Any:
    """A reset highway-env env for scenario ``name`` (``hw-intersection`` ...) with mixed traffic.

    ``table`` overrides the scenario's defaults (highway-env config keys plus tpsim's, see
    ``config.TPSIM_DEFAULTS``; ``{"ego_policy": "agent"}`` lets ``env.step(action)`` drive the
    ego). ``density`` scales vehicle spawning and bicycle/pedestrian rates. The env is a
    ``gymnasium.Env``; ``records.road_users(env)`` lists every road user in tpsim's frame and
    ``env.advance()`` steps one 0.5 s frame without an agent.
    """
    from tpsim.simulators.highway.scenario_envs import resolve_config

    return env_from_config(
        resolve_config(dict(table or {}), name, source), density, seed, source or name
    )


def env_from_config(
    config: dict[str, Any],
    density: float,
    seed: int | None,
    where: str = "scenario",
    pedestrians: float = 1.0,
    bicycles: float = 1.0,
) -> Any:
    """A reset env of a resolved config (``scenario_envs.resolve_config``) at ``density``, with the
    pedestrian and bicycle rates further multiplied by ``pedestrians`` and ``bicycles``."""
    from tpsim.simulators.highway.config import scaled
    from tpsim.simulators.highway.scenario_envs import ENVS

    env = ENVS[config["env"]](config=scaled(config, density, where, pedestrians, bicycles))
    env.reset(seed=seed)
    return env


def simulate(
    config: dict[str, Any],
    *,
    name: str,
    frames: int,
    density: float,
    seed: int,
    progress: bool = False,
    where: str = "scenario",
    pedestrians: float = 1.0,
    bicycles: float = 1.0,
) -> tuple[Tracks, dict[str, Any], int, str]:
    """Run a resolved config for ``frames`` frames; returns (tracks, metadata, collisions, the
    road's ``RoadMap`` as JSON text for ``road.json``).

    Frame ``k`` is the state at ``k * FRAME_DT`` (0.5 s) after reset. Positions are box centres in a
    right-handed frame (highway-env's y and heading negated).
    """
    import highway_env
    from tqdm import tqdm

    from tpsim.simulators.highway.records import road_users
    from tpsim.simulators.highway.roadmap import highway_roadmap

    env = env_from_config(config, density, seed, where, pedestrians, bicycles)
    rec = TrackRecorder()
    for frame in tqdm(range(frames), desc=name, unit="frame", disable=not progress, leave=False):
        if frame:
            env.advance()
        users = road_users(env)
        rec.record(
            frame,
            [u.tpsim_id for u in users],
            [u.object_type for u in users],
            [u.x for u in users],
            [u.y for u in users],
            [u.length for u in users],
            [u.width for u in users],
            [u.height for u in users],
            [u.heading for u in users],
        )
    counts = env.road.collision_counts()
    meta = {
        "simulator_version": highway_env.__version__,
        "env": config["env"],
        "simulation_frequency": int(config["simulation_frequency"]),
        "spawned": dict(sorted(env.spawned.items())),
        "collision_pairs": counts,
    }
    road_json = highway_roadmap(env).to_json()
    env.close()
    return rec.tracks(source=name), meta, int(sum(counts.values())), road_json
