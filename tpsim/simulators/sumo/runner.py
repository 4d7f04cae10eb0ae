"""Run a SUMO scenario through libsumo and log every road user at 2 Hz.

``simulate`` runs in a worker process of its own (``tpsim.simulators.process``): libsumo holds
one simulation per process and a SUMO crash kills its process. The state is read in bulk
by ``frames.FrameReader`` (variable subscriptions, made once per agent when it is first seen at
a logged frame), the reader the ego env uses too.
"""

from __future__ import annotations

import math
import time
import xml.etree.ElementTree as ET
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from tpsim.errors import TpsimError
from tpsim.format.tracks import FRAME_DT
from tpsim.simulators.lifetime import scratch_dir
from tpsim.simulators.sumo.config import SumoScenario
from tpsim.simulators.sumo.demand import write_demand
from tpsim.simulators.sumo.frames import FrameReader
from tpsim.simulators.sumo.signals import SIGNALS_FILE
from tpsim.simulators.sumo.tools import sumo_binary, sumo_messages


class SumoError(TpsimError):
    """SUMO refused the scenario or failed while running it."""


def sumo_command(
    scen: SumoScenario, net_path: Path, route_file: Path, stats_file: Path, extra: Sequence[str] = ()
) -> list[str]:
    """The SUMO command line (``libsumo.start`` argument) for a scenario, ``extra`` options
    appended (a gym env's collision and saved-state settings)."""
    end = scen.warmup + scen.duration
    cmd = [
        str(sumo_binary("sumo")), "--net-file", str(net_path), "--route-files", str(route_file),
        "--step-length", f"{scen.step_length:g}", "--begin", "0", "--end", f"{end + 1:g}",
        "--seed", str(scen.seed), "--pedestrian.model", scen.pedestrian_model,
        "--collision.action", scen.collision_action, "--time-to-teleport", f"{scen.time_to_teleport:g}",
        "--statistic-output", str(stats_file), "--no-step-log", "true", "--no-warnings", "true",
        "--duration-log.disable", "true",
    ]
    if scen.lateral_resolution > 0:
        cmd += ["--lateral-resolution", f"{scen.lateral_resolution:g}"]
    if scen.driverstate_probability > 0:
        cmd += ["--device.driverstate.probability", f"{scen.driverstate_probability:g}",
                "--device.driverstate.initialAwareness", f"{scen.driverstate_awareness:g}"]
    if scen.striping_dawdling is not None:
        cmd += ["--pedestrian.striping.dawdling", f"{scen.striping_dawdling:g}"]
    signals = route_file.parent / SIGNALS_FILE  # written beside the routes by write_demand when retimed
    if not scen.signals.is_default:
        cmd += ["--additional-files", str(signals)]
    return [*cmd, *extra]


def read_statistics(path: Path) -> dict[str, Any]:
    """Collisions, teleports and counts from SUMO's ``--statistic-output`` file."""
    root = ET.parse(path).getroot()

    def attr(tag: str, name: str) -> int:
        el = root.find(tag)
        return int(float(el.get(name, 0))) if el is not None else 0

    return {
        "collisions": attr("safety", "collisions"),
        "emergency_stops": attr("safety", "emergencyStops"),
        "teleports": attr("teleports", "total"),
        "teleports_jam": attr("teleports", "jam"),
        "person_teleports": attr("personTeleports", "total"),
        "vehicles_inserted": attr("vehicles", "inserted"),
        "persons_loaded": attr("persons", "loaded"),
    }


