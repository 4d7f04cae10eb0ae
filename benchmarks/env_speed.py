"""Speed in the loop: TrafficPredict's latency per env step (all agents of a step in one batched
call, one CPU thread) for 5-30 agents against CV, and each env's steps/s with CV predictions
against the bare simulator stepping the same traffic (same seeds, same actions, same run).

Command: nice -n 10 python -m benchmarks.env_speed   (writes results/env_speed.md and .json)

Baselines in the same run: CV for the latency, the bare env (no prediction wrapper) for the
stepping rate; the ratio is wrapped steps/s over bare steps/s.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

import numpy as np

from benchmarks._result import timed, write_result
from benchmarks.model_speed import latency_ms, synthetic_scene

AGENTS = (5, 10, 20, 30)
ENVS = ("tpsim/Crossroad-v0", "tpsim/IntersectionPredict-v0")
TARGET_MS = 10.0  # issue 16: TrafficPredict per env step up to 30 agents


def steps_per_second(env, seeds: range, steps: int) -> float:
    """Env steps per second over ``seeds`` (``steps`` steps each of a fixed mild acceleration,
    resets excluded)."""
    action = np.array([0.1], dtype=np.float32)

    def episode() -> int:
        for n in range(1, steps + 1):
            _, _, term, trunc, _ = env.step(action)
            if term or trunc:
                return n
        return steps

    total, n = 0.0, 0
    for s in seeds:
        env.reset(seed=s)
        t = timed(episode)
        total += t.best
        n += t.value
    return n / total


def main(argv: list[str] | None = None) -> int:
    import gymnasium as gym
    import torch

    import tpsim  # noqa: F401
    from tpsim.models.physics import ConstantVelocity
    from tpsim.models.registry import make_predictor

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("results"))
    ap.add_argument("--episodes", type=int, default=4)
    ap.add_argument("--steps", type=int, default=40)
    args = ap.parse_args(argv)
    torch.set_num_threads(1)
    tp, cv = make_predictor("trafficpredict", 4, 6), ConstantVelocity()
    lat = []
    for n in AGENTS:
        scene = synthetic_scene(n, obs=4, seed=n)
        lat.append({"agents": n, "tp_ms": latency_ms(tp, scene, 6), "cv_ms": latency_ms(cv, scene, 6),
                    "tp_cpu_ms": latency_ms(tp, scene, 6, thread_cpu=True)})
        print(f"{n} agents: TP {lat[-1]['tp_ms']:.2f} ms ({lat[-1]['tp_cpu_ms']:.2f} ms CPU), CV {lat[-1]['cv_ms']:.3f} ms", flush=True)
    rates = []
    for env_id in ENVS:
        wrapped = gym.make(env_id, predictor="cv")
        seeds = range(args.episodes)
        r_wrapped = steps_per_second(wrapped, seeds, args.steps)
        bare = wrapped.unwrapped
        r_bare = steps_per_second(bare, seeds, args.steps)  # the same env object without the wrapper
        wrapped.close()
        rates.append({"env": env_id, "bare_steps_per_s": r_bare, "cv_steps_per_s": r_wrapped, "ratio": r_wrapped / r_bare})
        print(f"{env_id}: bare {r_bare:.1f} steps/s, with CV {r_wrapped:.1f} steps/s ({r_wrapped / r_bare:.2f} x)", flush=True)
    lines = ["# Speed in the loop", "",
             f"On {os.cpu_count()} shared CPU cores (other jobs were running: compare within a table, not across runs).", "",
             "## Predictor latency per env step (one batched call for all agents, one thread)", "",
             f"Median of 30 calls on a synthetic scene, obs 4 / pred 6. Target: TrafficPredict <= {TARGET_MS:g} ms per step "
             "up to 30 agents. Wall time, and the CPU time of the predicting thread alone (what other jobs on the "
             "machine inflate less).", "",
             "| agents | TrafficPredict [ms] | TrafficPredict CPU [ms] | CV [ms] | TP / CV |", "|---|---|---|---|---|"]
    lines += [f"| {r['agents']} | {r['tp_ms']:.2f} | {r['tp_cpu_ms']:.2f} | {r['cv_ms']:.3f} | {r['tp_ms'] / r['cv_ms']:.0f} |"
              for r in lat]
    lines += ["", f"## Env steps per second, CV predictions vs the bare simulator ({args.episodes} episodes x "
              f"<= {args.steps} steps, the same seeds and actions)", "",
              "| env | bare [steps/s] | with CV [steps/s] | ratio |", "|---|---|---|---|"]
    lines += [f"| {r['env']} | {r['bare_steps_per_s']:.1f} | {r['cv_steps_per_s']:.1f} | {r['ratio']:.2f} |" for r in rates]
    write_result("env_speed", {"latency": lat, "env": rates}, "\n".join(lines), out=args.out, threads=1, indent=1)
    print(f"wrote {args.out / 'env_speed.md'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
