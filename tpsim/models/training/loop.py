"""Training loop for the learned models (no CLI here): windows -> padded graphs -> Gaussian NLL.

``train`` runs these steps, one function each: ``prepare_data`` (the sources' training and
validation windows), ``new_summary`` (what the checkpoints record), ``build_run`` or
``resume_run`` (model, optimiser and weight average), then per epoch ``epoch_windows`` (the
augmented windows), ``train_epoch`` (the batches), ``validate``, ``keep_best`` and
``early_stop``, and ``write_checkpoints``.

Deterministic for a seed on CPU: the model is initialised under ``seed``, and epoch ``e``
draws its order, rotations and teacher-forcing choices from ``numpy.random.default_rng([seed,
e])``, so a run resumed at an epoch boundary continues exactly as an uninterrupted one.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, cast

import numpy as np
import torch
from torch.optim.swa_utils import AveragedModel

from tpsim.datasets.windows import Window, cut_windows
from tpsim.errors import TpsimError
from tpsim.format.jsonio import write_json
from tpsim.format.tracks import Tracks
from tpsim.models.networks.core import StepModel
from tpsim.models.networks.zoo import build_model
from tpsim.models.training.augment import noisy_windows, reflections
from tpsim.models.training.averaging import (
    after_batch,
    after_epoch,
    average_file,
    averaged,
    resume_average,
    weight_average,
)
from tpsim.models.training.checkpoint import (
    load_model,
    load_optimiser,
    make_header,
    optimiser_tensors,
    read_tensors,
    save_checkpoint,
    save_tensors,
)
from tpsim.models.training.config import TrainConfig, learning_rate
from tpsim.models.training.loss import CHALLENGE_WEIGHTS, batch_loss, class_weights, evaluate_loss
from tpsim.models.training.sources import mixed_order, split_source
from tpsim.models.training.summary import data_summary, resume_differences, source_summary

__all__ = [  # the loop's own names and, for its callers, the config and the loss it runs
    "CHALLENGE_WEIGHTS",
    "TrainConfig",
    "batch_loss",
    "class_weights",
    "evaluate_loss",
    "learning_rate",
    "split_train_val",
    "train",
    "windows_of",
]


def split_train_val(tracks: Sequence[Tracks], val_every: int) -> tuple[list[Tracks], list[Tracks]]:
    """Carve validation out of one source's training files (``sources.split_source``)."""
    return split_source(tracks, val_every)


def windows_of(tracks: Sequence[Tracks], obs: int, pred: int, stride: int | None) -> list[Window]:
    """All windows of ``tracks`` (``stride`` 1 for training, ``None`` = ``pred`` for validation)."""
    return [w for t in tracks for w in cut_windows(t, obs, pred, stride=stride)]


LAST, LAST_OPTIM = "last.safetensors", "last.optim.safetensors"


@dataclass
class TrainingData:
    """The windows of a run, cut once.

    ``parts[s]`` and ``part_windows[s]`` are source ``s``'s training files and windows (stride 1),
    ``train_windows`` all of them in source order and ``val_windows`` the pooled validation
    windows (stride ``pred``); ``table`` and ``sources`` describe them in the checkpoint header.
    """

    parts: list[list[Tracks]]
    part_windows: list[list[Window]]
    train_windows: list[Window]
    val_windows: list[Window]
    class_weight: torch.Tensor | None  # the loss weight per Category (cfg.class_share)
    shares: tuple[float, ...]  # each source's share of an epoch
    table: dict[str, Any]
    sources: list[dict[str, Any]]

    @property
    def counts(self) -> list[int]:
        """Training windows per source."""
        return [len(w) for w in self.part_windows]


