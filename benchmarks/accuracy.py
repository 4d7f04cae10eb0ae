r"""Accuracy on the real ApolloScape data: train TP, TP-NoCL, TP-NoSA, ED, SL, SA on the train
split, score them and the physics baselines on the test split (paper's Table 2 layout).

Command (the two settings run side by side, one thread each, on the 2-core machine):
    .venv/bin/python -m benchmarks.model_speed
    .venv/bin/python -m benchmarks.accuracy --settings 4/6 --threads 1 &
    .venv/bin/python -m benchmarks.accuracy --settings 6/6 --threads 1; wait
    .venv/bin/python -m benchmarks.accuracy --settings 4/6 --models trafficpredict,ed \
        --seeds 1,2 --threads 1 &
    .venv/bin/python -m benchmarks.accuracy --settings 6/6 --models trafficpredict,ed \
        --seeds 1,2 --threads 1; wait
(writes results/apolloscape.md and .json, merging what each run adds into what the file holds, the
runs under runs/accuracy/). Seed 0 fills the main table; every seed, 0 included, goes into the
table of seeds. ``--ship`` would write seed 0's TP, trained on real data only, as the shipped
checkpoints tpsim/pretrained/trafficpredict_o{4,6}p6.safetensors; they were made that way until
the transfer benchmark's recipe beat it (``benchmarks.transfer --ship``). The training budget is a
number of batches, not a wall-clock time, so the run is reproducible.
"""

from __future__ import annotations

import argparse
import fcntl
import statistics
from pathlib import Path

import torch

from benchmarks._result import envelope, read_result, resolve, timed, write_result
from tpsim.datasets.splits import apollo_dir, load_split
from tpsim.datasets.windows import cut_windows
from tpsim.metrics.evaluation import evaluate_windows
from tpsim.models.networks.zoo import LABELS
from tpsim.models.predictors.learned import LearnedPredictor
from tpsim.models.predictors.registry import make_predictor, pretrained_path
from tpsim.models.training.checkpoint import load_model, save_checkpoint
from tpsim.models.training.loop import TrainConfig, train

LEARNED = ("ed", "sl", "sa", "tp-nocl", "tp-nosa", "trafficpredict")
PHYSICS = ("still", "cv", "cv-window", "kalman")
CATS = ("pedestrian", "bicycle", "vehicle", "total")  # the paper's row order
MAIN_SEED = 0
MERGED = (
    "models",
    "training",
    "seeds",
)  # parts of a setting that a run adds to rather than replaces


def _seed_row(report: dict) -> dict:
    return {
        "wsade": report["wsade"],
        "wsfde": report["wsfde"],
        **{f"ade_{c}": report["groups"][c]["ade"] for c in ("vehicle", "pedestrian", "bicycle")},
    }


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


def _seeds_of(res: dict, kind: str) -> dict:
    """Scores per seed of ``kind`` in a setting: the seeds table, and seed 0 from the main table."""
    rows = dict(res.get("seeds", {}).get(kind, {}))
    if kind in res["models"]:
        rows.setdefault(str(MAIN_SEED), _seed_row(res["models"][kind]))
    return rows


def _seed_stats(rows: dict) -> tuple[list[float], float, float]:
    """WSADE per seed (in seed order), their mean and sample standard deviation."""
    vals = [rows[k]["wsade"] for k in sorted(rows, key=int)]
    return vals, statistics.mean(vals), statistics.stdev(vals) if len(vals) > 1 else 0.0


def _seed_line(kind: str, rows: dict, cv: float) -> str:
    vals, mean, sd = _seed_stats(rows)
    peds = [rows[k]["ade_pedestrian"] for k in sorted(rows, key=int)]
    return (
        f"| {LABELS.get(kind, kind)} ({', '.join(sorted(rows, key=int))}) | "
        f"{' / '.join(f'{v:.3f}' for v in vals)} | {mean:.3f} | {sd:.3f} | "
        f"{100 * (mean - cv) / cv:+.1f} % | {' / '.join(f'{v:.3f}' for v in peds)} |"
    )


def doc_commands(doc: str) -> list[str]:
    """The commands of a benchmark's docstring: its lines that start with ``    .venv/``, each with
    the lines that continue it (after a trailing backslash)."""
    out: list[str] = []
    for line in doc.splitlines():
        if line.startswith("    .venv/") or (out and out[-1].endswith("\\") and line[:8].isspace()):
            out.append(line[4:])
    return out


def commands() -> list[str]:
    """This module's commands."""
    return doc_commands(__doc__)


