"""One sweep task: make (or reuse) a cell's data, or load the real test split, and score every model
(all agents and per error stratum, ``tpsim.metrics.strata``), with the cell's traffic regime.

``run_task`` is what an executor runs, in a worker process or a Ray task: it takes and
returns plain picklable values, and its result holds no timings, so the tables are the same
whichever executor ran it.
"""

from __future__ import annotations

import json
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tpsim.format.tracks import Tracks
from tpsim.metrics.evaluation import EvalReport
from tpsim.sweep.cells import Cell, Generator, ensure_cell


@dataclass(frozen=True)
class Task:
    """A synthetic cell (``cell`` set) or the real data (``real_dir`` set), and the models to
    score."""

    models: tuple[str, ...]  # as the user named them (the table's model column)
    model_specs: tuple[
        str, ...
    ]  # what make_predictor loads: the same, checkpoint paths made absolute
    obs: int
    pred: int
    cells_dir: str = ""
    cell: Cell | None = None
    real_dir: str | None = None
    real_split: str = "test"
    generate: Generator | None = None  # None: the scenario generator

    @property
    def label(self) -> str:
        return self.cell.name if self.cell is not None else real_label(self.real_split)


def real_label(split: str) -> str:
    """The scenario column of the real data's rows."""
    return f"apollo-{split}"


GROUND_TRUTH_DIR = (
    "ground_truth"  # an observed cell's exact tracks, same file names (tpsim.simulators.recording)
)


def read_cell(folder: Path, truth: bool = False) -> list[Tracks]:
    """The trajectory files a cell's ``metadata.json`` lists, in order; with ``truth`` their exact
    counterparts under ``ground_truth/`` (an observed cell), or ``[]`` when the cell has none."""
    from tpsim.format.io import read_tracks

    meta = json.loads((folder / "metadata.json").read_text(encoding="utf-8"))
    root = folder / GROUND_TRUTH_DIR if truth else folder
    if truth and not root.is_dir():
        return []
    return [read_tracks(root / f) for f in meta["files"]]


def load_task_tracks(task: Task) -> tuple[list[Tracks], list[Tracks], bool]:
    """The task's tracks (as observed), their ground truth (``[]`` when the data is exact or real),
    and whether a cached cell was reused."""
    if task.cell is not None:
        folder, reused = ensure_cell(task.cell, Path(task.cells_dir), task.generate)
        return read_cell(folder), read_cell(folder, truth=True), reused
    from tpsim.datasets.splits import load_split

    if task.real_dir is None:
        raise ValueError(f"task {task.label}: neither a cell nor the real data")
    return load_split(task.real_dir, task.real_split), [], False


def _scores(groups: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """``{"groups": {g: {ade, fde, count, per_step}}, "wsade", "wsfde"}`` of ``DisplacementMetric``
    groups."""
    from tpsim.metrics.displacement import weighted_score

    return {
        "groups": {
            g: {k: v[k] for k in ("ade", "fde", "count", "per_step")} for g, v in groups.items()
        },
        "wsade": weighted_score({g: v["ade"] for g, v in groups.items()}),
        "wsfde": weighted_score({g: v["fde"] for g, v in groups.items()}),
    }


def metric_columns(report: EvalReport) -> dict[str, dict[str, Any]]:
    """``{column key: {group: value}}`` of every registered metric's table columns besides the
    displacement metric's (which the strata break down): the sweep table's extra columns."""
    return {
        c.key: {g: v.get(c.key) for g, v in o.groups.items()}
        for o in report.outputs
        if o.metric.name != "displacement"
        for c in o.metric.columns()
    }


def score_tracks(
    tracks: list[Tracks],
    models: tuple[str, ...],
    obs: int,
    pred: int,
    specs: tuple[str, ...] | None = None,
) -> dict[str, Any]:
    """Per model name (loaded from ``specs`` when given): the ``EvalReport`` groups (ade, fde,
    count, per_step ... per category), WSADE, WSFDE, ``strata``: the same per error stratum
    (``tpsim.metrics.strata.STRATA``), and ``columns``: the other registered metrics' values.

    A model that gets no window (no agent stays ``obs + pred`` frames) scores NaN with count 0.
    """
    from tpsim.datasets.windows import cut_windows
    from tpsim.metrics.displacement import DisplacementMetric, displacement_errors
    from tpsim.metrics.evaluation import evaluate_windows
    from tpsim.metrics.strata import STRATA, StrataMetric, window_strata
    from tpsim.models.predictors.base import Prediction
    from tpsim.models.predictors.registry import make_predictor

    windows = [w for t in tracks for w in cut_windows(t, obs, pred)]
    strata = [window_strata(w) for w in windows]  # the same for every model
    out: dict[str, Any] = {}
    for spec, load in zip(models, specs or models, strict=True):
        predictor = make_predictor(load, obs, pred)
        if "torch" in sys.modules:
            # One thread in every worker: results must not depend on how many threads a worker has.
            sys.modules["torch"].set_num_threads(1)
        if not windows:
            empty = _scores(DisplacementMetric(pred).compute())
            out[spec] = {
                **empty,
                "windows": 0,
                "strata": {name: empty for name in STRATA},
                "columns": {},
            }
            continue
        preds: list[Prediction] = []
        report = evaluate_windows(predictor, windows, predictions=preds)
        metric = StrataMetric(pred)
        for w, p, s in zip(windows, preds, strata, strict=True):
            metric.update_errors(displacement_errors(p.mean[w.scored], w.future[w.scored]), s)
        out[spec] = {
            **_scores(report.groups),
            "windows": report.windows,
            "strata": {name: _scores(groups) for name, groups in metric.compute().items()},
            "columns": metric_columns(report),
        }
    return out


def run_task(task: Task) -> dict[str, Any]:
    """Generate or load the task's data, score every model; a plain dict (see
    ``report.tidy_rows``)."""
    from tpsim.datasets.regime import traffic_regime
    from tpsim.datasets.stats import compute_stats
    from tpsim.errors import TpsimError

    try:
        tracks, truth, reused = load_task_tracks(task)
        scores = score_tracks(tracks, task.models, task.obs, task.pred, task.model_specs)
    except TpsimError as exc:
        # Re-raised as a plain TpsimError (subclasses with extra init args do not unpickle).
        raise TpsimError(f"{task.label}: {exc}") from None
    cell = task.cell
    return {
        "scenario": cell.label if cell else real_label(task.real_split),
        "density": cell.density if cell else None,
        "observation": cell.observation if cell else None,
        "pedestrians": cell.pedestrians if cell else None,
        "bicycles": cell.bicycles if cell else None,
        "variant": cell.variant if cell else "",
        "seed": cell.seed if cell else None,
        "cell": task.label,
        "real": cell is None,
        "reused": reused,
        "stats": compute_stats(tracks).to_dict(),
        # the regime describes the traffic: measured on the ground truth where an observation model
        # degraded the tracks (its fragments and jitter would count as encounters and motion)
        "regime": {
            **traffic_regime(truth or tracks).to_dict(),
            "measured_on": "ground truth" if truth else "tracks",
        },
        "models": scores,
    }
