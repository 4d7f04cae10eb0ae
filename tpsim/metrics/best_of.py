"""Best-of-K ADE / FDE (minADE@K, minFDE@K) from K samples of the predicted distribution."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, ClassVar

import numpy as np

from tpsim.datasets.windows import Window
from tpsim.metrics.base import Column, fmt
from tpsim.metrics.displacement import DisplacementMetric, displacement_errors, weighted_score
from tpsim.models.predictors.base import Prediction


class BestOfScore:
    """The ``Metric`` of ``--samples K``: per agent, the sample of least ADE gives minADE; minFDE is
    taken over the samples independently of minADE, as is customary."""

    name: ClassVar[str] = "best_of"
    section: ClassVar[str] = "best_of"
    needs: ClassVar[frozenset[str]] = frozenset({"samples"})

    def __init__(self, pred: int, samples: int = 0) -> None:
        self.samples = samples
        self._metric = DisplacementMetric(pred)

    def columns(self) -> list[Column]:
        return [
            Column("ade", f"minADE@{self.samples} [m]"),
            Column("fde", f"minFDE@{self.samples} [m]"),
        ]

    def update(self, window: Window, prediction: Prediction, draws: np.ndarray | None) -> None:
        if draws is None:
            raise ValueError("best_of needs samples")
        s = window.scored
        err = displacement_errors(draws, window.future[s][None])  # [K, n, pred]
        pick = err.mean(axis=2).argmin(axis=0)
        best = err[pick, np.arange(err.shape[1])]
        best[:, -1] = err[:, :, -1].min(axis=0)
        self._metric.update(best, window.object_type[s], window.extent)

    def compute(self) -> dict[str, dict[str, Any]]:
        return dict(self._metric.compute())

    def summary(self, groups: Mapping[str, Mapping[str, Any]]) -> dict[str, Any]:
        return {
            "samples": self.samples,
            "best_of_wsade": weighted_score({g: v["ade"] for g, v in groups.items()}),
            "best_of_wsfde": weighted_score({g: v["fde"] for g, v in groups.items()}),
        }

    def lines(self, summary: Mapping[str, Any]) -> list[str]:
        return [
            f"Best of {self.samples}: WSADE {fmt(summary['best_of_wsade'])} m, "
            f"WSFDE {fmt(summary['best_of_wsfde'])} m."
        ]
