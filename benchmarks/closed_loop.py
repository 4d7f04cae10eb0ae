"""The prediction-quality ladder in closed loop: the predictive planner fed by oracle, TP, Kalman, CV,
CV with 0.5 m / 1 m position noise and no prediction, on the same seeds.

Commands (each cell lands in results/closed_loop/cells/ as soon as it is done, so a run can be
split; ``--report`` assembles results/closed_loop.md, .json and the figure from the cells):

    nice -n 10 python -m benchmarks.closed_loop --env tpsim/Crossroad-v0 --density 1 --episodes 100
    nice -n 10 python -m benchmarks.closed_loop --report

Baseline in the same run: ``none`` (agents assumed static). Differences to it are paired over
the same seeds: a percentile bootstrap (2000 resamples, seeded) of the mean per-episode
difference; "significant" means its 95 % interval excludes 0. Rates carry Wilson intervals,
means bootstrap intervals (tpsim.planning.summary).
"""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path
from typing import Any

import numpy as np

from benchmarks._result import RESULTS, resolve, write_result
from tpsim.errors import TpsimError
from tpsim.metrics.intervals import bootstrap_ratio, intervals_overlap
from tpsim.planning.summary import BOOTSTRAP_SEED

LADDER = ("oracle", "trafficpredict", "kalman", "cv", "cv+noise0.5", "cv+noise1", "none")
CELLS = RESULTS / "closed_loop" / "cells"


def _cell_path(root: Path, env: str, density: float, predictor: str) -> Path:
    return root / f"{env.split('/')[-1]}_d{density:g}_{predictor.replace('+', '_')}.json"


def run_cells(env: str, density: float, episodes: int, predictors: tuple[str, ...], root: Path) -> None:
    """Evaluate every predictor on seeds ``0 .. episodes-1`` and write one cell file each."""
    from tpsim.planning.closed_loop import episode_dicts, evaluate

    root.mkdir(parents=True, exist_ok=True)
    for p in predictors:
        try:
            summary, logs = evaluate(env, p, episodes, seed=0, density=density)
        except TpsimError as exc:
            print(f"{p}: not run ({exc})", flush=True)
            continue
        eps = episode_dicts(logs)
        for e, lg in zip(eps, logs, strict=True):
            e["min_ttc"] = float(min(min(lg.ttc, default=10.0), 10.0))
        cell = {**summary, "episodes_detail": eps, "cpu_count": os.cpu_count()}
        path = _cell_path(root, env, density, p)
        write_result(path.stem, cell, out=path.parent, indent=1, threads=1)
        print(f"{env} d{density:g} {p}: at fault {summary['at_fault_collision_rate']:.3f} "
              f"any {summary['collision_rate']:.3f} completion {summary['route_completion']:.2f} "
              f"ADE {summary['loop_ade']:.2f} ({summary['wall_s']:.0f} s)", flush=True)


def _per_episode(cell: dict[str, Any], key: str, seeds: set[int] | None = None) -> np.ndarray:
    e = [x for x in cell["episodes_detail"] if seeds is None or x["seed"] in seeds]
    if key == "progress":
        return np.array([min(x["progress"] / max(x["route_length"], 1e-6), 1.0) for x in e])
    if key == "at_fault":
        return np.array([float(x["collision"] and x["at_fault"]) for x in e])
    return np.array([float(x[key]) for x in e])


def paired_difference(a: np.ndarray, b: np.ndarray, rng: np.random.Generator, resamples: int = 2000) -> tuple[float, float, float]:
    """Mean of ``a - b`` over paired episodes and its 95 % percentile-bootstrap interval."""
    d = a - b
    idx = rng.integers(0, d.size, size=(resamples, d.size))
    means = d[idx].mean(axis=1)
    return float(d.mean()), float(np.quantile(means, 0.025)), float(np.quantile(means, 0.975))


def _fmt(c: dict[str, Any], name: str, f: str = ".3f") -> str:
    lo, hi = c[f"{name}_ci95"]
    return f"{c[name]:{f}} [{lo:{f}}, {hi:{f}}]"


