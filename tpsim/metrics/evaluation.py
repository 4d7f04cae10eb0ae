"""Run a predictor over windows and score it: the one scoring code path of tpsim."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from tpsim.datasets.windows import Window, cut_windows
from tpsim.format.tracks import CATEGORY_NAMES, CHALLENGE_WEIGHTS, Tracks
from tpsim.metrics.displacement import (
    GROUPS,
    DisplacementMetric,
    displacement_errors,
    weighted_score,
)
from tpsim.models.base import Prediction, Predictor

NORMALISATION_NOTE = (
    "normalised = metres / extent, extent = larger side of the bounding box of all scored agents "
    "(types 1-4) of the window's source file (each one-minute file is scaled isometrically into "
    "the unit square, as the paper's 'isometrically normalized' sequences)"
)


@dataclass
class EvalReport:
    """Scores of one model on one set of windows.

    ``groups[g]`` holds ``ade, fde, ade_norm, fde_norm, count, per_step`` for g in vehicle,
    pedestrian, bicycle, total; ``best_of`` the same for best-of-K samples (``samples > 0``).
    """

    model: str
    obs: int
    pred: int
    windows: int
    sources: int
    groups: dict[str, dict[str, Any]]
    samples: int = 0
    best_of: dict[str, dict[str, Any]] | None = None
    meta: dict[str, Any] = field(default_factory=dict)

    @property
    def wsade(self) -> float:
        return weighted_score({g: v["ade"] for g, v in self.groups.items()})

    @property
    def wsfde(self) -> float:
        return weighted_score({g: v["fde"] for g, v in self.groups.items()})

    @property
    def per_step(self) -> dict[str, list[float]]:
        """Mean error [m] at each predicted step (0.5 s ... pred * 0.5 s), per group."""
        return {g: v["per_step"] for g, v in self.groups.items()}

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready (NaN becomes ``None``), deterministic (no timings)."""
        return _no_nan(self._dict())

    def _dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {
            "model": self.model, "obs": self.obs, "pred": self.pred, "windows": self.windows,
            "sources": self.sources, "groups": self.groups,
            "wsade": self.wsade, "wsfde": self.wsfde,
            "wsade_norm": weighted_score({g: v["ade_norm"] for g, v in self.groups.items()}),
            "wsfde_norm": weighted_score({g: v["fde_norm"] for g, v in self.groups.items()}),
            "normalisation": NORMALISATION_NOTE, **self.meta,
        }
        if self.best_of is not None:
            d["samples"] = self.samples
            d["best_of"] = self.best_of
            d["best_of_wsade"] = weighted_score({g: v["ade"] for g, v in self.best_of.items()})
            d["best_of_wsfde"] = weighted_score({g: v["fde"] for g, v in self.best_of.items()})
        return d

    def rows(self) -> list[list[str]]:
        """Table rows: group, ADE, FDE, ADE norm, FDE norm, agents (+ best-of-K columns)."""
        out = []
        for g in GROUPS:
            v = self.groups[g]
            row = [g, _f(v["ade"]), _f(v["fde"]), _f(v["ade_norm"], 4), _f(v["fde_norm"], 4), str(v["count"])]
            if self.best_of is not None:
                row += [_f(self.best_of[g]["ade"]), _f(self.best_of[g]["fde"])]
            out.append(row)
        return out

    def header(self) -> list[str]:
        h = ["category", "ADE [m]", "FDE [m]", "ADE [norm]", "FDE [norm]", "agents"]
        if self.best_of is not None:
            h += [f"minADE@{self.samples} [m]", f"minFDE@{self.samples} [m]"]
        return h

    def to_markdown(self) -> str:
        """A Markdown table with WSADE / WSFDE underneath."""
        lines = [
            f"# {self.model}: obs {self.obs} / pred {self.pred} frames ({self.obs / 2:g} s / {self.pred / 2:g} s)",
            "",
            f"{self.windows} windows from {self.sources} files.",
            "",
            "| " + " | ".join(self.header()) + " |",
            "|" + "---|" * len(self.header()),
        ]
        lines += ["| " + " | ".join(r) + " |" for r in self.rows()]
        d = self._dict()
        lines += [
            "",
            f"WSADE {_f(self.wsade)} m, WSFDE {_f(self.wsfde)} m "
            f"(normalised: {_f(d['wsade_norm'], 4)}, {_f(d['wsfde_norm'], 4)}).",
        ]
        if self.best_of is not None:
            lines.append(f"Best of {self.samples}: WSADE {_f(d['best_of_wsade'])} m, WSFDE {_f(d['best_of_wsfde'])} m.")
        weights = ", ".join(f"{CATEGORY_NAMES[c]} {w:.2f}" for c, w in CHALLENGE_WEIGHTS.items())
        lines += ["", f"Weights: {weights}. Units: {NORMALISATION_NOTE}.", ""]
        return "\n".join(lines)


