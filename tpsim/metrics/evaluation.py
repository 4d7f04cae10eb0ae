"""Run a predictor over windows and score it: the one scoring code path of tpsim."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from tpsim.datasets.windows import Window, cut_windows
from tpsim.format.tracks import CATEGORY_NAMES, CHALLENGE_WEIGHTS, Tracks
from tpsim.metrics.base import MAIN_SECTION, Column, MetricOutput, fmt
from tpsim.metrics.displacement import GROUPS
from tpsim.metrics.registry import make_metrics
from tpsim.models.predictors.base import Prediction, Predictor

NORMALISATION_NOTE = (
    "normalised = metres / extent, extent = larger side of the bounding box of all scored agents "
    "(types 1-4) of the window's source file (each one-minute file is scaled isometrically into "
    "the unit square, as the paper's 'isometrically normalized' sequences)"
)


@dataclass
class EvalReport:
    """Scores of one model on one set of windows: one ``MetricOutput`` per metric, in report order.

    ``groups[g]`` holds the main section's values (``ade, fde, ade_norm, fde_norm, count,
    per_step`` and those of any other metric of section ``groups``) for g in vehicle, pedestrian,
    bicycle, total; ``best_of`` the same for best-of-K samples (``samples > 0``).
    """

    model: str
    obs: int
    pred: int
    windows: int
    sources: int
    outputs: list[MetricOutput]
    samples: int = 0
    meta: dict[str, Any] = field(default_factory=dict)

    def section(self, name: str) -> dict[str, dict[str, Any]] | None:
        """The per-group values of every metric of section ``name`` (``None`` when none ran)."""
        parts = [o.groups for o in self.outputs if o.metric.section == name]
        if not parts:
            return None
        return {g: {k: v for p in parts for k, v in p.get(g, {}).items()} for g in GROUPS}

    @property
    def groups(self) -> dict[str, dict[str, Any]]:
        return self.section(MAIN_SECTION) or {g: {} for g in GROUPS}

    @property
    def best_of(self) -> dict[str, dict[str, Any]] | None:
        return self.section("best_of")

    @property
    def summary(self) -> dict[str, Any]:
        """Every metric's aggregate numbers (``wsade``, ``wsfde``, ...), one dict."""
        return {k: v for o in self.outputs for k, v in o.summary.items()}

    @property
    def wsade(self) -> float:
        return float(self.summary["wsade"])

    @property
    def wsfde(self) -> float:
        return float(self.summary["wsfde"])

    @property
    def per_step(self) -> dict[str, list[float]]:
        """Mean error [m] at each predicted step (0.5 s ... pred * 0.5 s), per group."""
        return {g: v["per_step"] for g, v in self.groups.items()}

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready (NaN becomes ``None``), deterministic (no timings)."""
        return _no_nan(self._dict())

    def _dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {
            "model": self.model,
            "obs": self.obs,
            "pred": self.pred,
            "windows": self.windows,
            "sources": self.sources,
            "normalisation": NORMALISATION_NOTE,
            **self.meta,
        }
        for name in dict.fromkeys(o.metric.section for o in self.outputs):
            d[name] = self.section(name)
        d.update(self.summary)
        return d

    def _columns(self) -> list[tuple[str, Column]]:
        return [(o.metric.section, c) for o in self.outputs for c in o.metric.columns()]

    def rows(self) -> list[list[str]]:
        """Table rows: group, then every metric's columns (ADE, FDE, ADE norm, FDE norm, agents,
        ...)."""
        sections = {name: self.section(name) or {} for name, _ in self._columns()}
        return [
            [g] + [fmt(sections[name][g].get(c.key), c.digits) for name, c in self._columns()]
            for g in GROUPS
        ]

    def header(self) -> list[str]:
        return ["category"] + [c.header for _, c in self._columns()]

    def to_markdown(self) -> str:
        """A Markdown table with each metric's summary lines (WSADE / WSFDE, ...) underneath."""
        lines = [
            f"# {self.model}: obs {self.obs} / pred {self.pred} frames ({self.obs / 2:g} s / "
            f"{self.pred / 2:g} s)",
            "",
            f"{self.windows} windows from {self.sources} files.",
            "",
            "| " + " | ".join(self.header()) + " |",
            "|" + "---|" * len(self.header()),
        ]
        lines += ["| " + " | ".join(r) + " |" for r in self.rows()]
        lines.append("")
        for o in self.outputs:
            lines += o.metric.lines(o.summary)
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


