"""The SUMO backend of ``tpsim.simulators.base.Simulator``: a scenario table -> a ``Recording``."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from tpsim.config import to_table
from tpsim.format.tracks import AgentType, Tracks
from tpsim.simulators.base import COMMON_KEYS, CommonConfig, Recording, Scenario, check_arrivals
from tpsim.simulators.process import Progress, run_in_process
from tpsim.simulators.sumo.config import SumoScenario, scenario_from_table
from tpsim.simulators.sumo.runner import simulate, simulated_seconds
from tpsim.simulators.sumo.tools import resolve_network
from tpsim.simulators.wander import Wander, wander_tracks

SIGNALS_FILE = "signals.json"
_WANDER_STREAM = 0x3A1C  # seeds the walkers' drift apart from SUMO's and the observation's streams
RATE_KEYS = (
    "vehicles_per_hour",
    "bicycles_per_hour",
    "pedestrians_crossing_per_hour",
    "pedestrians_along_per_hour",
)
# the common multiplier (on top of density) of each class's rate keys
CLASS_MULTIPLIER = {
    "bicycles_per_hour": "bicycles",
    "pedestrians_crossing_per_hour": "pedestrians",
    "pedestrians_along_per_hour": "pedestrians",
}


def resolve(
    table: dict[str, Any], *, source: Path, duration: float, seed: int
) -> tuple[SumoScenario, Path]:
    """The ``SumoScenario`` of a file's SUMO keys with the common ``duration`` [s] and ``seed``,
    and its network file (a relative path is taken relative to the scenario file)."""
    scen = scenario_from_table(table, str(source))
    scen = replace(scen, duration=float(duration), seed=int(seed))
    scen.check(str(source))
    base = source.parent if source.suffix == ".toml" else None
    return scen, resolve_network(scen.network, base)


class SumoSimulator:
    """SUMO through libsumo, one simulation per spawned worker process."""

    name = "sumo"
    default_seed: int | None = 0
    default_duration = 600.0  # [s]
    # what a behaviour overlay (tpsim.simulators.overlay) may set: how road users move, not the
    # network, demand or logging
    behaviour_keys = (
        "vtypes",
        "signals",
        "pedestrian_model",
        "pedestrian_wander",
        "pedestrian_pause",
        "striping_dawdling",
        "lateral_resolution",
        "driverstate_probability",
        "driverstate_awareness",
    )

    def build(
        self, table: dict[str, Any], common: CommonConfig, source: str
    ) -> tuple[SumoScenario, Path]:
        """``(SumoScenario, network file)``; the demand after density is bounded per key."""
        scen, net_path = resolve(
            table,
            source=Path(source),
            duration=common.duration or self.default_duration,
            seed=int(common.seed or 0),
        )
        for key in RATE_KEYS:
            factor = common.density * (
                getattr(common, CLASS_MULTIPLIER[key]) if key in CLASS_MULTIPLIER else 1.0
            )
            check_arrivals(
                getattr(scen.demand, key) * factor / 3600.0, f"demand.{key}", common.density, source
            )
        return scen, net_path

    def table(self, config: tuple[SumoScenario, Path]) -> dict[str, Any]:
        """The SUMO keys of the resolved scenario (every key, defaults included)."""
        return {k: v for k, v in to_table(config[0]).items() if k not in COMMON_KEYS}

    def run(self, scenario: Scenario, *, progress: bool) -> Recording:
        """Simulate in a worker process (a SUMO crash cannot take the caller)."""
        scen, net_path = scenario.config
        result = run_in_process(
            simulate,
            scen,
            str(net_path),
            density=scenario.density,
            source=scenario.source,
            pedestrians=scenario.pedestrians,
            bicycles=scenario.bicycles,
            progress=Progress(
                total=simulated_seconds(scen), desc=f"sumo {scenario.name}", unit="sim s"
            ),
            show_progress=progress,
            what=f"SUMO ({scenario.name})",
        )
        return _recording(result, scen, net_path)

    def record(self, scenario: Scenario) -> Recording:
        """Simulate in this process: for a caller that is a worker process of its own (libsumo
        holds one simulation per process; a crash takes this process)."""
        scen, net_path = scenario.config
        result = simulate(
            scen,
            str(net_path),
            density=scenario.density,
            source=scenario.source,
            pedestrians=scenario.pedestrians,
            bicycles=scenario.bicycles,
        )
        return _recording(result, scen, net_path)


def _recording(result: dict[str, Any], scen: SumoScenario, net_path: Path) -> Recording:
    """The ``Recording`` of what ``runner.simulate`` returned (walkers' drift applied)."""
    tracks = Tracks.from_columns(**result["columns"]) if result["columns"] else Tracks.empty()
    sigma, tau = scen.pedestrian_wander
    if sigma > 0:  # its own stream: the drift never shifts another random draw
        tracks = wander_tracks(
            tracks, Wander(sigma=sigma, tau=tau), np.random.default_rng([scen.seed, _WANDER_STREAM])
        )
    types, counts = np.unique(tracks.object_type, return_counts=True)
    ids_per_type = {
        AgentType(int(t)).name.lower(): int(
            len(np.unique(tracks.object_id[tracks.object_type == t]))
        )
        for t in types
    }
    metadata = {
        "simulator_version": result[
            "sumo_version"
        ],  # from the worker: libsumo stays out of this process
        "network": net_path.name,
        "warmup_s": scen.warmup,
        "step_length_s": scen.step_length,
        "tracks_per_type": ids_per_type,
        "rows_per_type": {
            AgentType(int(t)).name.lower(): int(n) for t, n in zip(types, counts, strict=True)
        },
        "sumo_statistics": result["sumo"],
        "teleports": result["sumo"]["teleports"],
        "demand": result["demand"],
    }
    extra = {}
    if result["signals"]:
        # traffic-light states per logged frame (run frame = minute file k * 120 + frame id), for
        # drawing
        extra[SIGNALS_FILE] = (
            json.dumps({"traffic_lights": result["signals"]}, sort_keys=True, allow_nan=False)
            + "\n"
        )
    return Recording(
        tracks=tracks,
        metadata=metadata,
        collisions=int(result["sumo"]["collisions"]),
        extra_files=extra,
    )


SUMO = SumoSimulator()
