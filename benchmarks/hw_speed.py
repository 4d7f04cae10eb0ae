"""Generation speed of the highway-env junction (``hw-intersection``, 600 simulated seconds, seed 1,
seen through the ``apollo`` observation model, as a sweep cell or a training-data build makes it):
today's code against the new in the same run, the output files compared byte for byte, and where the
time goes (pyinstrument, by part: ``speed_probe.HW_PARTS``).

"Today" is the newest ``main`` this checkout has merged (``baseline.main_base``): the commit before
the speed work (``baseline.BASELINE``) plus the fixes that landed since, so that the same seed must
give the same bytes. One run is one simulation: its frames depend on each other, so it is not split
across processes (a sweep runs its cells in parallel instead).

Command: .venv/bin/python -m benchmarks.hw_speed   (timed: give it the whole CPU; writes
results/hw_speed.md and .json)
"""

from __future__ import annotations

import argparse
from pathlib import Path

from benchmarks._result import write_result
from benchmarks.baseline import command, load_note, main_base, probe, trees


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("results"))
    ap.add_argument("--duration", type=float, default=600.0)
    ap.add_argument(
        "--profile-duration",
        type=float,
        default=600.0,
        help="simulated seconds of the profiled runs (0: none; they take as long again)",
    )
    args = ap.parse_args()
    base = main_base()
    where = trees(base)
    res: dict = {
        "today": base,
        "command": command("hw_speed"),
        "duration_s": args.duration,
        "load_before": load_note(),
        "timed": {},
        "profiled": {},
    }
    run = ("hw", "--duration", f"{args.duration:g}", "--seed", "1", "--observation", "apollo")
    for name, tree in where.items():
        res["timed"][name] = probe(tree, *run)
    if args.profile_duration > 0:
        res["profile_duration_s"] = args.profile_duration
        prof = (
            "hw",
            "--duration",
            f"{args.profile_duration:g}",
            "--seed",
            "1",
            "--observation",
            "apollo",
            "--profile",
        )
        for name, tree in where.items():
            res["profiled"][name] = probe(tree, *prof)
    res["load_after"] = load_note()
    t, n = res["timed"]["today"], res["timed"]["new"]
    res["identical"] = t["files"] == n["files"] and bool(n["files"])
    res["speedup_wall"] = t["wall_s"] / n["wall_s"]
    res["speedup_cpu"] = t["cpu_s"] / n["cpu_s"]
    md = _markdown(res)
    write_result("hw_speed", res, md, out=args.out, command=res["command"], threads=1)
    print(md)


def _markdown(r: dict) -> str:
    t, n = r["timed"]["today"], r["timed"]["new"]
    lines = [
        "# highway-env generation speed",
        "",
        f"Command: `{r['command']}` (a 2-core machine shared with other jobs: {r['load_before']} "
        "before,",
        f"{r['load_after']} after). `tpsim generate --scenario hw-intersection",
        f'--duration {r["duration_s"]:g} --seed 1 --observation apollo`, in process; "today" is '
        f"main at {r['today']} (without",
        'this branch), "new" this checkout, one after the other.',
        "",
        "| | today | new | today / new |",
        "|---|---:|---:|---:|",
        f"| wall [s] | {t['wall_s']:.1f} | {n['wall_s']:.1f} | **{r['speedup_wall']:.2f}** |",
        f"| CPU [s] | {t['cpu_s']:.1f} | {n['cpu_s']:.1f} | {r['speedup_cpu']:.2f} |",
        "",
        f"Output: {len(n['files'])} trajectory files, "
        f"{'byte-identical' if r['identical'] else 'DIFFERENT'} to today's "
        "(SHA-256 of every file). Target: at least 2 x faster, same bytes.",
        "",
    ]
    if r["profiled"]:
        parts = sorted(
            {k for p in r["profiled"].values() for k in p["breakdown_s"]},
            key=lambda k: -r["profiled"]["today"]["breakdown_s"].get(k, 0.0),
        )
        tot = {name: sum(p["breakdown_s"].values()) for name, p in r["profiled"].items()}
        lines += [
            "## Where the time goes (pyinstrument, 5 ms samples of wall time, separate profiled "
            f"runs of {r['profile_duration_s']:g} s)",
            "",
            "| part | today [s] | today [%] | new [s] | new [%] |",
            "|---|---:|---:|---:|---:|",
        ]
        for k in parts:
            a, b = (r["profiled"][name]["breakdown_s"].get(k, 0.0) for name in ("today", "new"))
            lines.append(
                f"| {k} | {a:.1f} | {100 * a / tot['today']:.0f} | {b:.1f} | "
                f"{100 * b / tot['new']:.0f} |"
            )
        lines += [
            f"| total | {tot['today']:.1f} | 100 | {tot['new']:.1f} | 100 |",
            "",
            "A sample counts for the innermost listed call on its stack "
            "(benchmarks/speed_probe.py, HW_PARTS): "
            "the lane geometry a neighbour search computes counts as neighbour search.",
            "",
        ]
    return "\n".join(lines)


if __name__ == "__main__":
    main()
