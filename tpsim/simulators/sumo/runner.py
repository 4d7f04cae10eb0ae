"""Run a SUMO scenario through libsumo and log every road user at 2 Hz.

``simulate`` runs in a worker process of its own (``tpsim.simulators.process``): libsumo holds
one simulation per process and a SUMO crash kills its process. SUMO writes the road users'
states itself, as its floating car data (``--fcd-output``, CSV, every ``FRAME_DT`` from the
warm-up's end, positions and angles with 17 decimals: the doubles SUMO holds, as a subscription
would return them), which is read in one pass after the run: no Python runs per agent and frame
(``read_fcd``); the vType table and the conversions are those of ``frames``, which reads the
running simulation for the ego env. Only the traffic lights are asked per logged frame.
"""

from __future__ import annotations

import csv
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
from tpsim.simulators.sumo.convert import sumo_to_centre
from tpsim.simulators.sumo.demand import write_demand
from tpsim.simulators.sumo.frames import INVALID, TypeTable
from tpsim.simulators.sumo.signals import SIGNALS_FILE
from tpsim.simulators.sumo.tools import sumo_binary, sumo_messages


class SumoError(TpsimError):
    """SUMO refused the scenario or failed while running it."""


def sumo_command(
    scen: SumoScenario,
    net_path: Path,
    route_file: Path,
    stats_file: Path,
    extra: Sequence[str] = (),
) -> list[str]:
    """The SUMO command line (``libsumo.start`` argument) for a scenario, ``extra`` options
    appended (a gym env's collision and saved-state settings)."""
    end = scen.warmup + scen.duration
    cmd = [
        str(sumo_binary("sumo")),
        "--net-file",
        str(net_path),
        "--route-files",
        str(route_file),
        "--step-length",
        f"{scen.step_length:g}",
        "--begin",
        "0",
        "--end",
        f"{end + 1:g}",
        "--seed",
        str(scen.seed),
        "--pedestrian.model",
        scen.pedestrian_model,
        "--collision.action",
        scen.collision_action,
        "--time-to-teleport",
        f"{scen.time_to_teleport:g}",
        "--statistic-output",
        str(stats_file),
        "--no-step-log",
        "true",
        "--no-warnings",
        "true",
        "--duration-log.disable",
        "true",
    ]
    if scen.lateral_resolution > 0:
        cmd += ["--lateral-resolution", f"{scen.lateral_resolution:g}"]
    if scen.driverstate_probability > 0:
        cmd += [
            "--device.driverstate.probability",
            f"{scen.driverstate_probability:g}",
            "--device.driverstate.initialAwareness",
            f"{scen.driverstate_awareness:g}",
        ]
    if scen.striping_dawdling is not None:
        cmd += ["--pedestrian.striping.dawdling", f"{scen.striping_dawdling:g}"]
    signals = (
        route_file.parent / SIGNALS_FILE
    )  # written beside the routes by write_demand when retimed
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


# SUMO's --precision for the floating car data: every double of a position or angle above 0.01
FCD_DECIMALS = 17


def fcd_options(fcd: Path, scen: SumoScenario) -> list[str]:
    """SUMO options that write the floating car data ``read_fcd`` reads (CSV by the file's suffix).

    SUMO stamps a step's output with the time the step began: the state at ``t`` (as libsumo reports
    it after ``simulation.step(t)``) is the row of ``t - step_length``."""
    begin = scen.warmup - scen.step_length
    return [
        "--fcd-output",
        str(fcd),
        "--fcd-output.attributes",
        "x,y,angle,type",
        "--device.fcd.period",
        f"{FRAME_DT:g}",
        "--device.fcd.begin",
        f"{begin:.6f}",
        "--precision",
        str(FCD_DECIMALS),
    ]


def read_fcd(
    path: Path, scen: SumoScenario, n_frames: int
) -> tuple[np.ndarray, list[str], list[str], np.ndarray]:
    """SUMO's CSV floating car data -> ``frame`` ``[M]``, agent ids, vType ids and ``[M, 3]`` (x, y,
    angle), rows in SUMO's order (by frame; vehicles by id, then persons), frames ``0 .. n_frames -
    1`` (``FRAME_DT`` apart from the warm-up's end; see ``fcd_options``)."""
    warmup = scen.warmup - scen.step_length
    times, ids, kinds, xya = [], [], [], []
    with open(path, newline="") as f:
        rows = csv.reader(f, delimiter=";")
        header = next(rows, [])
        col = {name: k for k, name in enumerate(header)}
        t, i, x, y, a, k = (
            col[c]
            for c in (
                "timestep_time",
                "vehicle_id",
                "vehicle_x",
                "vehicle_y",
                "vehicle_angle",
                "vehicle_type",
            )
        )
        for r in rows:
            if len(r) > k and r[i]:  # a timestep without anyone has its time only
                times.append(r[t])
                ids.append(r[i])
                kinds.append(r[k])
                xya.append((float(r[x]), float(r[y]), float(r[a])))
    frame = np.rint((np.array(times, dtype=np.float64) - warmup) / FRAME_DT).astype(np.int64)
    xya_a = np.array(xya, dtype=np.float64).reshape(-1, 3)
    keep = (
        (frame >= 0) & (frame < n_frames) & (xya_a[:, 0] > INVALID)
    )  # (SUMO leaves teleporting agents out)
    pick = np.flatnonzero(keep).tolist()
    return frame[keep], [ids[j] for j in pick], [kinds[j] for j in pick], xya_a[keep]


