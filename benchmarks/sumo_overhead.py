"""Overhead of ``tpsim generate`` over bare SUMO stepping, and simulation speed.

Run: ``python -m benchmarks.sumo_overhead`` (writes results/sumo_overhead.md/.json).

In one run and on the same scenario (``crossroad``, 600 s logged after a 120 s warm-up):
- bare: a worker process builds the demand, starts libsumo and only steps it;
- generate: ``generate_scenario`` end to end (worker, subscriptions, conversion, recording,
  writing the files);
- generate + apollo: the same with ``observation="apollo"`` (the observation model applied to
  the whole run, ground truth not written).
All are timed from the caller, repeated and interleaved, the fastest of each kept. The ratios
generate / bare and generate + apollo / bare are the overheads (target <= 1.10 for both).
The observation step alone (``observe`` on the run's exact tracks) is timed too, and the stepping
loops alone (inside the worker) are compared. Then simulated seconds per wall second at density
1 and 4.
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
    scen, net = resolve_scenario(SCENARIO, duration=DURATION).config
    sim_s = simulated_seconds(scen)
    bare, gen, gen_obs, loop_bare, loop_rec = [], [], [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(REPEATS):
            t, res = _timed(run_in_process, simulate, scen, str(net), record=False)
            bare.append(t)
            loop_bare.append(res["wall_s"])
            t, _ = _timed(generate_scenario, SCENARIO, duration=DURATION, out=Path(tmp) / f"g{i}", progress=False)
            gen.append(t)
            t, _ = _timed(generate_scenario, SCENARIO, duration=DURATION, out=Path(tmp) / f"o{i}",
                          progress=False, observation="apollo")
            gen_obs.append(t)
            res = run_in_process(simulate, scen, str(net), record=True)
            loop_rec.append(res["wall_s"])
        exact = Tracks.from_columns(**res["columns"])  # the last recording run's exact tracks
        obs_s = []
        for i in range(REPEATS):
            t, observed = _timed(observe, exact, observation_from_spec("apollo"), i)
            obs_s.append(t)
        speed = {}
        for density in (1.0, 4.0):
            t, _ = _timed(generate_scenario, SCENARIO, duration=DURATION, density=density,
                          out=Path(tmp) / f"d{density:g}", progress=False)
            speed[f"{density:g}"] = {"wall_s": round(t, 3), "sim_s_per_wall_s": round(sim_s / t, 1)}
    data = {
        "scenario": SCENARIO,
        "duration_s": DURATION,
        "simulated_s": sim_s,
        "repeats": REPEATS,
        "bare_wall_s": round(min(bare), 3),
        "generate_wall_s": round(min(gen), 3),
        "overhead_ratio": round(min(gen) / min(bare), 3),
        "generate_apollo_wall_s": round(min(gen_obs), 3),
        "apollo_overhead_ratio": round(min(gen_obs) / min(bare), 3),
        "apollo_over_generate_ratio": round(min(gen_obs) / min(gen), 3),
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
        f"fastest of {REPEATS} interleaved runs each, 2-core shared machine.",
        "",
        "| what | wall [s] |",
        "|---|---:|",
        f"| bare SUMO stepping, in a worker (end to end) | {data['bare_wall_s']} |",
        f"| `tpsim generate` (end to end, files written) | {data['generate_wall_s']} |",
        f"| **overhead ratio** (target <= 1.10) | **{data['overhead_ratio']}** |",
        f"| `tpsim generate --observation apollo` (end to end) | {data['generate_apollo_wall_s']} |",
        f"| **overhead ratio with apollo observation** (target <= 1.10) | **{data['apollo_overhead_ratio']}** |",
        f"| generate with apollo / generate without (the observation model's own share) | {data['apollo_over_generate_ratio']} |",
        f"| `observe` alone ({data['observe_rows_in']} exact rows -> {data['observe_rows_out']} observed) | {data['observe_s']} |",
        f"| stepping loop only, bare | {data['loop_bare_s']} |",
        f"| stepping loop with subscriptions + recording | {data['loop_recording_s']} |",
        f"| loop overhead ratio | {data['loop_overhead_ratio']} |",
        "",
        "| density | wall [s] | simulated s per wall s |",
        "|---:|---:|---:|",
        *(f"| {d} | {v['wall_s']} | {v['sim_s_per_wall_s']} |" for d, v in speed.items()),
        "",
    ]
    write_result("sumo_overhead", data, "\n".join(md), threads=1)
    print("\n".join(md))
    return data


if __name__ == "__main__":
    main()
