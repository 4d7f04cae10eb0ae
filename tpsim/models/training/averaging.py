"""Averages of a model's weights over training (``torch.optim.swa_utils.AveragedModel``).

``ema``: an exponential moving average, updated after every batch. ``swa_start``: checkpoint
averaging (stochastic weight averaging, Izmailov et al. 2018), the equal-weight mean of the
weights at the end of every epoch from epoch ``swa_start`` on. The average is what a run
validates and keeps; it is saved beside ``last.safetensors`` so that a resumed run continues it.
"""

from __future__ import annotations

from pathlib import Path

from torch.optim.swa_utils import AveragedModel, get_ema_multi_avg_fn

from tpsim.errors import TpsimError
from tpsim.models.networks.core import StepModel
from tpsim.models.training.checkpoint import load_model
from tpsim.models.training.config import TrainConfig

EMA_FILE, SWA_FILE = "last.ema.safetensors", "last.swa.safetensors"


def weight_average(cfg: TrainConfig, model: StepModel) -> AveragedModel | None:
    """The average ``cfg`` asks for of ``model``'s weights (``None``: no average)."""
    if cfg.ema is not None:
        return AveragedModel(model, multi_avg_fn=get_ema_multi_avg_fn(cfg.ema), use_buffers=True)
    if cfg.swa_start is not None:
        return AveragedModel(model, use_buffers=True)  # the running mean of what it is given
    return None


def average_file(cfg: TrainConfig) -> str:
    """The file name of the saved average of a run with ``cfg``."""
    return EMA_FILE if cfg.ema is not None else SWA_FILE


def after_batch(cfg: TrainConfig, average: AveragedModel | None, model: StepModel) -> None:
    """Fold ``model``'s weights into an exponential moving average after an optimiser step."""
    if average is not None and cfg.ema is not None:
        average.update_parameters(model)


def after_epoch(
    cfg: TrainConfig, average: AveragedModel | None, model: StepModel, epoch: int
) -> None:
    """Add ``model``'s weights at the end of ``epoch`` (0-based) to the checkpoint average."""
    if average is not None and cfg.swa_start is not None and epoch + 1 >= cfg.swa_start:
        average.update_parameters(model)


def averaged(average: AveragedModel | None) -> bool:
    """Whether ``average`` holds an average yet (a checkpoint average starts at ``swa_start``)."""
    return average is not None and int(average.n_averaged) > 0


def resume_average(cfg: TrainConfig, average: AveragedModel, out: Path, epochs_done: int) -> None:
    """Continue ``average`` from the one a run in ``out`` saved after ``epochs_done`` epochs
    (``TpsimError`` if it should have saved one and did not)."""
    # an EMA counts as started (the next update averages instead of copying); a checkpoint
    # average is the mean of the epochs swa_start..epochs_done
    n = 1 if cfg.ema is not None else epochs_done - (cfg.swa_start or 1) + 1
    if epochs_done <= 0 or n <= 0:
        return
    path = out / average_file(cfg)
    if not path.exists():
        raise TpsimError(f"{out}: nothing to resume the weight average from (no {path.name})")
    average.module.load_state_dict(load_model(path)[0].state_dict())
    average.n_averaged.fill_(n)