def prepare_data(
    cfg: TrainConfig,
    tracks: Sequence[Tracks] | Sequence[Sequence[Tracks]],
    data: dict[str, Any] | None = None,
    sources: Sequence[dict[str, Any]] | None = None,
) -> TrainingData:
    """Carve validation from each source and cut the windows; ``TpsimError`` if there is nothing to
    train or, with ``val_every`` > 1, nothing to validate on."""
    groups: list[list[Tracks]] = (
        [cast(list[Tracks], list(tracks))]
        if not tracks or isinstance(tracks[0], Tracks)
        else [list(s) for s in cast(Sequence[Sequence[Tracks]], tracks)]
    )
    if cfg.weights is not None and len(cfg.weights) != len(groups):
        raise TpsimError(f"{len(cfg.weights)} weight(s) for {len(groups)} training source(s)")
    splits = [split_source(g, cfg.val_every) for g in groups]
    parts = [tr for tr, _ in splits]
    train_tracks = [t for tr in parts for t in tr]
    val_tracks = [v for _, va in splits for v in va]
    part_w = [windows_of(tr, cfg.obs, cfg.pred, stride=1) for tr in parts]
    part_val = [len(windows_of(va, cfg.obs, cfg.pred, stride=None)) for _, va in splits]
    counts = [len(w) for w in part_w]
    train_w = [w for ws in part_w for w in ws]
    val_w = windows_of(val_tracks, cfg.obs, cfg.pred, stride=None)
    window = f"{cfg.obs}+{cfg.pred} frames"
    if not train_w:
        raise TpsimError(f"no training window of {window} in the data")
    if cfg.val_every > 1 and not val_w:
        raise TpsimError(
            f"too little data: {sum(len(g) for g in groups)} file(s) leave no validation window "
            f"of {window} (one file in every val_every is held out; give at least two files long "
            "enough for a window)"
        )
    infos = list(sources) if sources is not None else [None] * len(groups)
    return TrainingData(
        parts=parts,
        part_windows=part_w,
        train_windows=train_w,
        val_windows=val_w,
        class_weight=class_weights(train_w, cfg.class_share),
        shares=cfg.weights or tuple(c / sum(counts) for c in counts),
        table={
            **(data or {}),
            "train": data_summary(train_tracks),
            "val": data_summary(val_tracks),
            "train_windows": len(train_w),
            "val_windows": len(val_w),
        },
        sources=[
            source_summary(tr, va, c, v, i)
            for (tr, va), c, v, i in zip(splits, counts, part_val, infos, strict=True)
        ],
    )


def new_summary(cfg: TrainConfig, d: TrainingData) -> dict[str, Any]:
    """The training summary of a run before its first epoch (stored in every checkpoint header)."""
    return {
        "data": d.table,
        "sources": d.sources,
        "weights": [round(w, 6) for w in d.shares],
        "config": asdict(cfg),
        "history": [],
        "best_epoch": None,
        "best_val_ade": None,
        "best_val_score": None,
        "epochs_done": 0,
    }


@dataclass
class Run:
    """What training changes: the model, its optimiser, the weight average and the epochs done."""

    model: StepModel
    opt: torch.optim.Optimizer
    average: AveragedModel | None
    start: int = 0  # epochs done before this process

    @property
    def scored(self) -> StepModel:
        """The weights that are validated and kept: the average once there is one."""
        if self.average is None or not averaged(self.average):
            return self.model
        # torch types AveragedModel.module as any Module: it is the deep copy of ``model``
        return cast(StepModel, self.average.module)


def _adam(cfg: TrainConfig, model: StepModel) -> torch.optim.Optimizer:
    return torch.optim.Adam(model.parameters(), lr=cfg.lr, betas=(0.9, 0.999))


def build_run(cfg: TrainConfig) -> Run:
    """A new model initialised under ``cfg.seed`` (the global RNG left as it was), its optimiser
    and its weight average."""
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(cfg.seed)
        model = build_model(cfg.model, cfg.hparams)
    return Run(model, _adam(cfg, model), weight_average(cfg, model))


