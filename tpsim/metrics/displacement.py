"""ADE / FDE per category and the ApolloScape challenge's weighted sums (WSADE / WSFDE)."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any, ClassVar

import numpy as np

from tpsim.datasets.windows import Window
from tpsim.format.tracks import CATEGORY_NAMES, CHALLENGE_WEIGHTS, Category, category_of
from tpsim.metrics.base import MAIN_SECTION, Column, fmt
from tpsim.models.predictors.base import Prediction

SCORED = (Category.VEHICLE, Category.PEDESTRIAN, Category.BICYCLE)
CATEGORY_WEIGHTS = (
    CHALLENGE_WEIGHTS  # the challenge's weights (defined once, in tpsim.format.tracks)
)
WEIGHTS_TEXT = " + ".join(f"{w:.2f} {CATEGORY_NAMES[c]}" for c, w in CHALLENGE_WEIGHTS.items())
GROUPS = ("vehicle", "pedestrian", "bicycle", "total")


def displacement_errors(pred: np.ndarray, truth: np.ndarray) -> np.ndarray:
    """``[N, P]`` Euclidean distance [m] between predicted and true positions ``[N, P, 2]``."""
    return np.linalg.norm(np.asarray(pred) - np.asarray(truth), axis=-1)


def group_masks(object_type: np.ndarray) -> dict[str, np.ndarray]:
    """``{group: [N] bool}`` of agents with ApolloScape types ``object_type`` ``[N]``, for each of
    ``GROUPS`` (``total``: every scored class), so a per-group metric sums over the same agents."""
    cats = category_of(object_type)
    out = {GROUPS[int(c)]: cats == c for c in SCORED}
    out["total"] = np.isin(cats, SCORED)
    return out


def weighted_score(per_category: dict[str, float]) -> float:
    """The challenge's weighted sum (``CHALLENGE_WEIGHTS``: 0.20 vehicle + 0.58 pedestrian + 0.22
    bicycle).

    Categories with no scored agent (NaN) are left out and the remaining weights rescaled to
    sum to 1, so data without pedestrians (a highway) still gets a score; on data with all
    three classes this is exactly the challenge's formula.
    """
    num = den = 0.0
    for cat, w in CATEGORY_WEIGHTS.items():
        v = per_category.get(GROUPS[int(cat)], math.nan)
        if not math.isnan(v):
            num += w * v
            den += w
    return num / den if den else math.nan


class DisplacementMetric:
    """Streaming ADE / FDE: ``update`` per batch of scored agents, ``compute`` at the end.

    ADE of a category is the mean displacement over every predicted point of its scored
    agents; FDE the mean over their last points. Errors divided by ``scale`` (one per agent)
    give the normalised columns.
    """

    def __init__(self, pred: int) -> None:
        self.pred = pred
        self._sum = np.zeros((4, pred))  # per group, per step [m]
        self._sum_norm = np.zeros((4, pred))
        self._count = np.zeros(4, dtype=np.int64)

    def update(
        self, errors: np.ndarray, object_type: np.ndarray, scale: np.ndarray | float = 1.0
    ) -> None:
        """Add ``errors`` ``[N, pred]`` [m] of agents with ApolloScape types ``[N]``."""
        errors = np.asarray(errors, dtype=np.float64)
        if errors.size == 0:
            return
        if errors.shape[1] != self.pred:
            raise ValueError(f"errors have {errors.shape[1]} steps, metric expects {self.pred}")
        norm = (
            errors / np.broadcast_to(np.asarray(scale, dtype=np.float64), (len(errors),))[:, None]
        )
        for g, sel in enumerate(group_masks(object_type).values()):
            self._sum[g] += errors[sel].sum(axis=0)
            self._sum_norm[g] += norm[sel].sum(axis=0)
            self._count[g] += int(sel.sum())

    def compute(self) -> dict[str, dict[str, Any]]:
        """``{group: {ade, fde, ade_norm, fde_norm, count, per_step}}`` for vehicle, pedestrian,
        bicycle, total (floats [m], count an int, per_step a list of floats)."""
        out = {}
        for g, name in enumerate(GROUPS):
            n = self._count[g]
            per_step = self._sum[g] / n if n else np.full(self.pred, math.nan)
            per_step_norm = self._sum_norm[g] / n if n else np.full(self.pred, math.nan)
            out[name] = {
                "ade": float(per_step.mean()),
                "fde": float(per_step[-1]),
                "ade_norm": float(per_step_norm.mean()),
                "fde_norm": float(per_step_norm[-1]),
                "count": int(n),
                "per_step": [float(v) for v in per_step],
            }
        return out


class DisplacementScore:
    """The ``Metric`` of the report's main columns: ADE / FDE per category in metres and normalised
    by the window's extent, the agent count, per-step errors, and WSADE / WSFDE over categories."""

    name: ClassVar[str] = "displacement"
    section: ClassVar[str] = MAIN_SECTION
    needs: ClassVar[frozenset[str]] = frozenset({"mean"})

    def __init__(self, pred: int, samples: int = 0) -> None:
        self._metric = DisplacementMetric(pred)

    def columns(self) -> list[Column]:
        return [
            Column("ade", "ADE [m]"),
            Column("fde", "FDE [m]"),
            Column("ade_norm", "ADE [norm]", 4),
            Column("fde_norm", "FDE [norm]", 4),
            Column("count", "agents", None),
        ]

    def update(self, window: Window, prediction: Prediction, draws: np.ndarray | None) -> None:
        s = window.scored
        self._metric.update(
            displacement_errors(prediction.mean[s], window.future[s]),
            window.object_type[s],
            window.extent,
        )

    def compute(self) -> dict[str, dict[str, Any]]:
        return dict(self._metric.compute())

    def summary(self, groups: Mapping[str, Mapping[str, Any]]) -> dict[str, Any]:
        return {
            f"ws{k}": weighted_score({g: v[k] for g, v in groups.items()})
            for k in ("ade", "fde", "ade_norm", "fde_norm")
        }

    def lines(self, summary: Mapping[str, Any]) -> list[str]:
        return [
            f"WSADE {fmt(summary['wsade'])} m, WSFDE {fmt(summary['wsfde'])} m "
            f"(normalised: {fmt(summary['wsade_norm'], 4)}, {fmt(summary['wsfde_norm'], 4)})."
        ]
