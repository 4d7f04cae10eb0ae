"""Speed in the loop: TrafficPredict's latency per env step (all agents of a step in one batched
call, one CPU thread) for 5-30 agents against CV, each env's steps/s with CV predictions
against the bare simulator stepping the same traffic (same seeds, same actions, same run), and
the env with perception in the loop (``observation="apollo"``) against the same env without.

Command: nice -n 10 python -m benchmarks.env_speed   (writes results/env_speed.md and .json)

Baselines in the same run: CV for the latency, the bare env (no prediction wrapper) for the
stepping rate (the ratio is wrapped steps/s over bare steps/s), and the env without perception
for the perception's cost (its steps/s over the perceiving env's; target <= 1.2), measured in
alternating rounds so that both see the same load.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np

from benchmarks._result import timed, write_result
from benchmarks.model_speed import latency_ms, synthetic_scene

AGENTS = (5, 10, 20, 30)
ENVS = (
    "tpsim/Crossroad-v0",
    "tpsim/IntersectionPredict-v0",
    "tpsim/MergePredict-v0",
    "tpsim/StreetPredict-v0",
)
TARGET_MS = 10.0  # issue 16: TrafficPredict per env step up to 30 agents
TARGET_PERCEPTION = (
    1.2  # issue 24: the env with perception costs at most this many times the env without
)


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


def perception_cost(env_id: str, episodes: int, steps: int) -> dict:
    """Steps/s of ``env_id`` with CV predictions without and with ``apollo`` perception, in
    alternating rounds on the same seeds and actions (wall and process CPU time)."""
    import gymnasium as gym

    action = np.array([0.1], dtype=np.float32)
    specs = ("none", "apollo")
    wall, cpu, n = dict.fromkeys(specs, 0.0), dict.fromkeys(specs, 0.0), dict.fromkeys(specs, 0)
    for rnd in range(episodes):
        for spec in specs if rnd % 2 == 0 else specs[::-1]:
            env = gym.make(
                env_id, predictor="cv", observation=spec
            )  # one at a time: libsumo holds one simulation
            env.reset(seed=rnd)
            t0, c0 = time.perf_counter(), time.process_time()
            for _ in range(steps):
                _, _, term, trunc, _ = env.step(action)
                n[spec] += 1
                if term or trunc:
                    break
            wall[spec] += time.perf_counter() - t0
            cpu[spec] += time.process_time() - c0
            env.close()
    out = {"env": env_id}
    for spec in specs:
        out[f"{spec}_steps_per_s"], out[f"{spec}_cpu_steps_per_s"] = (
            n[spec] / wall[spec],
            n[spec] / cpu[spec],
        )
    out["cost_ratio"] = out["none_steps_per_s"] / out["apollo_steps_per_s"]
    out["cpu_cost_ratio"] = out["none_cpu_steps_per_s"] / out["apollo_cpu_steps_per_s"]
    return out


def main(argv: list[str] | None = None) -> int:
    import gymnasium as gym
    import torch

    import tpsim  # noqa: F401
    from tpsim.models.predictors.physics import ConstantVelocity
    from tpsim.models.predictors.registry import make_predictor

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
        lat.append(
            {
                "agents": n,
                "tp_ms": latency_ms(tp, scene, 6),
                "cv_ms": latency_ms(cv, scene, 6),
                "tp_cpu_ms": latency_ms(tp, scene, 6, thread_cpu=True),
            }
        )
        print(
            f"{n} agents: TP {lat[-1]['tp_ms']:.2f} ms ({lat[-1]['tp_cpu_ms']:.2f} ms CPU), "
            f"CV {lat[-1]['cv_ms']:.3f} ms",
            flush=True,
        )
    rates, perc = [], []
    for env_id in ENVS:
        perc.append(perception_cost(env_id, args.episodes, args.steps))
        print(
            f"{env_id}: perception costs {perc[-1]['cost_ratio']:.2f} x "
            f"(CPU {perc[-1]['cpu_cost_ratio']:.2f} x)",
            flush=True,
        )
    for env_id in ENVS[:2]:
        wrapped = gym.make(env_id, predictor="cv")
        seeds = range(args.episodes)
        r_wrapped = steps_per_second(wrapped, seeds, args.steps)
        bare = wrapped.unwrapped
        r_bare = steps_per_second(
            bare, seeds, args.steps
        )  # the same env object without the wrapper
        wrapped.close()
        rates.append(
            {
                "env": env_id,
                "bare_steps_per_s": r_bare,
                "cv_steps_per_s": r_wrapped,
                "ratio": r_wrapped / r_bare,
            }
        )
        print(
            f"{env_id}: bare {r_bare:.1f} steps/s, with CV {r_wrapped:.1f} steps/s "
            f"({r_wrapped / r_bare:.2f} x)",
            flush=True,
        )
    lines = [
        "# Speed in the loop",
        "",
        f"On {os.cpu_count()} shared CPU cores (other jobs were running: compare within a table, "
        "not across runs).",
        "",
        "## Predictor latency per env step (one batched call for all agents, one thread)",
        "",
        "Median of 30 calls on a synthetic scene, obs 4 / pred 6. Target: TrafficPredict "
        f"<= {TARGET_MS:g} ms per step up to 30 agents. Wall time, and the CPU time of the "
        "predicting thread alone (what other jobs on the machine inflate less).",
        "",
        "| agents | TrafficPredict [ms] | TrafficPredict CPU [ms] | CV [ms] | TP / CV |",
        "|---|---|---|---|---|",
    ]
    lines += [
        f"| {r['agents']} | {r['tp_ms']:.2f} | {r['tp_cpu_ms']:.2f} | {r['cv_ms']:.3f} "
        f"| {r['tp_ms'] / r['cv_ms']:.0f} |"
        for r in lat
    ]
    lines += [
        "",
        "## Env steps per second, CV predictions vs the bare simulator "
        f"({args.episodes} episodes x <= {args.steps} steps, the same seeds and actions)",
        "",
        "| env | bare [steps/s] | with CV [steps/s] | ratio |",
        "|---|---|---|---|",
    ]
    lines += [
        f"| {r['env']} | {r['bare_steps_per_s']:.1f} | {r['cv_steps_per_s']:.1f} "
        f"| {r['ratio']:.2f} |"
        for r in rates
    ]
    lines += [
        "",
        "## Perception in the loop: CV predictions without and with `apollo` perception "
        f"({args.episodes} alternating rounds x <= {args.steps} steps, the same seeds and "
        "actions)",
        "",
        f"Target: the env with perception costs at most {TARGET_PERCEPTION:g} x the env without "
        "(steps/s without / with).",
        "",
        "| env | without [steps/s] | with apollo [steps/s] | cost (wall) | cost (process CPU) |",
        "|---|---|---|---|---|",
    ]
    lines += [
        f"| {r['env']} | {r['none_steps_per_s']:.1f} | {r['apollo_steps_per_s']:.1f} "
        f"| {r['cost_ratio']:.2f} | {r['cpu_cost_ratio']:.2f} |"
        for r in perc
    ]
    write_result(
        "env_speed",
        {"latency": lat, "env": rates, "perception": perc},
        "\n".join(lines),
        out=args.out,
        threads=1,
        indent=1,
    )
    print(f"wrote {args.out / 'env_speed.md'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
