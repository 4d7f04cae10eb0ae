r"""The accuracy matrix (results/accuracy.md, .json, accuracy_curves.png).

CV, Kalman, TrafficPredict as in the paper, TrafficPredict with the residual head (tp-res), the
spatio-temporal transformer baseline (stt) and the residual head alone (res-mlp), each learned
model trained for 3 seeds on the same data with the same budget; scored per class at obs 4 / pred 6
and 6 / 6 on the real test split, on a clean version of it (smoothed, scored against the smoothed
future), and on synthetic traffic exact and observed through `apollo` (scored against the exact
future).

Data (the transfer recipe, benchmarks/transfer.py "TP mix10, exact 0.3"): the real train split,
SUMO crossroad and highway-env hw-intersection (seed 1, 600 s each) with weights 0.6 / 0.2 / 0.2,
the synthetic files observed through `apollo` at a level drawn from U(0, 2) per file and epoch or
left exact with probability 0.3. Validation: every 8th real train file and the last file of each
synthetic source.

Commands (one thread; both settings in one process, seed by seed, so that an interrupted run has
every setting's first seeds; finished runs under --runs are reused; each budget has its own rows,
``label [budget]``):
    .venv/bin/python -m benchmarks.accuracy --matrix --budget slot40
    .venv/bin/python -m benchmarks.accuracy --matrix --budget slot70 --models TP-Res,STT \
        --runs runs/accuracy_matrix_slot70 --finished-only
    .venv/bin/python -m benchmarks.accuracy --matrix --ship --budget slot70 \
        --runs runs/accuracy_matrix_slot70
("full", the default, is the budget the matrix was designed for: 20 epochs of 150 batches.)
``--finished-only`` trains nothing: it scores the finished runs under --runs and skips the others.
``--ship`` trains nothing: of the TrafficPredict rows (TP, TP-Res) of ``--budget`` and their seeds
it takes the run with the lowest WSADE on the real validation files (the test split plays no part)
and writes it as tpsim/pretrained/trafficpredict_o{obs}p{pred}.safetensors (float16); the row
"TP shipped" is then rescored.
"""

from __future__ import annotations

import argparse
import fcntl
import json
import statistics
import time
from dataclasses import asdict, dataclass, replace
from pathlib import Path

import torch

from benchmarks._result import envelope, read_result, resolve, write_result
from benchmarks.transfer import (
    MIX_WEIGHTS,
    SCENARIOS,
    TEST_SEED,
    TRAIN_SEED,
    build_test_sets,
    generate,
)
from tpsim.datasets.smoothing import smooth_tracks
from tpsim.datasets.splits import apollo_dir, load_split
from tpsim.datasets.windows import cut_windows
from tpsim.format.jsonio import write_json
from tpsim.metrics.evaluation import evaluate_windows
from tpsim.models.predictors.learned import LearnedPredictor
from tpsim.models.predictors.registry import make_predictor, pretrained_path
from tpsim.models.training.checkpoint import load_model, read_tensors, save_checkpoint
from tpsim.models.training.loop import TrainConfig, train
from tpsim.models.training.sources import split_source


@dataclass(frozen=True)
class Budget:
    """What every learned model gets: ``epochs`` of ``batches`` batches of 8 scenes, a cosine
    learning rate from ``lr`` after ``warmup`` batches, early stopping after ``patience`` epochs
    without a better validation ADE, and an exponential moving average of the weights (decay
    ``ema``) validated and kept."""

    seeds: tuple[int, ...] = (0, 1, 2)
    epochs: int = 20
    batches: int = 150
    lr: float = 1e-3
    warmup: int = 100
    patience: int = 5
    ema: float = 0.995


