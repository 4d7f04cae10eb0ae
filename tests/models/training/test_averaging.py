"""Checkpoint averaging (``swa_start``, torch.optim.swa_utils.AveragedModel; issue 27, 2)."""

from __future__ import annotations

import pytest
import torch

from tests.models.conftest import TINY, make_tracks
from tpsim.errors import TpsimError
from tpsim.models.networks.zoo import build_model
from tpsim.models.training.averaging import weight_average
from tpsim.models.training.checkpoint import load_model
from tpsim.models.training.loop import TrainConfig, train

QUIET = {"progress": False, "log": lambda m: None}


def _tracks():
    return [make_tracks(seed=i, source=f"tiny_{i}_frame.txt") for i in range(3)]


def _cfg(**kw):
    base = {"epochs": 2, "batch_size": 4, "lr": 1e-2, "hparams": TINY, "val_every": 3}
    return TrainConfig(**{**base, **kw})


def _model(seed: int):
    torch.manual_seed(seed)
    return build_model("trafficpredict", TINY)


def _weights(path):
    return load_model(path)[0].state_dict()


def test_the_average_of_identical_checkpoints_is_the_checkpoint():
    m = _model(0)
    avg = weight_average(_cfg(swa_start=1), m)
    for _ in range(3):
        avg.update_parameters(m)
    for k, v in m.state_dict().items():
        assert torch.equal(avg.module.state_dict()[k], v), k


def test_the_averaged_weights_are_the_mean():
    models = [_model(s) for s in (1, 2, 3)]
    avg = weight_average(_cfg(swa_start=1), models[0])
    for m in models:
        avg.update_parameters(m)
    states = [m.state_dict() for m in models]
    assert any(not torch.equal(states[0][k], states[1][k]) for k in states[0])  # a real mean
    for k, v in avg.module.state_dict().items():
        mean = sum(s[k] for s in states) / 3
        assert torch.allclose(v, mean, rtol=0, atol=1e-6), k


def test_a_run_keeps_the_mean_of_its_epochs_and_resumes_it_exactly(tmp_path):
    # staircase schedule: a 1-epoch run's weights are those of epoch 1 of a 2-epoch run
    one = train(_cfg(epochs=1), _tracks(), tmp_path / "one", **QUIET)
    two = train(_cfg(swa_start=1), _tracks(), tmp_path / "two", **QUIET)
    assert [r["train_loss"] for r in two["history"][:1]] == [one["history"][0]["train_loss"]]
    e1, e2 = (
        _weights(tmp_path / "one" / "last.safetensors"),
        _weights(tmp_path / "two" / "last.safetensors"),
    )
    avg = _weights(tmp_path / "two" / "last.swa.safetensors")
    for k in e1:
        assert torch.allclose(avg[k], (e1[k] + e2[k]) / 2, rtol=0, atol=1e-6), k
    # the average is what is validated: epoch 1's score is the raw weights' (an average of one)
    assert two["history"][0]["val_ade"] == one["history"][0]["val_ade"]
    best = _weights(tmp_path / "two" / "best.safetensors")
    kept = avg if two["best_epoch"] == 2 else e1
    assert all(torch.equal(best[k], kept[k]) for k in best)
    train(_cfg(epochs=1, swa_start=1), _tracks(), tmp_path / "re", **QUIET)
    again = train(_cfg(swa_start=1), _tracks(), tmp_path / "re", resume=True, **QUIET)
    assert again["history"][-1]["val_ade"] == two["history"][-1]["val_ade"]
    resumed = _weights(tmp_path / "re" / "last.swa.safetensors")
    assert all(torch.equal(resumed[k], avg[k]) for k in avg)


def test_the_average_starts_at_swa_start(tmp_path):
    plain = train(_cfg(epochs=3), _tracks(), tmp_path / "plain", **QUIET)
    late = train(_cfg(epochs=3, swa_start=3), _tracks(), tmp_path / "late", **QUIET)
    # before swa_start the raw weights are scored; from it on the average (here of one epoch)
    assert [r["val_ade"] for r in late["history"]] == [r["val_ade"] for r in plain["history"]]
    raw = _weights(tmp_path / "late" / "last.safetensors")
    avg = _weights(tmp_path / "late" / "last.swa.safetensors")
    assert all(torch.equal(raw[k], avg[k]) for k in raw)


def test_one_average_at_a_time():
    with pytest.raises(TpsimError, match="ema and swa_start"):
        _cfg(ema=0.9, swa_start=1)
    with pytest.raises(TpsimError, match=r"swa_start: must be in \[1, "):
        _cfg(swa_start=0)
