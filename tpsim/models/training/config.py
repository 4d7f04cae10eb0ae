"""What defines a training run (``TrainConfig``) and its learning-rate schedule."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Annotated, Any, Literal

from tpsim.config import Range, check_in_place, from_table
from tpsim.datasets.windows import HORIZON_RANGE
from tpsim.errors import TpsimError
from tpsim.observation import LEVEL_RANGE
from tpsim.simulators.base import SEED_RANGE

Share = Annotated[float, Range(0, 1)]  # a probability or a share of a whole
Weight = Annotated[float, Range(0, 1e6)]  # a loss weight


@dataclass
class TrainConfig:
    """Everything that defines a training run (saved as ``config.json`` next to the checkpoints).

    Every field is checked against its type and ``Range`` when the config is made
    (``tpsim.config.check_in_place``): ``TpsimError("training config: key: ...")``.
    """

    model: str = "trafficpredict"
    obs: Annotated[int, HORIZON_RANGE] = 4
    pred: Annotated[int, HORIZON_RANGE] = 6
    epochs: Annotated[int, Range(1, 100_000)] = 10
    batch_size: Annotated[int, Range(1, 4096)] = 8  # scenes per batch (the paper's 8)
    lr: Annotated[float, Range(0, 10, lo_open=True)] = 1e-3
    # staircase: lr * lr_decay ** (epoch // decay_every)
    lr_decay: Annotated[float, Range(0, 1, lo_open=True)] = 0.9
    decay_every: Annotated[int, Range(1, 100_000)] = 1
    clip: Annotated[float, Range(0, 1e6, lo_open=True)] = 10.0  # gradients clipped to [-clip, clip]
    seed: Annotated[int, SEED_RANGE] = 0
    teacher_start: Share = 0.0  # probability a scene is teacher-forced, linear to teacher_end
    teacher_end: Share = 0.0
    rotate: bool = True  # random rotation of each training scene about its origin
    # train files with sorted index % val_every == val_every - 1 validate
    val_every: Annotated[int, Range(1, 1000)] = 8
    # wall-clock cap; stops mid-epoch (not deterministic)
    max_minutes: Annotated[float, Range(0, 1e6)] | None = None
    max_batches: Annotated[int, Range(1, 10**9)] | None = None  # batches per epoch cap
    nll_weight: Weight = 1.0  # loss = nll_weight * NLL + ade_weight * mean displacement error [m]
    ade_weight: Weight = 1.0
    # False: the NLL trains only the output head's sigmas and rho (means and hidden states detached)
    # and the displacement error alone trains the network; with the NLL on everything (the paper's
    # loss) no model left constant velocity (results/tp_experiments.md)
    nll_trains_mean: bool = False
    observed_weight: Weight = 0.0  # weight of the one-step NLL inside the observed frames
    # target share of the loss per class (vehicle, pedestrian, bicycle): the challenge's WSADE
    # weights (0.20, 0.58, 0.22); each point is weighted by share / (the class's share of training
    # points). None: every point alike (the default: the share did not help, see
    # results/tp_experiments.md)
    class_share: tuple[Share, Share, Share] | None = None
    # validation score that picks the best epoch: "ade" (every future point alike) or "wsade" (the
    # per-class ADEs weighted by class_share, or by the challenge's weights when that is None)
    select_by: Literal["ade", "wsade"] = "ade"
    # decay of an exponential moving average of the weights, updated after every batch; the average
    # is what is validated and saved as best.safetensors (None: the weights themselves)
    ema: Annotated[float, Range(0, 1, lo_open=True, hi_open=True)] | None = None
    # checkpoint averaging (stochastic weight averaging): from this epoch (1-based) on, the mean of
    # the weights at the end of every epoch is what is validated and saved (None: no such average;
    # exclusive with ema)
    swa_start: Annotated[int, Range(1, 100_000)] | None = None
    # share of each training source in every epoch (one per source, summing to 1); None: every
    # window of every source once, i.e. shares proportional to the sources' window counts
    weights: tuple[Share, ...] | None = None
    # augmentation: each training file observed through this observation spec (e.g. "apollo") at a
    # level drawn from U(0, observation_max_level) per file and epoch (None: the files as they are)
    observation: str | None = None
    observation_max_level: Annotated[float, LEVEL_RANGE] = 2.0
    # probability that a file is left exact in an epoch instead: a U(0, 2) level is almost never
    # near 0, and a model that never sees clean tracks smooths them as if they were noisy
    observation_exact_share: Share = 0.0
    # 0-based sources the observation applies to (None: all)
    observe_sources: tuple[Annotated[int, Range(0, 10_000)], ...] | None = None
    reflect: bool = False  # mirror each training scene with probability 1/2 (for scene frames)
    hparams: dict[str, Any] = field(default_factory=dict)
    # "staircase": lr * lr_decay ** (epoch // decay_every), set per epoch; "cosine": set per batch,
    # a linear warm-up over warmup_batches, then a half cosine from lr to lr * lr_min_ratio at the
    # last batch
    lr_schedule: Literal["staircase", "cosine"] = "staircase"
    lr_min_ratio: Share = 0.01
    warmup_batches: Annotated[int, Range(0, 10**9)] = 0
    # early stopping: stop after this many epochs without a better validation score (None: never)
    patience: Annotated[int, Range(1, 100_000)] | None = None

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> TrainConfig:
        """A config from a table (``config.json``, a header's ``training.config``); unknown keys
        refused."""
        return from_table(cls, d, "training config")

    def __post_init__(self) -> None:
        check_in_place(self, "training config")
        from tpsim.models.training.header import check_hparams

        check_hparams("training config", self.model, self.hparams)
        if self.ema is not None and self.swa_start is not None:
            raise TpsimError(
                "training config: ema and swa_start: give one weight average, not both"
            )
        if self.observation is not None:
            from tpsim.observation import observation_from_spec

            observation_from_spec(self.observation)  # an unknown spec fails before any training


def learning_rate(cfg: TrainConfig, epoch: int, batch: int, n_batches: int) -> float:
    """The learning rate of batch ``batch`` (0-based) of ``epoch`` under ``cfg.lr_schedule``."""
    if cfg.lr_schedule == "staircase":
        return cfg.lr * cfg.lr_decay ** (epoch // max(cfg.decay_every, 1))
    step, total = epoch * n_batches + batch, max(cfg.epochs * n_batches, 1)
    if step < cfg.warmup_batches:
        return cfg.lr * (step + 1) / cfg.warmup_batches
    frac = (step - cfg.warmup_batches) / max(total - 1 - cfg.warmup_batches, 1)
    low = cfg.lr * cfg.lr_min_ratio
    return low + 0.5 * (cfg.lr - low) * (1 + math.cos(math.pi * min(frac, 1.0)))