def resume_run(
    cfg: TrainConfig, out: Path, summary: dict[str, Any], log: Callable[[str], None]
) -> Run:
    """The run saved in ``out``, continued: its model, optimiser state and weight average, and its
    history copied into ``summary``. ``TpsimError`` if there is none, or it ran other settings."""
    last, last_opt = out / LAST, out / LAST_OPTIM
    if not last.exists() or not last_opt.exists():
        raise TpsimError(f"{out}: nothing to resume (no {LAST} / {LAST_OPTIM})")
    model, header = load_model(last)
    model.train()
    opt = _adam(cfg, model)
    meta, tensors = read_tensors(last_opt)
    load_optimiser(opt, meta, tensors)
    prev = header.get("training", {})
    differences = resume_differences(prev, cfg, summary["sources"])
    if differences:
        raise TpsimError(
            f"{out}: cannot resume a run with other settings ({'; '.join(differences)}); "
            "give the run's own settings, or train into a new --out"
        )
    keys = ("history", "best_epoch", "best_val_ade", "best_val_score", "epochs_done")
    summary.update({k: prev[k] for k in keys if k in prev})
    start = int(summary["epochs_done"])
    log(f"resuming {cfg.model} after epoch {start}")
    average = weight_average(cfg, model)
    if average is not None:
        resume_average(cfg, average, out, start)
    return Run(model, opt, average, start)


def batches_per_epoch(cfg: TrainConfig, d: TrainingData) -> int:
    """Every training window once, at most ``cfg.max_batches``."""
    n = math.ceil(len(d.train_windows) / cfg.batch_size)
    return min(n, cfg.max_batches) if cfg.max_batches else n


def epoch_windows(cfg: TrainConfig, d: TrainingData, epoch: int) -> tuple[list[Window], list[int]]:
    """The training windows of ``epoch`` and their count per source: with ``cfg.observation`` the
    files of the observed sources are observed afresh (from their own random stream, so the
    epoch's order and rotations do not depend on it)."""
    if cfg.observation is None:
        return d.train_windows, d.counts
    arng = np.random.default_rng([cfg.seed, epoch, 1])
    noisy = [
        noisy_windows(
            tr,
            cfg.observation,
            cfg.observation_max_level,
            cfg.obs,
            cfg.pred,
            arng,
            cfg.observation_exact_share,
        )
        if cfg.observe_sources is None or s in cfg.observe_sources
        else d.part_windows[s]
        for s, tr in enumerate(d.parts)
    ]
    return [w for ws in noisy for w in ws], [len(ws) for ws in noisy]


@dataclass
class EpochStats:
    """What one epoch of batches did."""

    lr: float  # the learning rate of its first batch
    teacher: float  # the probability that a scene was teacher-forced
    loss: float  # mean training loss over its batches
    batches: int
    started: float  # time.monotonic() at its first batch
    stopped: bool  # cfg.max_minutes ran out in it


def _set_lr(opt: torch.optim.Optimizer, lr: float) -> None:
    for group in opt.param_groups:
        group["lr"] = lr


