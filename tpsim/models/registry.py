"""Predictors by name (``--model cv``) or by checkpoint path (``--model runs/x/model.pt``)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from tpsim.errors import TpsimError
from tpsim.models.base import Predictor
from tpsim.models.physics import ConstantVelocity, KalmanCV, StandStill

# name -> factory(obs, pred); learned models resolve to checkpoints (see _learned below).
_PHYSICS: dict[str, Callable[[int, int], Predictor]] = {
    "still": lambda obs, pred: StandStill(),
    "cv": lambda obs, pred: ConstantVelocity(window=False),
    "cv-window": lambda obs, pred: ConstantVelocity(window=True),
    "kalman": lambda obs, pred: KalmanCV(),
}


def available_predictors() -> list[str]:
    """Names ``make_predictor`` accepts besides checkpoint paths."""
    return sorted(_PHYSICS)


def make_predictor(spec: str, obs: int = 4, pred: int = 6) -> Predictor:
    """A predictor from a registered name or a checkpoint path."""
    if spec in _PHYSICS:
        return _PHYSICS[spec](obs, pred)
    if Path(spec).suffix in (".pt", ".safetensors") or Path(spec).exists():
        raise TpsimError(f"{spec}: checkpoints are not supported yet")
    raise TpsimError(f"unknown model {spec!r} (known: {', '.join(available_predictors())}, or a checkpoint path)")