def markdown(doc: dict) -> str:
    lines = [
        "# TrafficPredict and baselines on ApolloScape (real test split)",
        "",
        "Commands (benchmarks/accuracy.py):",
        "",
        "```",
        *commands(),
        "```",
        "",
        f"Training: {doc['training_note']}",
        "",
        f"Normalised units: {doc['normalisation']}.",
        "",
    ]
    for res in doc["settings"].values():
        models = [m for m in (*LEARNED, *PHYSICS) if m in res["models"]]
        lines += [
            f"## obs {res['obs']} / pred {res['pred']} frames ({res['obs'] / 2:g} s / "
            f"{res['pred'] / 2:g} s)",
            "",
            f"{res['windows']} test windows.",
            "",
            "### metres",
            "",
        ]
        lines += _table(res["models"], models, "", 3)
        lines += ["", "### normalised (error / extent of the source file)", ""]
        lines += _table(res["models"], models, "_norm", 4)
        train_rows = [
            f"| {LABELS.get(m, m)} | {res['training'][m]['batches']} | "
            f"{res['training'][m]['epochs_done']} | {res['training'][m]['best_epoch']} | "
            f"{res['training'][m]['best_val_ade']:.3f} | {res['training'][m]['seconds']:.0f} |"
            for m in LEARNED
            if m in res.get("training", {})
        ]
        if train_rows:
            lines += [
                "",
                "| model | batches | epochs | best epoch | val ADE [m] | train seconds |",
                "|---|---|---|---|---|---|",
                *train_rows,
            ]
        seed_rows = [
            _seed_line(kind, _seeds_of(res, kind), res["models"]["cv"]["wsade"])
            for kind in LEARNED
            if len(_seeds_of(res, kind)) > 1
        ]
        if seed_rows:
            lines += [
                "",
                "### seeds (the same budget; seed 0 is the table's)",
                "",
                "| model | WSADE per seed [m] | mean | sd | mean vs CV | pedestrian ADE per seed "
                "[m] |",
                "|---|---|---|---|---|---|",
                *seed_rows,
            ]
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
            f"- obs {res['obs']} / pred {res['pred']}: TP WSADE {tp:.3f} m vs constant velocity "
            f"{cv:.3f} m ({100 * (tp - cv) / cv:+.1f} %; target -10 %: "
            f"{'met' if tp <= 0.9 * cv else 'not met'}). Ordering by WSADE: {order}."
        )
        seeds = {
            kind: _seeds_of(res, kind)
            for kind in ("trafficpredict", *(k for k in LEARNED if k != "trafficpredict"))
        }
        if len(seeds["trafficpredict"]) > 1:
            parts = []
            for kind, rows in seeds.items():
                if len(rows) > 1:
                    vals, mean, sd = _seed_stats(rows)
                    parts.append(
                        f"{LABELS.get(kind, kind)} {mean:.3f} (sd {sd:.3f}, "
                        f"{100 * (mean - cv) / cv:+.1f} % vs CV)"
                    )
            out.append(
                f"  Over seeds {', '.join(sorted(seeds['trafficpredict'], key=int))}, mean WSADE: "
                + ", ".join(parts)
                + "."
            )
        paper = ms.get("tp-nosa", {}).get("wsade"), ms.get("tp-nocl", {}).get("wsade")
        if None not in paper:
            beats = all(tp < ms[m]["wsade"] for m in ("ed", "sl", "sa") if m in ms)
            out.append(
                "  Paper's ordering TP < TP-NoSA < TP-NoCL: "
                f"{'holds' if tp < paper[0] < paper[1] else 'does not hold'}; TP better than ED, "
                f"SL and SA: {'yes' if beats else 'no'}."
            )
    if speed:
        out.append(
            "- Speed (results/model_speed.md): one scene of 50 agents, obs 4 / pred 6, one CPU "
            f"thread: {speed['latency_ms']['neighbourhood']:.1f} ms with the class-pair "
            f"neighbourhood, {speed['latency_ms']['full']:.1f} ms with the full graph (target 50 "
            f"ms); one epoch of the real train split ({speed['epoch']['batches']} batches of 8 "
            f"scenes, {speed['epoch'].get('threads', 2)} thread(s)): "
            f"{speed['epoch']['seconds']:.0f} s (target 120 s)."
        )
    return out


