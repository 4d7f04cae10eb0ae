"""Realism report: the real ApolloScape train split beside SUMO crossroad and highway-env
hw-intersection at density 1, with and without the observation model, and the issue's targets.

Command (writes results/realism.md, results/realism.json and results/realism/<feature>.png):
    nice -n 10 python -m benchmarks.realism --observations none,apollo

Every scenario variant is simulated once by ``tpsim generate --scenario S --duration D --seed 1 --density 1``
(300 s of crossroad, 180 s of hw-intersection) into a temporary folder; each observation spec is
then applied to its ground truth with ``tpsim.observation.observe`` (``OBS_DRAWS`` draws pooled,
draw j of file k seeded by (1, k, j)), and each cell is described by ``tpsim.datasets.realism`` against the real train split
(43 files). Variant
"today" is the shipped scenario without the behaviour options it opts in to (``OPT_INS``), so the
code defaults (today's behaviour) apply; "today + X" adds one option X to it; "shipped" is the file
as shipped. Each option's effect is thus measured against today's behaviour in the same run.
CV's WSADE (obs 4 / pred 6) of each cell is set beside
CV's on the real test split, computed in the same run.
"""

from __future__ import annotations

import argparse
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from benchmarks._result import RESULTS, resolve, write_result
from tpsim.cli.main import main as tpsim_main
from tpsim.config import load_toml, to_toml
from tpsim.datasets.realism import (
    CLASSES,
    FEATURES,
    Realism,
    Samples,
    compare,
    feature_samples,
    realism_markdown,
)
from tpsim.datasets.realism_plots import write_figures
from tpsim.datasets.splits import apollo_dir, load_split
from tpsim.format.io import read_folder
from tpsim.format.tracks import Tracks
from tpsim.metrics.evaluation import evaluate_tracks
from tpsim.models.registry import make_predictor
from tpsim.observation import observation_from_spec, observe
from tpsim.simulators.scenario import find_scenario

SEED = 1
OBS_DRAWS = 4  # independent observation draws pooled per cell (see _observed)
SCENARIOS = {"crossroad": 300.0, "hw-intersection": 180.0}  # [s] logged
REAL = "real train"
# the behaviour options (item 4 of issue 14) each shipped scenario opts in to, as dotted key paths
OPT_INS: dict[str, tuple[str, ...]] = {
    "crossroad": ("vtypes.car.lc_sigma", "vtypes.bicycle.lc_sigma"),
    "hw-intersection": (),  # pedestrian_wander overshoots the real heading change under apollo
}
_LC = 0.8  # [m] lcSigma tried alone
# variant -> keys set after removing OPT_INS (None: the shipped file unchanged)
VARIANTS: dict[str, dict[str, dict[str, Any] | None]] = {
    "crossroad": {
        "shipped": None,
        "today": {},
        f"today + lc_sigma {_LC:g}": {f"vtypes.{k}.lc_sigma": _LC for k in ("car", "bus", "truck", "bicycle")},
        "today + driverstate": {"driverstate_probability": 1.0, "driverstate_awareness": 0.5},
        "today + dawdling 0.5": {"striping_dawdling": 0.5},  # SUMO's default is 0.2
        "today + jupedsim": {"pedestrian_model": "jupedsim"},
    },
    # shipped = today here (no opt-in), so no separate "today" run
    "hw-intersection": {"shipped": None, "today + wander 0.35": {"pedestrian_wander": [0.35, 3.0]}},
}
MAIN = ("shipped", "today")  # variants in the issue's table, the full tables and the figures
# targets of issue 14 (with observation "apollo", at density 1)
MEDIAN_TOL = 0.25  # CV one-step error median per class within 25 % of the real train split's
W1_RATIO = 0.30  # W1 of CV one-step error and of |acceleration| <= 30 % of the noise-free run's
WSADE_TOL = 0.30  # CV's WSADE within 30 % of its real test-split figure


@dataclass(frozen=True)
class Cell:
    """One synthetic cell: scenario, behaviour variant and observation spec."""

    scenario: str
    variant: str
    observation: str

    @property
    def label(self) -> str:
        return f"{self.scenario} ({self.variant}), obs {self.observation}"


def _set(table: dict[str, Any], key: str, value: Any) -> None:
    *parents, leaf = key.split(".")
    for part in parents:
        table = table.setdefault(part, {})
    if value is None:
        table.pop(leaf, None)
    else:
        table[leaf] = value


def _scenario_arg(scenario: str, variant: str, tmp: Path) -> str:
    """The --scenario argument: the shipped name, or a copy of its file made into ``variant``."""
    extra = VARIANTS[scenario][variant]
    if extra is None:
        return scenario
    table = load_toml(find_scenario(scenario))
    for key in OPT_INS[scenario]:
        _set(table, key, None)
    for key, value in extra.items():
        _set(table, key, value)
    path = tmp / f"{scenario}-{_slug(variant)}.toml"
    path.write_text(to_toml(table))
    return str(path)


def _slug(text: str) -> str:
    return "".join(c if c.isalnum() else "-" for c in text)