BUDGETS = {
    "full": Budget(),
    "probe": Budget(seeds=(0,), epochs=3, batches=100, patience=3),
    # what one CPU slot of the shared 2-core machine does in about 40 minutes (both settings,
    # 3 seeds)
    "slot40": Budget(epochs=8, batches=80, warmup=50, patience=3),
    # what one CPU slot does in about 70 minutes for TP-Res and STT (both settings, 3 seeds)
    "slot70": Budget(epochs=12, batches=150, warmup=100, patience=4),
    "smoke": Budget(seeds=(0,), epochs=1, batches=3, warmup=0, patience=1),
}
# label -> (model kind, hyper-parameters)
MODELS = {
    "TP (paper)": ("trafficpredict", {}),
    "TP-Res": ("tp-res", {}),
    "STT": ("stt", {}),
    "Res-MLP": ("res-mlp", {}),
}
SHIPPABLE = (
    "TP (paper)",
    "TP-Res",
)  # the rows that may become the shipped trafficpredict checkpoint
SHIPPED, BEFORE = "TP shipped", "TP shipped before"
COLUMNS = (
    "real test",
    "real clean",
    "crossroad none",
    "crossroad apollo -> truth",
    "hw-intersection none",
    "hw-intersection apollo -> truth",
)
CLASSES = ("vehicle", "pedestrian", "bicycle")
SMOOTH = {
    "window": 7,
    "degree": 2,
}  # the clean version of the real test split (tpsim.datasets.smoothing)


def sources(gen: Path) -> tuple[list, list[str]]:
    """The recipe's training sources and their names."""
    groups = [load_split(apollo_dir() / "prediction_train", "train")]
    names = ["real train split"]
    for s in SCENARIOS:
        groups.append(
            load_split(generate(s, TRAIN_SEED, 600.0, gen / f"{s}_s{TRAIN_SEED}_600s"), "all")
        )
        names.append(f"{s} seed {TRAIN_SEED}, 600 s")
    return groups, names


def test_sets(obs: int, pred: int, gen_dir: Path) -> dict[str, list]:
    """Evaluation windows of every column."""
    real = load_split(apollo_dir() / "prediction_train", "test")
    gen = {s: generate(s, TEST_SEED, 120.0, gen_dir / f"{s}_s{TEST_SEED}") for s in SCENARIOS}
    sets = build_test_sets(real, gen, obs, pred)
    sets["real clean"] = [
        w for t in real for w in cut_windows(smooth_tracks(t, **SMOOTH), obs, pred)
    ]
    return {c: sets[c] for c in COLUMNS}


def real_validation(obs: int, pred: int) -> list:
    """Windows of the real validation files (carved from the train split as training carves
    them)."""
    _, val = split_source(load_split(apollo_dir() / "prediction_train", "train"), 8)
    return [w for t in val for w in cut_windows(t, obs, pred)]


def score(predictor, sets: dict[str, list]) -> dict[str, dict]:
    """Per column: WSADE, WSFDE and the ADE and FDE per class [m]."""
    out = {}
    for name, windows in sets.items():
        d = evaluate_windows(predictor, windows).to_dict()
        out[name] = {
            "wsade": d["wsade"],
            "wsfde": d["wsfde"],
            "windows": d["windows"],
            **{f"{m}_{g}": d["groups"][g][m] for g in CLASSES for m in ("ade", "fde")},
        }
    return out


def config(kind: str, hparams: dict, seed: int, obs: int, pred: int, b: Budget) -> TrainConfig:
    """The recipe and budget as a ``TrainConfig``."""
    return TrainConfig(
        model=kind,
        obs=obs,
        pred=pred,
        epochs=b.epochs,
        max_batches=b.batches,
        seed=seed,
        lr=b.lr,
        lr_schedule="cosine",
        warmup_batches=b.warmup,
        patience=b.patience,
        ema=b.ema,
        hparams=hparams,
        weights=MIX_WEIGHTS,
        observation="apollo",
        observe_sources=(1, 2),
        observation_exact_share=0.3,
    )


def run_dir(runs: Path, label: str, obs: int, pred: int, seed: int) -> Path:
    return runs / f"{MODELS[label][0]}_o{obs}p{pred}_s{seed}"


def row_name(label: str, budget: str) -> str:
    """The matrix row of ``label``'s runs under ``budget`` (runs of several budgets share it)."""
    return f"{label} [{budget}]"