def main() -> None:
    import sys

    if (
        "--matrix" in sys.argv[1:]
    ):  # the accuracy matrix (results/accuracy.md): benchmarks/accuracy_matrix.py
        from benchmarks.accuracy_matrix import main as matrix

        matrix([a for a in sys.argv[1:] if a != "--matrix"])
        return
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", type=Path, default=None)
    ap.add_argument("--settings", default="4/6,6/6")
    ap.add_argument("--models", default=",".join(LEARNED))
    ap.add_argument("--epochs", type=int, default=12)
    ap.add_argument(
        "--batches-per-epoch", type=int, default=100, help="an 'epoch' here is this many batches"
    )
    ap.add_argument(
        "--threads",
        type=int,
        default=2,
        help="torch threads (1 when two settings run side by side)",
    )
    ap.add_argument("--teacher-start", type=float, default=0.0)
    ap.add_argument("--runs", type=Path, default=Path("runs/accuracy"))
    ap.add_argument("--out", type=Path, default=Path("results"))
    ap.add_argument(
        "--seeds",
        default="0",
        help="training seeds; seed 0 fills the main table (and is the one --ship writes)",
    )
    ap.add_argument(
        "--ship",
        action="store_true",
        help="copy the TP checkpoints into tpsim/pretrained (float16)",
    )
    ap.add_argument(
        "--report-only",
        action="store_true",
        help="train nothing: rewrite apolloscape.md and the closing note from apolloscape.json "
        "and model_speed.json",
    )
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    data = args.data or apollo_dir() / "prediction_train"
    train_tracks, test_tracks = load_split(data, "train"), load_split(data, "test")
    models = [m for m in args.models.split(",") if m]
    seeds = [int(v) for v in args.seeds.split(",") if v]
    doc: dict = {
        "data": str(data),
        "settings": {},
        "training_note": (
            f"{args.epochs} epochs of {args.batches_per_epoch} batches of 8 scenes for every model "
            "(the same budget for all, counted in batches so that the run is reproducible), on "
            "the train split minus every 8th train file (validation); Adam lr 1e-3 with staircase "
            "decay 0.9 per epoch, gradient clip 10, inputs and outputs in each agent's frame, "
            "loss = mean displacement error of the rollout + Gaussian NLL of the output head's "
            f"sigmas (TrainConfig defaults), teacher forcing {args.teacher_start} -> 0, seed "
            f"{MAIN_SEED} (other seeds: the table of seeds); best epoch by validation ADE."
        ),
    }
    args.out, args.runs = resolve(args.out), resolve(args.runs)
    json_path, md_path = args.out / "apolloscape.json", args.out / "apolloscape.md"
    args.out.mkdir(parents=True, exist_ok=True)
    args.runs.mkdir(parents=True, exist_ok=True)
    env = envelope(
        threads=args.threads
    )  # the file's envelope names the run that wrote it last; each setting keeps its own

    def flush() -> None:
        # settings may run in separate processes: merge ours into what the file holds, under a lock
        with open(args.runs / "apolloscape.lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            merged = read_result(json_path)
            settings = merged.get("settings", {})
            for key, ours in doc["settings"].items():
                base = settings.get(key, {})
                settings[key] = {
                    **base,
                    **ours,
                    **{part: {**base.get(part, {}), **ours.get(part, {})} for part in MERGED},
                }
                for kind, rows in ours.get("seeds", {}).items():
                    settings[key]["seeds"][kind] = {**base.get("seeds", {}).get(kind, {}), **rows}
            full = {**doc, "settings": {k: settings[k] for k in sorted(settings)}}
            speed = read_result(args.out / "model_speed.json") or None
            full["closing"] = closing(full, speed)
            write_result("apolloscape", full, markdown(full), out=args.out, env=env)

    if args.report_only:
        doc = read_result(json_path)
        flush()
        print(md_path.read_text())
        return
    for setting in args.settings.split(","):
        obs, pred = (int(v) for v in setting.split("/"))
        windows = [w for t in test_tracks for w in cut_windows(t, obs, pred)]
        res = doc["settings"][setting] = {
            "obs": obs,
            "pred": pred,
            "windows": len(windows),
            "models": {},
            "training": {},
            "seeds": {},
            "envelope": env,
        }
        for name in PHYSICS:
            rep = evaluate_windows(make_predictor(name, obs, pred), windows)
            res["models"][name] = rep.to_dict()
            doc["normalisation"] = rep.to_dict()["normalisation"]
        flush()
        for seed in seeds:
            for kind in models:
                cfg = TrainConfig(
                    model=kind,
                    obs=obs,
                    pred=pred,
                    epochs=args.epochs,
                    seed=seed,
                    max_batches=args.batches_per_epoch,
                    teacher_start=args.teacher_start,
                )
                run = args.runs / (
                    f"{kind}_o{obs}p{pred}" + ("" if seed == MAIN_SEED else f"_s{seed}")
                )
                t = timed(
                    train,
                    cfg,
                    train_tracks,
                    run,
                    progress=False,
                    data={"source": "apolloscape prediction_train, split train"},
                )
                summary, seconds = t.value, t.best
                model, header = load_model(run / "best.safetensors")
                rep = evaluate_windows(LearnedPredictor(model, header, name=kind), windows)
                res["seeds"].setdefault(kind, {})[str(seed)] = _seed_row(rep.to_dict())
                print(
                    f"{setting} {kind} seed {seed}: WSADE {rep.wsade:.3f} (cv "
                    f"{res['models']['cv']['wsade']:.3f})",
                    flush=True,
                )
                if seed == MAIN_SEED:
                    res["models"][kind] = rep.to_dict()
                    res["training"][kind] = {
                        "epochs_done": summary["epochs_done"],
                        "best_epoch": summary["best_epoch"],
                        "batches": sum(h["batches"] for h in summary["history"]),
                        "best_val_ade": summary["best_val_ade"],
                        "seconds": seconds,
                        "history": summary["history"],
                        "stopped_early": summary.get("stopped_early"),
                    }
                    if args.ship and kind == "trafficpredict":
                        target = pretrained_path(kind, obs, pred)
                        target.parent.mkdir(parents=True, exist_ok=True)
                        save_checkpoint(
                            target, model, {**header, "name": "trafficpredict"}, half=True
                        )
                flush()
    flush()
    print(md_path.read_text())


if __name__ == "__main__":
    main()
