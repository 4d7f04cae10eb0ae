"""Range checks for command-line numbers: a value out of range is a usage error (exit 2), never a crash.

typer's ``min``/``max`` let NaN through (every comparison with NaN is false) and accept ``inf``,
so float flags use ``number(lo, hi)`` as their callback; integer flags use typer's own bounds.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import typer

SEED_MAX = 2**31 - 1  # SUMO's --seed is a C int
DENSITY_MAX = 20.0  # x the scenario's demand; beyond it SUMO's insertion queue grows without bound
DURATION_MAX = 24 * 3600.0  # [s] one simulated day


def number(lo: float, hi: float, *, lo_open: bool = False) -> Callable[[float | None], float | None]:
    """A typer callback accepting a finite float in ``[lo, hi]`` (``(lo, hi]`` when ``lo_open``); None passes."""

    def check(value: float | None) -> float | None:
        if value is None:
            return None
        below = value <= lo if lo_open else value < lo
        if not math.isfinite(value) or below or value > hi:
            left = "(" if lo_open else "["
            raise typer.BadParameter(f"{value:g} is not a finite number in {left}{lo:g}, {hi:g}]")
        return value

    return check