def _no_nan(value: Any) -> Any:
    if isinstance(value, float) and math.isnan(value):
        return None
    if isinstance(value, dict):
        return {k: _no_nan(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_no_nan(v) for v in value]
    return value


def _f(v: float | None, digits: int = 3) -> str:
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{digits}f}"


def evaluate_windows(
    predictor: Predictor,
    windows: Sequence[Window],
    samples: int = 0,
    seed: int = 0,
    progress: bool = False,
    batch_size: int = 1024,
    predictions: list[Prediction] | None = None,
) -> EvalReport:
    """Score ``predictor`` on the scored agents of ``windows`` (all with the same obs / pred).

    With ``samples = K > 0`` also best-of-K ADE / FDE from ``predictor.sample``. When
    ``predictions`` is a list, the predictions are appended to it (for export). ``batch_size``
    windows go to each ``predict_batch`` call (a learned model packs them into forward calls by size).
    """
    if not windows:
        raise ValueError("no windows to evaluate")
    obs, pred = windows[0].obs, windows[0].pred
    metric = DisplacementMetric(pred)
    best = DisplacementMetric(pred) if samples > 0 else None
    rng = np.random.default_rng(seed)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(windows), desc=f"evaluate {predictor.name}", unit="window", leave=False)
    for lo in range(0, len(windows), batch_size):
        chunk = windows[lo:lo + batch_size]
        scenes = [w.scene() for w in chunk]
        preds = predictor.predict_batch(scenes, pred)
        for w, scene, p in zip(chunk, scenes, preds, strict=True):
            s = w.scored
            metric.update(displacement_errors(p.mean[s], w.future[s]), w.object_type[s], w.extent)
            if best is not None:
                draws = predictor.sample_prediction(p, scene, pred, samples, rng)[:, s]  # [K, n, pred, 2]
                err = displacement_errors(draws, w.future[s][None])  # [K, n, pred]
                pick = err.mean(axis=2).argmin(axis=0)
                best_err = err[pick, np.arange(err.shape[1])]
                # minFDE is taken over samples independently of minADE, as is customary
                best_err[:, -1] = err[:, :, -1].min(axis=0)
                best.update(best_err, w.object_type[s], w.extent)
        if predictions is not None:
            predictions.extend(preds)
        if bar is not None:
            bar.update(len(chunk))
    if bar is not None:
        bar.close()
    return EvalReport(
        model=predictor.name, obs=obs, pred=pred, windows=len(windows),
        sources=len({w.source for w in windows}), groups=metric.compute(), samples=samples,
        best_of=best.compute() if best is not None else None,
    )


def evaluate_tracks(
    predictor: Predictor,
    tracks: Sequence[Tracks],
    obs: int = 4,
    pred: int = 6,
    **kwargs: Any,
) -> EvalReport:
    """Cut evaluation windows (stride ``pred``) from every file and score ``predictor`` on them."""
    windows = [w for t in tracks for w in cut_windows(t, obs, pred)]
    if not windows:
        raise ValueError(f"no window of {obs}+{pred} frames with a scored agent in the data")
    return evaluate_windows(predictor, windows, **kwargs)


def predictions_to_tracks(windows: Sequence[Window], predictions: Sequence[Prediction]) -> list[Tracks]:
    """Predictions of the scored agents in the ApolloScape result layout, one ``Tracks`` per source file.

    Frame ids continue the window's (start + obs + step), so a result file lines up with the
    file it was predicted from.
    """
    by_source: dict[str, list[dict[str, np.ndarray]]] = {}
    for w, p in zip(windows, predictions, strict=True):
        s = np.nonzero(w.scored)[0]
        steps = np.arange(w.pred)
        n = len(s)
        by_source.setdefault(w.source, []).append({
            "frame": np.repeat(w.start_frame + w.obs + steps[None], n, axis=0).ravel(),
            "object_id": np.repeat(w.object_id[s], w.pred),
            "object_type": np.repeat(w.object_type[s], w.pred),
            "x": p.mean[s, :, 0].ravel(),
            "y": p.mean[s, :, 1].ravel(),
        })
    out = []
    for source, parts in by_source.items():
        cols = {k: np.concatenate([q[k] for q in parts]) for k in parts[0]}
        out.append(Tracks.from_columns(**cols, source=source))
    return out
