"""Transfer benchmark: do models trained on real, or on real + synthetic traffic with observation
noise, predict the real test split and synthetic traffic (exact and observed through `apollo`)?

Models: CV, Kalman, the shipped TP, and trained here with the budget's batches: TP on the real
train split only, TP on the mix (real train split + SUMO crossroad + highway-env hw-intersection,
seed 1, 2 min each, weights 0.6/0.2/0.2, the synthetic sources observed through `apollo` at a
level drawn from U(0, 2) per file and epoch), ED on the same mix, TP on the "mix10" (the same with
10 min of each simulator) where a synthetic file is left exact with probability 0.3 per epoch, and
with ``--inputs-compare`` TP on the real split with ``inputs = "xy+heading+size"``. Test sets: the
real test split; crossroad and hw-intersection at density 1 with seed 101 (no training run used it),
observed through `none`, through `apollo` (scored against the observed futures) and through
`apollo` scored against the exact futures ("apollo -> truth").

Commands (write results/transfer.md and .json; finished training runs under --runs are reused):
  nice -n 10 .venv/bin/python -m benchmarks.transfer --budget reduced --inputs-compare
      # about 30 CPU-minutes
  nice -n 10 .venv/bin/python -m benchmarks.transfer --budget full --inputs-compare
      # about 2 CPU-hours
The inputs comparison (``--inputs-compare``) and the recipe's ablations (``--ablations``: mix10
without the exact share, and with 0.5) train the first seed of the budget only. With
``--ship LABEL`` the seed of LABEL with the lowest validation ADE becomes the shipped TP of each
setting. The shipped checkpoints were made by
  nice -n 10 .venv/bin/python -m benchmarks.transfer --budget full --inputs-compare --ablations
      --ship "TP mix10, exact 0.3"
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
from dataclasses import asdict, dataclass
from pathlib import Path

import torch

from benchmarks._result import envelope, read_result, resolve, timed, write_result
from tpsim.datasets.splits import apollo_dir, load_split
from tpsim.datasets.windows import cut_windows
from tpsim.format.jsonio import write_json
from tpsim.metrics.evaluation import evaluate_windows
from tpsim.models.predictors.learned import LearnedPredictor
from tpsim.models.predictors.registry import make_predictor, pretrained_path
from tpsim.models.training.augment import observed_windows
from tpsim.models.training.checkpoint import load_model, save_checkpoint
from tpsim.models.training.loop import TrainConfig, train
from tpsim.observation import observation_from_spec


@dataclass(frozen=True)
class Budget:
    """How much to train: ``epochs`` of ``batches`` batches of 8 scenes per model and seed."""

    seeds: tuple[int, ...]
    epochs: int
    batches: int
    settings: tuple[tuple[int, int], ...]
    duration: float  # [s] simulated per synthetic training and test source
    long_duration: float = 600.0  # [s] per synthetic training source of the "mix10" recipes


BUDGETS = {
    "reduced": Budget(seeds=(0,), epochs=2, batches=100, settings=((4, 6), (6, 6)), duration=120.0),
    "full": Budget(
        seeds=(0, 1, 2), epochs=12, batches=100, settings=((4, 6), (6, 6)), duration=120.0
    ),
}
SCENARIOS = ("crossroad", "hw-intersection")
TRAIN_SEED, TEST_SEED, OBS_SEED = 1, 101, 7
MIX_WEIGHTS = (0.6, 0.2, 0.2)
# label -> (model kind, sources, model hyper-parameters, training options). Sources: "real" (the
# real train split), "mix" (and the synthetic sources of budget.duration), "mix10" (and synthetic
# sources of budget.long_duration each)
TRAINED = {
    "TP real": ("trafficpredict", "real", {}, {}),
    "TP mix": ("trafficpredict", "mix", {}, {}),
    "ED mix": ("ed", "mix", {}, {}),
    "TP mix10, exact 0.3": ("trafficpredict", "mix10", {}, {"observation_exact_share": 0.3}),
}
RECIPE = "TP mix10, exact 0.3"  # the recipe shipped
RICH = {"TP real, xy+heading+size": ("trafficpredict", "real", {"inputs": "xy+heading+size"}, {})}
# what the recipe's two changes give apart (--ablations)
ABLATIONS = {
    "TP mix10": ("trafficpredict", "mix10", {}, {}),
    "TP mix10, exact 0.5": ("trafficpredict", "mix10", {}, {"observation_exact_share": 0.5}),
}
ONE_SEED = {**RICH, **ABLATIONS}  # trained for the budget's first seed only
COLUMNS = [
    "real test",
    *(f"{s} {o}" for s in SCENARIOS for o in ("none", "apollo", "apollo -> truth")),
]


def generate(scenario: str, seed: int, duration: float, out: Path) -> Path:
    """``tpsim generate`` into ``out`` (kept between runs), density 1."""
    if not (out / "metadata.json").exists():
        subprocess.run(
            [
                sys.executable,
                "-m",
                "tpsim.cli.main",
                "generate",
                "--scenario",
                scenario,
                "--seed",
                str(seed),
                "--duration",
                str(duration),
                "--density",
                "1",
                "--out",
                str(out),
                "--overwrite",
                "--no-progress",
            ],
            check=True,
            capture_output=True,
        )
    return out


def build_test_sets(real_test: list, gen: dict[str, Path], obs: int, pred: int) -> dict[str, list]:
    """Evaluation windows of every column."""
    apollo = observation_from_spec("apollo")
    sets = {"real test": [w for t in real_test for w in cut_windows(t, obs, pred)]}
    for s in SCENARIOS:
        files = load_split(gen[s], "all")
        sets[f"{s} none"] = [w for t in files for w in cut_windows(t, obs, pred)]
        for label, exact in (("apollo", False), ("apollo -> truth", True)):
            sets[f"{s} {label}"] = [
                w
                for k, t in enumerate(files)
                for w in observed_windows(t, apollo, OBS_SEED + k, obs, pred, exact_future=exact)
            ]
    return sets


def score(predictor, sets: dict[str, list]) -> dict[str, dict]:
    """Per column: WSADE and the ADE per class [m]."""
    out = {}
    for name, windows in sets.items():
        d = evaluate_windows(predictor, windows).to_dict()
        out[name] = {
            "wsade": d["wsade"],
            "windows": d["windows"],
            **{
                f"ade_{g}": d["groups"][g]["ade"]
                for g in ("vehicle", "pedestrian", "bicycle", "total")
            },
        }
    return out


def train_one(
    label: str,
    spec: tuple,
    seed: int,
    obs: int,
    pred: int,
    budget: Budget,
    sources: dict,
    runs: Path,
) -> tuple[Path, float]:
    """Train (or reuse a finished run of) ``label``; returns its best checkpoint and the training
    seconds."""
    kind, which, hp, options = spec
    run = run_dir(runs, label, obs, pred, seed)
    log = run / "log.json"
    if log.exists() and json.loads(log.read_text()).get("epochs_done") == budget.epochs:
        return run / "best.safetensors", float(json.loads(log.read_text()).get("seconds", 0.0))
    mix = which != "real"
    cfg = TrainConfig(
        model=kind,
        obs=obs,
        pred=pred,
        epochs=budget.epochs,
        seed=seed,
        max_batches=budget.batches,
        hparams=hp,
        weights=MIX_WEIGHTS if mix else None,
        observation="apollo" if mix else None,
        observe_sources=(1, 2) if mix else None,
        **options,
    )
    seconds_of = budget.long_duration if which == "mix10" else budget.duration
    groups = (
        [sources["real"], *(sources[(s, seconds_of)] for s in SCENARIOS)]
        if mix
        else sources["real"]
    )
    names = (
        ["real train split", *(f"{s} seed {TRAIN_SEED}, {seconds_of:.0f} s" for s in SCENARIOS)]
        if mix
        else ["real train split"]
    )
    seconds = timed(
        train,
        cfg,
        groups,
        run,
        progress=False,
        log=lambda m: print(f"  {label}: {m}", flush=True),
        sources=[{"path": n, "split": "train"} for n in names],
    ).best
    summary = json.loads(log.read_text())
    write_json(log, {**summary, "seconds": seconds})
    return run / "best.safetensors", seconds


SHIPPED = "TP shipped"


def run_dir(runs: Path, label: str, obs: int, pred: int, seed: int) -> Path:
    """The folder of one training run."""
    return runs / f"{label.replace(' ', '_').replace(',', '')}_o{obs}p{pred}_s{seed}"


def ship(label: str, seeds: tuple[int, ...], obs: int, pred: int, runs: Path) -> dict:
    """Write the run of ``label`` whose seed has the lowest validation ADE (the test sets play no
    part in the choice) as the shipped checkpoint; returns what was chosen."""
    val = {
        seed: float(
            json.loads((run_dir(runs, label, obs, pred, seed) / "log.json").read_text())[
                "best_val_ade"
            ]
        )
        for seed in seeds
    }
    seed = min(val, key=val.__getitem__)
    model, header = load_model(run_dir(runs, label, obs, pred, seed) / "best.safetensors")
    recipe = (
        f"benchmarks/transfer.py label {label!r}, seed {seed} "
        f"(lowest validation ADE of seeds {list(seeds)})"
    )
    save_checkpoint(
        pretrained_path("trafficpredict", obs, pred),
        model,
        {**header, "name": "trafficpredict", "recipe": recipe},
        half=True,
    )
    return {"label": label, "seed": seed, "val_ade": val, "recipe": recipe}


def shipped_note(obs: int, pred: int) -> str:
    """What the shipped checkpoint scored in the table is, from its header."""
    from tpsim.models.training.checkpoint import read_tensors

    header, _ = read_tensors(pretrained_path("trafficpredict", obs, pred))
    return str(
        header.get("recipe", "real train split only, 1200 batches (benchmarks/accuracy.py --ship)")
    )


def _cell(vals: list[float], cv: float | None) -> str:
    if not vals or any(v is None for v in vals):
        return "-"
    m = statistics.mean(vals)
    text = f"{m:.3f}" + (f" ± {statistics.stdev(vals):.3f}" if len(vals) > 1 else "")
    return text + (f" ({100 * (m / cv - 1):+.1f} %)" if cv else "")


def markdown(doc: dict) -> str:
    b = doc["budget"]
    lines = [
        "# Transfer: real and synthetic test sets",
        "",
        "Command: `nice -n 10 .venv/bin/python -m benchmarks.transfer "
        f"--budget {doc['budget_name']}"
        + (" --inputs-compare" if doc.get("inputs_compare") else "")
        + (" --ablations" if doc.get("ablations") else "")
        + (f' --ship "{doc["ship"]}"' if doc.get("ship") else "")
        + "`",
        "",
        f"**Budget: {doc['budget_name']}** — seeds {list(b['seeds'])}, "
        f"{b['epochs']} epochs of {b['batches']} batches of 8 scenes "
        f"per trained model ({b['epochs'] * b['batches']} batches; the shipped TP had 1200), "
        "synthetic sources of "
        f"{b['duration']:.0f} s. {doc['budget_note']}",
        "",
        "WSADE [m] per test set (mean ± sd over seeds where there are several), "
        "and the change against CV on the same set. "
        "Mix = real train split + crossroad + hw-intersection (seed 1) with weights 0.6/0.2/0.2, "
        "the synthetic sources "
        "observed through `apollo` at a random level in [0, 2] per file and epoch (futures exact); "
        "mix10 = the same with "
        "10 min of each simulator instead of 2, and `exact 0.3`: "
        "a synthetic file is left exact with probability 0.3 per epoch. "
        "Test synthetic traffic: density 1, seed 101; "
        "`apollo` is scored against the observed futures, "
        "`apollo -> truth` against the exact ones. "
        "The `apollo` preset used is stored in transfer.json "
        "(`apollo_preset`): "
        f"{doc.get('apollo_preset_note', 'tpsim/observation/presets/apollo.toml when this ran')}.",
        "",
    ]
    for res in doc["settings"].values():
        lines += [
            f"## obs {res['obs']} / pred {res['pred']}",
            "",
            "| model | " + " | ".join(COLUMNS) + " |",
            "|---|" + "---|" * len(COLUMNS),
        ]
        cv = {c: res["models"]["CV"]["seeds"]["-"][c]["wsade"] for c in COLUMNS}
        for label, m in res["models"].items():
            cells = [
                _cell(
                    [s[c]["wsade"] for s in m["seeds"].values()], None if label == "CV" else cv[c]
                )
                for c in COLUMNS
            ]
            lines.append(f"| {label} | " + " | ".join(cells) + " |")
        lines += [
            "",
            "ADE per class [m] on the real test split and on crossroad (none):",
            "",
            "| model | real vehicle | real pedestrian | real bicycle "
            "| crossroad vehicle | crossroad pedestrian | crossroad bicycle |",
            "|---|---|---|---|---|---|---|",
        ]
        for label, m in res["models"].items():
            cells = [
                _cell([s[c][f"ade_{g}"] for s in m["seeds"].values()], None)
                for c in ("real test", "crossroad none")
                for g in ("vehicle", "pedestrian", "bicycle")
            ]
            lines.append(f"| {label} | " + " | ".join(cells) + " |")
        lines += [
            "",
            f"{SHIPPED}: {res.get('shipped_note', 'the checkpoint shipped when this ran')}.",
        ]
        if res.get("shipped"):
            val = ", ".join(f"seed {k} {v:.3f} m" for k, v in res["shipped"]["val_ade"].items())
            lines += [f"Validation ADE of the candidates: {val}."]
        times = ", ".join(f"{k} {v:.0f} s" for k, v in res.get("train_seconds", {}).items())
        lines += [
            "",
            f"Training time (wall, shared 2-core machine): {times or '-'}.",
            "",
            *summary(res),
            "",
        ]
    return "\n".join(lines)


def _mean(m: dict, column: str, field: str = "wsade", seeds: set[str] | None = None) -> float:
    return statistics.mean(
        s[column][field] for k, s in m["seeds"].items() if seeds is None or k in seeds
    )


def summary(res: dict) -> list[str]:
    """Sentences comparing the rows, computed from the table."""
    models = res["models"]
    out = []
    for a, b in (
        ("TP mix", "TP real"),
        ("ED mix", "TP mix"),
        (RECIPE, "TP mix"),
        (RECIPE, "TP real"),
        ("TP mix10", "TP mix"),
        (RECIPE, "TP mix10"),
        ("TP mix10, exact 0.5", RECIPE),
        ("TP real, xy+heading+size", "TP real"),
    ):
        if a not in models or b not in models:
            continue
        same = set(models[a]["seeds"]) & set(models[b]["seeds"])  # compared on the seeds both ran
        changes = {
            c: 100 * (_mean(models[a], c, seeds=same) / _mean(models[b], c, seeds=same) - 1)
            for c in COLUMNS
        }
        synth = [v for c, v in changes.items() if c != "real test"]
        out.append(
            f"- {a} against {b}: real test {changes['real test']:+.1f} %, "
            f"synthetic sets {min(synth):+.1f} % to "
            f"{max(synth):+.1f} % (mean {statistics.mean(synth):+.1f} %)."
        )
    for label in models:
        if label == "CV":
            continue
        beat = [c for c in COLUMNS if _mean(models[label], c) <= _mean(models["CV"], c)]
        out.append(
            f"- {label} is at or below CV on {len(beat)} of {len(COLUMNS)} sets"
            + (f" ({', '.join(beat)})." if beat else ".")
        )
    rich, plain = models.get("TP real, xy+heading+size"), models.get("TP real")
    if rich and plain:
        same = set(rich["seeds"]) & set(plain["seeds"])
        ratio = {
            g: _mean(rich, "real test", f"ade_{g}", same)
            / _mean(plain, "real test", f"ade_{g}", same)
            for g in ("vehicle", "pedestrian", "bicycle")
        }
        per = ", ".join(f"{g} {100 * (r - 1):+.1f} %" for g, r in ratio.items())
        out.append(
            "- Heading and size as inputs, ADE per class on the real test split "
            "against xy on the same "
            f"seed{'s' if len(same) > 1 else ''} ({', '.join(sorted(same))}): {per}."
        )
    return ["Summary (computed from the table above):", "", *out] if out else []


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--budget", choices=sorted(BUDGETS), default="reduced")
    ap.add_argument(
        "--inputs-compare",
        action="store_true",
        help="also train TP on the real split with xy+heading+size",
    )
    ap.add_argument(
        "--ablations",
        action="store_true",
        help="also train the recipe's ablations (mix10 without the exact share, and with 0.5)",
    )
    ap.add_argument("--settings", default=None, help="e.g. 4/6 (default: the budget's)")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--runs", type=Path, default=Path("runs/transfer"))
    ap.add_argument("--out", type=Path, default=Path("results"))
    ap.add_argument(
        "--report-only",
        action="store_true",
        help="train nothing: rewrite transfer.md from transfer.json",
    )
    ap.add_argument(
        "--ship",
        default=None,
        metavar="LABEL",
        help="after training, ship the seed of LABEL (e.g. 'TP mix') "
        "with the lowest validation ADE as "
        "tpsim/pretrained/trafficpredict_o<obs>p<pred>.safetensors (float16) and score it again",
    )
    args = ap.parse_args()
    args.out, args.runs = resolve(args.out), resolve(args.runs)
    env = envelope(threads=args.threads)
    if args.report_only:
        doc = read_result(args.out / "transfer.json")
        write_result("transfer", doc, markdown(doc), out=args.out, env=env)
        print((args.out / "transfer.md").read_text())
        return
    torch.set_num_threads(args.threads)
    budget = BUDGETS[args.budget]
    settings = (
        budget.settings
        if args.settings is None
        else tuple(tuple(int(v) for v in s.split("/")) for s in args.settings.split(","))
    )
    real = apollo_dir() / "prediction_train"
    sources = {"real": load_split(real, "train")}
    for s in SCENARIOS:
        sources[(s, budget.duration)] = load_split(
            generate(s, TRAIN_SEED, budget.duration, args.runs / "gen" / f"{s}_s{TRAIN_SEED}"),
            "all",
        )
        sources[(s, budget.long_duration)] = load_split(
            generate(
                s,
                TRAIN_SEED,
                budget.long_duration,
                args.runs / "gen" / f"{s}_s{TRAIN_SEED}_{budget.long_duration:.0f}s",
            ),
            "all",
        )
    gen_test = {
        s: generate(s, TEST_SEED, budget.duration, args.runs / "gen" / f"{s}_s{TEST_SEED}")
        for s in SCENARIOS
    }
    real_test = load_split(real, "test")
    json_path = args.out / "transfer.json"
    doc = read_result(json_path)
    from tpsim.observation.config import PRESETS_DIR

    doc.update(
        {
            "apollo_preset": (PRESETS_DIR / "apollo.toml").read_text(),
            "apollo_preset_note": "tpsim/observation/presets/apollo.toml when this ran",
        }
    )
    doc.update(
        {
            "budget_name": args.budget,
            "budget": asdict(budget),
            "inputs_compare": args.inputs_compare,
            "ablations": args.ablations,
            "ship": args.ship,
            "settings": doc.get("settings", {}),
            "budget_note": "A reduced budget: the trained models are far from converged "
            "and are compared at equal "
            "budget with each other, not with the shipped TP."
            if args.budget == "reduced"
            else "",
        }
    )
    trained = {
        **TRAINED,
        **(RICH if args.inputs_compare else {}),
        **(ABLATIONS if args.ablations else {}),
    }
    if args.ship is not None and (
        args.ship not in trained or trained[args.ship][0] != "trafficpredict"
    ):
        ap.error(
            "--ship takes a TrafficPredict label of this run: "
            f"{', '.join(k for k, v in trained.items() if v[0] == 'trafficpredict')}"
        )

    def flush() -> None:
        write_result("transfer", doc, markdown(doc), out=args.out, env=env)

    for obs, pred in settings:
        key = f"{obs}/{pred}"
        sets = build_test_sets(real_test, gen_test, obs, pred)
        res = doc["settings"].setdefault(
            key, {"obs": obs, "pred": pred, "models": {}, "train_seconds": {}}
        )
        res["windows"] = {c: len(w) for c, w in sets.items()}
        res["models"].pop(
            "TP shipped (real, 1200 batches)", None
        )  # the row's name before --ship existed
        for label, name in (("CV", "cv"), ("Kalman", "kalman"), (SHIPPED, "trafficpredict")):
            res["models"][label] = {"seeds": {"-": score(make_predictor(name, obs, pred), sets)}}
            res["shipped_note"] = shipped_note(obs, pred)
            print(
                f"{key} {label}: real test WSADE "
                f"{res['models'][label]['seeds']['-']['real test']['wsade']:.3f}",
                flush=True,
            )
            flush()
        for label, spec in trained.items():
            # the inputs comparison trains the first seed only: three more TP runs per setting
            # did not fit the full budget's time on 2 cores
            for seed in budget.seeds[:1] if label in ONE_SEED else budget.seeds:
                path, seconds = train_one(label, spec, seed, obs, pred, budget, sources, args.runs)
                model, header = load_model(path)
                row = score(LearnedPredictor(model, header, name=label), sets)
                res["models"].setdefault(label, {"seeds": {}})["seeds"][str(seed)] = row
                res["train_seconds"][f"{label} s{seed}"] = seconds
                print(
                    f"{key} {label} seed {seed}: real test WSADE {row['real test']['wsade']:.3f} "
                    f"({seconds:.0f} s)",
                    flush=True,
                )
                flush()
        if args.ship is not None:
            res["shipped"] = ship(args.ship, budget.seeds, obs, pred, args.runs)
            res["models"][SHIPPED] = {
                "seeds": {"-": score(make_predictor("trafficpredict", obs, pred), sets)}
            }
            res["shipped_note"] = shipped_note(obs, pred)
            print(
                f"{key} shipped {args.ship} seed {res['shipped']['seed']}: real test WSADE "
                f"{res['models'][SHIPPED]['seeds']['-']['real test']['wsade']:.3f}",
                flush=True,
            )
            flush()
    flush()
    print((args.out / "transfer.md").read_text())


if __name__ == "__main__":
    main()
