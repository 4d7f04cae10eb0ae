"""Sweep throughput on this machine's 2 cores: cells per hour of ``tpsim sweep`` with the local
process pool and with Ray (2 workers each), for a sweep and for one twice its size, today's code (a
git worktree of ``baseline.BASELINE``) beside the new (``--codes new``: the new code alone).

The sweep: CV and the shipped TrafficPredict scored on ``crossroad`` and ``hw-intersection`` at
density 1, seen exactly and through the ``apollo`` observation model, 60 simulated seconds per cell;
``--seeds`` seeds make the small sweep (4 cells per seed), twice as many the large one. Every run
starts from an empty output folder (no cached cell) in a fresh ``tpsim sweep`` process, timed end to
end (start-up, generation, scoring, tables, plots and report).

Command: .venv/bin/python -m benchmarks.sweep_speed   (timed: give it the whole CPU; writes
results/sweep_speed.md and .json)
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from benchmarks._result import write_result
from benchmarks.baseline import BASELINE, command, load_note, trees

SWEEP = [
    "--model",
    "cv",
    "--model",
    "trafficpredict",
    "--scenario",
    "crossroad",
    "--scenario",
    "hw-intersection",
    "--density",
    "1",
    "--observation",
    "none,apollo",
    "--duration",
    "60",
    "--workers",
    "2",
    "--no-real",
    "--no-progress",
]
CELLS_PER_SEED = 4


def sweep_seconds(tree: Path, executor: str, seeds: int) -> float:
    """Wall time [s] of one ``tpsim sweep`` process of ``tree``'s code into an empty folder."""
    env = {**os.environ, "PYTHONPATH": str(tree)}
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        subprocess.run(
            [
                sys.executable,
                "-m",
                "tpsim.cli.main",
                "sweep",
                *SWEEP,
                "--executor",
                executor,
                "--seeds",
                str(seeds),
                "--out",
                str(Path(tmp) / "sweep"),
            ],
            env=env,
            cwd=tmp,
            check=True,
            capture_output=True,
        )
        return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("results"))
    ap.add_argument(
        "--seeds",
        type=int,
        default=2,
        help="seeds of the small sweep (the large one has twice as many)",
    )
    ap.add_argument(
        "--codes",
        default="today,new",
        help="which code to time: today,new (side by side) or new alone (half the time)",
    )
    args = ap.parse_args()
    codes = [c.strip() for c in args.codes.split(",") if c.strip()]
    if not codes or set(codes) - {"today", "new"}:
        ap.error(f"--codes takes today and/or new, not {args.codes!r}")
    res: dict = {
        "baseline": BASELINE,
        "command": command("sweep_speed"),
        "load_before": load_note(),
        "sweep": SWEEP,
        "runs": [],
    }
    # untimed: the first sweep of a run paid for cold caches (bytecode, imports from disk) and took
    # longer than the timed one of twice its size after it (results/sweep_speed.md of a245d2b)
    for name, tree in trees().items():
        if name in codes:
            sweep_seconds(tree, "local", 1)
    for seeds in (args.seeds, 2 * args.seeds):
        for executor in ("local", "ray"):
            for name, tree in trees().items():
                if name not in codes:
                    continue
                wall = sweep_seconds(tree, executor, seeds)
                cells = seeds * CELLS_PER_SEED
                res["runs"].append(
                    {
                        "code": name,
                        "executor": executor,
                        "cells": cells,
                        "wall_s": wall,
                        "cells_per_hour": cells / wall * 3600,
                    }
                )
    res["load_after"] = load_note()
    md = _markdown(res)
    write_result("sweep_speed", res, md, out=args.out, command=res["command"])
    print(md)


def _markdown(r: dict) -> str:
    runs = {(x["code"], x["executor"], x["cells"]): x for x in r["runs"]}
    sizes = sorted({x["cells"] for x in r["runs"]})
    codes = [c for c in ("today", "new") if any(x["code"] == c for x in r["runs"])]
    names = {"today": f"today ({r['baseline']}, a git worktree)", "new": "new (this checkout)"}
    lines = [
        "# Sweep throughput",
        "",
        f"Command: `{r['command']}` (a 2-core machine shared with other jobs: "
        f"{r['load_before']} before,",
        f"{r['load_after']} after).",
        "",
        "`tpsim sweep "
        + " ".join(r["sweep"])
        + " --executor E --seeds S`, end to end from an empty folder (start-up, generation,",
        "scoring, tables, plots and report); code timed: "
        + ", ".join(names[c] for c in codes)
        + ".",
        "",
        "| code | cells | local [s] | Ray [s] | local [cells/h] | Ray [cells/h] | Ray / local |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for code in codes:
        for n in sizes:
            a, b = runs[(code, "local", n)], runs[(code, "ray", n)]
            lines.append(
                f"| {code} | {n} | {a['wall_s']:.1f} | {b['wall_s']:.1f} | "
                f"{a['cells_per_hour']:.0f} | {b['cells_per_hour']:.0f} | "
                f"{b['cells_per_hour'] / a['cells_per_hour']:.2f} |"
            )
    if len(codes) == 2:
        lines += ["", "New against today (cells per hour):"]
        for e in ("local", "ray"):
            ratio = {
                n: runs[("new", e, n)]["cells_per_hour"] / runs[("today", e, n)]["cells_per_hour"]
                for n in sizes
            }
            parts = [f"{n} cells {ratio[n]:.2f}" for n in sizes]
            lines.append(f"- {e}: " + ", ".join(parts))
    lines += [
        "",
        "Scaling (time of the large sweep / time of the small one; 2.00 is linear, less means the "
        "fixed start-up is shared):",
    ]
    for code in codes:
        parts = [
            f"{e} {runs[(code, e, sizes[-1])]['wall_s'] / runs[(code, e, sizes[0])]['wall_s']:.2f}"
            for e in ("local", "ray")
        ]
        lines.append(f"- {code}: " + ", ".join(parts))
    lines.append("")
    return "\n".join(lines)


if __name__ == "__main__":
    main()
