"""Averages of a model's weights over training (``torch.optim.swa_utils.AveragedModel``).

``ema``: an exponential moving average, updated after every batch. The average is what a run
validates and keeps; it is saved beside ``last.safetensors`` so that a resumed run continues it.
"""

from __future__ import annotations

from pathlib import Path

from torch.optim.swa_utils import AveragedModel, get_ema_multi_avg_fn

from tpsim.errors import TpsimError
from tpsim.models.networks.core import StepModel
from tpsim.models.training.checkpoint import load_model
from tpsim.models.training.config import TrainConfig

EMA_FILE = "last.ema.safetensors"


def weight_average(cfg: TrainConfig, model: StepModel) -> AveragedModel | None:
    """The average ``cfg`` asks for of ``model``'s weights (``None``: no average)."""
    if cfg.ema is None:
        return None
    return AveragedModel(model, multi_avg_fn=get_ema_multi_avg_fn(cfg.ema), use_buffers=True)


def resume_average(average: AveragedModel, out: Path) -> None:
    """Continue ``average`` from the one a run in ``out`` saved (``TpsimError`` if there is none)."""
    path = out / EMA_FILE
    if not path.exists():
        raise TpsimError(f"{out}: nothing to resume the weight average from (no {EMA_FILE})")
    average.module.load_state_dict(load_model(path)[0].state_dict())
    average.n_averaged.fill_(1)  # the next update averages instead of copying
