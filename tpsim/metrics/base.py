"""The ``Metric`` protocol: what a score needs, what it outputs per agent group, how it aggregates.

``evaluate_windows`` makes one instance per registered metric (``tpsim.metrics.registry``), feeds
it every window with its prediction, and builds the report (table columns, JSON, Markdown lines)
from what the metrics declare here, so a report names no metric by hand.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar, Protocol

import numpy as np

from tpsim.datasets.windows import Window
from tpsim.models.predictors.base import Prediction

MAIN_SECTION = "groups"  # a metric whose section is this one adds its values to the main groups
NEEDS = frozenset({"mean", "samples"})  # the predicted means; K draws per window (``--samples``)


@dataclass(frozen=True)
class Column:
    """One table column: the value ``key`` of a metric's per-group output, its header and digits
    (``None``: an integer count, printed as is)."""

    key: str
    header: str
    digits: int | None = 3


class Metric(Protocol):
    """A streaming score over windows: ``update`` per window, ``compute`` and ``summary`` at the
    end.

    ``needs`` declares what ``update`` reads: ``"mean"`` (``prediction.mean``) and/or
    ``"samples"`` (``draws`` ``[K, n_scored, pred, 2]``, drawn once per window and shared by every
    metric; a metric that needs samples is left out when ``samples == 0``). ``compute`` returns
    plain numbers per agent group (``tpsim.metrics.displacement.GROUPS``: vehicle, pedestrian,
    bicycle, total) under the report's ``section``; ``summary`` aggregates them over the groups
    (top-level JSON keys, e.g. the challenge's weighted sums).
    """

    name: ClassVar[str]
    section: ClassVar[str]
    needs: ClassVar[frozenset[str]]

    def columns(self) -> list[Column]:
        """The table columns, in order (a subset of ``compute``'s keys)."""
        ...

    def update(self, window: Window, prediction: Prediction, draws: np.ndarray | None) -> None:
        """Add one window's scored agents (``window.scored``)."""
        ...

    def compute(self) -> dict[str, dict[str, Any]]:
        """``{group: {key: value}}``: NaN where a group has no scored agent."""
        ...

    def summary(self, groups: Mapping[str, Mapping[str, Any]]) -> dict[str, Any]:
        """Numbers over the groups of ``compute``'s output (``{}`` when there are none)."""
        ...

    def lines(self, summary: Mapping[str, Any]) -> list[str]:
        """Markdown lines under the table (``[]`` when there are none)."""
        ...


def fmt(v: float | None, digits: int | None = 3) -> str:
    """A table cell: ``-`` for a missing value (NaN or None), ``digits`` decimals (``None``: as
    is)."""
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    return str(v) if digits is None else f"{v:.{digits}f}"


@dataclass
class MetricOutput:
    """What one metric produced on one evaluation: its instance, groups and summary."""

    metric: Metric
    groups: dict[str, dict[str, Any]]
    summary: dict[str, Any]