def label_of(row: str) -> tuple[str, str]:
    """(model label, budget name) of a row that ``row_name`` named (budget "": a bare label)."""
    label, sep, budget = row.rpartition(" [")
    return (label, budget.removesuffix("]")) if sep else (row, "")


def run_rows(res: dict) -> list[str]:
    """The learned rows of a setting, in ``MODELS`` order, then by budget."""
    return sorted(res["runs"], key=lambda r: (list(MODELS).index(label_of(r)[0]), r))


def train_run(
    label: str,
    seed: int,
    obs: int,
    pred: int,
    b: Budget,
    data: tuple,
    runs: Path,
    finished_only: bool = False,
) -> Path | None:
    """Train ``label`` (or reuse its finished run); returns the run folder (``None``: not
    finished and ``finished_only``)."""
    kind, hp = MODELS[label]
    run = run_dir(runs, label, obs, pred, seed)
    cfg = config(kind, hp, seed, obs, pred, b)
    if finished_only and not (run / "done.json").exists():
        return None
    if (run / "done.json").exists():
        if TrainConfig.from_dict(json.loads((run / "config.json").read_text())) != cfg:
            raise SystemExit(
                f"{run}: a finished run with another budget or recipe; give another --runs"
            )
        return run
    groups, names = data
    t0 = time.monotonic()
    train(
        cfg,
        groups,
        run,
        progress=False,
        log=lambda m: print(f"  {label} s{seed}: {m}", flush=True),
        sources=[{"path": n, "split": "train"} for n in names],
    )
    write_json(run / "done.json", {"seconds": time.monotonic() - t0})
    return run


def run_record(run: Path, obs: int, pred: int, val_windows: list, sets: dict) -> dict:
    """Scores of a finished run: the test columns, the real validation files and its training
    log."""
    model, header = load_model(run / "best.safetensors")
    pr = LearnedPredictor(model, header)
    log = json.loads((run / "log.json").read_text())
    val = evaluate_windows(pr, val_windows).to_dict()
    return {
        "scores": score(pr, sets),
        "real_val_wsade": val["wsade"],
        "real_val_ade": val["groups"]["total"]["ade"],
        "history": [
            {k: h[k] for k in ("epoch", "lr", "train_loss", "val_ade", "val_wsade", "seconds")}
            for h in log["history"]
        ],
        "best_epoch": log["best_epoch"],
        "best_val_ade": log["best_val_ade"],
        "stopped_early": log.get("stopped_early"),
        "batches": sum(h["batches"] for h in log["history"]),
        "seconds": json.loads((run / "done.json").read_text())["seconds"],
    }


def ship(doc: dict, runs: Path, budget: str) -> None:
    """Write the TrafficPredict run of ``budget`` (its runs under ``runs``) with the lowest real
    validation WSADE of each setting as the shipped checkpoint."""
    for res in doc["settings"].values():
        obs, pred = res["obs"], res["pred"]
        rows = [row_name(label, budget) for label in SHIPPABLE]
        cands = {
            (row, seed): r["real_val_wsade"]
            for row in rows
            for seed, r in res["runs"].get(row, {}).items()
        }
        row, seed = min(cands, key=cands.__getitem__)
        label = label_of(row)[0]
        model, header = load_model(run_dir(runs, label, obs, pred, int(seed)) / "best.safetensors")
        recipe = (
            f"benchmarks/accuracy_matrix.py row {row!r}, seed {seed} (lowest WSADE on the real "
            f"validation files of rows {', '.join(rows)} x seeds {sorted({s for _, s in cands})})"
        )
        save_checkpoint(
            pretrained_path("trafficpredict", obs, pred),
            model,
            {**header, "name": "trafficpredict", "recipe": recipe},
            half=True,
        )
        res["shipped"] = {
            "label": row,
            "seed": seed,
            "recipe": recipe,
            "candidates": {f"{k[0]} s{k[1]}": v for k, v in sorted(cands.items())},
        }


