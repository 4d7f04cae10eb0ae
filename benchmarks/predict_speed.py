"""Time of ``tpsim predict`` on the challenge's test file (415 sequences of 6 frames): the shipped
TrafficPredict against constant velocity in the same run, end to end (a fresh process: imports,
reading, checkpoint loading, writing) and the forecasting alone (in process), for each number of
torch threads asked for.

Command: nice -n 10 python -m benchmarks.predict_speed --threads 1,2 --repeats 1
(writes results/predict_speed.md and .json)
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import torch

from benchmarks._result import timed, write_result
from tpsim.datasets.splits import apollo_dir
from tpsim.format.io import read_tracks
from tpsim.models.predictors.forecast import forecast_tracks
from tpsim.models.predictors.registry import make_predictor

MODELS = ("cv", "trafficpredict")


def cli_seconds(model: str, data: Path, out: Path, threads: int) -> float:
    """Wall time [s] of one ``tpsim predict`` process."""
    return timed(
        subprocess.run,
        [
            sys.executable,
            "-m",
            "tpsim.cli.main",
            "predict",
            "--model",
            model,
            "--data",
            str(data),
            "--obs",
            "6",
            "--pred",
            "6",
            "--out",
            str(out),
            "--threads",
            str(threads),
            "--overwrite",
        ],
        check=True,
        capture_output=True,
    ).best


def forecast_seconds(model: str, data: Path) -> tuple[float, int]:
    """(wall time [s] of ``forecast_tracks`` on the read file, rows written)."""
    tracks = read_tracks(data)
    predictor = make_predictor(model, 6, 6)
    t = timed(forecast_tracks, predictor, tracks, 6, 6)
    return t.best, len(t.value)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--data",
        type=Path,
        default=None,
        help="[default: $TPSIM_APOLLO_DIR/prediction_test/prediction_test.txt]",
    )
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--threads", default="1,2", help="comma-separated torch thread counts to time")
    ap.add_argument("--out", type=Path, default=Path("results"))
    args = ap.parse_args()
    data = args.data or apollo_dir() / "prediction_test" / "prediction_test.txt"
    res: dict = {"data": data.name, "repeats": args.repeats, "runs": []}
    with tempfile.TemporaryDirectory() as tmp:
        for threads in (int(t) for t in args.threads.split(",")):
            torch.set_num_threads(threads)
            for model in MODELS:
                cli = [
                    cli_seconds(model, data, Path(tmp) / f"{model}.txt", threads)
                    for _ in range(args.repeats)
                ]
                fc = [forecast_seconds(model, data) for _ in range(args.repeats)]
                res["runs"].append(
                    {
                        "model": model,
                        "threads": threads,
                        "cli_s": statistics.median(cli),
                        "forecast_s": statistics.median(t for t, _ in fc),
                        "rows": fc[0][1],
                        "frames": len(read_tracks(Path(tmp) / f"{model}.txt").frames),
                    }
                )
            tp, cv = res["runs"][-1], res["runs"][-2]
            tp["ratio_cli_vs_cv"] = tp["cli_s"] / cv["cli_s"]
            tp["ratio_forecast_vs_cv"] = tp["forecast_s"] / cv["forecast_s"]
    md = "\n".join(
        [
            "# `tpsim predict` on the challenge test file",
            "",
            "On a 2-core machine shared with other jobs: the figures are upper bounds.",
            "",
            f"`{data.name}`, obs 6 / pred 6, median of {args.repeats} runs; "
            "the ratio is TP / CV at the same thread count.",
            "",
            "| model | torch threads | `tpsim predict` process [s] | forecasting alone [s] "
            "| ratio TP / CV (process, forecasting) | predicted frames | rows |",
            "|---|---|---|---|---|---|---|",
            *(
                f"| {r['model']} | {r['threads']} | {r['cli_s']:.2f} | {r['forecast_s']:.3f} | "
                + (
                    f"{r['ratio_cli_vs_cv']:.1f}, {r['ratio_forecast_vs_cv']:.0f}"
                    if "ratio_cli_vs_cv" in r
                    else "-"
                )
                + f" | {r['frames']} | {r['rows']} |"
                for r in res["runs"]
            ),
            "",
            "Target: the shipped TP under 30 s for the whole process. "
            "`tpsim predict` uses 1 thread by default"
            " (`--threads`): on a machine shared with other jobs, "
            "torch's extra threads wait on each other.",
            "",
        ]
    )
    write_result(
        "predict_speed", res, md, out=args.out, threads=[int(t) for t in args.threads.split(",")]
    )
    print(md)


if __name__ == "__main__":
    main()