def _generate(scenario: str, variant: str, tmp: Path) -> list[Tracks]:
    """The ground truth of one scenario variant (observation none), one ``Tracks`` per minute."""
    out = tmp / f"{scenario}-{_slug(variant)}"
    argv = ["generate", "--scenario", _scenario_arg(scenario, variant, tmp), "--duration",
            str(SCENARIOS[scenario]), "--seed", str(SEED), "--density", "1", "--out", str(out), "--no-progress"]
    if tpsim_main(argv) != 0:
        raise SystemExit(f"tpsim {' '.join(argv)} failed")
    return read_folder(out)


def _observed(truth: list[Tracks], spec: str) -> list[Tracks]:
    """``truth`` seen through observation ``spec`` ``OBS_DRAWS`` times (draw j of file k seeded by
    (SEED, k, j)), pooled: one draw's recorder and noise vary so much that a change of behaviour
    would be lost in it. ``none`` is drawn once (it is the identity)."""
    cfg = observation_from_spec(spec)
    draws = 1 if cfg.is_identity else OBS_DRAWS
    return [observe(t, cfg, np.random.default_rng([SEED, k, j])) for j in range(draws) for k, t in enumerate(truth)]


def _cv_wsade(tracks: list) -> float:
    return float(evaluate_tracks(make_predictor("cv", 4, 6), tracks, obs=4, pred=6).wsade)


def _issue_table(r: Realism, sources: list[str]) -> str:
    """The issue's 'what was measured' table: v / p / b per metric, one column per source."""
    rows = (("CV one-step error, median [m]", "cv_error", "median", 3),
            ("CV one-step error, p90 [m]", "cv_error", "p90", 2),
            ("abs. change of velocity, median [m/s^2]", "accel", "median", 2),
            ("heading change of moving agents, median [rad/s]", "heading_rate", "median", 3))
    text = "| per class (vehicle / pedestrian / bicycle) | " + " | ".join(sources) + " |\n"
    text += "|---|" + "---|" * len(sources) + "\n"
    for label, feat, stat, digits in rows:
        cells = []
        for s in sources:
            vals = [getattr(r.get(s, c, feat), stat) for c in CLASSES]
            cells.append(" / ".join("-" if v != v else f"{v:.{digits}f}" for v in vals))
        text += f"| {label} | " + " | ".join(cells) + " |\n"
    return text


def _behaviour_table(r: Realism, observations: list[str]) -> str:
    """Per scenario and observation: each behaviour variant's features (median / p90 (W1))."""
    text = ""
    for scen, variants in VARIANTS.items():
        text += f"\n**{scen}**: shipped opts in to {', '.join(f'`{k}`' for k in OPT_INS[scen]) or 'nothing'}\n"
        for o in observations:
            text += f"\nobservation `{o}`; cells: median / p90 (W1 to real train)\n\n"
            text += "| class | feature | " + " | ".join(variants) + " |\n"
            text += "|---|---|" + "---|" * len(variants) + "\n"
            for c in CLASSES:
                for feat in ("heading_rate", "cv_error", "speed", "nn_distance"):
                    f = FEATURES[feat]
                    vals = []
                    for v in variants:
                        x = r.get(Cell(scen, v, o).label, c, feat)
                        vals.append("-" if x.n == 0 else
                                    f"{x.median:.{f.digits}f} / {x.p90:.{f.digits}f} ({x.w1:.{f.digits}f})")
                    text += f"| {c} | {f.label} [{f.unit}] | " + " | ".join(vals) + " |\n"
    return text


def _targets(r: Realism, wsade: dict[str, float], real_test: float, cells: list[Cell]) -> tuple[list[dict], str]:
    """Check the issue's targets on every cell with observation 'apollo' against its 'none' twin."""
    checks: list[dict] = []
    for cell in cells:
        if cell.observation != "apollo" or cell.variant != "shipped":
            continue
        twin = Cell(cell.scenario, cell.variant, "none").label
        for c in CLASSES:
            sim, real = r.get(cell.label, c, "cv_error").median, r.get(REAL, c, "cv_error").median
            ratio = sim / real if real else float("nan")
            checks.append({"cell": cell.label, "target": f"CV one-step median, {c}: within {MEDIAN_TOL:.0%} of real",
                           "value": f"{sim:.3f} m vs {real:.3f} m ({ratio - 1:+.0%})",
                           "met": bool(abs(ratio - 1) <= MEDIAN_TOL)})
            for feat in ("cv_error", "accel"):
                w, w0 = r.get(cell.label, c, feat).w1, r.get(twin, c, feat).w1
                q = w / w0 if w0 else float("nan")
                checks.append({"cell": cell.label,
                               "target": f"W1 of {FEATURES[feat].label}, {c}: <= {W1_RATIO:.0%} of obs none",
                               "value": f"{w:.3f} vs {w0:.3f} ({q:.0%})", "met": bool(q <= W1_RATIO)})
        q = wsade[cell.label] / real_test
        checks.append({"cell": cell.label, "target": f"CV WSADE 4/6 within {WSADE_TOL:.0%} of real test",
                       "value": f"{wsade[cell.label]:.3f} m vs {real_test:.3f} m ({q - 1:+.0%})",
                       "met": bool(abs(q - 1) <= WSADE_TOL)})
    if not checks:
        return checks, "Not checked: this run has no cell with observation `apollo`.\n"
    text = "| cell | target | value | met |\n|---|---|---|---|\n"
    text += "".join(f"| {k['cell']} | {k['target'].replace('|', chr(92) + '|')} | {k['value']} | "
                    f"{'yes' if k['met'] else 'NO'} |\n" for k in checks)
    met = sum(k["met"] for k in checks)
    return checks, f"{met} of {len(checks)} checks met.\n\n" + text


