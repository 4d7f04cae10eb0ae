"""``LearnedPredictor``: any ``StepModel`` behind the ``Predictor`` interface."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import torch

from tpsim.datasets.windows import Scene
from tpsim.models.networks.core import StepModel
from tpsim.models.networks.graph import Graph, graph_of_scenes
from tpsim.models.predictors.base import Prediction, Predictor

BATCH_ROWS = 2048  # padded agent rows per forward call: large products, states that stay in cache


def size_batches(sizes: Sequence[int], rows: int) -> list[list[int]]:
    """Indices of ``sizes`` (agents per scene) in batches sorted by size, each padding to at most
    ``rows`` rows (``len(batch) * max(size)``; a scene larger than that alone)."""
    order = np.argsort(np.asarray(sizes), kind="stable")
    out: list[list[int]] = []
    for i in order.tolist():
        if out and (len(out[-1]) + 1) * max(sizes[i], 1) <= rows:
            out[-1].append(i)
        else:
            out.append([i])
    return out


class LearnedPredictor(Predictor):
    """Predicts by rolling the model forward on its own means.

    ``sampling="path"`` (default) draws one standard-normal pair per agent and sample and maps it
    through every step's Gaussian: the models are trained with the NLL of each step around their
    own mean rollout, so those Gaussians are the marginals of the whole path and each sample is a
    smooth path. ``"autoregressive"`` draws each step and feeds the draw back; with these
    marginal sigmas the noise is integrated twice and the spread explodes (see the README).
    """

    def __init__(
        self,
        model: StepModel,
        header: dict[str, Any] | None = None,
        name: str | None = None,
        sampling: str = "path",
    ) -> None:
        if sampling not in ("path", "autoregressive"):
            raise ValueError(f"sampling must be 'path' or 'autoregressive', not {sampling!r}")
        self.sampling = sampling
        self.model = model.eval()
        self.header = header or {}
        self.name = name or self.header.get("name") or model.kind

    def _run(
        self, g: Graph, pred: int, generator: torch.Generator | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        with torch.inference_mode():  # cheaper per operation than no_grad: no version counters
            gauss_t, path_t = self.model.rollout(g, pred, generator=generator)
        gauss, path = (
            gauss_t.double().numpy(),
            path_t.double().numpy(),
        )  # [B, N, pred, 5], [B, N, pred, 2]
        gauss[..., :2] += g.origin[:, None, None, :]
        path += g.origin[:, None, None, :]
        gone = ~g.current.numpy()
        gauss[gone] = np.nan
        path[gone] = np.nan
        return gauss, path

    def predict_batch(self, scenes: Sequence[Scene], pred: int) -> list[Prediction]:
        """Forecast ``scenes`` in forward calls of up to ``BATCH_ROWS`` padded agent rows, scenes of
        similar sizes together (sorted by agent count: little padding), returned in their order."""
        if not scenes:
            return []
        res: list[Prediction | None] = [None] * len(scenes)
        for chunk in size_batches([s.n_agents for s in scenes], BATCH_ROWS):
            batch = [scenes[i] for i in chunk]
            gauss, _ = self._run(graph_of_scenes(batch, self.model.radius()), pred)
            for b, (i, s) in enumerate(zip(chunk, batch, strict=True)):
                g = gauss[b, : s.n_agents]
                res[i] = Prediction(mean=g[..., :2].copy(), gaussian=g.copy())
        return res  # type: ignore[return-value]

    def predict(self, scene: Scene, pred: int) -> Prediction:
        return self.predict_batch([scene], pred)[0]

    def sample(self, scene: Scene, pred: int, k: int, rng: np.random.Generator) -> np.ndarray:
        """``[k, N, pred, 2]`` futures (NaN for agents not current); see the class docstring."""
        if self.sampling == "autoregressive":
            g = graph_of_scenes([scene], self.model.radius()).repeat(k)
            gen = torch.Generator().manual_seed(int(rng.integers(0, 2**62)))
            _, path = self._run(g, pred, generator=gen)
            return path[:, : scene.n_agents]
        return self.sample_prediction(self.predict(scene, pred), scene, pred, k, rng)

    def sample_prediction(
        self, prediction: Prediction, scene: Scene, pred: int, k: int, rng: np.random.Generator
    ) -> np.ndarray:
        """``sample`` given this predictor's ``prediction`` of ``scene`` (reused by path
        sampling)."""
        if self.sampling == "autoregressive":
            return self.sample(scene, pred, k, rng)
        gauss = prediction.gaussian  # [N, pred, 5]
        if gauss is None:  # (predict_batch always gives one)
            raise ValueError(f"{self.name}: no Gaussian to sample from")
        z = rng.standard_normal((k, gauss.shape[0], 1, 2))
        sx, sy, rho = gauss[..., 2], gauss[..., 3], gauss[..., 4]
        x = sx * z[..., 0]
        y = sy * (rho * z[..., 0] + np.sqrt(np.clip(1 - rho**2, 0.0, 1.0)) * z[..., 1])
        return gauss[..., :2] + np.stack([x, y], axis=-1)
