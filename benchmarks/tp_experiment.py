"""One training experiment of results/tp_experiments.md: train, then score against CV on the test
split.

Command: .venv/bin/python -m benchmarks.tp_experiment trafficpredict --epochs 3 --max-batches 60 \\
             [--set ade_weight=1.0 --set lr=3e-4 ...]   (any TrainConfig field, value as JSON)

Prints WSADE / WSFDE of constant velocity and of the trained model on the real test split (obs 4 /
pred 6 unless --set obs=/pred= says otherwise). Rows of the experiments log whose change is a code
change (noted there) were run with this script on the code of that moment.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
from pathlib import Path


def main(argv: list[str] | None = None) -> None:
    import torch

    from tpsim.datasets import apollo_dir, cut_windows, load_split
    from tpsim.metrics import evaluate_windows
    from tpsim.models.predictors.learned import LearnedPredictor
    from tpsim.models.predictors.physics import ConstantVelocity
    from tpsim.models.training.checkpoint import load_model
    from tpsim.models.training.loop import TrainConfig, train

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("model")
    ap.add_argument("--epochs", type=int, default=3)
    ap.add_argument("--max-batches", type=int, default=60)
    ap.add_argument("--set", action="append", default=[], metavar="FIELD=JSON")
    ap.add_argument("--out", type=Path, default=Path("runs/experiments"))
    ap.add_argument(
        "--threads",
        type=int,
        default=2,
        help="torch threads (1 when another job shares the 2 cores)",
    )
    args = ap.parse_args(argv)
    known = {f.name for f in dataclasses.fields(TrainConfig)}
    overrides = {}
    for item in args.set:
        key, _, value = item.partition("=")
        if key not in known:
            ap.error(f"--set {key}: not a TrainConfig field ({', '.join(sorted(known))})")
        overrides[key] = json.loads(value)
    torch.set_num_threads(args.threads)
    cfg = TrainConfig(
        model=args.model, epochs=args.epochs, max_batches=args.max_batches, **overrides
    )
    data = apollo_dir() / "prediction_train"
    from benchmarks._result import resolve

    run = resolve(args.out) / args.model
    train(cfg, load_split(data, "train"), run, progress=False)
    windows = [w for t in load_split(data, "test") for w in cut_windows(t, cfg.obs, cfg.pred)]
    model, header = load_model(run / "best.safetensors")
    for predictor in (ConstantVelocity(), LearnedPredictor(model, header)):
        r = evaluate_windows(predictor, windows)
        print(f"{predictor.name}: WSADE {r.wsade:.3f} m  WSFDE {r.wsfde:.3f} m")


if __name__ == "__main__":
    main()
