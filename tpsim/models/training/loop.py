"""Training loop for the learned models (no CLI here): windows -> padded graphs -> Gaussian NLL.

Deterministic for a seed on CPU: the model is initialised under ``seed``, and epoch ``e``
draws its order, rotations and teacher-forcing choices from ``numpy.random.default_rng([seed,
e])``, so a run resumed at an epoch boundary continues exactly as an uninterrupted one.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Annotated, Any, Literal, cast

import numpy as np
import torch

from tpsim.config import Range, check_in_place, from_table
from tpsim.datasets.windows import HORIZON_RANGE, Window, cut_windows
from tpsim.errors import TpsimError
from tpsim.format.jsonio import write_json
from tpsim.format.tracks import CATEGORY_NAMES, Category, Tracks, category_of
from tpsim.format.tracks import CHALLENGE_WEIGHTS as CATEGORY_CHALLENGE_WEIGHTS
from tpsim.models.networks.core import StepModel, gaussian_nll, loss_mask, observed_mask
from tpsim.models.networks.graph import graph_of_windows
from tpsim.models.networks.zoo import build_model
from tpsim.models.training.augment import noisy_windows, reflections
from tpsim.models.training.checkpoint import (
    load_model,
    make_header,
    read_tensors,
    save_checkpoint,
    save_tensors,
)
from tpsim.models.training.sources import mixed_order, split_source
from tpsim.observation import LEVEL_RANGE
from tpsim.simulators.base import SEED_RANGE

# the challenge's WSADE weights of vehicle, pedestrian, bicycle, in Category order
CHALLENGE_WEIGHTS = tuple(
    CATEGORY_CHALLENGE_WEIGHTS[c] for c in (Category.VEHICLE, Category.PEDESTRIAN, Category.BICYCLE)
)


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
    lr_decay: Annotated[float, Range(0, 1, lo_open=True)] = (
        0.9  # staircase: lr * lr_decay ** (epoch // decay_every)
    )
    decay_every: Annotated[int, Range(1, 100_000)] = 1
    clip: Annotated[float, Range(0, 1e6, lo_open=True)] = 10.0  # gradients clipped to [-clip, clip]
    seed: Annotated[int, SEED_RANGE] = 0
    teacher_start: Share = 0.0  # probability a scene is teacher-forced, linear to teacher_end
    teacher_end: Share = 0.0
    rotate: bool = True  # random rotation of each training scene about its origin
    val_every: Annotated[int, Range(1, 1000)] = (
        8  # train files with sorted index % val_every == val_every - 1 validate
    )
    max_minutes: Annotated[float, Range(0, 1e6)] | None = (
        None  # wall-clock cap; stops mid-epoch (not deterministic)
    )
    max_batches: Annotated[int, Range(1, 10**9)] | None = (
        None  # batches per epoch cap (deterministic)
    )
    nll_weight: Weight = 1.0  # loss = nll_weight * NLL + ade_weight * mean displacement error [m]
    ade_weight: Weight = 1.0
    # False: the NLL trains only the output head's sigmas and rho (means and hidden states detached)
    # and the displacement error alone trains the network; with the NLL on everything (the paper's
    # loss) no model left constant velocity (results/tp_experiments.md)
    nll_trains_mean: bool = False
    observed_weight: Weight = 0.0  # weight of the one-step NLL inside the observed frames
    # target share of the loss per class (vehicle, pedestrian, bicycle): the challenge's WSADE
    # weights (0.20, 0.58, 0.22); each point is weighted by share / (the class's share of training
    # points). None: every point alike (the default: the share did not help, see results/tp_experiments.md)
    class_share: tuple[Share, Share, Share] | None = None
    # validation score that picks the best epoch: "ade" (every future point alike) or "wsade" (the
    # per-class ADEs weighted by class_share, or by the challenge's weights when that is None)
    select_by: Literal["ade", "wsade"] = "ade"
    # decay of an exponential moving average of the weights, updated after every batch; the average
    # is what is validated and saved as best.safetensors (None: the weights themselves)
    ema: Annotated[float, Range(0, 1, lo_open=True, hi_open=True)] | None = None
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
    reflect: bool = (
        False  # mirror each training scene with probability 1/2 (meant for scene frames)
    )
    hparams: dict[str, Any] = field(default_factory=dict)
    # "staircase": lr * lr_decay ** (epoch // decay_every), set per epoch; "cosine": set per batch, a
    # linear warm-up over warmup_batches, then a half cosine from lr to lr * lr_min_ratio at the last batch
    lr_schedule: Literal["staircase", "cosine"] = "staircase"
    lr_min_ratio: Share = 0.01
    warmup_batches: Annotated[int, Range(0, 10**9)] = 0
    # early stopping: stop after this many epochs without a better validation score (None: never)
    patience: Annotated[int, Range(1, 100_000)] | None = None

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> TrainConfig:
        """A config from a table (``config.json``, a header's ``training.config``); unknown keys refused."""
        return from_table(cls, d, "training config")

    def __post_init__(self) -> None:
        check_in_place(self, "training config")
        from tpsim.models.training.header import check_hparams

        check_hparams("training config", self.model, self.hparams)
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


def split_train_val(tracks: Sequence[Tracks], val_every: int) -> tuple[list[Tracks], list[Tracks]]:
    """Carve validation out of one source's training files (``tpsim.models.training.sources.split_source``)."""
    return split_source(tracks, val_every)


def windows_of(tracks: Sequence[Tracks], obs: int, pred: int, stride: int | None) -> list[Window]:
    """All windows of ``tracks`` (``stride`` 1 for training, ``None`` = ``pred`` for validation)."""
    return [w for t in tracks for w in cut_windows(t, obs, pred, stride=stride)]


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

    The loss is ``cfg.nll_weight`` times the mean Gaussian NLL plus ``cfg.ade_weight`` times the mean
    displacement error of the means, plus ``cfg.observed_weight`` times the one-step NLL inside the
    observed frames. Without ``cfg.nll_trains_mean`` the NLL sees the means and the network's hidden
    states detached, so it fits only the output head's sigmas and rho and the displacement error
    alone trains the network.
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


def _optim_tensors(opt: torch.optim.Optimizer) -> tuple[dict[str, torch.Tensor], dict[str, Any]]:
    sd = opt.state_dict()
    tensors = {
        f"{i}.{k}": v for i, st in sd["state"].items() for k, v in st.items() if torch.is_tensor(v)
    }
    return tensors, {"param_groups": sd["param_groups"]}


def _load_optim(
    opt: torch.optim.Optimizer, meta: dict[str, Any], tensors: dict[str, torch.Tensor]
) -> None:
    state: dict[int, dict[str, torch.Tensor]] = {}
    for key, v in tensors.items():
        i, name = key.split(".", 1)
        state.setdefault(int(i), {})[name] = v
    opt.load_state_dict({"state": state, "param_groups": meta["param_groups"]})


def class_weights(windows: Sequence[Window], share: Sequence[float] | None) -> torch.Tensor | None:
    """``[4]`` loss weight per Category so that each scored class gets ``share`` of the loss (0 for other)."""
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


def data_summary(tracks: Sequence[Tracks]) -> dict[str, Any]:
    """What a model was trained on: file names and row counts (stored in the checkpoint)."""
    return {
        "files": sorted(Path(t.source).name for t in tracks),
        "rows": int(sum(len(t) for t in tracks)),
    }


def source_summary(
    train_tracks: Sequence[Tracks],
    val_tracks: Sequence[Tracks],
    n_train: int,
    n_val: int,
    info: dict[str, Any] | None,
) -> dict[str, Any]:
    """One source of a training run as recorded in the checkpoint header."""
    return {
        **(info or {}),
        "train_files": len(train_tracks),
        "val_files": len(val_tracks),
        "train_windows": n_train,
        "val_windows": n_val,
        "rows": int(sum(len(t) for t in train_tracks) + sum(len(t) for t in val_tracks)),
    }


# what a resumed run may change: how far it goes (epochs are boundaries the schedule already has)
RESUMABLE = ("epochs", "max_minutes")


def resume_differences(
    prev: dict[str, Any], cfg: TrainConfig, sources: Sequence[dict[str, Any]]
) -> list[str]:
    """What differs between the run recorded in a checkpoint header's ``training`` table (``prev``)
    and ``cfg`` with its data (``sources``, as ``source_summary`` describes them): ``"obs 4 -> 6"``."""
    import json

    def plain(v: Any) -> Any:  # tuples as JSON has them
        return json.loads(json.dumps(v))

    old, now = prev.get("config", {}), plain(asdict(cfg))
    out = [
        f"{k} {old[k]!r} -> {v!r}"
        for k, v in now.items()
        if k not in RESUMABLE and k in old and old[k] != v
    ]
    before = prev.get("sources") or []
    if len(before) != len(sources):
        out.append(f"{len(before)} --data source(s) -> {len(sources)}")
    for i, (a, b) in enumerate(zip(before, plain(list(sources)), strict=False), start=1):
        for k in sorted(set(a) | set(b)):
            if a.get(k) != b.get(k):
                out.append(f"--data source {i}: {k} {a.get(k)!r} -> {b.get(k)!r}")
                break
    return out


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
    """Train ``cfg.model`` on ``tracks`` (one source: a list of files; several: a list of such lists,
    described by ``sources``, one dict each, e.g. ``{"path": ..., "split": ...}``); writes ``last.safetensors``, ``last.optim.safetensors``,
    ``best.safetensors`` (lowest validation ADE), ``config.json`` and ``log.json`` under ``out``
    (with ``cfg.ema`` also ``last.ema.safetensors``, the running average that resuming continues).

    Returns the training summary stored in the checkpoints' header.
    """
    out = Path(out)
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
    if not train_w:
        raise TpsimError(f"no training window of {cfg.obs}+{cfg.pred} frames in the data")
    if cfg.val_every > 1 and not val_w:
        raise TpsimError(
            f"too little data: {sum(len(g) for g in groups)} file(s) leave no validation window of {cfg.obs}+{cfg.pred} frames "
            "(one file in every val_every is held out; give at least two files long enough for a window)"
        )
    out.mkdir(parents=True, exist_ok=True)  # only now: refused data leaves no empty folder
    cw = class_weights(train_w, cfg.class_share)
    infos = list(sources) if sources is not None else [None] * len(groups)
    shares = cfg.weights or tuple(c / sum(counts) for c in counts)
    summary: dict[str, Any] = {
        "data": {
            **(data or {}),
            "train": data_summary(train_tracks),
            "val": data_summary(val_tracks),
            "train_windows": len(train_w),
            "val_windows": len(val_w),
        },
        "sources": [
            source_summary(tr, va, c, v, i)
            for (tr, va), c, v, i in zip(splits, counts, part_val, infos, strict=True)
        ],
        "weights": [round(w, 6) for w in shares],
        "config": asdict(cfg),
        "history": [],
        "best_epoch": None,
        "best_val_ade": None,
        "best_val_score": None,
        "epochs_done": 0,
    }
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(cfg.seed)
        model = build_model(cfg.model, cfg.hparams)
    opt = torch.optim.Adam(model.parameters(), lr=cfg.lr, betas=(0.9, 0.999))
    start = 0
    last, last_opt, last_ema = (
        out / "last.safetensors",
        out / "last.optim.safetensors",
        out / "last.ema.safetensors",
    )
    if resume:
        if not last.exists() or not last_opt.exists():
            raise TpsimError(
                f"{out}: nothing to resume (no last.safetensors / last.optim.safetensors)"
            )
        model, header = load_model(last)
        model.train()
        opt = torch.optim.Adam(model.parameters(), lr=cfg.lr, betas=(0.9, 0.999))
        meta, tensors = read_tensors(last_opt)
        _load_optim(opt, meta, tensors)
        prev = header.get("training", {})
        differences = resume_differences(prev, cfg, summary["sources"])
        if differences:
            raise TpsimError(
                f"{out}: cannot resume a run with other settings ({'; '.join(differences)}); "
                "give the run's own settings, or train into a new --out"
            )
        summary.update(
            {
                k: prev[k]
                for k in ("history", "best_epoch", "best_val_ade", "best_val_score", "epochs_done")
                if k in prev
            }
        )
        start = int(summary["epochs_done"])
        log(f"resuming {cfg.model} after epoch {start}")
    average = None
    if cfg.ema is not None:
        from torch.optim.swa_utils import AveragedModel, get_ema_multi_avg_fn

        average = AveragedModel(model, multi_avg_fn=get_ema_multi_avg_fn(cfg.ema), use_buffers=True)
        if resume and start > 0:
            if not last_ema.exists():
                raise TpsimError(
                    f"{out}: nothing to resume the weight average from (no last.ema.safetensors)"
                )
            average.module.load_state_dict(load_model(last_ema)[0].state_dict())
            average.n_averaged.fill_(1)  # the next update averages instead of copying
    # torch types AveragedModel.module as any Module: it is the deep copy of ``model``
    scored = model if average is None else cast(StepModel, average.module)
    write_json(out / "config.json", asdict(cfg))
    model.train()
    t0 = time.monotonic()
    n_batches = math.ceil(len(train_w) / cfg.batch_size)
    if cfg.max_batches:
        n_batches = min(n_batches, cfg.max_batches)
    for epoch in range(start, cfg.epochs):
        rng = np.random.default_rng([cfg.seed, epoch])
        lr = learning_rate(cfg, epoch, 0, n_batches)
        for group in opt.param_groups:
            group["lr"] = lr
        frac = epoch / max(cfg.epochs - 1, 1)
        p_teacher = cfg.teacher_start + (cfg.teacher_end - cfg.teacher_start) * frac
        epoch_w, epoch_counts = train_w, counts
        if cfg.observation is not None:
            arng = np.random.default_rng(
                [cfg.seed, epoch, 1]
            )  # its own stream: the order stays the same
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
                else part_w[s]
                for s, tr in enumerate(parts)
            ]
            epoch_w, epoch_counts = [w for ws in noisy for w in ws], [len(ws) for ws in noisy]
        total = (
            min(n_batches * cfg.batch_size, len(epoch_w))
            if cfg.weights is None
            else n_batches * cfg.batch_size
        )
        order = mixed_order(epoch_counts, cfg.weights, total, rng)
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(
                total=n_batches,
                desc=f"{cfg.model} epoch {epoch + 1}/{cfg.epochs}",
                unit="batch",
                leave=False,
            )
        tot, cnt, stopped = 0.0, 0, False
        te = time.monotonic()
        for bi in range(n_batches):
            idx = order[bi * cfg.batch_size : (bi + 1) * cfg.batch_size]
            rot = rng.uniform(0, 2 * np.pi, len(idx)) if cfg.rotate else None
            teacher = torch.from_numpy(rng.random(len(idx)) < p_teacher)
            refl = reflections(len(idx), rng) if cfg.reflect else None
            if len(idx) == 0:
                break
            if cfg.lr_schedule != "staircase":
                for group in opt.param_groups:
                    group["lr"] = learning_rate(cfg, epoch, bi, n_batches)
            loss, _, n = batch_loss(model, [epoch_w[i] for i in idx], cfg, rot, teacher, cw, refl)
            if n == 0:
                continue
            opt.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_value_(model.parameters(), cfg.clip)
            opt.step()
            if average is not None:
                average.update_parameters(model)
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
        nan = float("nan")
        val = (
            evaluate_loss(scored, val_w, cfg.pred, weights=cfg.class_share or CHALLENGE_WEIGHTS)
            if val_w
            else {"nll": nan, "ade": nan, "wsade": nan, "points": 0}
        )
        rec = {
            "epoch": epoch + 1,
            "lr": lr,
            "teacher": p_teacher,
            "train_loss": tot / max(cnt, 1),
            "batches": cnt,
            "seconds": round(time.monotonic() - te, 1),
            "val_nll": val["nll"],
            "val_ade": val["ade"],
            "val_wsade": val["wsade"],
            **{k: v for k, v in val.items() if k.startswith("ade_")},
        }
        summary["history"].append(rec)
        summary["epochs_done"] = epoch + 1
        if stopped:  # before the checkpoint header and log.json are written, so both record it
            summary["stopped_early"] = f"max_minutes {cfg.max_minutes} reached in epoch {epoch + 1}"
        log(
            f"{cfg.model} epoch {epoch + 1}: train loss {rec['train_loss']:.3f}  val nll {val['nll']:.3f}  "
            f"val ADE {val['ade']:.3f} m  val WSADE {val['wsade']:.3f} m  ({rec['seconds']} s)"
        )
        score = val[cfg.select_by]
        best = summary.get("best_val_score")
        improved = best is None or (score == score and score < best) or not val_w
        if improved:
            summary["best_epoch"] = epoch + 1
            summary["best_val_ade"], summary["best_val_score"] = (
                (val["ade"], score) if val_w else (None, None)
            )
        if (
            cfg.patience is not None
            and not stopped
            and epoch + 1 - summary["best_epoch"] >= cfg.patience
        ):
            stopped = True
            summary["stopped_early"] = (
                f"no better validation {cfg.select_by} in {cfg.patience} epochs after epoch "
                f"{summary['best_epoch']} (stopped after epoch {epoch + 1})"
            )
        header = make_header(
            model,
            cfg.obs,
            cfg.pred,
            summary,
            sources=summary["sources"],
            weights=summary["weights"],
        )
        if improved:
            save_checkpoint(out / "best.safetensors", scored, header)
        save_checkpoint(last, model, header)
        if average is not None:
            save_checkpoint(last_ema, scored, header)
        tensors, meta = _optim_tensors(opt)
        save_tensors(last_opt, tensors, meta)
        write_json(out / "log.json", summary)
        if stopped:
            log(summary["stopped_early"])
            break
    return summary
