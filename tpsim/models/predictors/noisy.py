"""``NoisyPredictor``: another predictor's means plus Gaussian position noise, a controlled rung
of worse prediction for closed-loop ladders (``cv+noise0.5`` = CV with 0.5 m noise)."""

from __future__ import annotations

import re

import numpy as np

from tpsim.datasets.windows import Scene
from tpsim.errors import TpsimError
from tpsim.models.predictors.base import Prediction, Predictor

_SPEC = re.compile(r"^(?P<base>.+)\+noise(?P<sigma>\d+(\.\d*)?)$")


class NoisyPredictor(Predictor):
    """Adds independent ``N(0, sigma^2)`` noise [m] to each axis of every predicted point of
    ``base``; the generator is reseeded per episode (``reseed``) so episodes are reproducible
    in any order. Gaussians, if any, are dropped (they would no longer describe the error)."""

    def __init__(self, base: Predictor, sigma: float, seed: int = 0) -> None:
        if not np.isfinite(sigma) or sigma < 0:
            raise TpsimError(f"noise sigma must be a finite number >= 0 (got {sigma})")
        self.base, self.sigma = base, float(sigma)
        self.name = f"{base.name}+noise{sigma:g}"
        self.reseed(seed)

    def reseed(self, seed: int) -> None:
        """Restart the noise stream from ``seed``."""
        self._rng = np.random.default_rng([seed, 0x5EED])

    def predict(self, scene: Scene, pred: int) -> Prediction:
        mean = self.base.predict(scene, pred).mean
        return Prediction(mean=mean + self._rng.normal(0.0, self.sigma, size=mean.shape))


def parse_noisy(spec: str) -> tuple[str, float] | None:
    """``("cv", 0.5)`` for ``"cv+noise0.5"``; ``None`` when ``spec`` names no noise."""
    m = _SPEC.match(spec)
    return (m["base"], float(m["sigma"])) if m else None
