"""Command-line numbers checked with the config module's ranges: out of range is a usage error (exit
2).

One number type (``tpsim.config.Range``) bounds both scenario keys and flags; typer's own
``min``/``max`` let NaN through (every comparison with NaN is false) and accept ``inf``, so float
flags use ``number(RANGE)`` as their callback; integer flags take ``lo``/``hi`` as typer bounds.
"""

from __future__ import annotations

from collections.abc import Callable

import typer

from tpsim.config import Range
from tpsim.datasets.windows import HORIZON_RANGE
from tpsim.errors import TpsimError
from tpsim.simulators.base import DENSITY_RANGE, DURATION_RANGE, SEED_RANGE

__all__ = [
    "DENSITY_RANGE",
    "DURATION_RANGE",
    "HORIZON_MAX",
    "SAMPLES_MAX",
    "SEED_MAX",
    "SEED_RANGE",
    "THREADS_MAX",
    "number",
]

SEED_MAX = int(SEED_RANGE.hi)
HORIZON_MAX = int(HORIZON_RANGE.hi)  # --obs / --pred: the checkpoint header's bound
THREADS_MAX = 1024  # --threads
SAMPLES_MAX = 1000  # --samples: K futures per agent are held at once


def number(rng: Range) -> Callable[[float | None], float | None]:
    """A typer callback accepting a float inside ``rng`` (finite); None (the flag not given)
    passes."""

    def check(value: float | None) -> float | None:
        if value is None:
            return None
        try:
            rng.check(value, "value")
        except TpsimError:
            raise typer.BadParameter(
                f"{value:g} is not a finite number in {rng.describe()}"
            ) from None
        return value

    return check
