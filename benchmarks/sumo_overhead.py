"""Overhead of ``tpsim generate`` over bare SUMO stepping, today's code beside the new, and
simulation speed.

Run: ``python -m benchmarks.sumo_overhead`` (timed: give it the whole CPU, e.g. ``/work/bin/heavy
--both``; writes results/sumo_overhead.md/.json).

In one run and on the same scenario (``crossroad``, 600 s logged after a 120 s warm-up):
- bare: a worker process builds the demand, starts libsumo and only steps it;
- generate: ``generate_scenario`` end to end (worker, recording, conversion, writing the files),
  with today's code (``baseline.BASELINE``, a git worktree) and with the new;
- generate + apollo: the same with ``observation="apollo"`` (the observation model applied to
  the whole run, ground truth not written).
Each runs in a fresh process (``speed_probe.py sumo``), timed from the caller, repeated and
interleaved, the fastest of each kept. The ratios generate / bare are the overheads (target <=
1.10); the files of today's and the new generate are compared byte for byte. The observation step
alone (``observe`` on the run's exact tracks) is timed too, and the stepping loops alone (inside the
worker). Then simulated seconds per wall second at density 1 and 4.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

from benchmarks._result import timed, write_result
from tpsim.format.tracks import Tracks
from tpsim.observation import observation_from_spec, observe
from tpsim.simulators.process import run_in_process
from tpsim.simulators.scenario import generate_scenario, resolve_scenario
from tpsim.simulators.sumo.runner import simulate, simulated_seconds

SCENARIO = "crossroad"
DURATION = 600.0  # [s]
REPEATS = 3


def _timed(fn, *args, **kwargs) -> tuple[float, object]:
    t = timed(fn, *args, **kwargs)
    return t.best, t.value


def main() -> dict:
    from benchmarks.baseline import BASELINE, command, load_note, probe, trees

    where = trees()
    new = where["new"]
    scen, net = resolve_scenario(SCENARIO, duration=DURATION).config
    sim_s = simulated_seconds(scen)
    load_before = load_note()
    runs: dict[str, list[dict]] = {
        "bare": [],
        "today": [],
        "new": [],
        "today_apollo": [],
        "new_apollo": [],
    }
    loop_bare, loop_rec = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(REPEATS):
            runs["bare"].append(probe(new, "sumo", "bare", "--duration", f"{DURATION:g}"))
            for name, tree in where.items():
                runs[name].append(probe(tree, "sumo", "generate", "--duration", f"{DURATION:g}"))
                runs[f"{name}_apollo"].append(
                    probe(
                        tree,
                        "sumo",
                        "generate",
                        "--duration",
                        f"{DURATION:g}",
                        "--observation",
                        "apollo",
                    )
                )
            loop_bare.append(run_in_process(simulate, scen, str(net), record=False)["wall_s"])
            res = run_in_process(simulate, scen, str(net), record=True)
            loop_rec.append(res["wall_s"])
        exact = Tracks.from_columns(**res["columns"])  # the last recording run's exact tracks
        obs_s = []
        for i in range(REPEATS):
            t, observed = _timed(observe, exact, observation_from_spec("apollo"), i)
            obs_s.append(t)
        speed = {}
        for density in (1.0, 4.0):
            t, _ = _timed(
                generate_scenario,
                SCENARIO,
                duration=DURATION,
                density=density,
                out=Path(tmp) / f"d{density:g}",
                progress=False,
            )
            speed[f"{density:g}"] = {"wall_s": round(t, 3), "sim_s_per_wall_s": round(sim_s / t, 1)}
    best = {k: min(r["wall_s"] for r in v) for k, v in runs.items()}
    cpu = {k: min(r["cpu_s"] for r in v) for k, v in runs.items()}
    same = all(r["files"] == runs["today"][0]["files"] for r in runs["today"] + runs["new"])
    same_apollo = all(
        r["files"] == runs["today_apollo"][0]["files"]
        for r in runs["today_apollo"] + runs["new_apollo"]
    )
    data = {
        "scenario": SCENARIO,
        "duration_s": DURATION,
        "simulated_s": sim_s,
        "repeats": REPEATS,
        "baseline": BASELINE,
        "load_before": load_before,
        "load_after": load_note(),
        "bare_wall_s": round(best["bare"], 3),
        "generate_today_wall_s": round(best["today"], 3),
        "generate_wall_s": round(best["new"], 3),
        "overhead_ratio_today": round(best["today"] / best["bare"], 3),
        "overhead_ratio": round(best["new"] / best["bare"], 3),
        "generate_apollo_today_wall_s": round(best["today_apollo"], 3),
        "generate_apollo_wall_s": round(best["new_apollo"], 3),
        "apollo_overhead_ratio_today": round(best["today_apollo"] / best["bare"], 3),
        "apollo_overhead_ratio": round(best["new_apollo"] / best["bare"], 3),
        "apollo_over_generate_ratio": round(best["new_apollo"] / best["new"], 3),
        "cpu_s": {k: round(v, 3) for k, v in cpu.items()},
        "cpu_overhead_ratio_today": round(cpu["today"] / cpu["bare"], 3),
        "cpu_overhead_ratio": round(cpu["new"] / cpu["bare"], 3),
        "cpu_apollo_overhead_ratio_today": round(cpu["today_apollo"] / cpu["bare"], 3),
        "cpu_apollo_overhead_ratio": round(cpu["new_apollo"] / cpu["bare"], 3),
        "identical_files": same,
        "identical_files_apollo": same_apollo,
        "observe_s": round(min(obs_s), 4),
        "observe_rows_in": len(exact),
        "observe_rows_out": len(observed),
        "loop_bare_s": round(min(loop_bare), 3),
        "loop_recording_s": round(min(loop_rec), 3),
        "loop_overhead_ratio": round(min(loop_rec) / min(loop_bare), 3),
        "sim_speed": speed,
    }
    md = [
        "# SUMO overhead of `tpsim generate`",
        "",
        f"Scenario `{SCENARIO}`, {DURATION:g} s logged ({sim_s:g} s simulated), density 1, "
        f"fastest of {REPEATS} "
        f'interleaved runs each, each in a fresh process; "today" is commit {BASELINE} (a git '
        'worktree), "new" this '
        f"checkout. 2-core shared machine: {data['load_before']} before, {data['load_after']} "
        "after.",
        "",
        "| what | today [s] | new [s] |",
        "|---|---:|---:|",
        f"| bare SUMO stepping, in a worker (end to end) | {data['bare_wall_s']} | "
        f"{data['bare_wall_s']} |",
        f"| `tpsim generate` (end to end, files written) | {data['generate_today_wall_s']} | "
        f"{data['generate_wall_s']} |",
        f"| **overhead ratio** generate / bare (target <= 1.10) | {data['overhead_ratio_today']} "
        f"| **{data['overhead_ratio']}** |",
        "| `tpsim generate --observation apollo` (end to end) | "
        f"{data['generate_apollo_today_wall_s']} | {data['generate_apollo_wall_s']} |",
        "| **overhead ratio with apollo observation** (target <= 1.10) | "
        f"{data['apollo_overhead_ratio_today']} | **{data['apollo_overhead_ratio']}** |",
        "| CPU seconds (caller and worker, user + system): bare / generate / with apollo | "
        f"{data['cpu_s']['bare']} / "
        f"{data['cpu_s']['today']} / {data['cpu_s']['today_apollo']} | {data['cpu_s']['bare']} / "
        f"{data['cpu_s']['new']} / "
        f"{data['cpu_s']['new_apollo']} |",
        f"| **overhead ratio by CPU seconds** generate / bare (less disturbed by other jobs) | "
        f"{data['cpu_overhead_ratio_today']} | **{data['cpu_overhead_ratio']}** |",
        "| **overhead ratio by CPU seconds with apollo observation** | "
        f"{data['cpu_apollo_overhead_ratio_today']} | "
        f"**{data['cpu_apollo_overhead_ratio']}** |",
        "",
        "Output files of today's and the new generate: "
        f"{'byte-identical' if same else 'DIFFERENT'} "
        f"(with apollo observation: {'byte-identical' if same_apollo else 'DIFFERENT'}).",
        "",
        "New code alone:",
        "",
        "| what | wall [s] |",
        "|---|---:|",
        "| generate with apollo / generate without (the observation model's own share) | "
        f"{data['apollo_over_generate_ratio']} |",
        f"| `observe` alone ({data['observe_rows_in']} exact rows -> {data['observe_rows_out']} "
        f"observed) | {data['observe_s']} |",
        f"| stepping loop only, bare | {data['loop_bare_s']} |",
        "| stepping loop with recording (SUMO's floating car data, read after the run) | "
        f"{data['loop_recording_s']} |",
        f"| loop overhead ratio | {data['loop_overhead_ratio']} |",
        "",
        "| density | wall [s] | simulated s per wall s |",
        "|---:|---:|---:|",
        *(f"| {d} | {v['wall_s']} | {v['sim_s_per_wall_s']} |" for d, v in speed.items()),
        "",
    ]
    write_result("sumo_overhead", data, "\n".join(md), command=command("sumo_overhead"), threads=1)
    print("\n".join(md))
    return data


if __name__ == "__main__":
    main()
