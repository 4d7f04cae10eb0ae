"""Behaviour calibration, before and after: scenarios without and with their fitted overlays
(scenarios/behaviour/), seen through ``apollo``, against the real train split.

Command (writes results/behaviour.md and results/behaviour.json):
    /work/bin/heavy python -m benchmarks.behaviour [--scenario crossroad=crossroad-apollo ...]

Cells: each scenario (crossroad 300 s, hw-intersection 180 s) at density 1, seeds 1, 2 and 3 (the
calibration searched seed 1 and checked seed 2, see the overlay's header; seed 3 it never saw), each
``before`` (``--behaviour none``: the behaviour keys as the scenario file sets them, observed
through the ``apollo`` preset) and ``after`` (the overlay, observed through ``apollo`` as the
overlay refines it). The ground truth of each run is observed ``OBS_DRAWS``
times (draw j of minute file k seeded by (seed, k, j)), pooled, as benchmarks/realism.py does.

Per cell and class: the CV one-step median, the W1 distances of the CV one-step error and of
|acceleration| to the real data as a share of the noise-free run's (the same behaviour with
observation ``none``), the stop share (rows standing, ``tpsim.datasets.regime.row_speeds``) and the
calibration's profile distance (``tpsim.calibration.profile``); then benchmarks/realism.py's 20
checks (per scenario: median within 25 %, both W1 ratios at most 30 % per class, CV's WSADE at
obs 4 / pred 6 within 30 % of its real test-split figure) per seed, and which hold on all three.
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from benchmarks._result import RESULTS, timed, write_result
from benchmarks.realism_targets import MEDIAN_TOL, W1_RATIO, WSADE_TOL
from tpsim.calibration.profile import distance, profile
from tpsim.datasets.realism import CLASSES, feature_samples, wasserstein_1d
from tpsim.datasets.splits import apollo_dir, load_split
from tpsim.format.io import read_folder
from tpsim.format.tracks import Tracks
from tpsim.metrics.evaluation import evaluate_tracks
from tpsim.models.predictors.registry import make_predictor
from tpsim.observation import observe
from tpsim.simulators.scenario import generate_scenario, resolve_scenario

DURATIONS = {"crossroad": 300.0, "hw-intersection": 180.0}  # [s] logged
OVERLAYS = {
    "crossroad": "crossroad-apollo"
}  # scenario -> its fitted overlay (a shipped name or a path)
SEEDS = (1, 2, 3)
VARIANTS = ("before", "after")  # --behaviour none, or the fitted overlay
OBS_DRAWS = 4


def _cv_wsade(tracks: list[Tracks]) -> float:
    return float(evaluate_tracks(make_predictor("cv", 4, 6), tracks, obs=4, pred=6).wsade)


def _stop(files: list[Tracks]) -> dict[str, float]:
    return profile(files).stop


def _cell(scenario: str, behaviour: str, seed: int, tmp: Path) -> dict[str, Any]:
    """Generate one run (exact) and observe it ``OBS_DRAWS`` times."""
    variant = "before" if behaviour == "none" else "after"
    out = generate_scenario(
        scenario,
        duration=DURATIONS[scenario],
        seed=seed,
        density=1.0,
        progress=False,
        out=tmp / f"{scenario}-{variant}-{seed}",
        behaviour=behaviour,
    )
    truth = read_folder(out)
    obs = resolve_scenario(
        scenario, duration=DURATIONS[scenario], seed=seed, observation="apollo", behaviour=behaviour
    ).observation
    seen = [
        observe(t, obs, np.random.default_rng([seed, k, j]))
        for j in range(OBS_DRAWS)
        for k, t in enumerate(truth)
    ]
    return {
        "truth": truth,
        "seen": seen,
        "overlay": resolve_scenario(scenario, duration=10.0, behaviour=behaviour).behaviour,
    }


def _checks(scenario: str, m: dict[str, Any], real: dict[str, Any]) -> list[dict[str, Any]]:
    out = []
    for c in CLASSES:
        med, ref = m["cv_median"][c], real["cv_median"][c]
        out.append(
            {
                "target": f"CV one-step median, {c}: within {MEDIAN_TOL:.0%} of real",
                "value": med / ref - 1,
                "met": bool(abs(med / ref - 1) <= MEDIAN_TOL),
            }
        )
        for feat in ("cv_error", "accel"):
            q = m["w1_ratio"][feat][c]
            out.append(
                {
                    "target": f"W1 of {feat}, {c}: <= {W1_RATIO:.0%} of obs none",
                    "value": q,
                    "met": bool(q <= W1_RATIO),
                }
            )
    q = m["cv_wsade"] / real["cv_wsade_test"] - 1
    out.append(
        {
            "target": f"CV WSADE 4/6 within {WSADE_TOL:.0%} of real test",
            "value": q,
            "met": bool(abs(q) <= WSADE_TOL),
        }
    )
    return [{"scenario": scenario, **k} for k in out]


def _measure(cell: dict[str, Any], real_samples: dict, real_profile: Any) -> dict[str, Any]:
    seen, truth = feature_samples(cell["seen"]), feature_samples(cell["truth"])
    w1 = {
        feat: {
            c: wasserstein_1d(seen[feat][c], real_samples[feat][c])
            / wasserstein_1d(truth[feat][c], real_samples[feat][c])
            for c in CLASSES
        }
        for feat in ("cv_error", "accel")
    }
    prof = profile(cell["seen"])
    d, parts = distance(prof, real_profile)
    return {
        "cv_median": {c: float(np.median(seen["cv_error"][c])) for c in CLASSES},
        "w1_ratio": w1,
        "stop": prof.stop,
        "stop_exact": _stop(cell["truth"]),
        "profile_distance": d,
        "profile_distance_per_class": {c: float(np.mean(list(parts[c].values()))) for c in CLASSES},
        "cv_wsade": _cv_wsade(cell["seen"]),
        "overlay": cell["overlay"],
    }


def _fmt(v: float, pct: bool = False) -> str:
    if v != v:
        return "-"
    return f"{v:+.0%}" if pct else f"{v:.3f}"


def _markdown(data: dict[str, Any]) -> str:
    real = data["real"]
    cv = " / ".join(f"{real['cv_median'][c]:.3f}" for c in CLASSES)
    stop = " / ".join(f"{real['stop'][c]:.2f}" for c in CLASSES)
    scens = data["overlays"]
    md = (
        "# Behaviour calibration: before and after (`tpsim calibrate --behaviour`)\n\n"
        "Scenarios without (`before`: `--behaviour none`, observed through the `apollo` preset) "
        "and "
        "with (`after`: the fitted overlay, observed through `apollo` as the overlay refines it) "
        f"the fitted behaviour, at density 1, seeds {', '.join(map(str, SEEDS))} (the "
        "calibration searched seeds 1 and 11 and checked 2 and 12; it never saw seed 3), "
        + ", ".join(f"{s} {DURATIONS[s]:g} s with `{o}`" for s, o in scens.items())
        + f", {OBS_DRAWS} observation draws pooled per run (benchmarks/behaviour.py says how "
        "each number is made).\n\n"
        f"Real train split: CV one-step median {cv} m, stop share {stop} "
        "(vehicle / pedestrian / bicycle); "
        f"CV WSADE 4/6 on the real test split {real['cv_wsade_test']:.3f} m.\n\n"
    )
    for scen in scens:
        overlay = Path(data["cells"][scen]["after"]["1"]["overlay"]).name
        md += f"## {scen}\n\nOverlay: `{overlay}`. Cells: seed 1 / 2 / 3.\n\n"
        md += "| class | measure | before | after |\n|---|---|---|---|\n"
        rows = [
            ("CV one-step median [m]", lambda m, c: m["cv_median"][c], False),
            ("CV median vs real", lambda m, c: m["cv_median"][c] / real["cv_median"][c] - 1, True),
            ("W1 CV error / noise-free", lambda m, c: m["w1_ratio"]["cv_error"][c], False),
            ("W1 abs. acceleration / noise-free", lambda m, c: m["w1_ratio"]["accel"][c], False),
            ("stop share, observed", lambda m, c: m["stop"][c], False),
            ("stop share, exact", lambda m, c: m["stop_exact"][c], False),
            ("profile distance", lambda m, c: m["profile_distance_per_class"][c], False),
        ]
        for c in CLASSES:
            for label, get, pct in rows:
                cells = []
                for v in VARIANTS:
                    cells.append(
                        " / ".join(_fmt(get(data["cells"][scen][v][str(s)], c), pct) for s in SEEDS)
                    )
                md += f"| {c} | {label} | {cells[0]} | {cells[1]} |\n"
        for label, key in (
            ("CV WSADE 4/6 [m]", "cv_wsade"),
            ("profile distance, all classes", "profile_distance"),
        ):
            cells = [
                " / ".join(_fmt(data["cells"][scen][v][str(s)][key]) for s in SEEDS)
                for v in VARIANTS
            ]
            md += f"| all | {label} | {cells[0]} | {cells[1]} |\n"
        md += "\n"
    head = ["variant", *(f"seed {s}" for s in SEEDS), "on all seeds"]
    md += (
        "## benchmarks/realism.py's checks (observation `apollo`)\n\n| "
        + " | ".join(head)
        + " |\n"
        + "|---" * len(head)
        + "|\n"
    )
    for v in VARIANTS:
        per = [data["checks"][v][str(s)] for s in SEEDS]
        allthree = sum(all(p[i]["met"] for p in per) for i in range(len(per[0])))
        md += (
            f"| {v} | "
            + " | ".join(f"{sum(k['met'] for k in p)} of {len(p)}" for p in per)
            + f" | {allthree} of {len(per[0])} |\n"
        )
    md += (
        "\nThe W1 checks of the CV one-step error and of |acceleration| agree by construction "
        "(the CV one-step error is |acceleration| times dt squared, and W1 scales with its "
        "values), so they are one check counted twice.\n"
    )
    md += (
        f"\nPer check, seeds {' / '.join(map(str, SEEDS))} (value: the median's or WSADE's "
        "relative miss, or the W1 ratio; 'y' met):\n\n"
    )
    md += "| scenario | target | before | after |\n|---|---|---|---|\n"
    n = len(data["checks"]["before"]["1"])
    for i in range(n):
        k0 = data["checks"]["before"]["1"][i]
        cells = []
        for v in VARIANTS:
            parts = []
            for s in SEEDS:
                k = data["checks"][v][str(s)][i]
                pct = "median" in k["target"] or "WSADE" in k["target"]
                shown = _fmt(k["value"], pct) if pct else f"{k['value']:.0%}"
                parts.append(shown + (" y" if k["met"] else ""))
            cells.append(" / ".join(parts))
        md += f"| {k0['scenario']} | {k0['target']} | {cells[0]} | {cells[1]} |\n"
    md += f"\nWall time of this benchmark: {data['wall_s']:.0f} s.\n"
    return md


def run(out_dir: Path, overlays: dict[str, str]) -> dict[str, Any]:
    """Measure every (scenario, variant, seed) cell and write ``behaviour.json`` / ``.md`` to
    ``out_dir``."""
    t = timed(_run, overlays)
    data = {**t.value, "wall_s": t.best}
    md = _markdown(data)
    write_result("behaviour", data, md, out=out_dir, threads=1)
    print(md)
    return data


def _run(overlays: dict[str, str]) -> dict[str, Any]:
    data_dir = apollo_dir() / "prediction_train"
    train = load_split(data_dir, "train")
    real_samples = feature_samples(train)
    real_profile = profile(train)
    real = {
        "cv_median": {c: float(np.median(real_samples["cv_error"][c])) for c in CLASSES},
        "stop": real_profile.stop,
        "cv_wsade_test": _cv_wsade(load_split(data_dir, "test")),
    }
    cells: dict[str, dict[str, dict[str, Any]]] = {}
    checks: dict[str, dict[str, list]] = {v: {} for v in VARIANTS}
    with tempfile.TemporaryDirectory(prefix="tpsim-behaviour-") as tmp:
        for scen, overlay in overlays.items():
            cells[scen] = {}
            for v in VARIANTS:
                cells[scen][v] = {}
                for s in SEEDS:
                    print(f"{scen} {v} seed {s}", flush=True)
                    m = _measure(
                        _cell(scen, "none" if v == "before" else overlay, s, Path(tmp)),
                        real_samples,
                        real_profile,
                    )
                    cells[scen][v][str(s)] = m
                    checks[v].setdefault(str(s), []).extend(_checks(scen, m, real))
    return {
        "real": real,
        "cells": cells,
        "checks": checks,
        "seeds": list(SEEDS),
        "overlays": overlays,
        "durations": {s: DURATIONS[s] for s in overlays},
        "obs_draws": OBS_DRAWS,
    }


def _pair(text: str) -> tuple[str, str]:
    scen, sep, overlay = text.partition("=")
    if not sep or scen not in DURATIONS:
        raise argparse.ArgumentTypeError(
            f"expected SCENARIO=OVERLAY with SCENARIO one of {', '.join(DURATIONS)}"
        )
    return scen, overlay


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", type=Path, default=RESULTS, help="folder of behaviour.md/.json")
    ap.add_argument(
        "--scenario",
        type=_pair,
        action="append",
        help="SCENARIO=OVERLAY, repeatable (default: "
        + ", ".join(f"{k}={v}" for k, v in OVERLAYS.items())
        + ")",
    )
    args = ap.parse_args()
    run(args.out, dict(args.scenario) if args.scenario else dict(OVERLAYS))
