"""Time of ``tpsim predict`` on the challenge's test file (415 sequences of 6 frames): the shipped
TrafficPredict against constant velocity in the same run, end to end (a fresh process: imports,
reading, checkpoint loading, writing) and the forecasting alone (in process), for each number of
torch threads asked for.

Command: nice -n 10 .venv/bin/python -m benchmarks.predict_speed --threads 1,2 --repeats 1
(writes results/predict_speed.md and .json)
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import torch

from tpsim.datasets.splits import apollo_dir
from tpsim.format.io import read_tracks, write_atomic
from tpsim.format.jsonio import write_json
from tpsim.models.forecast import forecast_tracks
from tpsim.models.registry import make_predictor

MODELS = ("cv", "trafficpredict")


def cli_seconds(model: str, data: Path, out: Path, threads: int) -> float:
    """Wall time [s] of one ``tpsim predict`` process."""
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "tpsim.cli.main", "predict", "--model", model, "--data", str(data),
                    "--obs", "6", "--pred", "6", "--out", str(out), "--threads", str(threads), "--overwrite"], check=True,
                   capture_output=True)
    return time.perf_counter() - t0


def forecast_seconds(model: str, data: Path) -> tuple[float, int]:
    """(wall time [s] of ``forecast_tracks`` on the read file, rows written)."""
    tracks = read_tracks(data)
    predictor = make_predictor(model, 6, 6)
    t0 = time.perf_counter()
    res = forecast_tracks(predictor, tracks, 6, 6)
    return time.perf_counter() - t0, len(res)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", type=Path, default=None, help="[default: $TPSIM_APOLLO_DIR/prediction_test/prediction_test.txt]")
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
                cli = [cli_seconds(model, data, Path(tmp) / f"{model}.txt", threads) for _ in range(args.repeats)]
                fc = [forecast_seconds(model, data) for _ in range(args.repeats)]
                res["runs"].append({"model": model, "threads": threads, "cli_s": statistics.median(cli),
                                    "forecast_s": statistics.median(t for t, _ in fc), "rows": fc[0][1],
                                    "frames": len(read_tracks(Path(tmp) / f"{model}.txt").frames)})
            tp, cv = res["runs"][-1], res["runs"][-2]
            tp["ratio_cli_vs_cv"] = tp["cli_s"] / cv["cli_s"]
            tp["ratio_forecast_vs_cv"] = tp["forecast_s"] / cv["forecast_s"]
    md = "\n".join([
        "# `tpsim predict` on the challenge test file",
        "",
        f"Command: `nice -n 10 .venv/bin/python -m benchmarks.predict_speed --threads {args.threads} --repeats {args.repeats}`"
        " (on a 2-core machine shared with other jobs: the figures are upper bounds)",
        "",
        f"`{data.name}`, obs 6 / pred 6, median of {args.repeats} runs; the ratio is TP / CV at the same thread count.",
        "",
        "| model | torch threads | `tpsim predict` process [s] | forecasting alone [s] | ratio TP / CV (process, forecasting) | predicted frames | rows |",
        "|---|---|---|---|---|---|---|",
        *(f"| {r['model']} | {r['threads']} | {r['cli_s']:.2f} | {r['forecast_s']:.3f} | "
          + (f"{r['ratio_cli_vs_cv']:.1f}, {r['ratio_forecast_vs_cv']:.0f}" if "ratio_cli_vs_cv" in r else "-")
          + f" | {r['frames']} | {r['rows']} |" for r in res["runs"]),
        "",
        "Target: the shipped TP under 30 s for the whole process. `tpsim predict` uses 1 thread by default"
        " (`--threads`): on a machine shared with other jobs, torch's extra threads wait on each other.",
        "",
    ])
    args.out.mkdir(parents=True, exist_ok=True)
    write_json(args.out / "predict_speed.json", res)
    write_atomic(args.out / "predict_speed.md", md.encode())
    print(md)


if __name__ == "__main__":
    main()
