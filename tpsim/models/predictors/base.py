"""The predictor interface every model (physics or learned) implements."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from tpsim.datasets.windows import Scene


@dataclass(frozen=True, eq=False)
class Prediction:
    """Forecast for every agent of a scene.

    ``mean`` ``[N, pred, 2]`` metres, world frame (NaN for agents not in the last observed
    frame); ``gaussian`` ``[N, pred, 5]`` = (mu_x, mu_y, sigma_x, sigma_y, rho) per step when
    the model gives a distribution, else ``None``.
    """

    mean: np.ndarray
    gaussian: np.ndarray | None = None


class Predictor(ABC):
    """Forecasts positions from observed frames; stateless between calls."""

    name: str = "predictor"

    @abstractmethod
    def predict(self, scene: Scene, pred: int) -> Prediction:
        """Forecast ``pred`` steps (``scene.frame_dt`` apart) for the agents of ``scene``."""

    def predict_batch(self, scenes: Sequence[Scene], pred: int) -> list[Prediction]:
        """Forecast several scenes; learned models override this to batch on tensors."""
        return [self.predict(s, pred) for s in scenes]

    def sample(self, scene: Scene, pred: int, k: int, rng: np.random.Generator) -> np.ndarray:
        """``[k, N, pred, 2]`` futures drawn from the predicted distribution.

        The default draws one standard-normal pair per trajectory and applies it to every
        step's Gaussian, giving coherent paths (errors of a motion model grow along a path
        rather than jumping between steps); a model without a distribution returns its mean
        ``k`` times.
        """
        return self.sample_prediction(self.predict(scene, pred), scene, pred, k, rng)

    def sample_prediction(
        self, prediction: Prediction, scene: Scene, pred: int, k: int, rng: np.random.Generator
    ) -> np.ndarray:
        """``sample`` given this predictor's ``prediction`` of ``scene`` (``evaluate`` has it from a
        batch): the same draws without forecasting again where the samples come from the prediction
        alone; a subclass that overrides ``sample`` is asked ``sample`` instead."""
        if type(self).sample is not Predictor.sample:
            return self.sample(scene, pred, k, rng)
        if prediction.gaussian is None:
            return np.broadcast_to(prediction.mean, (k, *prediction.mean.shape)).copy()
        return sample_gaussian(prediction.gaussian, k, rng)


def sample_gaussian(
    g: np.ndarray, k: int, rng: np.random.Generator, coherent: bool = True
) -> np.ndarray:
    """``[k, N, P, 2]`` samples of the bivariate Gaussians ``g`` ``[N, P, 5]`` (mu, sigma, rho).

    ``coherent`` shares one standard-normal draw across the ``P`` steps of a trajectory;
    otherwise every step is drawn independently.
    """
    mu, sx, sy, rho = g[..., :2], g[..., 2], g[..., 3], g[..., 4]
    shape = (k, *g.shape[:-2], 1, 2) if coherent else (k, *g.shape[:-1], 2)
    z = np.broadcast_to(rng.standard_normal(shape), (k, *g.shape[:-1], 2))
    x = sx * z[..., 0]
    y = sy * (rho * z[..., 0] + np.sqrt(np.clip(1 - rho**2, 0.0, 1.0)) * z[..., 1])
    return mu + np.stack([x, y], axis=-1)
