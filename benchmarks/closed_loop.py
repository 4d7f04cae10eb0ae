"""The prediction-quality ladder in closed loop: the predictive planner fed by oracle, TP, Kalman,
CV, CV with 0.5 m / 1 m position noise and no prediction, on the same seeds, with exact perception
and with the ``apollo`` observation model in the loop, on every scenario family.

Commands (a cell's chunks land in runs/closed_loop/chunks/ as they finish, so a run can be split
or interrupted; a finished cell lands in results/closed_loop/cells/; ``report`` assembles
results/closed_loop.md, .json and one figure per family from the cells):

    nice -n 10 python -m benchmarks.closed_loop run --env tpsim/Crossroad-v0 \\
        --family left_turn --observation apollo --episodes 300
    # rerun one cell (a new checkpoint):
    nice -n 10 python -m benchmarks.closed_loop run --env tpsim/Crossroad-v0 \\
        --family left_turn --observation apollo --episodes 300 --predictor trafficpredict \\
        --overwrite
    nice -n 10 python -m benchmarks.closed_loop report
    # every family and perception at the committed budget, then the report:
    sh benchmarks/closed_loop_ladder.sh

A cell file keeps the envelope of the run that wrote it and its episodes one line each (a column
list and rows), so that 300 episodes stay a few hundred lines.

``run`` takes ``--executor local|ray`` and ``--workers N`` (tpsim.sweep.executors). Baseline in the
same run: ``cv``. Differences are paired over the same seeds: a percentile bootstrap (2000
resamples, seeded) of the mean per-episode difference; "significant" means its 95 % interval
excludes 0. Rates carry Wilson intervals, means bootstrap intervals. The score is nuPlan-style
(``tpsim.planning.score``), its progress reference the oracle with the same perception on the same
seed (the best this planner does with what it perceives; an oracle run with exact perception as
well would cost another oracle cell per family).
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path
from typing import Any

import numpy as np

from benchmarks._result import RESULTS, ROOT, envelope, resolve, write_result
from tpsim.errors import TpsimError
from tpsim.metrics.intervals import bootstrap_mean, wilson
from tpsim.planning.ladder import (
    LADDER,
    assemble,
    cell_json,
    cell_name,
    chunks,
    paired_difference,
    read_cell,
    run_chunk,
    spearman,
)
from tpsim.planning.loop_ade import weighted_ade
from tpsim.planning.score import episode_score

CELLS = RESULTS / "closed_loop" / "cells"
CHUNKS = ROOT / "runs" / "closed_loop"  # scratch (git-ignored): every episode's per-step logs
COMMAND = "nice -n 10 python -m benchmarks.closed_loop"
PERCEPTIONS = ("none", "apollo")
BASE = "cv"
INTRO = """The predictive speed planner (`tpsim.planning.predictive`: constant-acceleration
candidates, then gap acceptance by creeping with a braking contingency) fed by each predictor of the
ladder, on the same seeds (0 .. N-1) of each scenario family, with exact perception (`none`) and
with the fitted ApolloScape observation model in the loop (`apollo`, `tpsim.envs.perception`: every
other road user passes through it online, with AR(1) position noise, time jitter and outliers,
heading noise and flips, box jitter, misses, fragments under new ids and a 61 m range around the
ego, before the predictor and the planner see it). Collisions, fault, TTC, comfort and the loop
errors are measured on the simulator's truth.