def run(observations: list[str], out_dir: Path) -> dict[str, Any]:
    """Generate every cell, describe it, check the targets; write realism.md/.json and the figures."""
    out_dir = resolve(out_dir)
    data_dir = apollo_dir() / "prediction_train"
    samples: dict[str, Samples] = {REAL: feature_samples(load_split(data_dir, "train"))}
    real_all = "real, all 53 files"
    samples[real_all] = feature_samples(load_split(data_dir, "all"))
    real_test = _cv_wsade(load_split(data_dir, "test"))
    wsade: dict[str, float] = {}
    cells = [Cell(s, v, o) for s, vs in VARIANTS.items() for v in vs for o in observations]
    with tempfile.TemporaryDirectory(prefix="tpsim-realism-") as tmp:
        truths: dict[tuple[str, str], list[Tracks]] = {}
        for cell in cells:
            key = (cell.scenario, cell.variant)
            if key not in truths:
                print(f"generating {cell.scenario} ({cell.variant})", flush=True)
                truths[key] = _generate(cell.scenario, cell.variant, Path(tmp))
            tracks = _observed(truths[key], cell.observation)
            samples[cell.label] = feature_samples(tracks)
            wsade[cell.label] = _cv_wsade(tracks)
    r = compare(samples, REAL)
    checks, targets_md = _targets(r, wsade, real_test, cells)
    fig_dir = out_dir / "realism"
    labels = [c.label for c in cells if c.variant in MAIN]
    figs = write_figures({k: samples[k] for k in (REAL, *labels)}, fig_dir)
    md = (
        "# Realism: real ApolloScape vs SUMO and highway-env (`tpsim.datasets.realism`)\n\n"
        f"Reference `{REAL}`: the 43 files of the fixed train split of prediction_train. Synthetic cells: "
        f"`tpsim generate --scenario S --duration D --seed {SEED} --density 1` seen through "
        f"`tpsim.observation.observe(minute file k, observation_from_spec(O), rng=(1, k, j))` for j < {OBS_DRAWS} "
        "(pooled; `none` once), "
        + ", ".join(f"{s} {d:g} s" for s, d in SCENARIOS.items())
        + f"; observations run: {', '.join(f'`{o}`' for o in observations)}. "
        "Variant `today`: the shipped file without the behaviour options it opts in to "
        "(benchmarks/realism.py `OPT_INS`), so their code defaults (today's behaviour) apply; "
        "`today + X`: with option X alone; `shipped`: the file as shipped. Definitions: tpsim/datasets/realism.py. "
        "|acceleration| is |dv|/dt of the same frame triples as the CV one-step error, i.e. exactly "
        "that error / dt^2 (dt = 0.5 s): their distributions, and so their W1 ratios, coincide.\n\n"
        "## The issue's table, per source\n\n"
        f"`{real_all}` is the whole prediction_train folder, on which the issue's 'real' column was measured.\n\n"
        + _issue_table(r, [REAL, real_all, *labels])
        + "\n## Behaviour options: each variant against today's behaviour\n"
        + _behaviour_table(r, observations)
        + "\n## Targets (issue 14, with observation `apollo`)\n\n" + targets_md
        + "\n## CV WSADE (obs 4 / pred 6) per cell\n\n| data | CV WSADE [m] |\n|---|---:|\n"
        + f"| real test split | {real_test:.3f} |\n"
        + "".join(f"| {k} | {v:.3f} |\n" for k, v in wsade.items())
        + "\n## All features per class (median / p90; W1 to the real train split)\n"
        + realism_markdown(compare({k: samples[k] for k in (REAL, real_all, *labels)}, REAL))
        + "\n## Figures\n\n" + "".join(f"- [{p.stem}](realism/{p.name})\n" for p in figs)
    )
    data = {"realism": r.to_dict(), "cv_wsade": wsade, "cv_wsade_real_test": real_test, "targets": checks,
            "observations": observations, "seed": SEED, "obs_draws": OBS_DRAWS, "durations": SCENARIOS,
            "opt_ins": OPT_INS, "variants": VARIANTS}
    write_result("realism", data, md, out=out_dir, threads=1, files=[f"realism/{p.name}" for p in figs])
    print(md)
    return data


def _args() -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--observations", default="none,apollo", help="comma-separated observation specs")
    ap.add_argument("--out", type=Path, default=RESULTS, help="folder of realism.md/.json and realism/")
    return ap.parse_args()


if __name__ == "__main__":
    a = _args()
    run([o.strip() for o in a.observations.split(",") if o.strip()], a.out)