def figure(groups: dict[tuple[str, float], dict[str, dict]], path: Path) -> None:
    """At-fault collision rate, mean episode min TTC and progress vs loop ADE, one point per predictor."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = (("at_fault_collision_rate", "at-fault collision rate"), ("mean_episode_min_ttc", "mean episode min TTC [s]"),
              ("mean_progress", "route progress"))
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
    markers = dict(zip(LADDER, "o*sDv^x", strict=True))
    for gi, ((env, dens), cells) in enumerate(sorted(groups.items())):
        colour = f"C{gi}"
        for ax, (key, label) in zip(axes, panels, strict=True):
            for p, c in cells.items():
                x, (xlo, xhi) = c["loop_ade"], c["loop_ade_ci95"]
                y, (ylo, yhi) = c[key], c[f"{key}_ci95"]
                ax.errorbar([x], [y], xerr=[[max(x - xlo, 0)], [max(xhi - x, 0)]], yerr=[[max(y - ylo, 0)], [max(yhi - y, 0)]], color=colour,
                            marker=markers.get(p, "o"), capsize=3, ls="none",
                            label=f"{env.split('/')[-1]} d{dens:g} {p}" if key == panels[0][0] else None)
                ax.annotate(p, (x, y), textcoords="offset points", xytext=(4, 4), fontsize=7, color=colour)
            ax.set_xlabel("loop ADE of the predictions seen [m]")
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
    fig.legend(loc="center right", fontsize=7)
    fig.tight_layout(rect=(0, 0, 0.83, 1))
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def paired_table(cells: dict[str, dict], ref: str, rng: np.random.Generator) -> list[str]:
    """Markdown lines: every predictor's paired differences to ``ref`` on the seeds both ran."""
    base = cells[ref]
    lines = ["", f"Paired differences to `{ref}` on the seeds both ran (mean [95 % bootstrap interval]; **bold**: "
             "the interval excludes 0):", "", "| predictor | seeds | at-fault collision | progress | episode min TTC [s] |",
             "|---|---|---|---|---|"]
    base_seeds = {x["seed"] for x in base["episodes_detail"]}
    significant: list[str] = []
    for p, c in cells.items():
        common = base_seeds & {x["seed"] for x in c["episodes_detail"]}
        if p == ref or not common:
            continue
        row = []
        for key in ("at_fault", "progress", "min_ttc"):
            m, lo, hi = paired_difference(_per_episode(c, key, common), _per_episode(base, key, common), rng)
            s = f"{m:+.3f} [{lo:+.3f}, {hi:+.3f}]"
            row.append(f"**{s}**" if lo > 0 or hi < 0 else s)
            if lo > 0 or hi < 0:
                significant.append(f"{p} {key} {m:+.3f}")
        lines.append(f"| {p} | {len(common)} | " + " | ".join(row) + " |")
    return lines + ["", f"Significant paired differences to `{ref}`: " + ("; ".join(significant) or "none") + "."]


