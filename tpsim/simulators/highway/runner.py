"""Run a tpsim highway-env scenario and write it like the real data (0.5 s frames, 10 columns)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from tpsim.errors import TpsimError
from tpsim.format.tracks import FRAME_DT, Tracks
from tpsim.simulators.recording import TrackRecorder, write_run


def make_env(
    name: str, table: dict[str, Any] | None = None, density: float = 1.0, seed: int | None = None,
    pedestrians: float = 1.0, bicycles: float = 1.0,
) -> Any:
    """A reset highway-env env for scenario ``name`` (``hw-intersection`` ...) with mixed traffic.

    ``table`` overrides the scenario's defaults (highway-env config keys plus tpsim's, see
    ``scenarios.TPSIM_DEFAULTS``; ``{"ego_policy": "agent"}`` lets ``env.step(action)`` drive the
    ego). ``density`` scales vehicle spawning and bicycle/pedestrian rates, ``pedestrians`` and
    ``bicycles`` the pedestrian and bicycle rates on top of it. The env is a
    ``gymnasium.Env``; ``env.road_users()`` lists every road user in tpsim's frame and
    ``env.advance()`` steps one 0.5 s frame without an agent.
    """
    from tpsim.simulators.highway.scenarios import ENVS, resolve_config, scaled

    config = scaled(resolve_config(dict(table or {}), name), density, pedestrians, bicycles)
    env = ENVS[config["env"]](config=config)
    env.reset(seed=seed)
    return env


def simulate(
    name: str, table: dict[str, Any], *, duration: float | None, density: float, seed: int,
    progress: bool = False, pedestrians: float = 1.0, bicycles: float = 1.0,
) -> tuple[Tracks, dict[str, Any], str]:
    """Run the scenario; returns (tracks, metadata, resolved scenario as TOML text).

    Frame ``k`` is the state at ``k * 0.5`` s after reset; ``duration`` [s] (None: the
    scenario's own) gives ``round(duration / 0.5)`` frames. Positions are box centres in a
    right-handed frame (highway-env's y and heading negated).
    """
    import highway_env
    from tqdm import tqdm

    from tpsim.simulators.highway.scenarios import resolve_config, to_toml

    config = resolve_config(dict(table), name)
    duration = float(config["duration"] if duration is None else duration)
    if not duration > 0:
        raise TpsimError(f"--duration must be positive, not {duration}")
    frames = int(round(duration / FRAME_DT))
    env = make_env(name, table, density, seed, pedestrians, bicycles)
    rec = TrackRecorder()
    for frame in tqdm(range(frames), desc=name, unit="frame", disable=not progress, leave=False):
        if frame:
            env.advance()
        users = env.road_users()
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
    road = env.road
    meta = {
        "simulator": "highway-env",
        "scenario": name,
        "env": config["env"],
        "seed": int(seed),
        "density": float(density),
        # recorded only when set, so that runs without them keep their bytes
        **{k: float(v) for k, v in (("pedestrians", pedestrians), ("bicycles", bicycles)) if v != 1.0},
        "duration": duration,
        "frame_dt": FRAME_DT,
        "highway_env_version": highway_env.__version__,
        "simulation_frequency": int(config["simulation_frequency"]),
        "spawned": dict(sorted(env.spawned.items())),
        "collisions": road.collision_counts(),
    }
    config["duration"] = duration
    env.close()
    return rec.tracks(source=name), meta, to_toml(config)


def generate(
    table: dict[str, Any], *, name: str, source: Path | None, duration: float | None,
    density: float, seed: int | None, out: Path, overwrite: bool, progress: bool,
    pedestrians: float = 1.0, bicycles: float = 1.0,
) -> Path:
    """``tpsim generate`` for a highway-env scenario: simulate, then write ``out`` atomically.

    Writes ``<name>_<k>_frame.txt`` per simulated minute, ``metadata.json`` (scenario, seed,
    density, highway-env version, counts, collisions) and the resolved ``scenario.toml``.
    A missing ``seed`` is drawn once and recorded, so any run can be repeated.
    """
    out = Path(out)
    if out.exists() and not overwrite:
        raise TpsimError(f"{out}: output folder exists (pass --overwrite to replace it)")
    if seed is None:
        from tpsim.simulators.highway.scenarios import resolve_config

        seed = resolve_config(dict(table), name)["seed"]
    if seed is None:
        seed = int(np.random.SeedSequence().generate_state(1)[0])
    tracks, meta, toml_text = simulate(
        name, table, duration=duration, density=density, seed=seed, progress=progress,
        pedestrians=pedestrians, bicycles=bicycles,
    )
    if source is not None:
        meta["scenario_file"] = Path(source).name
    return write_run(out, tracks, meta, prefix=name, overwrite=overwrite,
                     extra_files={"scenario.toml": toml_text})
