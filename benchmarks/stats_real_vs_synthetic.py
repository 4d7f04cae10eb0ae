"""``tpsim stats`` of the real ApolloScape training data beside the SUMO scenarios at density 1.

Run: ``python -m benchmarks.stats_real_vs_synthetic`` (writes
results/stats_real_vs_synthetic.md/.json). The synthetic columns are 600 s of each SUMO
scenario, seed 0, density 1; the crossroad is the one tuned to the real data.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

from benchmarks._result import write_result
from tpsim.datasets.splits import apollo_dir
from tpsim.datasets.stats import MOVING_SPEED, compute_stats, stats_markdown
from tpsim.format.io import read_folder
from tpsim.simulators.scenario import generate_scenario

SCENARIOS = ("crossroad", "tjunction", "roundabout", "arterial")
DURATION = 600.0  # [s]


def main() -> dict:
    named = {
        "real (ApolloScape train, 53 files)": compute_stats(
            read_folder(apollo_dir() / "prediction_train")
        )
    }
    with tempfile.TemporaryDirectory() as tmp:
        for name in SCENARIOS:
            out = generate_scenario(
                name, duration=DURATION, seed=0, out=Path(tmp) / name, progress=False
            )
            named[f"sumo {name}"] = compute_stats(read_folder(out))
    md = (
        "# Real vs synthetic traffic (`tpsim stats`)\n\n"
        f"SUMO scenarios: {DURATION:g} s logged, seed 0, density 1. Speeds are over steps between "
        f"consecutive frames of one agent, moving only (>= {MOVING_SPEED} m/s). Track durations "
        "and "
        "paths count what is logged: the real data sees agents only within the perception range "
        "of the recording car; SUMO logs the whole network, except the crossroad, which logs only "
        "agents within 60 m of its centre (`log_radius`).\n\n" + stats_markdown(named)
    )
    data = {k: v.to_dict() for k, v in named.items()}
    write_result("stats_real_vs_synthetic", data, md, threads=1)
    print(md)
    return data


if __name__ == "__main__":
    main()