def record_fcd(
    recorder: Any, path: Path, scen: SumoScenario, n_frames: int, types: TypeTable
) -> None:
    """Log the floating car data of a run into ``recorder``: box centres, the log radius applied,
    each frame's vehicles then persons by id (the order of libsumo's subscription results, which
    numbered the agents before)."""
    frame, ids, kinds, xya = read_fcd(path, scen, n_frames)
    names, kind = np.unique(np.array(kinds, dtype=str), return_inverse=True)
    table = np.array([types(k) for k in names.tolist()], dtype=np.float64).reshape(-1, 5)[
        kind
    ]  # type, l, w, h, front
    person = table[:, 4] == 0  # persons are reported at their centre
    cx, cy, heading = sumo_to_centre(xya[:, 0], xya[:, 1], xya[:, 2], table[:, 1], table[:, 4])
    order = np.lexsort((np.array(ids, dtype=str), person, frame))
    if scen.log_radius > 0:
        seen = np.hypot(cx - scen.log_centre[0], cy - scen.log_centre[1]) <= scen.log_radius
        order = order[seen[order]]
    # a person and a vehicle may share an id: the keys tell them apart
    keys = [
        ("p" if p else "v", ids[j])
        for j, p in zip(order.tolist(), person[order].tolist(), strict=True)
    ]
    recorder.record(
        frame[order],
        keys,
        table[order, 0].astype(np.int64),
        cx[order],
        cy[order],
        table[order, 1],
        table[order, 2],
        table[order, 3],
        heading[order],
    )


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
    statistics, "demand": ..., "wall_s": ..., "sumo_version": ...}`` (a state string has one of
    SUMO's signal letters ``rygGsuoO`` per controlled link, in link-index order).
    """
    import libsumo

    from tpsim.simulators.recording import TrackRecorder

    n_frames = max(1, round(scen.duration / FRAME_DT))
    spf = scen.steps_per_frame
    warm_steps = round(scen.warmup / scen.step_length)
    total_steps = warm_steps + (n_frames - 1) * spf
    steps_per_second = round(1.0 / scen.step_length)
    recorder = TrackRecorder()
    with scratch_dir("sumo") as tmp:
        folder = Path(tmp)
        info = write_demand(
            scen,
            Path(net_path),
            folder,
            density=density,
            source=source,
            pedestrians=pedestrians,
            bicycles=bicycles,
        )
        stats_file = folder / "statistics.xml"
        fcd = folder / "fcd.csv"
        extra = fcd_options(fcd, scen) if record else []
        with sumo_messages(
            folder / "sumo.log"
        ) as explain:  # SUMO's own error lines go into our one-line error
            try:
                libsumo.start(
                    sumo_command(scen, Path(net_path), info.route_file, stats_file, extra)
                )
            except libsumo.TraCIException as exc:
                raise SumoError(
                    f"{source}: SUMO could not load the scenario: {explain(exc)}"
                ) from None
            signals: dict[str, list[str]] = {tl: [] for tl in libsumo.trafficlight.getIDList()}
            t0 = time.perf_counter()
            try:
                # Step straight to each logged frame (and to each second of the warm-up, for the
                # progress bar); SUMO writes the road users itself (fcd_options)
                stops = sorted(
                    {
                        *range(steps_per_second, warm_steps, steps_per_second),
                        *range(warm_steps, total_steps + 1, spf),
                    }
                )
                done = 0
                for stop in stops:
                    if stop > 0:
                        libsumo.simulation.step(stop * scen.step_length)
                    if report is not None:
                        report((stop - done) * scen.step_length)
                    done = stop
                    if not record or stop < warm_steps:
                        continue
                    for tl, states in signals.items():
                        states.append(libsumo.trafficlight.getRedYellowGreenState(tl))
                types = TypeTable(libsumo)
                for (
                    type_id
                ) in libsumo.vehicletype.getIDList():  # while SUMO runs: the data names vTypes only
                    types(type_id)
            except libsumo.TraCIException as exc:
                raise SumoError(
                    f"{source}: SUMO failed at t={libsumo.simulation.getTime():g} s: {explain(exc)}"
                ) from None
            finally:
                wall = time.perf_counter() - t0
                libsumo.close()
        if record:
            record_fcd(recorder, fcd, scen, n_frames, types)
            wall = time.perf_counter() - t0
        stats = read_statistics(stats_file)
    return {
        "columns": recorder.tracks().columns() if record else {},
        "signals": signals,
        "sumo": stats,
        "demand": {"od_pairs": info.od_pairs, "skipped": info.skipped},
        "wall_s": wall,
        "simulated_s": total_steps * scen.step_length,
        "sumo_version": sumo_version(),
    }


def sumo_version() -> str:
    """The SUMO version of the installed libsumo, e.g. ``"1.28.0"``."""
    import libsumo

    return str(libsumo.getVersion()[1]).replace("SUMO", "").strip()


def simulated_seconds(scen: SumoScenario) -> float:
    """[s] SUMO runs for a scenario: warm-up plus the logged frames."""
    n_frames = max(1, round(scen.duration / FRAME_DT))
    return scen.warmup + (n_frames - 1) * FRAME_DT if math.isfinite(scen.duration) else math.inf
