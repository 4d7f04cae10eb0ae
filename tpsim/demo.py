"""``make demo``: the main job end to end on embedded defaults.

1. validate the real data and score the physics baselines and the shipped TrafficPredict on the
   real test split (when the data is present; otherwise say how to get it);
2. generate a short synthetic crossroad with SUMO and score the same models on it;
3. a small stress-test sweep (crossroad and hw-intersection, two densities).

Everything lands in ``results/demo/`` (and ``results/sweeps/demo/``).
"""

from __future__ import annotations

import sys
from pathlib import Path

from tpsim.cli.main import main as cli

OUT = Path("results/demo")
SWEEP_OUT = Path("results/sweeps/demo")


def _run(*args: str) -> None:
    print(f"\n$ tpsim {' '.join(args)}", flush=True)
    rc = cli(list(args))
    if rc != 0:
        raise SystemExit(rc)


def real_data_step() -> bool:
    """Score baselines on the real test split; False (with instructions) when the data is absent."""
    from tpsim.datasets.splits import DOWNLOAD_HINT, apollo_dir

    data = apollo_dir() / "prediction_train"
    if not data.is_dir():
        print(
            f"\nNo ApolloScape data at {data}: skipping the real-data step.\nTo get it: "
            f"{DOWNLOAD_HINT}."
        )
        return False
    _run("validate", str(data))
    for model in ("cv", "kalman", "trafficpredict"):
        _run(
            "evaluate",
            "--model",
            model,
            "--data",
            str(data),
            "--split",
            "test",
            "--out",
            str(OUT),
            "--no-progress",
        )
    return True


def synthetic_step() -> None:
    """Generate one simulated minute of the SUMO crossroad and score CV and TP on it."""
    run = Path("runs/demo/crossroad")
    _run(
        "generate",
        "--scenario",
        "crossroad",
        "--duration",
        "60",
        "--seed",
        "1",
        "--out",
        str(run),
        "--overwrite",
        "--no-progress",
    )
    _run("stats", str(run))
    for model in ("cv", "trafficpredict"):
        _run(
            "evaluate",
            "--model",
            model,
            "--data",
            str(run),
            "--out",
            str(OUT),
            "--name",
            f"{model}_crossroad_o4p6",
            "--no-progress",
        )


def sweep_step() -> None:
    """The small stress-test sweep: crossroad and hw-intersection at two densities."""
    from tpsim.sweep.run import run_demo_sweep

    print("\n$ tpsim sweep --config sweeps/demo.toml", flush=True)
    run_demo_sweep(SWEEP_OUT, progress=False)


def main() -> int:
    """Run every demo step in order; every result file it wrote gets its envelope (command ``make
    demo``, see ``tpsim.format.provenance``)."""
    import time

    from tpsim.format.provenance import envelope, stamp_folder

    start = time.time()
    real_data_step()
    synthetic_step()
    sweep_step()
    env = envelope("make demo")  # after the runs: the threads are torch's as they ran
    stamp_folder(OUT, env, since=start)  # what this run wrote, not what an earlier one left
    stamp_folder(SWEEP_OUT, env, index="report.md", exclude=("cells/*", ".*"), since=start)
    print(f"\nDemo finished: evaluations in {OUT}/, sweep report in results/sweeps/demo/report.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