def _mean_sd(vals: list[float]) -> tuple[float, float]:
    return statistics.mean(vals), statistics.stdev(vals) if len(vals) > 1 else 0.0


def rows_of(res: dict) -> dict[str, list[dict]]:
    """Label -> the score tables of its seeds (one entry for the physics and shipped rows)."""
    out = {label: [res["fixed"][label]] for label in ("CV", "Kalman") if label in res["fixed"]}
    for row in run_rows(res):
        out[row] = [r["scores"] for _, r in sorted(res["runs"][row].items())]
    out.update({label: [s] for label, s in res["fixed"].items() if label not in out})
    return out


def cell(vals: list[float], ref: float | None, digits: int = 3) -> str:
    m, sd = _mean_sd(vals)
    text = f"{m:.{digits}f}" + (f" ± {sd:.{digits}f}" if len(vals) > 1 else "")
    return text + (f" ({m / ref:.3f} x)" if ref else "")


def commands() -> list[str]:
    """This module's commands."""
    from benchmarks.accuracy import doc_commands

    return doc_commands(__doc__)


def budget_lines(budgets: dict[str, dict]) -> list[str]:
    """One line per budget that a row ran (``[name]`` in the row's label)."""
    return [
        f"- `[{name}]`: {b['epochs']} epochs of {b['batches']} batches of 8 scenes at most, Adam "
        f"with a cosine learning rate from {b['lr']:g} after {b['warmup']} warm-up batches, early "
        f"stopping after {b['patience']} epochs without a better validation ADE, an exponential "
        f"moving average of the weights (decay {b['ema']}) validated and kept."
        for name, b in sorted(budgets.items())
    ]


def markdown(doc: dict) -> str:
    lines = [
        "# Accuracy matrix",
        "",
        "Commands (benchmarks/accuracy_matrix.py):",
        "",
        "```",
        *commands(),
        "```",
        "",
        "**Budgets** (every seed of a row; the seeds are those of the training table). The best "
        "epoch by validation ADE (pooled over the three sources' validation files) is scored.",
        "",
        *budget_lines(doc.get("budgets", {})),
        "",
        "**Data**: the transfer recipe (benchmarks/transfer.py `TP mix10, exact 0.3`): real "
        "train split + crossroad + hw-intersection (seed 1, 600 s each), weights 0.6 / 0.2 / "
        "0.2, the synthetic files observed through `apollo` at a U(0, 2) level per file and "
        "epoch or left exact with probability 0.3.",
        "",
        "**Test sets**: the real test split; `real clean`: the same files smoothed "
        f"(Savitzky-Golay, degree {SMOOTH['degree']} over {SMOOTH['window']} frames, "
        "tpsim.datasets.smoothing), observed and future frames alike; synthetic traffic at "
        f"density 1, seed {TEST_SEED}, exact (`none`) and observed through `apollo`, scored "
        "against the exact future.",
        "",
        "Cells: mean ± sd over seeds [m] and the ratio to CV on the same set. Rows: CV and "
        "Kalman (physics), TP (paper) (the paper's TrafficPredict, rolled out on its own means), "
        "TP-Res (TrafficPredict's graph as the encoder of a direct residual head on a physics "
        "forecast, tpsim.models.networks.residual_tp), STT (the spatio-temporal transformer "
        "baseline with the same head, tpsim.models.networks.transformer), Res-MLP (the head "
        "alone, no encoder), TP shipped before (the checkpoint shipped when the matrix was first "
        "run) and TP shipped (the checkpoint shipped now).",
        "",
    ]
    for res in doc["settings"].values():
        rows = rows_of(res)
        cv = rows["CV"][0]
        lines += [
            f"## obs {res['obs']} / pred {res['pred']}",
            "",
            "WSADE [m]:",
            "",
            "| model | " + " | ".join(COLUMNS) + " |",
            "|---|" + "---|" * len(COLUMNS),
        ]
        for label, seeds in rows.items():
            lines.append(
                f"| {label} | "
                + " | ".join(
                    cell([s[c]["wsade"] for s in seeds], None if label == "CV" else cv[c]["wsade"])
                    for c in COLUMNS
                )
                + " |"
            )
        for column in COLUMNS:
            lines += [
                "",
                f"Per class, {column} (ADE [m] per class, WSADE, WSFDE):",
                "",
                "| model | vehicle | pedestrian | bicycle | WSADE | WSFDE |",
                "|---|---|---|---|---|---|",
            ]
            for label, seeds in rows.items():
                ref = None if label == "CV" else cv[column]
                cells = [
                    cell([s[column][f"ade_{g}"] for s in seeds], ref and ref[f"ade_{g}"])
                    for g in CLASSES
                ]
                cells += [
                    cell([s[column][k] for s in seeds], ref and ref[k]) for k in ("wsade", "wsfde")
                ]
                lines.append(f"| {label} | " + " | ".join(cells) + " |")
        lines += [
            "",
            *learning_curves(res),
            "",
            *training_table(res),
            "",
            *shipped_lines(res),
            "",
            *targets(res),
            "",
        ]
    return "\n".join(lines)


