"""The traffic regime of the sweep scenarios over density: where does traffic still flow?

Run: ``nice -n 10 python -m benchmarks.density_regime`` (writes
results/density_regime.md/.json; cells are cached under results/_scratch/density_regime).
For each scenario, density and seed it simulates one sweep cell (``tpsim.sweep.cells``, the
sweep's own generator and cache) and reports ``tpsim.datasets.regime.traffic_regime``: the
share of stopped vehicle frames, the vehicle median moving speed and close encounters per
minute by class pair, and whether the cell is jammed. The sweeps' default density range is
chosen from this table.
"""

from __future__ import annotations

import argparse
import math
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context
from typing import Any

from benchmarks._result import RESULTS, write_result
from tpsim.datasets.regime import JAMMED_SHARE, PAIRS, traffic_regime
from tpsim.sweep.cells import Cell, ensure_cell
from tpsim.sweep.evaluation import read_cell

CACHE = RESULTS / "_scratch" / "density_regime" / "cells"
DENSITIES = {
    "crossroad": (0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 2.0),
    "hw-intersection": (0.125, 0.25, 0.375, 0.5, 0.75, 1.0),
}
SEEDS = (0, 1)
DURATION = 120.0  # [s] simulated per cell, as the density sweep's cells


def measure(cell: Cell) -> dict[str, Any]:
    """Generate (or reuse) ``cell`` and return its regime as a dict."""
    folder, _ = ensure_cell(cell, CACHE)
    tracks = read_cell(folder)
    rows = sum(len(t) for t in tracks)
    frames = sum(len(t.frames) for t in tracks)
    return {
        "scenario": cell.scenario,
        "density": cell.density,
        "seed": cell.seed,
        "agents_per_frame": rows / frames if frames else math.nan,
        **traffic_regime(tracks).to_dict(),
    }


def _f(v: float | None, digits: int = 2) -> str:
    return "-" if v is None or not math.isfinite(v) else f"{v:.{digits}f}"


def markdown(rows: list[dict[str, Any]]) -> str:
    """The regime table: one line per (scenario, density), mean over seeds."""
    lines = [
        "# Traffic regime over density",
        "",
        f"Each line: mean over seeds {', '.join(map(str, SEEDS))} of cells of {DURATION:g} s "
        "simulated "
        "(`tpsim.datasets.regime`). Stopped = vehicle speed over ±1 s below 0.5 m/s; jammed = "
        "more than "
        f"{JAMMED_SHARE:.0%} of vehicle frames stopped (in how many seeds); encounters = onsets "
        "of a pair "
        "coming within its class-pair radius, per minute.",
        "",
        "| scenario | density | agents/frame | stopped vehicle frames | vehicle median moving "
        "speed [m/s] | jammed | " + " | ".join(f"{p} /min" for p in PAIRS) + " |",
        "|" + "---|" * (6 + len(PAIRS)),
    ]
    keys = sorted({(r["scenario"], r["density"]) for r in rows})
    for sc, d in keys:
        mine = [r for r in rows if r["scenario"] == sc and r["density"] == d]

        def mean(get: Any, mine: list = mine) -> float:
            v = [get(r) for r in mine if get(r) is not None]
            return sum(v) / len(v) if v else math.nan

        jam = sum(r["jammed"] for r in mine)
        cells = [
            sc,
            f"{d:g}",
            _f(mean(lambda r: r["agents_per_frame"]), 1),
            _f(mean(lambda r: r["stopped_share"])),
            _f(mean(lambda r: r["vehicle_moving_speed_median"]), 1),
            f"{jam} of {len(mine)}",
        ]
        cells += [_f(mean(lambda r, p=p: r["encounters_per_minute"][p]), 1) for p in PAIRS]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main(workers: int = 2) -> list[dict[str, Any]]:
    cells = [
        Cell(scenario=sc, density=d, seed=s, duration=DURATION)
        for sc, dens in DENSITIES.items()
        for d in dens
        for s in SEEDS
    ]
    with ProcessPoolExecutor(max_workers=workers, mp_context=get_context("spawn")) as pool:
        rows = list(pool.map(measure, cells))
    write_result("density_regime", {"rows": rows}, markdown(rows), indent=1, threads=1)
    return rows


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, default=2)
    print(markdown(main(ap.parse_args().workers)))
