"""Accuracy on the real ApolloScape data: train TP, TP-NoCL, TP-NoSA, ED, SL, SA on the train
split, score them and the physics baselines on the test split (paper's Table 2 layout).

Command: nice -n 10 .venv/bin/python -m benchmarks.model_speed && nice -n 10 .venv/bin/python -m benchmarks.accuracy --ship
(writes results/apolloscape.md and .json, the runs under runs/accuracy/, and with --ship the
TP checkpoints tpsim/pretrained/trafficpredict_o{4,6}p6.safetensors)
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import torch

from tpsim.datasets.splits import apollo_dir, load_split
from tpsim.datasets.windows import cut_windows
from tpsim.format.io import write_atomic
from tpsim.metrics.evaluation import evaluate_windows
from tpsim.models.checkpoint import load_model, save_checkpoint
from tpsim.models.learned import LearnedPredictor
from tpsim.models.registry import make_predictor, pretrained_path
from tpsim.models.training import TrainConfig, train
from tpsim.models.zoo import LABELS

LEARNED = ("ed", "sl", "sa", "tp-nocl", "tp-nosa", "trafficpredict")
PHYSICS = ("still", "cv", "cv-window", "kalman")
CATS = ("pedestrian", "bicycle", "vehicle", "total")  # the paper's row order


def _table(results: dict[str, dict], models: list[str], key: str, digits: int) -> list[str]:
    head = "| Metric | category | " + " | ".join(LABELS.get(m, m) for m in models) + " |"
    lines = [head, "|---|---|" + "---|" * len(models)]
    for metric, name in (("ade", "ADE"), ("fde", "FDE")):
        for cat in CATS:
            vals = []
            for m in models:
                v = results[m]["groups"][cat][metric + key]
                vals.append("-" if v is None or v != v else f"{v:.{digits}f}")
            lines.append(f"| {name} | {cat} | " + " | ".join(vals) + " |")
    for metric in ("wsade", "wsfde"):
        vals = [f"{results[m][metric + key]:.{digits}f}" for m in models]
        lines.append(f"| {metric.upper()} | weighted | " + " | ".join(vals) + " |")
    return lines


def markdown(doc: dict) -> str:
    lines = [
        "# TrafficPredict and baselines on ApolloScape (real test split)",
        "",
        "Command: `nice -n 10 .venv/bin/python -m benchmarks.model_speed && nice -n 10 .venv/bin/python -m benchmarks.accuracy --ship`",
        "",
        f"Training: {doc['training_note']}",
        "",
        f"Normalised units: {doc['normalisation']}.",
        "",
    ]
    for res in doc["settings"].values():
        models = [m for m in (*LEARNED, *PHYSICS) if m in res["models"]]
        lines += [f"## obs {res['obs']} / pred {res['pred']} frames ({res['obs'] / 2:g} s / {res['pred'] / 2:g} s)", "",
                  f"{res['windows']} test windows.", "", "### metres", ""]
        lines += _table(res["models"], models, "", 3)
        lines += ["", "### normalised (error / extent of the source file)", ""]
        lines += _table(res["models"], models, "_norm", 4)
        train_rows = [f"| {LABELS.get(m, m)} | {res['training'][m]['batches']} | {res['training'][m]['epochs_done']} | {res['training'][m]['best_epoch']} | "
                      f"{res['training'][m]['best_val_ade']:.3f} | {res['training'][m]['seconds']:.0f} |"
                      for m in LEARNED if m in res.get("training", {})]
        if train_rows:
            lines += ["", "| model | batches | epochs | best epoch | val ADE [m] | train seconds |", "|---|---|---|---|---|---|", *train_rows]
        lines.append("")
    lines += ["## Closing note", ""] + doc.get("closing", []) + [""]
    return "\n".join(lines)


def closing(doc: dict, speed: dict | None) -> list[str]:
    out = []
    for res in doc["settings"].values():
        ms = res["models"]
        if "trafficpredict" not in ms or "cv" not in ms:
            continue
        tp, cv = ms["trafficpredict"]["wsade"], ms["cv"]["wsade"]
        ranked = sorted((m for m in ms), key=lambda m: ms[m]["wsade"])
        order = " < ".join(f"{LABELS.get(m, m)} {ms[m]['wsade']:.3f}" for m in ranked)
        out.append(
            f"- obs {res['obs']} / pred {res['pred']}: TP WSADE {tp:.3f} m vs constant velocity {cv:.3f} m "
            f"({100 * (tp - cv) / cv:+.1f} %; target -10 %: {'met' if tp <= 0.9 * cv else 'not met'}). "
            f"Ordering by WSADE: {order}."
        )
        paper = ms.get("tp-nosa", {}).get("wsade"), ms.get("tp-nocl", {}).get("wsade")
        if None not in paper:
            out.append(
                f"  Paper's ordering TP < TP-NoSA < TP-NoCL: {'holds' if tp < paper[0] < paper[1] else 'does not hold'}; "
                f"TP better than ED, SL and SA: "
                f"{'yes' if all(tp < ms[m]['wsade'] for m in ('ed', 'sl', 'sa') if m in ms) else 'no'}."
            )
    if speed:
        out.append(
            f"- Speed (results/model_speed.md): one scene of 50 agents, obs 4 / pred 6, one CPU thread: "
            f"{speed['latency_ms']['neighbourhood']:.1f} ms with the class-pair neighbourhood, "
            f"{speed['latency_ms']['full']:.1f} ms with the full graph (target 50 ms); one epoch of the real "
            f"train split ({speed['epoch']['batches']} batches of 8 scenes, 2 threads): {speed['epoch']['seconds']:.0f} s "
            f"(target 120 s)."
        )
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", type=Path, default=None)
    ap.add_argument("--settings", default="4/6,6/6")
    ap.add_argument("--models", default=",".join(LEARNED))
    ap.add_argument("--epochs", type=int, default=30)
    ap.add_argument("--batches-per-epoch", type=int, default=100, help="an 'epoch' here is this many batches")
    ap.add_argument("--minutes-graph", type=float, default=4.0, help="wall-clock cap per run of TP, TP-NoCL, TP-NoSA, SA")
    ap.add_argument("--minutes-rnn", type=float, default=2.0, help="wall-clock cap per run of ED and SL")
    ap.add_argument("--teacher-start", type=float, default=0.0)
    ap.add_argument("--runs", type=Path, default=Path("runs/accuracy"))
    ap.add_argument("--out", type=Path, default=Path("results"))
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--ship", action="store_true", help="copy the TP checkpoints into tpsim/pretrained (float16)")
    args = ap.parse_args()
    torch.set_num_threads(2)
    data = args.data or apollo_dir() / "prediction_train"
    train_tracks, test_tracks = load_split(data, "train"), load_split(data, "test")
    models = [m for m in args.models.split(",") if m]
    doc: dict = {
        "data": str(data), "settings": {},
        "training_note": (f"at most {args.epochs} epochs of {args.batches_per_epoch} batches of 8 scenes, capped at "
                          f"{args.minutes_graph} min of wall time per run for the graph models (TP, TP-NoCL, TP-NoSA, SA) "
                          f"and {args.minutes_rnn} min for ED and SL (the machine's 2 cores are shared, so the cap, not "
                          f"the epoch count, ends most runs and the batch counts differ between runs), on the train "
                          f"split minus every 8th train file (validation); Adam lr 1e-3 with staircase decay 0.9 per "
                          f"epoch, gradient clip 10, rotation augmentation, teacher forcing {args.teacher_start} -> 0, "
                          f"seed {args.seed}; best epoch by validation ADE."),
    }
    json_path, md_path = args.out / "apolloscape.json", args.out / "apolloscape.md"

    def flush() -> None:
        speed_path = args.out / "model_speed.json"
        speed = json.loads(speed_path.read_text()) if speed_path.exists() else None
        doc["closing"] = closing(doc, speed)
        args.out.mkdir(parents=True, exist_ok=True)
        write_atomic(json_path, (json.dumps(doc, indent=2, sort_keys=True) + "\n").encode())
        write_atomic(md_path, markdown(doc).encode())

    for setting in args.settings.split(","):
        obs, pred = (int(v) for v in setting.split("/"))
        windows = [w for t in test_tracks for w in cut_windows(t, obs, pred)]
        res = doc["settings"][setting] = {"obs": obs, "pred": pred, "windows": len(windows), "models": {}, "training": {}}
        for name in PHYSICS:
            rep = evaluate_windows(make_predictor(name, obs, pred), windows)
            res["models"][name] = rep.to_dict()
            doc["normalisation"] = rep.to_dict()["normalisation"]
        flush()
        for kind in models:
            minutes = args.minutes_rnn if kind in ("ed", "sl") else args.minutes_graph
            cfg = TrainConfig(model=kind, obs=obs, pred=pred, epochs=args.epochs, seed=args.seed, max_minutes=minutes,
                              max_batches=args.batches_per_epoch, teacher_start=args.teacher_start)
            run = args.runs / f"{kind}_o{obs}p{pred}"
            t0 = time.monotonic()
            summary = train(cfg, train_tracks, run, progress=False, data={"source": "apolloscape prediction_train, split train"})
            seconds = time.monotonic() - t0
            model, header = load_model(run / "best.safetensors")
            rep = evaluate_windows(LearnedPredictor(model, header, name=kind), windows)
            res["models"][kind] = rep.to_dict()
            res["training"][kind] = {"epochs_done": summary["epochs_done"], "best_epoch": summary["best_epoch"],
                                     "batches": sum(h["batches"] for h in summary["history"]),
                                     "best_val_ade": summary["best_val_ade"], "seconds": seconds,
                                     "history": summary["history"], "stopped_early": summary.get("stopped_early")}
            print(f"{setting} {kind}: WSADE {rep.wsade:.3f} (cv {res['models']['cv']['wsade']:.3f})", flush=True)
            if args.ship and kind == "trafficpredict":
                target = pretrained_path(kind, obs, pred)
                target.parent.mkdir(parents=True, exist_ok=True)
                save_checkpoint(target, model, {**header, "name": "trafficpredict"}, half=True)
            flush()
    flush()
    print(md_path.read_text())


if __name__ == "__main__":
    main()
