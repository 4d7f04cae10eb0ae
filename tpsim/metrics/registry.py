"""Every metric of ``tpsim evaluate`` by name: one line per metric, in report order.

A factory takes ``(pred, samples)`` and returns a ``tpsim.metrics.base.Metric``; its columns
join the report table in this order, its outputs the JSON. ``register_metric`` adds one from
outside the package (a test can instead ``monkeypatch.setitem(METRICS, name, factory)``).
"""

from __future__ import annotations

from collections.abc import Callable

from tpsim.metrics.base import NEEDS, Metric
from tpsim.metrics.best_of import BestOfScore
from tpsim.metrics.displacement import DisplacementScore

MetricFactory = Callable[[int, int], Metric]

METRICS: dict[str, MetricFactory] = {
    "displacement": DisplacementScore,  # ADE / FDE per category, WSADE / WSFDE
    "best_of": BestOfScore,  # minADE@K / minFDE@K (only with samples > 0)
}


def register_metric(name: str, factory: MetricFactory) -> None:
    """Add a metric under a new ``name`` (a ``ValueError`` if the name is taken)."""
    if name in METRICS:
        raise ValueError(f"metric {name!r} is already registered")
    METRICS[name] = factory


def make_metrics(pred: int, samples: int = 0, names: list[str] | None = None) -> list[Metric]:
    """The registered metrics (or those ``names``) for ``pred`` predicted steps and ``samples``
    draws, less those that need samples when ``samples == 0``."""
    out = []
    for name in names if names is not None else list(METRICS):
        if name not in METRICS:
            raise ValueError(f"unknown metric {name!r}; known: {', '.join(METRICS)}")
        metric = METRICS[name](pred, samples)
        unknown = sorted(set(metric.needs) - NEEDS)
        if unknown:
            raise ValueError(
                f"metric {name!r} needs {', '.join(unknown)}; a metric can need "
                f"{', '.join(sorted(NEEDS))}"
            )
        if "samples" in metric.needs and samples <= 0:
            continue
        out.append(metric)
    return out