def report(root: Path, out: Path) -> None:
    """results/closed_loop.md, .json and closed_loop_ladder.png from the cell files under ``root``
    (each cell keeps its own envelope, the command and commit that ran it)."""
    groups: dict[tuple[str, float], dict[str, dict]] = {}
    for f in sorted(root.glob("*.json")):
        c = json.loads(f.read_text())
        # the pooled ADE's interval from the episodes (cells written before summary.py bootstrapped the ratio)
        e = c["episodes_detail"]
        c["loop_ade_ci95"] = list(bootstrap_ratio(np.array([x["ade_total"] for x in e]), np.array([x["ade_count"] for x in e]),
                                                  np.random.default_rng(BOOTSTRAP_SEED)))
        groups.setdefault((c["env"], float(c["density"])), {})[c["predictor"]] = c
    if not groups:
        raise TpsimError(f"no cells under {root}: run the benchmark first")
    for g in groups.values():
        order = {p: i for i, p in enumerate(LADDER)}
        items = sorted(g.items(), key=lambda kv: order.get(kv[0], 99))
        g.clear()
        g.update(items)
    fig_path = out / "closed_loop_ladder.png"
    figure(groups, fig_path)
    rng = np.random.default_rng(0)
    lines = ["# Closed loop: the prediction-quality ladder", "",
             "The predictive speed planner (`tpsim.planning.predictive`: constant-acceleration candidates, then gap "
             "acceptance by creeping with a braking contingency) fed by each predictor, on the same seeds (0 .. N-1) "
             "of each env and density. Collisions are attributed after nuPlan's at-fault rules (`tpsim.planning.fault`). "
             "Rates: Wilson 95 % intervals over episodes (step shares over steps); means: bootstrap 95 % intervals over "
             "episodes. Loop ADE: the predictions of the agents in the planner's observation, scored against what "
             "those agents then did (every predicted point whose agent was still there). Latency is wall time on "
             f"{os.cpu_count()} shared CPU cores and varies between runs; everything else is determined by the seeds.", "",
             f"![ladder]({fig_path.name})", ""]
    payload: dict[str, Any] = {"cells": []}
    for (env, dens), cells in sorted(groups.items()):
        n = {c["episodes"] for c in cells.values()}
        lines += [f"## {env}, density {dens:g} ({', '.join(map(str, sorted(n)))} episodes per predictor)", "",
                  "| predictor | at-fault collisions | any collision | at fault: veh / ped / bic | route completion | progress "
                  "| mean ep. min TTC [s] | loop ADE [m] | hard braking | latency [ms] |", "|---|---|---|---|---|---|---|---|---|---|"]
        for p, c in cells.items():
            af = c["at_fault_rate_by_class"]
            lines.append(f"| {p} | {_fmt(c, 'at_fault_collision_rate')} | {_fmt(c, 'collision_rate')} | "
                         f"{af['vehicle']:.3f} / {af['pedestrian']:.3f} / {af['bicycle']:.3f} | {_fmt(c, 'route_completion', '.2f')} | "
                         f"{_fmt(c, 'mean_progress', '.2f')} | {_fmt(c, 'mean_episode_min_ttc', '.2f')} | "
                         f"{_fmt(c, 'loop_ade', '.2f')} | {c['hard_braking_rate']:.3f} | {c['latency_ms_mean']:.1f} |")
            payload["cells"].append({k: v for k, v in c.items() if k != "episodes_detail"})
        for ref in ("none", "oracle"):
            if ref in cells:
                lines += paired_table(cells, ref, rng)
        if "oracle" in cells and "none" in cells:
            o, b = cells["oracle"]["at_fault_collision_rate_ci95"], cells["none"]["at_fault_collision_rate_ci95"]
            lines += ["", f"Wilson intervals of the at-fault rate, oracle {o[0]:.3f}-{o[1]:.3f} vs none {b[0]:.3f}-{b[1]:.3f}: "
                      + ("overlap." if intervals_overlap(tuple(o), tuple(b)) else "do not overlap.")]
        lines.append("")
    write_result("closed_loop", payload, "\n".join(lines), out=out, indent=1, threads=1, files=[fig_path.name])
    print(f"wrote {out / 'closed_loop.md'}, {out / 'closed_loop.json'} and {fig_path}")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--env", default="tpsim/Crossroad-v0")
    ap.add_argument("--density", type=float, default=1.0)
    ap.add_argument("--episodes", type=int, default=100)
    ap.add_argument("--predictor", action="append", help=f"predictors to run (default: {', '.join(LADDER)})")
    ap.add_argument("--cells", type=Path, default=CELLS)
    ap.add_argument("--out", type=Path, default=Path("results"))
    ap.add_argument("--report", action="store_true", help="only assemble the report from the cells")
    args = ap.parse_args(argv)
    import torch

    torch.set_num_threads(1)  # TP in the loop on one thread (extra threads only spin on a shared machine)
    if not args.report:
        run_cells(args.env, args.density, args.episodes, tuple(args.predictor or LADDER), resolve(args.cells))
    report(resolve(args.cells), resolve(args.out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
