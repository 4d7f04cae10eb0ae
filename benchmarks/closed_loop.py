"""Closed-loop comparison of the predictive speed planner fed by none / CV / TP / oracle predictions.

Command (writes results/closed_loop.md and .json):

    nice -n 10 .venv/bin/python -m benchmarks.closed_loop

Baseline in the same run: ``none`` (agents assumed static); the ratio column is each
predictor's collision rate over the baseline's. Sizes are set below and written into the results.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

from tpsim.errors import TpsimError
from tpsim.format.jsonio import to_json

# (env id, densities, episodes, max steps per episode)
RUNS = (
    ("tpsim/Crossroad-v0", (1.0, 2.0), 24, 80),
    ("tpsim/IntersectionPredict-v0", (1.0, 2.0), 12, 40),
)
PREDICTORS = ("none", "cv", "trafficpredict", "oracle")
COMMAND = "nice -n 10 .venv/bin/python -m benchmarks.closed_loop"


def _available(predictor: str) -> str | None:
    """``None`` if the predictor can be made, else why not."""
    if predictor in ("none", "oracle"):
        return None
    from tpsim.models.registry import make_predictor

    try:
        make_predictor(predictor, 4, 6)
    except TpsimError as exc:
        return str(exc)
    return None


def main(argv: list[str] | None = None) -> int:
    from tpsim.format.io import write_atomic
    from tpsim.planning.closed_loop import evaluate

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("results"))
    ap.add_argument("--scale", type=float, default=1.0, help="multiply every episode count (smoke runs)")
    args = ap.parse_args(argv)
    rows, missing = [], {}
    for p in PREDICTORS:
        why = _available(p)
        if why:
            missing[p] = why
    for env_id, densities, episodes, steps in RUNS:
        n = max(1, round(episodes * args.scale))
        for density in densities:
            for p in PREDICTORS:
                if p in missing:
                    continue
                summary, _ = evaluate(env_id, p, n, seed=0, density=density, max_steps=steps)
                rows.append(summary)
                print(f"{env_id} density {density} {p}: collisions {summary['collision_rate']:.3f} "
                      f"min TTC {summary['min_ttc']:.2f} s ({summary['wall_s']:.0f} s)", flush=True)
    base = {(r["env"], r["density"]): r for r in rows if r["predictor"] == "none"}
    lines = [f"<!-- produced by: {COMMAND} -->", "# Closed loop: predictive speed planner with none / CV / TP / oracle", "",
             "Sizes: " + "; ".join(f"{e}: densities {', '.join(map(str, d))}, {round(n * args.scale)} episodes "
                                   f"(seeds 0..{round(n * args.scale) - 1}) of at most {s} steps (0.5 s)" for e, d, n, s in RUNS),
             f"on {os.cpu_count()} shared CPU cores. Baseline: `none` (agents static); ratio = collision rate / baseline's.",
             "TTC: constant-velocity time until the ego's and an agent's discs touch; TTC < 1.5 s share is over steps.",
             "Latency: wall time of the predictor per env step (varies between runs; everything else is seeded).", ""]
    for p, why in missing.items():
        lines.append(f"- **{p}: not run** ({why})")
    lines += ["", "| env | density | predictor | collision rate | ratio | veh / ped / bic | min TTC [s] | mean ep. min TTC [s] "
              "| steps TTC<1.5 s | route completion | progress | mean speed [m/s] | hard braking | latency [ms] |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        b = base.get((r["env"], r["density"]))
        ratio = "-" if not b or b["collision_rate"] == 0 else f"{r['collision_rate'] / b['collision_rate']:.2f}"
        c = r["collision_rate_by_class"]
        lines.append(
            f"| {r['env']} | {r['density']} | {r['predictor']} | {r['collision_rate']:.3f} | {ratio} | "
            f"{c['vehicle']:.2f} / {c['pedestrian']:.2f} / {c['bicycle']:.2f} | {r['min_ttc']:.2f} | "
            f"{r['mean_episode_min_ttc']:.2f} | {r['share_steps_ttc_under_bound']:.3f} | {r['route_completion']:.2f} | "
            f"{r['mean_progress']:.2f} | {r['mean_speed']:.2f} | {r['hard_braking_rate']:.3f} | {r['latency_ms_mean']:.2f} |")
    args.out.mkdir(parents=True, exist_ok=True)
    write_atomic(args.out / "closed_loop.md", ("\n".join(lines) + "\n").encode())
    payload = {"command": COMMAND, "runs": [list(r[:1]) + [list(r[1]), r[2], r[3]] for r in RUNS], "scale": args.scale,
               "missing": missing, "results": rows}
    write_atomic(args.out / "closed_loop.json", to_json(payload).encode())
    print(f"wrote {args.out / 'closed_loop.md'} and {args.out / 'closed_loop.json'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