The families (`scenario_family`; each one's doc in `tpsim/envs/` says why a wrong forecast costs
there): `left_turn` on `tpsim/Crossroad-v0` (SUMO: an unprotected left turn across oncoming traffic,
permissive green), `pedestrian_stepout` on `tpsim/StreetPredict-v0` (highway-env: walkers stepping
out between parked cars, half of them hasty), `cyclist_merge` and `dense_merge` on
`tpsim/MergePredict-v0` (highway-env: riders off an ending bike lane, and a dense ramp flow, cutting
into the ego's lane).

**Score** (`tpsim.planning.score`, after nuPlan's closed-loop score): multipliers for an at-fault
collision (nuPlan's rules, `tpsim.envs.fault`: not at fault while the ego stands or when hit from
behind), leaving the route corridor and not making progress; weighted TTC >= 0.95 s (5), progress
against the oracle's on the same seed and perception (5) and the share of steps with jerk <= 4.13
m/s^3 and lateral acceleration <= 4.89 m/s^2 (2). **Loop WSADE**: the challenge's weighted ADE of
the forecasts the planner saw, scored against what the agents then did (open-loop error of the same
predictions). **Forecast jitter**: how far a forecast for one instant moves from one step to the
next (temporal consistency). Rates: Wilson 95 % intervals; means and paired differences: percentile
bootstrap (2000 resamples) over episodes; Spearman's rho over the ladder with seeds resampled
(1000). Latency is wall time on a shared machine and varies between runs; everything else is
determined by the seeds."""


def run(args: argparse.Namespace) -> None:
    """Run every predictor's cell (missing chunks only, unless ``--overwrite``) and write the cell
    files."""
    from tpsim.format.io import write_atomic
    from tpsim.sweep.executors import run_tasks

    args.chunks, args.cells = resolve(args.chunks), resolve(args.cells)

    preds = tuple(args.predictor or LADDER)
    tasks, cells = [], {}
    for p in preds:
        name = cell_name(args.env, args.family, args.observation, args.density, p)
        done_cell = args.cells / f"{name}.json"
        if not args.overwrite and done_cell.is_file():
            have = read_cell(done_cell)["episodes"]
            if have >= args.episodes:
                # its chunks may be gone (runs/ is scratch): the cell file is the result, and one
                # of more seeds holds these (a staged ladder asks for 100, 200, then 300)
                print(f"{name}: cell file there ({have} episodes), kept", flush=True)
                continue
        ts = chunks(
            args.env,
            args.family,
            args.observation,
            args.density,
            p,
            args.episodes,
            args.chunk,
            args.chunks,
        )
        cells[p] = ts
        tasks += [t for t in ts if args.overwrite or not t.path.is_file()]
    print(
        f"{len(tasks)} chunks to run ({sum(len(v) for v in cells.values()) - len(tasks)} cached)",
        flush=True,
    )

    def done(r: dict[str, Any]) -> None:
        print(
            f"  {Path(r['path']).parent.name}/{Path(r['path']).name}: "
            f"{r['wall_s']:.0f} s wall, {r['cpu_s']:.0f} s CPU",
            flush=True,
        )

    if tasks:
        run_tasks(tasks, args.executor, args.workers, args.ray_address, on_done=done, fn=run_chunk)
    args.cells.mkdir(parents=True, exist_ok=True)
    for ts in cells.values():
        cell = assemble(ts)
        write_atomic(
            args.cells / f"{ts[0].cell}.json",
            cell_json(_rounded(cell), envelope(threads=1)).encode(),
        )
        print(
            f"{ts[0].cell}: at fault {cell['at_fault_collision_rate']:.3f}, "
            f"completion {cell['route_completion']:.2f}, loop WSADE {cell['loop_wsade']:.2f}, "
            f"jitter {cell['forecast_jitter']:.2f} ({cell['wall_s']:.0f} s)",
            flush=True,
        )


def _rounded(x: Any) -> Any:
    """Floats to 6 significant digits (cell files stay small; the report needs no more)."""
    if isinstance(x, float):
        return float(f"{x:.6g}")
    if isinstance(x, dict):
        return {k: _rounded(v) for k, v in x.items()}
    if isinstance(x, list):
        return [_rounded(v) for v in x]
    return x


# -- the report ---------------------------------------------------------------------------
def _load(root: Path) -> dict[tuple[str, str, float], dict[str, dict[str, dict]]]:
    """(env, family, density) -> perception -> predictor -> cell."""
    out: dict[tuple[str, str, float], dict[str, dict[str, dict]]] = {}
    for f in sorted(root.glob("*.json")):
        c = read_cell(f)
        out.setdefault((c["env"], c["scenario_family"], float(c["density"])), {}).setdefault(
            c["observation"], {}
        )[c["predictor"]] = c
    order = {p: i for i, p in enumerate(LADDER)}
    for group in out.values():
        for obs, cells in group.items():
            group[obs] = dict(sorted(cells.items(), key=lambda kv: order.get(kv[0], 99)))
    return out


def _scores(cell: dict, reference: dict | None) -> dict[int, dict[str, float]]:
    """seed -> score terms of every episode of ``cell`` against the reference cell's progress."""
    ref = {e["seed"]: e["progress"] for e in reference["episodes_detail"]} if reference else {}
    return {e["seed"]: episode_score(e, ref.get(e["seed"])) for e in cell["episodes_detail"]}


def _fmt(v: float, ci: tuple[float, float] | list[float], f: str = ".3f") -> str:
    return f"{v:{f}} [{ci[0]:{f}}, {ci[1]:{f}}]"


def _diff(
    a: dict[int, float], b: dict[int, float], rng: np.random.Generator
) -> tuple[float, float, float, int]:
    seeds = sorted(set(a) & set(b))
    m, lo, hi = paired_difference([a[s] for s in seeds], [b[s] for s in seeds], rng)
    return m, lo, hi, len(seeds)


def _sig(m: float, lo: float, hi: float) -> str:
    s = f"{m:+.3f} [{lo:+.3f}, {hi:+.3f}]"
    return f"**{s}**" if lo > 0 or hi < 0 else s


def ladder_correlation(
    cells: dict[str, dict],
    scores: dict[str, dict[int, dict]],
    rng: np.random.Generator,
    resamples: int = 1000,
) -> tuple[float, float, float]:
    """Spearman's rho between each predictor's loop WSADE and its mean score over the ladder, and a
    95 % interval from resampling the seeds all of them ran (paired)."""
    preds = list(cells)
    seeds = sorted(set.intersection(*(set(scores[p]) for p in preds)))
    if len(preds) < 3 or not seeds:
        return float("nan"), float("nan"), float("nan")
    ep = {p: {e["seed"]: e for e in cells[p]["episodes_detail"]} for p in preds}
    sc = np.array([[scores[p][s]["score"] for s in seeds] for p in preds])  # [P, S]
    tot = np.array([[ep[p][s]["ade_class_total"] for s in seeds] for p in preds])  # [P, S, 4]
    cnt = np.array([[ep[p][s]["ade_class_count"] for s in seeds] for p in preds])

    def rho(idx: np.ndarray) -> float:
        w = [weighted_ade(tot[i, idx].sum(0), cnt[i, idx].sum(0)) for i in range(len(preds))]
        return spearman(w, sc[:, idx].mean(1))

    full = rho(np.arange(len(seeds)))
    boots = [rho(rng.integers(0, len(seeds), len(seeds))) for _ in range(resamples)]
    boots = [b for b in boots if np.isfinite(b)]
    if not boots:
        return full, float("nan"), float("nan")
    return full, float(np.quantile(boots, 0.025)), float(np.quantile(boots, 0.975))


def figure(
    title: str,
    rows: dict[str, dict[str, dict[str, Any]]],
    rhos: dict[str, tuple[float, float, float]],
    path: Path,
) -> None:
    """Mean closed-loop score against the loop WSADE of the same predictions, one point per
    predictor and perception (95 % intervals both ways)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 5))
    markers = dict(zip(LADDER, "o*sDv^x", strict=True))
    for gi, (obs, preds) in enumerate(rows.items()):
        colour = f"C{gi}"
        r = rhos.get(obs, (float("nan"),) * 3)
        for i, (p, v) in enumerate(preds.items()):
            x, (xlo, xhi), y, (ylo, yhi) = v["wsade"], v["wsade_ci"], v["score"], v["score_ci"]
            ax.errorbar(
                [x],
                [y],
                xerr=[[max(x - xlo, 0)], [max(xhi - x, 0)]],
                yerr=[[max(y - ylo, 0)], [max(yhi - y, 0)]],
                color=colour,
                marker=markers.get(p, "o"),
                capsize=3,
                ls="none",
            )
            # labels staggered up and down the ladder, so that neighbours do not overwrite
            # each other
            ax.annotate(
                p,
                (x, y),
                textcoords="offset points",
                xytext=(5, 10 - 16 * (i % 3) + 4 * gi),
                fontsize=7,
                color=colour,
            )
        ax.plot(
            [],
            [],
            color=colour,
            marker="o",
            ls="none",
            label=f"perception {obs}: Spearman {r[0]:+.2f} [{r[1]:+.2f}, {r[2]:+.2f}]",
        )
    ax.set_xlim(left=0.0)
    ax.set_xlabel("open-loop WSADE of the predictions the planner saw [m]")
    ax.set_ylabel("closed-loop score (nuPlan-style, mean per episode)")
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def targets(groups: dict, rng: np.random.Generator) -> list[str]:
    """Issue 24's targets, checked on the cells: significant TP - CV and CV - none score differences
    with apollo perception in a family of each env kind (SUMO, highway-env), and the oracle's route
    completion (>= 0.9) and at-fault rate (<= 0.02) at density 1 with exact perception."""
    lines = ["## Targets", ""]
    sig: dict[str, list[str]] = {"sumo": [], "highway-env": []}
    for (env, fam, _dens), by_obs in sorted(groups.items()):
        kind = "sumo" if "Crossroad" in env else "highway-env"
        cells = by_obs.get("apollo", {})
        if not all(p in cells for p in ("trafficpredict", BASE, "none", "oracle")):
            continue
        sc = {
            p: {k: v["score"] for k, v in _scores(cells[p], cells["oracle"]).items()}
            for p in ("trafficpredict", BASE, "none")
        }
        d1, d2 = _diff(sc["trafficpredict"], sc[BASE], rng), _diff(sc[BASE], sc["none"], rng)
        if (d1[1] > 0 or d1[2] < 0) and (d2[1] > 0 or d2[2] < 0):
            sig[kind].append(f"{fam} (TP - CV {d1[0]:+.3f}, CV - none {d2[0]:+.3f})")
    for kind, fams in sig.items():
        lines.append(
            f"- apollo perception, {kind}: TP - CV and CV - none both significant in "
            + (", ".join(fams) + ": met" if fams else "no family: not met")
        )
    for (env, fam, dens), by_obs in sorted(groups.items()):
        o = by_obs.get("none", {}).get("oracle")
        if o is None or dens != 1.0:
            continue
        ok = o["route_completion"] >= 0.9 and o["at_fault_collision_rate"] <= 0.02
        lines.append(
            f"- oracle, perception none, {env.split('/')[-1]} / {fam}: completes "
            f"{_fmt(o['route_completion'], o['route_completion_ci95'], '.2f')}, at fault "
            f"{_fmt(o['at_fault_collision_rate'], o['at_fault_collision_rate_ci95'])} "
            f"over {o['episodes']} episodes "
            "(targets >= 0.9, <= 0.02): " + ("met" if ok else "not met")
        )
    return lines


def report(root: Path, out: Path) -> None:
    """results/closed_loop.md, .json and results/closed_loop/<family>.png from the cell files."""
    groups = _load(root)
    if not groups:
        raise TpsimError(f"no cells under {root}: run the benchmark first")
    rng = np.random.default_rng(0)
    head = [
        "# Closed loop: the prediction-quality ladder, with perception in the loop",
        "",
        f"Cells: `{COMMAND} run --env ENV --family FAMILY --observation OBS --episodes N` each "
        "(every cell file under `closed_loop/cells/` keeps the envelope of the run that wrote it; "
        "`sh benchmarks/closed_loop_ladder.sh` runs the committed budget), then "
        f"this report: `{COMMAND} report`.",
        "",
    ]
    body: list[str] = []
    headline = [
        "| env / family | perception | seeds | score TP - CV | score CV - none "
        "| at fault TP - CV | at fault CV - none | Spearman (WSADE, score) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    payload: dict[str, Any] = {"groups": []}
    for (env, fam, dens), by_obs in sorted(groups.items()):
        body += [
            f"## {env}, `{fam}`, density {dens:g}",
            "",
            f"![{fam}](closed_loop/{env.split('/')[-1]}_{fam}.png)",
            "",
        ]
        rows: dict[str, dict[str, dict[str, Any]]] = {}
        rhos: dict[str, tuple[float, float, float]] = {}
        for obs in [o for o in PERCEPTIONS if o in by_obs] + [
            o for o in by_obs if o not in PERCEPTIONS
        ]:
            cells = by_obs[obs]
            scores = {p: _scores(c, cells.get("oracle")) for p, c in cells.items()}
            rhos[obs] = ladder_correlation(cells, scores, rng)
            rows[obs] = {}
            n = sorted({c["episodes"] for c in cells.values()})
            body += [
                f"### perception `{obs}` ({', '.join(map(str, n))} episodes per predictor)",
                "",
                "| predictor | score | at-fault collisions | any collision | route completion "
                "| progress | TTC >= 0.95 s | comfort | loop ADE [m] | loop WSADE [m] "
                "| forecast jitter [m] | latency [ms] |",
                "|---" * 13 + "|",
            ]
            for p, c in cells.items():
                s = np.array([v["score"] for v in scores[p].values()])
                ttc = int(sum(v["ttc"] for v in scores[p].values()))
                comfort = np.array([v["comfort"] for v in scores[p].values()])
                e = c["episodes_detail"]
                tot, cnt = (
                    np.sum([x["ade_class_total"] for x in e], axis=0),
                    np.sum([x["ade_class_count"] for x in e], axis=0),
                )
                wsade_boot = []
                for _ in range(300):
                    i = rng.integers(0, len(e), len(e))
                    wsade_boot.append(
                        weighted_ade(
                            np.sum([e[j]["ade_class_total"] for j in i], 0),
                            np.sum([e[j]["ade_class_count"] for j in i], 0),
                        )
                    )
                row = {
                    "score": float(s.mean()),
                    "score_ci": bootstrap_mean(s, rng),
                    "wsade": weighted_ade(tot, cnt),
                    "wsade_ci": (
                        float(np.nanquantile(wsade_boot, 0.025)),
                        float(np.nanquantile(wsade_boot, 0.975)),
                    ),
                }
                rows[obs][p] = row
                body.append(
                    f"| {p} | {_fmt(row['score'], row['score_ci'])} "
                    f"| {_fmt(c['at_fault_collision_rate'], c['at_fault_collision_rate_ci95'])} "
                    f"| {_fmt(c['collision_rate'], c['collision_rate_ci95'])} "
                    f"| {_fmt(c['route_completion'], c['route_completion_ci95'], '.2f')} "
                    f"| {_fmt(c['mean_progress'], c['mean_progress_ci95'], '.2f')} "
                    f"| {_fmt(ttc / len(s), wilson(ttc, len(s)), '.2f')} "
                    f"| {comfort.mean():.3f} | {_fmt(c['loop_ade'], c['loop_ade_ci95'], '.2f')} "
                    f"| {row['wsade']:.2f} "
                    f"| {_fmt(c['forecast_jitter'], c['forecast_jitter_ci95'], '.2f')} "
                    f"| {c['latency_ms_mean']:.1f} |"
                )
                payload["groups"].append(
                    {
                        "env": env,
                        "family": fam,
                        "density": dens,
                        "observation": obs,
                        "predictor": p,
                        **{k: v for k, v in c.items() if k != "episodes_detail"},
                        **row,
                    }
                )
            body += [
                "",
                "Spearman's rho between loop WSADE and mean score over the ladder: "
                f"{rhos[obs][0]:+.2f} [{rhos[obs][1]:+.2f}, {rhos[obs][2]:+.2f}] "
                "(seeds resampled; a good ladder has rho near -1).",
                "",
            ]
            if BASE in cells:
                body += [
                    f"Paired differences to `{BASE}` (mean [95 % bootstrap interval], **bold**: "
                    "excludes 0):",
                    "",
                    "| predictor | seeds | score | at-fault collision | progress | comfort |",
                    "|---|---|---|---|---|---|",
                ]
                for p in cells:
                    if p == BASE:
                        continue
                    cols = []
                    for key in ("score", "no_at_fault_collision", "progress", "comfort"):
                        a = {k: v[key] for k, v in scores[p].items()}
                        b = {k: v[key] for k, v in scores[BASE].items()}
                        m, lo, hi, k = _diff(a, b, rng)
                        if (
                            key == "no_at_fault_collision"
                        ):  # as an at-fault rate: 1 - multiplier > 0
                            m, lo, hi = -m, -hi, -lo
                        cols.append(_sig(m, lo, hi))
                    body.append(f"| {p} | {k} | " + " | ".join(cols) + " |")
                body.append("")
            hl = []
            for a_name, b_name in (("trafficpredict", BASE), (BASE, "none")):
                if a_name in cells and b_name in cells:
                    sa = {k: v["score"] for k, v in scores[a_name].items()}
                    sb = {k: v["score"] for k, v in scores[b_name].items()}
                    m, lo, hi, k = _diff(sa, sb, rng)
                    hl.append((_sig(m, lo, hi), k))
                else:
                    hl.append(("-", 0))
            fa = []
            for a_name, b_name in (("trafficpredict", BASE), (BASE, "none")):
                if a_name in cells and b_name in cells:
                    fa_ = {
                        e["seed"]: float(e["collision"] and e["at_fault"])
                        for e in cells[a_name]["episodes_detail"]
                    }
                    fb_ = {
                        e["seed"]: float(e["collision"] and e["at_fault"])
                        for e in cells[b_name]["episodes_detail"]
                    }
                    m, lo, hi, _ = _diff(fa_, fb_, rng)
                    fa.append(_sig(m, lo, hi))
                else:
                    fa.append("-")
            r = rhos[obs]
            if max(k for _, k in hl) > 0:  # not a perception run for the oracle alone
                headline.append(
                    f"| {env.split('/')[-1]} / {fam} | {obs} | {max(k for _, k in hl)} "
                    f"| {hl[0][0]} | {hl[1][0]} | {fa[0]} | {fa[1]} "
                    f"| {r[0]:+.2f} [{r[1]:+.2f}, {r[2]:+.2f}] |"
                )
        figure(
            f"{env} / {fam} (density {dens:g}): score vs open-loop WSADE",
            rows,
            rhos,
            out / "closed_loop" / f"{env.split('/')[-1]}_{fam}.png",
        )
    every = [c for g in groups.values() for cells in g.values() for c in cells.values()]
    cpu_h = sum(c.get("cpu_s", c["wall_s"]) for c in every) / 3600
    wall_h = sum(c["wall_s"] for c in every) / 3600
    budget = (
        f"Cost: {cpu_h:.1f} CPU hours ({wall_h:.1f} h of wall time in one worker, on "
        f"{os.cpu_count()} cores shared with other jobs); {sum(c['episodes'] for c in every)} "
        f"episodes in {len(every)} cells. A cell's cost is that of its chunks when they ran (a "
        "rerun reuses the chunks under runs/closed_loop/chunks/), its CPU time including the SUMO "
        "oracle's forked lookaheads."
    )
    lines = head + [
        INTRO,
        "",
        budget,
        "",
        "## Headline: paired score differences and the open-loop / closed-loop correlation",
        "",
        "Paired over the seeds both ran, mean [95 % bootstrap interval]; **bold**: the interval "
        "excludes 0.",
        "",
        *headline,
        "",
        *targets(groups, rng),
        "",
        *body,
    ]
    write_result(
        "closed_loop",
        _rounded(payload),
        "\n".join(lines),
        out=out,
        indent=1,
        threads=1,
        files=["closed_loop/*.png"],
    )
    print(f"wrote {out / 'closed_loop.md'} and {out / 'closed_loop.json'}")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    sub = ap.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run the ladder's cells of one env, family and perception")
    r.add_argument("--env", default="tpsim/Crossroad-v0")
    r.add_argument("--family", required=True)
    r.add_argument("--observation", default="none")
    r.add_argument("--density", type=float, default=1.0)
    r.add_argument("--episodes", type=int, default=300)
    r.add_argument("--chunk", type=int, default=25, help="seeds per task")
    r.add_argument(
        "--predictor", action="append", help=f"predictors to run (default: {', '.join(LADDER)})"
    )
    r.add_argument("--executor", default="local", choices=("local", "ray"))
    r.add_argument("--workers", type=int, default=1)
    r.add_argument("--ray-address", default=None)
    r.add_argument("--overwrite", action="store_true", help="rerun chunks already there")
    r.add_argument("--chunks", type=Path, default=CHUNKS)
    r.add_argument("--cells", type=Path, default=CELLS)
    p = sub.add_parser("report", help="assemble results/closed_loop.md from the cells")
    p.add_argument("--cells", type=Path, default=CELLS)
    p.add_argument("--out", type=Path, default=Path("results"))
    args = ap.parse_args(argv)
    try:
        if args.command == "run":
            run(args)
        else:
            report(resolve(args.cells), resolve(args.out))
    except TpsimError as exc:
        print(f"closed_loop: error: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    raise SystemExit(main())