def learning_curves(res: dict) -> list[str]:
    """Validation ADE per epoch (pooled validation files, the EMA weights), mean over seeds."""
    labels = run_rows(res)
    if not labels:
        return []
    n = max(len(r["history"]) for seeds in res["runs"].values() for r in seeds.values())
    lines = [
        "Learning curves: validation ADE [m] per epoch (mean over the seeds that ran it; early "
        "stopping ends a seed's curve; figure: accuracy_curves.png):",
        "",
        "| epoch | " + " | ".join(labels) + " |",
        "|---|" + "---|" * len(labels),
    ]
    for e in range(n):
        cells = []
        for label in labels:
            vals = [
                r["history"][e]["val_ade"]
                for r in res["runs"][label].values()
                if len(r["history"]) > e
            ]
            cells.append(
                f"{statistics.mean(vals):.3f}"
                + (f" ({len(vals)})" if len(vals) < len(res["runs"][label]) else "")
                if vals
                else "-"
            )
        lines.append(f"| {e + 1} | " + " | ".join(cells) + " |")
    return lines


def training_table(res: dict) -> list[str]:
    lines = [
        "Training (wall seconds on the shared 2-core machine, one thread; batches run; best "
        "epoch; real validation WSADE):",
        "",
        "| model | seed | batches | best epoch | stopped early | seconds | pooled val ADE | real "
        "val WSADE |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for label in run_rows(res):
        for seed, r in sorted(res["runs"][label].items()):
            lines.append(
                f"| {label} | {seed} | {r['batches']} | {r['best_epoch']} | "
                f"{'yes' if r['stopped_early'] else 'no'} | {r['seconds']:.0f} | "
                f"{r['best_val_ade']:.3f} | {r['real_val_wsade']:.3f} |"
            )
    return lines


def shipped_lines(res: dict) -> list[str]:
    s = res.get("shipped")
    if not s:
        return [f"{SHIPPED}: {res.get('shipped_note', '-')}."]
    cands = ", ".join(f"{k} {v:.3f}" for k, v in s["candidates"].items())
    return [
        f"Shipped: {s['label']} seed {s['seed']}, the lowest real validation WSADE of the "
        f"candidates ({cands})."
    ]


def targets(res: dict) -> list[str]:
    """The issue's targets, computed from the table."""
    rows = rows_of(res)
    cv = rows["CV"][0]

    def mean(label: str, column: str, key: str = "wsade") -> float:
        return statistics.mean(s[column][key] for s in rows[label])

    out = ["Targets (mean of the seeds):", ""]
    for label in (*run_rows(res), SHIPPED):
        if label not in rows:
            continue
        real = mean(label, "real test") / cv["real test"]["wsade"]
        clean = [
            mean(label, c) / cv[c]["wsade"]
            for c in ("real clean", "crossroad none", "hw-intersection none")
        ]
        worse = [
            g for g in CLASSES if mean(label, "real test", f"ade_{g}") > cv["real test"][f"ade_{g}"]
        ]
        out.append(
            f"- {label}: real test {real:.3f} x CV (target 0.85: "
            f"{'met' if real <= 0.85 else 'not met'}); classes worse than CV on the real test "
            f"split: {', '.join(worse) or 'none'}; clean sets (real clean, crossroad, "
            f"hw-intersection exact) {' / '.join(f'{v:.3f}' for v in clean)} x CV (target 1.00: "
            f"{'met' if max(clean) <= 1.0 else 'not met'})."
        )
    for stt in (r for r in run_rows(res) if label_of(r)[0] == "STT"):
        budget = label_of(stt)[1]
        tp = [row_name(label, budget) for label in ("TP (paper)", "TP-Res")]
        for label in (*tp, SHIPPED):
            if label in rows:
                d = mean(label, "real test") - mean(stt, "real test")
                verdict = "better" if d < 0 else "not better"
                out.append(
                    f"- {label} against {stt} on the real test split: {d:+.3f} m WSADE ({verdict})."
                )
    return out


def plot_curves(doc: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    settings = list(doc["settings"].values())
    fig, axes = plt.subplots(1, len(settings), figsize=(6 * len(settings), 4), squeeze=False)
    for ax, res in zip(axes[0], settings, strict=True):
        for k, label in enumerate(run_rows(res)):
            seeds = res["runs"][label]
            for j, (_, r) in enumerate(sorted(seeds.items())):
                ax.plot(
                    [h["epoch"] for h in r["history"]],
                    [h["val_ade"] for h in r["history"]],
                    color=f"C{k}",
                    alpha=0.8,
                    label=label if j == 0 else None,
                )
        ax.set_title(f"obs {res['obs']} / pred {res['pred']}")
        ax.set_xlabel("epoch")
        ax.set_ylabel("validation ADE [m]")
        if res["runs"]:
            ax.legend()
    fig.tight_layout()
    tmp = path.with_suffix(".tmp.png")
    fig.savefig(tmp, dpi=90, metadata={"Software": None})
    plt.close(fig)
    tmp.replace(path)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--settings", default="4/6,6/6")
    ap.add_argument("--models", default=",".join(MODELS))
    ap.add_argument("--budget", choices=sorted(BUDGETS), default="full")
    ap.add_argument("--seeds", default=None, help="override the budget's seeds, e.g. 0")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--runs", type=Path, default=Path("runs/accuracy_matrix"))
    ap.add_argument("--out", type=Path, default=Path("results"))
    ap.add_argument(
        "--gen",
        type=Path,
        default=Path("runs/transfer/gen"),
        help="generated traffic (shared with benchmarks.transfer)",
    )
    ap.add_argument(
        "--ship",
        action="store_true",
        help="train nothing: ship from the finished runs and rescore (see above)",
    )
    ap.add_argument(
        "--finished-only",
        action="store_true",
        help="train nothing: score the finished runs under --runs, skip the others",
    )
    ap.add_argument(
        "--report-only",
        action="store_true",
        help="train nothing: rewrite accuracy.md from accuracy.json",
    )
    args = ap.parse_args(argv)
    torch.set_num_threads(args.threads)
    budget = BUDGETS[args.budget]
    if args.seeds is not None:
        budget = replace(budget, seeds=tuple(int(v) for v in args.seeds.split(",")))
    args.out, args.runs, args.gen = resolve(args.out), resolve(args.runs), resolve(args.gen)
    json_path = args.out / "accuracy.json"
    args.out.mkdir(parents=True, exist_ok=True)
    args.runs.mkdir(parents=True, exist_ok=True)
    env = envelope(
        threads=args.threads
    )  # the file's envelope names the run that wrote it last; each setting keeps its own
    ours: dict = {"settings": {}, "budgets": {args.budget: asdict(budget)}}

    def flush() -> dict:
        # runs may overlap (a --ship beside a training run): merge ours into the file under a lock
        with open(args.runs / "accuracy.lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            doc = read_result(json_path) or {"settings": {}}
            for key, res in ours["settings"].items():
                base = doc["settings"].get(key, {"fixed": {}, "runs": {}})
                runs = {**base.get("runs", {})}
                for label, seeds in res.get("runs", {}).items():
                    runs[label] = {**runs.get(label, {}), **seeds}
                doc["settings"][key] = {
                    **base,
                    **res,
                    "fixed": {**base.get("fixed", {}), **res.get("fixed", {})},
                    "runs": runs,
                }
            old = doc.get("budget_name")  # rows from before each budget had its own: that one's
            for res in doc["settings"].values():
                res["runs"] = {
                    k if label_of(k)[1] else row_name(k, old): v for k, v in res["runs"].items()
                }
            doc["settings"] = dict(sorted(doc["settings"].items()))
            doc["budgets"] = {
                **({old: doc["budget"]} if old else {}),
                **doc.get("budgets", {}),
                **ours.get("budgets", {}),
            }
            for key in ("budget", "budget_name"):
                doc.pop(key, None)
            plot_curves(doc, args.out / "accuracy_curves.png")
            write_result(
                "accuracy", doc, markdown(doc), out=args.out, env=env, files=["accuracy_curves.png"]
            )
            return doc

    if args.report_only or args.ship:
        doc = read_result(json_path)
        if args.ship:
            ship(doc, args.runs, args.budget)
            for res in doc["settings"].values():
                sets = test_sets(res["obs"], res["pred"], args.gen)
                res["fixed"][SHIPPED] = score(
                    make_predictor("trafficpredict", res["obs"], res["pred"]), sets
                )
                res["shipped_note"] = res["shipped"]["recipe"]
            ours = doc
        else:
            ours = {"settings": {}, "budgets": {}}
        flush()
        print((args.out / "accuracy.md").read_text())
        return
    data = sources(args.gen)
    done = read_result(json_path).get("settings", {})
    prepared = {}
    for setting in args.settings.split(","):
        obs, pred = (int(v) for v in setting.split("/"))
        key = f"{obs}/{pred}"
        sets = test_sets(obs, pred, args.gen)
        prepared[key] = (obs, pred, sets, real_validation(obs, pred))
        res = ours["settings"].setdefault(
            key,
            {
                "obs": obs,
                "pred": pred,
                "windows": {c: len(w) for c, w in sets.items()},
                "fixed": {},
                "runs": {},
                "envelope": env,
            },
        )
        for label, name in (("CV", "cv"), ("Kalman", "kalman")):
            res["fixed"][label] = score(make_predictor(name, obs, pred), sets)
        if BEFORE not in done.get(key, {}).get("fixed", {}):
            header, _ = read_tensors(pretrained_path("trafficpredict", obs, pred))
            res["fixed"][BEFORE] = score(make_predictor("trafficpredict", obs, pred), sets)
            res["before_note"] = str(header.get("recipe", "-"))
        flush()
    for (
        seed
    ) in budget.seeds:  # seed by seed over the settings: an interrupted run leaves whole seeds
        for key, (obs, pred, sets, val_w) in prepared.items():
            res = ours["settings"][key]
            for label in args.models.split(","):
                run = train_run(label, seed, obs, pred, budget, data, args.runs, args.finished_only)
                if run is None:
                    continue
                rec = run_record(run, obs, pred, val_w, sets)
                res["runs"].setdefault(row_name(label, args.budget), {})[str(seed)] = rec
                print(
                    f"{key} {label} seed {seed}: real test WSADE "
                    f"{rec['scores']['real test']['wsade']:.3f} (CV "
                    f"{res['fixed']['CV']['real test']['wsade']:.3f}), real val WSADE "
                    f"{rec['real_val_wsade']:.3f}, {rec['seconds']:.0f} s",
                    flush=True,
                )
                flush()
    print((args.out / "accuracy.md").read_text())


if __name__ == "__main__":
    main()
