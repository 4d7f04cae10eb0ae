"""Realism at three levels (issue 22): SUMO crossroad and highway-env hw-intersection, exact and
observed, three simulation seeds per cell, against the real ApolloScape train split; TSTR; the
issue's targets.

Command (writes results/realism.md, results/realism.json and results/realism/*.png through
``benchmarks._result.write_result``, with the envelope; generated data and trained models are kept
under --runs and reused):
    nice -n 10 python -m benchmarks.realism
(on the shared dev machine: /work/bin/heavy instead of nice -n 10; about 45-50 CPU-minutes).
With calibrated scenarios ("after"): name the scenario files or behaviour overlays that
``tpsim generate --scenario`` takes, extra generate arguments per scenario, and the previous
results to compare with (read before they are overwritten), e.g.
    python -m benchmarks.realism --scenario crossroad=crossroad.behaviour.toml \\
        --scenario hw-intersection=hw-intersection.behaviour.toml --compare results/realism.json

Per scenario and seed s (1, 2, 3): ``tpsim generate --scenario S --seed s --duration 600 --density 1
--observation apollo --ground-truth`` once; the observed files are the cell "S, apollo", its
ground truth the cell "S, exact". Levels (``tpsim.metrics.realism_report``, the code of ``tpsim
realism``): features, discriminator (classifiers gbt and mlp), models (profile of CV, Kalman,
cv-window, still, and TP and ED trained on the real train split). Reference: the real train split;
ceiling: the real test split. TSTR: per seed, TP trained only on that seed's observed crossroad +
hw-intersection files, scored on the real test split beside TP trained on the real train split
with the same budget (4 epochs x 300 batches of 8 scenes, training seed 0, one torch thread).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import shlex
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import torch

from benchmarks._result import RESULTS, command_line, envelope, resolve, write_result
from benchmarks.realism_targets import compare_markdown, headline, targets, targets_markdown
from tpsim.datasets.splits import apollo_dir, load_split
from tpsim.format import provenance
from tpsim.format.io import read_folder, write_atomic
from tpsim.format.jsonio import write_json
from tpsim.format.tracks import Tracks
from tpsim.metrics.profile import PROFILE_MODELS
from tpsim.metrics.realism_markdown import fmt, report_markdown
from tpsim.metrics.realism_report import ReportConfig, Source, realism_report, write_figures
from tpsim.models.predictors.learned import LearnedPredictor
from tpsim.models.predictors.registry import make_predictor
from tpsim.models.training.checkpoint import load_model
from tpsim.models.training.loop import TrainConfig, train

SCENARIOS = ("crossroad", "hw-intersection")
TP_REAL, ED_REAL = "TP (real train)", "ED (real train)"
CEILING = "real test split (ceiling)"


def _fingerprint(*parts: Any) -> str:
    return hashlib.sha256(json.dumps(parts, sort_keys=True, default=str).encode()).hexdigest()[:10]


def _scenario_fingerprint(spec: str, extra: list[str] | None = None) -> str:
    """What the generated data depends on besides the arguments: the bytes of every file a run
    reads (the scenario file, its behaviour overlay, a --behaviour given in ``extra``...)."""
    from tpsim.simulators.scenario import scenario_files

    behaviour = None
    args = list(extra or [])
    if "--behaviour" in args[:-1]:
        behaviour = args[args.index("--behaviour") + 1]
    try:
        files = scenario_files(spec, duration=60.0, behaviour=behaviour)
    except Exception:  # a spec the finder does not know: its own bytes, if it is a file
        return (
            hashlib.sha256(Path(spec).read_bytes()).hexdigest()[:10]
            if Path(spec).is_file()
            else spec
        )
    return _fingerprint([[f.name, hashlib.sha256(f.read_bytes()).hexdigest()] for f in files])


def generate(
    name: str, spec: str, extra: list[str], seed: int, duration: float, observation: str, runs: Path
) -> Path:
    """``tpsim generate`` of one scenario and seed into runs/gen (kept and reused); returns the
    folder."""
    obs_args = [] if observation == "scenario" else ["--observation", observation]
    argv = [
        "generate",
        "--scenario",
        spec,
        "--seed",
        str(seed),
        "--duration",
        f"{duration:g}",
        "--density",
        "1",
        *obs_args,
        "--ground-truth",
        *extra,
    ]
    out = runs / "gen" / f"{name}_{_fingerprint(argv, _scenario_fingerprint(spec, extra))}_s{seed}"
    if not (out / "metadata.json").exists():
        print(f"generating {name} seed {seed}: tpsim {' '.join(argv)}", flush=True)
        done = subprocess.run(
            [
                sys.executable,
                "-m",
                "tpsim.cli.main",
                *argv,
                "--out",
                str(out),
                "--overwrite",
                "--no-progress",
            ],
            capture_output=True,
            text=True,
        )
        if done.returncode != 0:
            raise SystemExit(f"tpsim {' '.join(argv)} failed: {done.stderr.strip()}")
    return out


def trained(
    label: str,
    kind: str,
    groups: list[list[Tracks]],
    names: list[str],
    cfg: dict[str, Any],
    runs: Path,
    key: str,
) -> tuple[LearnedPredictor, dict[str, Any]]:
    """Train ``kind`` on ``groups`` (or reuse the finished run under runs/models); the predictor
    and its log."""
    tc = TrainConfig(
        model=kind,
        obs=4,
        pred=6,
        epochs=cfg["epochs"],
        max_batches=cfg["batches"],
        seed=cfg["train_seed"],
    )
    run = runs / "models" / f"{label.split()[0].lower()}_{_fingerprint(key, cfg)}"
    log = run / "log.json"
    if not (log.exists() and json.loads(log.read_text()).get("epochs_done") == tc.epochs):
        print(f"training {label} ({tc.epochs} x {tc.max_batches} batches) -> {run}", flush=True)
        t0 = time.process_time()
        train(
            tc,
            groups if len(groups) > 1 else groups[0],
            run,
            progress=False,
            log=lambda m: print(f"  {label}: {m}", flush=True),
            sources=[{"path": n, "split": "all"} for n in names],
        )
        write_json(log, {**json.loads(log.read_text()), "cpu_seconds": time.process_time() - t0})
    model, header = load_model(run / "best.safetensors")
    summary = json.loads(log.read_text())
    return LearnedPredictor(model, header, name=label), {
        "run": str(run),
        "best_epoch": summary.get("best_epoch"),
        "cpu_seconds": summary.get("cpu_seconds"),
    }


def _wsade(predictor: Any, tracks: list[Tracks]) -> float:
    from tpsim.metrics.evaluation import evaluate_tracks

    return float(evaluate_tracks(predictor, tracks, obs=4, pred=6).wsade)


def train_synthetic_test_real(
    synthetic: dict[str, tuple[list[list[Tracks]], list[str]]],
    tp_real: Any,
    real_test: list[Tracks],
    budget: dict[str, Any],
    runs: Path,
) -> dict[str, Any]:
    """TSTR: per replicate (key -> its synthetic sources' files and names), TP trained on those
    files only (reused from ``runs`` when done), scored on ``real_test``, beside ``tp_real`` (TP
    trained on real data with the same ``budget``) and CV; WSADE at obs 4 / pred 6."""
    syn: dict[str, Any] = {}
    for key, (groups, names) in synthetic.items():
        model, info = trained(
            f"TP-syn seed {key}",
            "trafficpredict",
            groups,
            names,
            budget,
            runs,
            "syn:" + ",".join(Path(p).name for p in names),
        )
        syn[key] = {"wsade": _wsade(model, real_test), **info}
        print(f"TSTR seed {key}: {syn[key]['wsade']:.3f} m", flush=True)
    return {
        "synthetic": syn,
        "tp_real": _wsade(tp_real, real_test),
        "cv": _wsade(make_predictor("cv"), real_test),
        "budget": f"{budget['epochs']} epochs x {budget['batches']} batches of 8 scenes, "
        f"training seed "
        f"{budget['train_seed']}, 1 torch thread",
    }


def tstr_markdown(t: dict[str, Any]) -> str:
    """The TSTR table: WSADE on the real test split of TP trained on synthetic data only, per
    seed."""
    per = t["synthetic"]
    rows = [
        "| TP trained on synthetic only (crossroad + hw-intersection, observed), seeds "
        f"{', '.join(per)} | "
        f"{fmt([v['wsade'] for v in per.values()])} | "
        f"{fmt([v['wsade'] / t['tp_real'] for v in per.values()])} | "
        f"{fmt([v['wsade'] / t['cv'] for v in per.values()])} |",
        f"| {TP_REAL}, same budget | {t['tp_real']:.3f} | 1.000 | {t['tp_real'] / t['cv']:.3f} |",
        f"| CV | {t['cv']:.3f} | {t['cv'] / t['tp_real']:.3f} | 1.000 |",
    ]
    seeds = ", ".join(f"seed {k}: {v['wsade']:.3f} m" for k, v in per.items())
    return (
        "| model | WSADE on the real test split [m] | / TP real | / CV |\n|---|---:|---:|---:|\n"
        + "\n".join(rows)
        + f"\n\nPer seed: {seeds}. Budget: {t['budget']}.\n"
    )


def run(args: argparse.Namespace) -> dict[str, Any]:
    """Generate, train, report; write the markdown, JSON and figures."""
    before = json.loads(Path(args.compare).read_text()) if args.compare else None
    env = envelope(command_line(), threads=1)  # as the run starts: the commit and load it ran at
    torch.set_num_threads(1)
    specs = dict(SCENARIOS_DEFAULT)
    for item in args.scenario:
        name, sep, spec = item.partition("=")
        if not sep or name not in SCENARIOS:
            raise SystemExit(
                f"--scenario {item!r}: NAME=SPEC with NAME one of {', '.join(SCENARIOS)}"
            )
        specs[name] = spec
    extras: dict[str, list[str]] = {n: [] for n in SCENARIOS}
    for item in args.extra:
        name, _, text = item.partition("=")
        if name not in SCENARIOS:
            raise SystemExit(f"--extra {item!r}: NAME=ARGS with NAME one of {', '.join(SCENARIOS)}")
        extras[name] += shlex.split(text)
    seeds = [int(s) for s in args.seeds.split(",")]
    real = apollo_dir() / "prediction_train"
    real_train, real_test = load_split(real, "train"), load_split(real, "test")
    gen = {
        (n, s): generate(n, specs[n], extras[n], s, args.duration, args.observation, args.runs)
        for n in SCENARIOS
        for s in seeds
    }
    observed = {k: read_folder(v) for k, v in gen.items()}
    exact = {
        k: read_folder(v / "ground_truth") if (v / "ground_truth").is_dir() else observed[k]
        for k, v in gen.items()
    }
    budget = {"epochs": args.epochs, "batches": args.batches, "train_seed": 0}
    tp_real, tp_info = trained(
        TP_REAL, "trafficpredict", [real_train], ["real train split"], budget, args.runs, "real"
    )
    ed_real, ed_info = trained(
        ED_REAL, "ed", [real_train], ["real train split"], budget, args.runs, "real"
    )
    synthetic = {
        str(s): ([observed[(n, s)] for n in SCENARIOS], [str(gen[(n, s)]) for n in SCENARIOS])
        for s in seeds
    }
    tstr = train_synthetic_test_real(synthetic, tp_real, real_test, budget, args.runs)
    tstr.update(tp_real_info=tp_info, ed_real_info=ed_info)
    obs_label = "apollo" if args.observation != "scenario" else "observed"
    sources = [Source(CEILING, "ceiling", (tuple(real_test),), (f"{real} (test)",))]
    for n in SCENARIOS:
        for kind, data in (("exact", exact), (obs_label, observed)):
            sources.append(
                Source(
                    f"{n}, {kind}",
                    "synthetic",
                    tuple(tuple(data[(n, s)]) for s in seeds),
                    tuple(
                        str(gen[(n, s)] / ("ground_truth" if kind == "exact" else ""))
                        for s in seeds
                    ),
                )
            )
    predictors = {name: make_predictor(name) for name in PROFILE_MODELS} | {
        TP_REAL: tp_real,
        ED_REAL: ed_real,
    }
    cfg = ReportConfig(max_per_side=args.max_windows)
    report = realism_report(
        real_train, "real train", sources, cfg, predictors, log=lambda m: print(m, flush=True)
    )
    setup = {
        "scenarios": specs,
        "extra": extras,
        "seeds": seeds,
        "duration_s": args.duration,
        "observation": args.observation,
        "observed_label": obs_label,
        "density": 1,
        "command": env["command"],
    }
    doc = {
        "setup": setup,
        "report": report.doc,
        "tstr": tstr,
        "targets": targets(report.doc, tstr, seeds, obs_label),
        "headline": headline(report.doc, tstr, obs_label),
    }
    md = markdown(doc, before)
    out = resolve(args.out)
    figures = write_figures(report, out / args.stem)
    write_result(
        args.stem, doc, md, out=out, env=env, files=[f"{args.stem}/{p.name}" for p in figures]
    )
    print(md)
    return doc


def markdown(doc: dict[str, Any], before: dict[str, Any] | None = None) -> str:
    """results/realism.md from the benchmark's JSON (``before``: a previous run's, set beside
    it)."""
    setup, seeds = doc["setup"], doc["setup"]["seeds"]
    obs, extras = setup["observed_label"], setup["extra"]
    command = setup["command"]
    return "\n".join(
        [
            "# Realism at three levels: real ApolloScape vs SUMO crossroad and highway-env "
            "hw-intersection",
            "",
            f"Command: `{command}` (benchmarks/realism.py; the report's code is `tpsim realism`).",
            "",
            "Reference: the real train split (43 files of prediction_train); ceiling: the real "
            "test split (10 files). "
            "Synthetic cells: `tpsim generate --scenario S --seed s "
            f"--duration {setup['duration_s']:g} --density 1 "
            + (
                ""
                if setup["observation"] == "scenario"
                else f"--observation {setup['observation']} "
            )
            + "--ground-truth` for s in "
            + ", ".join(map(str, seeds))
            + "; `S, exact` is its ground truth, "
            f"`S, {obs}` the observed files. Scenarios: "
            + ", ".join(
                f"{k} = `{v}`" + (f" `{' '.join(extras[k])}`" if extras[k] else "")
                for k, v in setup["scenarios"].items()
            )
            + f". Every number is the mean over the {len(seeds)} seeds, "
            "± their standard deviation.",
            "",
            "## Targets (issue 22)",
            "",
            targets_markdown(doc["targets"], seeds, doc["report"]),
            "",
            *(["## Before and after", "", compare_markdown(before, doc), ""] if before else []),
            "## Train on synthetic, test on real (TSTR)",
            "",
            tstr_markdown(doc["tstr"]),
            "",
            report_markdown(doc["report"], title="The report", command=None)
            .replace("\n## ", "\n### ")
            .replace("# The report", "## The report"),
            "## Figures",
            "",
            "Feature histograms and the structure function (pooled over seeds): "
            + ", ".join(
                f"[{p}](realism/{p}.png)"
                for p in (
                    "speed",
                    "accel",
                    "heading_rate",
                    "cv_error",
                    "nn_distance",
                    "duration",
                    "gaps",
                    "structure",
                )
            ),
            "",
        ]
    )


SCENARIOS_DEFAULT = {n: n for n in SCENARIOS}


def _args() -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument(
        "--scenario",
        action="append",
        default=[],
        metavar="NAME=SPEC",
        help="the --scenario of `tpsim generate` for crossroad or hw-intersection "
        "(a file or overlay)",
    )
    ap.add_argument(
        "--extra",
        action="append",
        default=[],
        metavar="NAME=ARGS",
        help="more `tpsim generate` arguments for one scenario (quoted), "
        "e.g. hw-intersection='--behaviour f.toml'",
    )
    ap.add_argument(
        "--observation",
        default="apollo",
        help="observation spec of the observed cells; 'scenario': "
        "the scenario file's own [observation] table",
    )
    ap.add_argument("--seeds", default="1,2,3", help="simulation seeds (replicates of every cell)")
    ap.add_argument(
        "--duration", type=float, default=600.0, help="[s] simulated per scenario and seed"
    )
    ap.add_argument("--epochs", type=int, default=4)
    ap.add_argument("--batches", type=int, default=300, help="batches of 8 scenes per epoch")
    ap.add_argument(
        "--max-windows",
        type=int,
        default=4000,
        help="motion windows per side and class in the discriminator",
    )
    ap.add_argument(
        "--runs", type=Path, default=Path("runs/realism"), help="generated data and models (reused)"
    )
    ap.add_argument("--out", type=Path, default=RESULTS)
    ap.add_argument(
        "--stem", default="realism", help="file names: <stem>.md, <stem>.json, <stem>/*.png"
    )
    ap.add_argument(
        "--compare", default=None, help="a previous <stem>.json to set beside this run (read first)"
    )
    ap.add_argument(
        "--report-only",
        action="store_true",
        help="compute nothing: rewrite <stem>.md from <stem>.json",
    )
    return ap.parse_args()


if __name__ == "__main__":
    a = _args()
    if a.report_only:
        out = resolve(a.out)
        saved = json.loads((out / f"{a.stem}.json").read_text())
        env = saved.pop(provenance.KEY)  # the run's own envelope: the numbers are that run's
        text = markdown(saved, json.loads(Path(a.compare).read_text()) if a.compare else None)
        write_atomic(
            out / f"{a.stem}.md",
            (provenance.md_header(env) + "\n" + text.rstrip("\n") + "\n").encode(),
        )
        print(text)
    else:
        run(a)
