"""``generate``: a SUMO scenario table -> an output folder in the trajectory format."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from tpsim.format.tracks import AgentType, Tracks
from tpsim.simulators.process import Progress, run_in_process
from tpsim.simulators.recording import write_run
from tpsim.simulators.scenario import config_to_table, to_toml
from tpsim.simulators.sumo.config import SumoScenario, scenario_from_table
from tpsim.simulators.sumo.runner import simulate, simulated_seconds, sumo_version
from tpsim.simulators.sumo.tools import resolve_network


def resolve(
    table: dict[str, Any], *, source: Path, duration: float | None = None, seed: int | None = None
) -> tuple[SumoScenario, Path]:
    """The scenario of ``table`` with command-line overrides, and its network file."""
    scen = scenario_from_table(table, str(source))
    if duration is not None:
        scen = replace(scen, duration=float(duration))
    if seed is not None:
        scen = replace(scen, seed=int(seed))
    scen.check(str(source))
    base = source.parent if source.suffix == ".toml" else None
    return scen, resolve_network(scen.network, base)


def generate(
    table: dict[str, Any],
    *,
    name: str,
    source: Path,
    duration: float | None,
    density: float,
    seed: int | None,
    out: Path,
    overwrite: bool,
    progress: bool,
    pedestrians: float = 1.0,
    bicycles: float = 1.0,
) -> Path:
    """Simulate a SUMO scenario in a worker process and write ``out`` (see ``generate_scenario``).

    ``table`` is the scenario file's table without ``simulator``; ``source`` names the file in
    messages. Files: ``<name>_<k>_frame.txt`` per simulated minute, ``metadata.json`` (no
    timestamps, no absolute paths: identical runs give identical bytes) and ``scenario.toml``.
    """
    scen, net_path = resolve(table, source=Path(source), duration=duration, seed=seed)
    result = run_in_process(
        simulate, scen, str(net_path), density=density, source=str(source), pedestrians=pedestrians, bicycles=bicycles,
        progress=Progress(total=simulated_seconds(scen), desc=f"sumo {name}", unit="sim s"),
        show_progress=progress, what=f"SUMO ({name})",
    )
    tracks = Tracks.from_columns(**result["columns"]) if result["columns"] else Tracks.empty()
    types, counts = np.unique(tracks.object_type, return_counts=True)
    ids_per_type = {
        AgentType(int(t)).name.lower(): int(len(np.unique(tracks.object_id[tracks.object_type == t])))
        for t in types
    }
    metadata = {
        "simulator": "sumo",
        "scenario": name,
        "network": net_path.name,
        "seed": scen.seed,
        "density": density,
        # recorded only when set, so that runs without them keep their bytes
        **{k: float(v) for k, v in (("pedestrians", pedestrians), ("bicycles", bicycles)) if v != 1.0},
        "duration_s": scen.duration,
        "warmup_s": scen.warmup,
        "step_length_s": scen.step_length,
        "sumo_version": sumo_version(),
        "tracks_per_type": ids_per_type,
        "rows_per_type": {AgentType(int(t)).name.lower(): int(n) for t, n in zip(types, counts, strict=True)},
        "sumo_statistics": result["sumo"],
        "collisions": result["sumo"]["collisions"],
        "teleports": result["sumo"]["teleports"],
        "demand": result["demand"],
    }
    resolved = {"simulator": "sumo", **config_to_table(scen)}
    header = f"# resolved scenario {name!r} as simulated (density {density:g} scales every demand rate)\n"
    if (pedestrians, bicycles) != (1.0, 1.0):
        header += f"# and the pedestrian / bicycle rates are further multiplied by {pedestrians:g} / {bicycles:g}\n"
    return write_run(
        out, tracks, metadata, prefix=name, overwrite=overwrite,
        extra_files={"scenario.toml": header + to_toml(resolved)},
    )