def simulate(
    scen: SumoScenario,
    net_path: str,
    *,
    density: float = 1.0,
    source: str = "scenario",
    record: bool = True,
    pedestrians: float = 1.0,
    bicycles: float = 1.0,
    report: Callable[[float], None] | None = None,
) -> dict[str, Any]:
    """Run one scenario in this process (call it through ``run_in_process``).

    Logs every vehicle and person from the warm-up's end every ``FRAME_DT`` [s] into a
    ``TrackRecorder``. With ``record=False`` it only steps SUMO (the benchmark's baseline).
    ``report(seconds)`` is called once per simulated second. Returns ``{"columns": {name:
    [M] array}, "signals": {traffic light id: [state string per logged frame]}, "sumo":
    statistics, "demand": ..., "wall_s": ...}`` (a state string has one of SUMO's signal letters
    ``rygGsuoO`` per controlled link, in link-index order).
    """
    import libsumo

    from tpsim.simulators.recording import TrackRecorder

    recorder = TrackRecorder()
    with scratch_dir("sumo") as tmp:
        folder = Path(tmp)
        info = write_demand(
            scen, Path(net_path), folder, density=density, source=source, pedestrians=pedestrians, bicycles=bicycles
        )
        stats_file = folder / "statistics.xml"
        with sumo_messages(folder / "sumo.log") as explain:  # SUMO's own error lines go into our one-line error
            try:
                libsumo.start(sumo_command(scen, Path(net_path), info.route_file, stats_file))
            except libsumo.TraCIException as exc:
                raise SumoError(f"{source}: SUMO could not load the scenario: {explain(exc)}") from None
            t0 = time.perf_counter()
            try:
                signals = _step_and_log(libsumo, scen, recorder, record, report)
            except libsumo.TraCIException as exc:
                raise SumoError(f"{source}: SUMO failed at t={libsumo.simulation.getTime():g} s: {explain(exc)}") from None
            finally:
                wall = time.perf_counter() - t0
                libsumo.close()
        stats = read_statistics(stats_file)
    return {
        "columns": recorder.tracks().columns() if record else {},
        "signals": signals,
        "sumo": stats,
        "demand": {"od_pairs": info.od_pairs, "skipped": info.skipped},
        "wall_s": wall,
        "simulated_s": (round(scen.warmup / scen.step_length) + (max(1, round(scen.duration / FRAME_DT)) - 1)
                        * scen.steps_per_frame) * scen.step_length,
    }


def _step_and_log(libsumo: Any, scen: SumoScenario, recorder: Any, record: bool,
                  report: Callable[[float], None] | None) -> dict[str, list[str]]:
    """Step the started simulation to its end, logging every agent at each frame; returns the signal states."""
    n_frames = max(1, round(scen.duration / FRAME_DT))
    spf = scen.steps_per_frame
    warm_steps = round(scen.warmup / scen.step_length)
    total_steps = warm_steps + (n_frames - 1) * spf
    steps_per_second = round(1.0 / scen.step_length)
    reader = FrameReader(libsumo)
    signals: dict[str, list[str]] = {tl: [] for tl in libsumo.trafficlight.getIDList()}
    # Step straight to each logged frame (and to each second of the warm-up, for the
    # progress bar): libsumo evaluates subscriptions once per step() call, not per step.
    stops = sorted({*range(steps_per_second, warm_steps, steps_per_second), *range(warm_steps, total_steps + 1, spf)})
    done = 0
    for stop in stops:
        if stop > 0:
            libsumo.simulation.step(stop * scen.step_length)
        if report is not None:
            report((stop - done) * scen.step_length)
        done = stop
        if not record or stop < warm_steps:
            continue
        frame = (stop - warm_steps) // spf
        fr = reader.read()
        if scen.log_radius > 0:
            fr = fr.select(np.hypot(fr.x - scen.log_centre[0], fr.y - scen.log_centre[1]) <= scen.log_radius)
        keys = [("p" if p else "v", k) for k, p in zip(fr.ids, fr.person.tolist(), strict=True)]
        recorder.record(frame, keys, fr.object_type, fr.x, fr.y, fr.length, fr.width, fr.height, fr.heading)
        for tl, states in signals.items():
            states.append(libsumo.trafficlight.getRedYellowGreenState(tl))
    return signals


def sumo_version() -> str:
    """The SUMO version of the installed libsumo, e.g. ``"1.28.0"``."""
    import libsumo

    return str(libsumo.getVersion()[1]).replace("SUMO", "").strip()


def simulated_seconds(scen: SumoScenario) -> float:
    """[s] SUMO runs for a scenario: warm-up plus the logged frames."""
    n_frames = max(1, round(scen.duration / FRAME_DT))
    return scen.warmup + (n_frames - 1) * FRAME_DT if math.isfinite(scen.duration) else math.inf