def train_epoch(
    cfg: TrainConfig,
    run: Run,
    windows: Sequence[Window],
    counts: Sequence[int],
    epoch: int,
    n_batches: int,
    t0: float,
    class_weight: torch.Tensor | None = None,
    progress: bool = False,
) -> EpochStats:
    """``n_batches`` optimiser steps on ``windows`` (mixed from the sources by ``cfg.weights``),
    each followed by an update of the moving average (``cfg.ema``) and the epoch by one of the
    checkpoint average (``cfg.swa_start``); stops early once ``cfg.max_minutes`` have passed since
    ``t0``."""
    rng = np.random.default_rng([cfg.seed, epoch])
    lr = learning_rate(cfg, epoch, 0, n_batches)
    _set_lr(run.opt, lr)
    p_teacher = cfg.teacher_start + (cfg.teacher_end - cfg.teacher_start) * (
        epoch / max(cfg.epochs - 1, 1)
    )
    total = n_batches * cfg.batch_size
    if cfg.weights is None:
        total = min(total, len(windows))
    order = mixed_order(counts, cfg.weights, total, rng)
    bar = None
    if progress:
        from tqdm import tqdm

        desc = f"{cfg.model} epoch {epoch + 1}/{cfg.epochs}"
        bar = tqdm(total=n_batches, desc=desc, unit="batch", leave=False)
    tot, cnt, stopped = 0.0, 0, False
    te = time.monotonic()
    for bi in range(n_batches):
        idx = order[bi * cfg.batch_size : (bi + 1) * cfg.batch_size]
        # drawn before the checks below: every batch takes the same share of the stream
        rot = rng.uniform(0, 2 * np.pi, len(idx)) if cfg.rotate else None
        teacher = torch.from_numpy(rng.random(len(idx)) < p_teacher)
        refl = reflections(len(idx), rng) if cfg.reflect else None
        if len(idx) == 0:
            break
        if cfg.lr_schedule != "staircase":
            _set_lr(run.opt, learning_rate(cfg, epoch, bi, n_batches))
        batch = [windows[i] for i in idx]
        loss, _, n = batch_loss(run.model, batch, cfg, rot, teacher, class_weight, refl)
        if n == 0:
            continue
        run.opt.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_value_(run.model.parameters(), cfg.clip)
        run.opt.step()
        after_batch(cfg, run.average, run.model)
        tot += float(loss.detach())
        cnt += 1
        if bar is not None:
            bar.update(1)
            bar.set_postfix(loss=f"{tot / cnt:.3f}")
        if cfg.max_minutes is not None and time.monotonic() - t0 > cfg.max_minutes * 60:
            stopped = True
            break
    if bar is not None:
        bar.close()
    after_epoch(cfg, run.average, run.model, epoch)
    return EpochStats(lr, p_teacher, tot / max(cnt, 1), cnt, te, stopped)


def validate(cfg: TrainConfig, model: StepModel, val_windows: Sequence[Window]) -> dict[str, float]:
    """``evaluate_loss`` on the validation windows, weighted by ``cfg.class_share`` or the
    challenge's weights (NaN scores where there are none)."""
    if not val_windows:
        nan = float("nan")
        return {"nll": nan, "ade": nan, "wsade": nan, "points": 0}
    return evaluate_loss(model, val_windows, cfg.pred, weights=cfg.class_share or CHALLENGE_WEIGHTS)


def epoch_record(epoch: int, stats: EpochStats, val: dict[str, float]) -> dict[str, Any]:
    """One entry of the history (``log.json``): the epoch's training and validation figures; its
    seconds count the validation too."""
    return {
        "epoch": epoch + 1,
        "lr": stats.lr,
        "teacher": stats.teacher,
        "train_loss": stats.loss,
        "batches": stats.batches,
        "seconds": round(time.monotonic() - stats.started, 1),
        "val_nll": val["nll"],
        "val_ade": val["ade"],
        "val_wsade": val["wsade"],
        **{k: v for k, v in val.items() if k.startswith("ade_")},
    }


def keep_best(
    cfg: TrainConfig, summary: dict[str, Any], epoch: int, val: dict[str, float], validated: bool
) -> bool:
    """Whether ``epoch`` has the best validation ``cfg.select_by`` so far (without validation,
    every epoch is the best: the last is kept); if so, recorded in ``summary``."""
    score = val[cfg.select_by]
    best = summary.get("best_val_score")
    improved = best is None or (score == score and score < best) or not validated
    if improved:
        summary["best_epoch"] = epoch + 1
        summary["best_val_ade"], summary["best_val_score"] = (
            (val["ade"], score) if validated else (None, None)
        )
    return improved


