"""Where a model gains or loses against another on the real test split: ADE of one class per test
file, and the agents with the largest gap.

Command: .venv/bin/python -m benchmarks.error_breakdown --models
cv,trafficpredict,runs/accuracy/ed_o6p6/best.safetensors \\
             --obs 6 [--category pedestrian] [--worst 5]

The first model is the reference for the list of worst agents (gap = error of the second model minus
the first's). Names are resolved as in ``tpsim evaluate --model``. Prints only
(results/tp_experiments.md quotes it).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np


def main(argv: list[str] | None = None) -> None:
    import torch

    from tpsim.datasets import apollo_dir, cut_windows, load_split
    from tpsim.format.tracks import CATEGORY_NAMES, category_of
    from tpsim.metrics.displacement import displacement_errors
    from tpsim.models.predictors.registry import make_predictor

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--models", default="cv,trafficpredict")
    ap.add_argument("--obs", type=int, default=4)
    ap.add_argument("--pred", type=int, default=6)
    ap.add_argument("--category", default="pedestrian", choices=CATEGORY_NAMES[:3])
    ap.add_argument("--worst", type=int, default=5)
    args = ap.parse_args(argv)
    torch.set_num_threads(1)
    names = [m for m in args.models.split(",") if m]
    predictors = [make_predictor(m, args.obs, args.pred) for m in names]
    labels = [Path(m).parent.name if m.endswith(".safetensors") else m for m in names]
    cat = CATEGORY_NAMES.index(args.category)
    rows = []  # (file, window, agent, observed speeds [m/s], ADE per model)
    print(f"{args.category} ADE [m] per test file, obs {args.obs} / pred {args.pred}")
    print("| file | agents | " + " | ".join(labels) + " |")
    print("|---|---|" + "---|" * len(labels))
    for tracks in load_split(apollo_dir() / "prediction_train", "test"):
        windows = cut_windows(tracks, args.obs, args.pred)
        preds = [p.predict_batch([w.scene() for w in windows], args.pred) for p in predictors]
        err = [[] for _ in names]
        for wi, w in enumerate(windows):
            agents = np.nonzero(w.scored & (category_of(w.object_type) == cat))[0]
            # scored agents are present in every frame of the window: ADE = mean over the horizon
            ade = [
                displacement_errors(pr[wi].mean[agents], w.future[agents]).mean(axis=1)
                for pr in preds
            ]
            for j, i in enumerate(agents):
                for k in range(len(names)):
                    err[k].append(float(ade[k][j]))
                speed = 2 * np.linalg.norm(np.diff(w.positions[i, : args.obs], axis=0), axis=1)
                rows.append(
                    (
                        Path(tracks.source).name,
                        wi,
                        int(w.object_id[i]),
                        speed,
                        [float(a[j]) for a in ade],
                    )
                )
        if err[0]:
            print(
                f"| {Path(tracks.source).name} | {len(err[0])} | "
                + " | ".join(f"{np.mean(e):.3f}" for e in err)
                + " |"
            )
    if len(names) >= 2 and rows:
        print(f"\nworst {args.worst} agents for {labels[1]} against {labels[0]}:")
        for f, wi, oid, speed, ade in sorted(rows, key=lambda r: r[4][0] - r[4][1])[: args.worst]:
            print(
                f"  {f} window {wi} object {oid}: observed speeds {np.round(speed, 1).tolist()} "
                "m/s; ADE "
                + ", ".join(f"{lab} {v:.2f}" for lab, v in zip(labels, ade, strict=True))
            )


if __name__ == "__main__":
    main()
