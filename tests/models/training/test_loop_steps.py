"""The training loop's steps (issue 26, 4): ``train`` is their composition, and a refactor of them
keeps a seeded run's loss curve."""

from __future__ import annotations

import pytest
import torch

from tests.models.conftest import TINY, make_tracks
from tpsim.models.training import loop
from tpsim.models.training.loop import TrainConfig, train

# train losses and validation ADEs [m] of the run below, written by the loop before it was split
# into steps (main 86e2e7c); the tolerance allows for other CPUs' float paths, not for another
# order of random draws, which moves the first epoch's loss by far more
BEFORE = [
    (2.7295576333999634, 0.71575851192077),
    (2.345343127846718, 0.7046472708177235),
    (2.1510230749845505, 0.6971023740039931),
    (2.2278075218200684, 0.6973635753202769),
]


def _tracks():
    return [make_tracks(seed=i, source=f"tiny_{i}_frame.txt") for i in range(3)]


def _cfg(**kw):
    base = {"epochs": 4, "batch_size": 4, "lr": 1e-2, "hparams": TINY, "val_every": 3}
    return TrainConfig(**{**base, **kw})


def test_a_seeded_run_keeps_the_loss_curve_it_had_before_the_split(tmp_path):
    s = train(_cfg(), _tracks(), tmp_path / "run", progress=False, log=lambda m: None)
    got = [v for r in s["history"] for v in (r["train_loss"], r["val_ade"])]
    assert got == pytest.approx([v for pair in BEFORE for v in pair], rel=1e-4)


def test_train_is_the_composition_of_its_steps(tmp_path):
    cfg = _cfg(epochs=2, ema=0.9, lr_schedule="cosine", warmup_batches=2, max_batches=3)
    whole = train(cfg, _tracks(), tmp_path / "whole", progress=False, log=lambda m: None)
    d = loop.prepare_data(cfg, _tracks())
    run = loop.build_run(cfg)
    summary = loop.new_summary(cfg, d)
    n = loop.batches_per_epoch(cfg, d)
    assert n == 3
    for epoch in range(cfg.epochs):
        windows, counts = loop.epoch_windows(cfg, d, epoch)
        stats = loop.train_epoch(cfg, run, windows, counts, epoch, n, 0.0, d.class_weight)
        val = loop.validate(cfg, run.scored, d.val_windows)
        summary["history"].append(loop.epoch_record(epoch, stats, val))
        loop.keep_best(cfg, summary, epoch, val, True)
    assert [r["train_loss"] for r in summary["history"]] == [
        r["train_loss"] for r in whole["history"]
    ]
    assert summary["best_epoch"] == whole["best_epoch"]
    assert run.scored is run.average.module  # the average is what is scored
    saved = loop.load_model(tmp_path / "whole" / "last.ema.safetensors")[0].state_dict()
    for k, v in run.scored.state_dict().items():
        assert torch.equal(v, saved[k]), k