def early_stop(cfg: TrainConfig, summary: dict[str, Any], epoch: int) -> bool:
    """Whether ``cfg.patience`` epochs have passed without a better validation score; if so, the
    reason is recorded in ``summary["stopped_early"]``."""
    if cfg.patience is None or epoch + 1 - summary["best_epoch"] < cfg.patience:
        return False
    summary["stopped_early"] = (
        f"no better validation {cfg.select_by} in {cfg.patience} epochs after epoch "
        f"{summary['best_epoch']} (stopped after epoch {epoch + 1})"
    )
    return True


def write_checkpoints(
    out: Path, cfg: TrainConfig, run: Run, summary: dict[str, Any], improved: bool
) -> None:
    """The checkpoints of an epoch: ``best.safetensors`` (the scored weights) if it ``improved``,
    ``last.safetensors`` and its optimiser state, the weight average, and ``log.json``."""
    header = make_header(
        run.model,
        cfg.obs,
        cfg.pred,
        summary,
        sources=summary["sources"],
        weights=summary["weights"],
    )
    if improved:
        save_checkpoint(out / "best.safetensors", run.scored, header)
    save_checkpoint(out / LAST, run.model, header)
    if run.average is not None:
        save_checkpoint(out / average_file(cfg), run.scored, header)
    tensors, meta = optimiser_tensors(run.opt)
    save_tensors(out / LAST_OPTIM, tensors, meta)
    write_json(out / "log.json", summary)


def train(
    cfg: TrainConfig,
    tracks: Sequence[Tracks] | Sequence[Sequence[Tracks]],
    out: str | Path,
    resume: bool = False,
    progress: bool = True,
    log: Callable[[str], None] = print,
    data: dict[str, Any] | None = None,
    sources: Sequence[dict[str, Any]] | None = None,
) -> dict[str, Any]:
    """Train ``cfg.model`` on ``tracks`` (one source: a list of files; several: a list of such
    lists, described by ``sources``, one dict each, e.g. ``{"path": ..., "split": ...}``).

    Writes ``last.safetensors``, ``last.optim.safetensors``, ``best.safetensors`` (lowest
    validation score), ``config.json`` and ``log.json`` under ``out`` (with ``cfg.ema`` or
    ``cfg.swa_start`` also ``last.ema.safetensors`` or ``last.swa.safetensors``, the average that
    resuming continues). Returns the training summary stored in the checkpoints' header.
    """
    out = Path(out)
    d = prepare_data(cfg, tracks, data, sources)
    out.mkdir(parents=True, exist_ok=True)  # only now: refused data leaves no empty folder
    summary = new_summary(cfg, d)
    run = resume_run(cfg, out, summary, log) if resume else build_run(cfg)
    write_json(out / "config.json", asdict(cfg))
    run.model.train()
    t0 = time.monotonic()
    n_batches = batches_per_epoch(cfg, d)
    for epoch in range(run.start, cfg.epochs):
        windows, counts = epoch_windows(cfg, d, epoch)
        stats = train_epoch(
            cfg, run, windows, counts, epoch, n_batches, t0, d.class_weight, progress
        )
        val = validate(cfg, run.scored, d.val_windows)
        rec = epoch_record(epoch, stats, val)
        summary["history"].append(rec)
        summary["epochs_done"] = epoch + 1
        if stats.stopped:  # before the checkpoint header and log.json are written: both record it
            summary["stopped_early"] = f"max_minutes {cfg.max_minutes} reached in epoch {epoch + 1}"
        log(
            f"{cfg.model} epoch {epoch + 1}: train loss {rec['train_loss']:.3f}  "
            f"val nll {val['nll']:.3f}  val ADE {val['ade']:.3f} m  "
            f"val WSADE {val['wsade']:.3f} m  ({rec['seconds']} s)"
        )
        improved = keep_best(cfg, summary, epoch, val, bool(d.val_windows))
        stopped = stats.stopped or early_stop(cfg, summary, epoch)
        write_checkpoints(out, cfg, run, summary, improved)
        if stopped:
            log(summary["stopped_early"])
            break
    return summary