def evaluate_windows(
    predictor: Predictor,
    windows: Sequence[Window],
    samples: int = 0,
    seed: int = 0,
    progress: bool = False,
    batch_size: int = 1024,
    predictions: list[Prediction] | None = None,
    metrics: list[str] | None = None,
) -> EvalReport:
    """Score ``predictor`` on the scored agents of ``windows`` (all with the same obs / pred).

    Every registered metric (``tpsim.metrics.registry.METRICS``, or those named in ``metrics``)
    sees every window; with ``samples = K > 0`` each window also gets K draws of
    ``predictor.sample_prediction`` (best-of-K ADE / FDE). When ``predictions`` is a list, the
    predictions are appended to it (for export). ``batch_size`` windows go to each
    ``predict_batch`` call (a learned model packs them into forward calls by size).
    """
    if not windows:
        raise ValueError("no windows to evaluate")
    obs, pred = windows[0].obs, windows[0].pred
    active = make_metrics(pred, samples, metrics)
    draw = samples > 0 and any("samples" in m.needs for m in active)
    rng = np.random.default_rng(seed)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(
            total=len(windows), desc=f"evaluate {predictor.name}", unit="window", leave=False
        )
    for lo in range(0, len(windows), batch_size):
        chunk = windows[lo : lo + batch_size]
        scenes = [w.scene() for w in chunk]
        preds = predictor.predict_batch(scenes, pred)
        for w, scene, p in zip(chunk, scenes, preds, strict=True):
            # [K, n_scored, pred, 2], drawn once per window in window order (a seed replays them)
            draws = (
                predictor.sample_prediction(p, scene, pred, samples, rng)[:, w.scored]
                if draw
                else None
            )
            for m in active:
                m.update(w, p, draws)
        if predictions is not None:
            predictions.extend(preds)
        if bar is not None:
            bar.update(len(chunk))
    if bar is not None:
        bar.close()
    outputs = []
    for m in active:
        groups = m.compute()
        outputs.append(MetricOutput(m, groups, m.summary(groups)))
    return EvalReport(
        model=predictor.name,
        obs=obs,
        pred=pred,
        windows=len(windows),
        sources=len({w.source for w in windows}),
        outputs=outputs,
        samples=samples,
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


def predictions_to_tracks(
    windows: Sequence[Window], predictions: Sequence[Prediction]
) -> list[Tracks]:
    """Predictions of the scored agents in the ApolloScape result layout, one ``Tracks`` per source
    file.

    Frame ids continue the window's (start + obs + step), so a result file lines up with the
    file it was predicted from.
    """
    by_source: dict[str, list[dict[str, np.ndarray]]] = {}
    for w, p in zip(windows, predictions, strict=True):
        s = np.nonzero(w.scored)[0]
        steps = np.arange(w.pred)
        n = len(s)
        by_source.setdefault(w.source, []).append(
            {
                "frame": np.repeat(w.start_frame + w.obs + steps[None], n, axis=0).ravel(),
                "object_id": np.repeat(w.object_id[s], w.pred),
                "object_type": np.repeat(w.object_type[s], w.pred),
                "x": p.mean[s, :, 0].ravel(),
                "y": p.mean[s, :, 1].ravel(),
            }
        )
    out = []
    for source, parts in by_source.items():
        cols: dict[str, Any] = {k: np.concatenate([q[k] for q in parts]) for k in parts[0]}
        out.append(Tracks.from_columns(**cols, source=source))
    return out
