"""The training loss of a batch of windows and the validation scores of a model.

Both roll the model out on padded graphs of windows (``tpsim.models.networks.graph``); the loss is
a Gaussian NLL plus the mean displacement error, the validation the ADE per class and its WSADE.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import torch

from tpsim.datasets.windows import Window
from tpsim.format.tracks import CATEGORY_NAMES, Category, category_of
from tpsim.format.tracks import CHALLENGE_WEIGHTS as CATEGORY_CHALLENGE_WEIGHTS
from tpsim.models.networks.core import StepModel, gaussian_nll, loss_mask, observed_mask
from tpsim.models.networks.graph import graph_of_windows
from tpsim.models.training.config import TrainConfig

# the challenge's WSADE weights of vehicle, pedestrian, bicycle, in Category order
CHALLENGE_WEIGHTS = tuple(
    CATEGORY_CHALLENGE_WEIGHTS[c] for c in (Category.VEHICLE, Category.PEDESTRIAN, Category.BICYCLE)
)


def batch_loss(
    model: StepModel,
    windows: Sequence[Window],
    cfg: TrainConfig,
    rotation: np.ndarray | None = None,
    teacher: torch.Tensor | None = None,
    class_weight: torch.Tensor | None = None,
    reflect: np.ndarray | None = None,
) -> tuple[torch.Tensor, torch.Tensor, int]:
    """(loss, summed displacement error [m], count) over the loss positions of ``windows``.

    The loss is ``cfg.nll_weight`` times the mean Gaussian NLL plus ``cfg.ade_weight`` times the
    mean displacement error of the means, plus ``cfg.observed_weight`` times the one-step NLL inside
    the observed frames. Without ``cfg.nll_trains_mean`` the NLL sees the means and the network's
    hidden states detached, so it fits only the output head's sigmas and rho and the displacement
    error alone trains the network.
    """
    pred, ade_weight, nll_weight = cfg.pred, cfg.ade_weight, cfg.nll_weight
    observed_weight, nll_trains_mean = cfg.observed_weight, cfg.nll_trains_mean
    g = graph_of_windows(windows, model.radius(), rotation, reflect)
    gauss, _ = model.rollout(
        g, pred, teacher=teacher, observed=observed_weight > 0, detach_spread=not nll_trains_mean
    )
    if observed_weight > 0:
        o = g.obs - 1
        om = observed_mask(g)
        obs_nll = (
            gaussian_nll(gauss[:, :, :o], g.pos[:, :, 1 : g.obs])[om].mean() if om.any() else 0.0
        )
        gauss = gauss[:, :, o:]
    target = g.pos[:, :, g.obs : g.obs + pred]
    mask = loss_mask(g, pred)
    n = int(mask.sum())
    if n == 0:
        zero = gauss.sum() * 0
        return zero, zero.detach(), 0
    dist = (gauss[..., :2] - target).norm(dim=-1)[mask]
    g_nll = (
        gauss if nll_trains_mean else torch.cat([gauss[..., :2].detach(), gauss[..., 2:]], dim=-1)
    )
    if class_weight is None:
        nll = gaussian_nll(g_nll, target)[mask].mean()
        ade = dist.mean()
    else:
        w = class_weight[g.category].unsqueeze(-1).expand_as(mask)[mask]
        w = w / w.sum()
        nll = (gaussian_nll(g_nll, target)[mask] * w).sum()
        ade = (dist * w).sum()
    loss = nll_weight * nll + ade_weight * ade if ade_weight else nll
    if observed_weight > 0:
        loss = loss + observed_weight * obs_nll
    return loss, dist.sum().detach(), n


def evaluate_loss(
    model: StepModel,
    windows: Sequence[Window],
    pred: int,
    batch_size: int = 32,
    weights: Sequence[float] = CHALLENGE_WEIGHTS,
) -> dict[str, float]:
    """Validation: mean NLL and ADE [m] of the rollout on its own means, the ADE per class, and
    ``wsade``, the per-class ADEs weighted by ``weights`` (vehicle, pedestrian, bicycle; rescaled
    over the classes present)."""
    model.eval()
    tot_nll = 0.0
    err, cnt = np.zeros(3), np.zeros(3)
    with torch.no_grad():
        for lo in range(0, len(windows), batch_size):
            g = graph_of_windows(windows[lo : lo + batch_size], model.radius())
            gauss, _ = model.rollout(g, pred)
            target = g.pos[:, :, g.obs : g.obs + pred]
            mask = loss_mask(g, pred)
            if not mask.any():
                continue
            tot_nll += float(gaussian_nll(gauss, target)[mask].sum())
            dist = (gauss[..., :2] - target).norm(dim=-1)
            cat = g.category.unsqueeze(-1).expand_as(mask)[mask].numpy()
            np.add.at(err, cat, dist[mask].double().numpy())
            np.add.at(cnt, cat, 1)
    model.train()
    n = cnt.sum()
    ade_c = np.where(cnt > 0, err / np.maximum(cnt, 1), np.nan)
    w = np.where(cnt > 0, np.asarray(weights, dtype=float), 0.0)
    wsade = float(np.nansum(w * ade_c) / w.sum()) if w.sum() > 0 else float("nan")
    return {
        "nll": tot_nll / max(n, 1),
        "ade": float(err.sum() / max(n, 1)),
        "points": int(n),
        "wsade": wsade,
        **{f"ade_{name}": float(v) for name, v in zip(CATEGORY_NAMES[:3], ade_c, strict=True)},
    }


def class_weights(windows: Sequence[Window], share: Sequence[float] | None) -> torch.Tensor | None:
    """``[4]`` loss weight per Category so that each scored class gets ``share`` of the loss (0 for
    other)."""
    if share is None:
        return None
    counts = np.zeros(3)
    for w in windows:
        cat = category_of(w.object_type)
        fut = w.present[:, w.obs :].sum(axis=1) * w.present[:, w.obs - 1]
        np.add.at(counts, cat[cat < 3], fut[cat < 3])
    freq = counts / max(counts.sum(), 1)
    weight = np.where(freq > 0, np.asarray(share) / np.maximum(freq, 1e-9), 0.0)
    return torch.tensor([*weight, 0.0], dtype=torch.float32)
