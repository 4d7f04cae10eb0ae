import numpy as np
import pytest
import torch

from tests.models.conftest import TINY, make_tracks
from tpsim.errors import TpsimError
from tpsim.models.training.checkpoint import read_tensors
from tpsim.models.training.loop import TrainConfig, split_train_val, train


def _tracks():
    return [make_tracks(seed=i, source=f"tiny_{i}_frame.txt") for i in range(3)]


def _cfg(**kw):
    base = {
        "model": "trafficpredict",
        "epochs": 4,
        "batch_size": 4,
        "lr": 1e-2,
        "hparams": TINY,
        "val_every": 3,
    }
    return TrainConfig(**{**base, **kw})


def test_short_training_lowers_loss(tmp_path):
    s = train(_cfg(lr=3e-3), _tracks(), tmp_path / "run", progress=False, log=lambda m: None)
    h = s["history"]
    assert len(h) == 4 and h[-1]["train_loss"] < h[0]["train_loss"]
    assert (tmp_path / "run" / "best.safetensors").exists() and (
        tmp_path / "run" / "log.json"
    ).exists()
    header, _ = read_tensors(tmp_path / "run" / "best.safetensors")
    assert header["kind"] == "trafficpredict" and header["training"]["data"]["val"]["files"] == [
        "tiny_2_frame.txt"
    ]


def test_deterministic_and_resume_matches(tmp_path):
    a = train(_cfg(epochs=2), _tracks(), tmp_path / "a", progress=False, log=lambda m: None)
    b1 = train(_cfg(epochs=1), _tracks(), tmp_path / "b", progress=False, log=lambda m: None)
    assert b1["epochs_done"] == 1
    b = train(
        _cfg(epochs=2), _tracks(), tmp_path / "b", resume=True, progress=False, log=lambda m: None
    )
    assert b["epochs_done"] == 2
    _, wa = read_tensors(tmp_path / "a" / "last.safetensors")
    _, wb = read_tensors(tmp_path / "b" / "last.safetensors")
    for k in wa:
        assert torch.equal(wa[k], wb[k]), k
    assert a["history"][-1]["train_loss"] == b["history"][-1]["train_loss"]


def test_validation_files_are_carved_from_train():
    tr, val = split_train_val(_tracks(), 3)
    assert [t.source for t in val] == ["tiny_2_frame.txt"] and len(tr) == 2
    assert np.all([t.source != "tiny_2_frame.txt" for t in tr])


def test_challenge_weights_match_the_metrics():
    from tpsim.format.tracks import Category
    from tpsim.metrics.displacement import CATEGORY_WEIGHTS
    from tpsim.models.training.loop import CHALLENGE_WEIGHTS

    assert CHALLENGE_WEIGHTS == tuple(
        CATEGORY_WEIGHTS[c] for c in (Category.VEHICLE, Category.PEDESTRIAN, Category.BICYCLE)
    )


def test_select_by_wsade_records_per_class_validation(tmp_path):
    import pytest

    from tpsim.errors import TpsimError

    s = train(
        _cfg(epochs=2, lr=3e-3, select_by="wsade"),
        _tracks(),
        tmp_path / "run",
        progress=False,
        log=lambda m: None,
    )
    h = s["history"]
    assert all(np.isfinite(r["val_wsade"]) for r in h)
    best = min(range(len(h)), key=lambda i: h[i]["val_wsade"])
    assert s["best_epoch"] == best + 1 and s["best_val_score"] == h[best]["val_wsade"]
    with pytest.raises(TpsimError, match="select_by"):
        TrainConfig(select_by="fde")
    with pytest.raises(TpsimError, match="observation_exact_share"):
        TrainConfig(observation_exact_share=1.5)


def test_weight_average_is_saved_and_resumed(tmp_path):
    """With ``ema`` the average (not the raw weights) is validated and kept, and a resumed run
    continues the average exactly as an uninterrupted one."""
    a = train(
        _cfg(epochs=2, ema=0.9), _tracks(), tmp_path / "a", progress=False, log=lambda m: None
    )
    train(_cfg(epochs=1, ema=0.9), _tracks(), tmp_path / "b", progress=False, log=lambda m: None)
    b = train(
        _cfg(epochs=2, ema=0.9),
        _tracks(),
        tmp_path / "b",
        resume=True,
        progress=False,
        log=lambda m: None,
    )
    assert a["history"][-1]["val_ade"] == b["history"][-1]["val_ade"]
    _, avg_a = read_tensors(tmp_path / "a" / "last.ema.safetensors")
    _, avg_b = read_tensors(tmp_path / "b" / "last.ema.safetensors")
    _, raw = read_tensors(tmp_path / "a" / "last.safetensors")
    for k in avg_a:
        assert torch.equal(avg_a[k], avg_b[k]), k
    assert any(not torch.equal(avg_a[k], raw[k]) for k in raw)
    plain = train(_cfg(epochs=2), _tracks(), tmp_path / "c", progress=False, log=lambda m: None)
    assert (
        plain["history"][-1]["train_loss"] == a["history"][-1]["train_loss"]
    )  # the average does not touch training
    assert plain["history"][-1]["val_ade"] != a["history"][-1]["val_ade"]


def test_two_sources_with_weights_are_recorded(tmp_path):
    real = _tracks()
    synthetic = [make_tracks(n_frames=40, seed=9, source="gen_0.txt")]
    s = train(
        _cfg(epochs=1, weights=(0.75, 0.25), val_every=3, observation="apollo", max_batches=4),
        [real, synthetic],
        tmp_path / "mix",
        progress=False,
        log=lambda m: None,
        sources=[{"path": "real", "split": "train"}, {"path": "gen", "split": "train"}],
    )
    assert s["history"][0]["batches"] == 4
    header, _ = read_tensors(tmp_path / "mix" / "best.safetensors")
    assert header["weights"] == [0.75, 0.25]
    real_s, gen_s = header["sources"]
    assert (real_s["path"], real_s["train_files"], real_s["val_files"]) == ("real", 2, 1)
    assert (gen_s["path"], gen_s["train_files"], gen_s["val_files"]) == (
        "gen",
        1,
        1,
    )  # carved by time
    assert gen_s["val_windows"] >= 0 and gen_s["train_windows"] > 0
    assert header["training"]["config"]["observation"] == "apollo"


def test_a_stopped_run_says_so_in_its_checkpoint_and_log(tmp_path):
    import json

    s = train(
        _cfg(epochs=3, max_minutes=0.0),
        _tracks(),
        tmp_path / "run",
        progress=False,
        log=lambda m: None,
    )
    assert s["epochs_done"] == 1 and s["stopped_early"].startswith(
        "max_minutes 0.0 reached in epoch 1"
    )
    header, _ = read_tensors(tmp_path / "run" / "last.safetensors")
    assert header["training"]["stopped_early"] == s["stopped_early"]
    assert (
        json.loads((tmp_path / "run" / "log.json").read_text())["stopped_early"]
        == s["stopped_early"]
    )


def test_cosine_schedule_warms_up_then_decays():
    from tpsim.models.training.loop import learning_rate

    cfg = TrainConfig(epochs=2, lr=1e-3, lr_schedule="cosine", warmup_batches=4, lr_min_ratio=0.1)
    lrs = [learning_rate(cfg, e, b, 10) for e in range(2) for b in range(10)]
    assert lrs[:4] == pytest.approx([2.5e-4, 5e-4, 7.5e-4, 1e-3])
    assert all(a >= b for a, b in zip(lrs[3:], lrs[4:], strict=False))
    assert lrs[-1] == pytest.approx(1e-4)
    assert learning_rate(TrainConfig(lr=1e-3, lr_decay=0.5), 2, 7, 10) == pytest.approx(
        2.5e-4
    )  # staircase as before
    with pytest.raises(TpsimError, match="lr_schedule"):
        TrainConfig(lr_schedule="linear")


def test_early_stopping_ends_the_run_and_keeps_the_best_epoch(tmp_path, monkeypatch):
    import tpsim.models.training.loop as training

    # scripted validation scores: epoch 2 is the best, epochs 3-5 are not better, 6 would be
    scores = iter([3.0, 2.0, 2.5, 2.1, 2.2, 1.0])
    real = training.evaluate_loss

    def scripted(*args, **kw):
        val = real(*args, **kw)
        ade = next(scores)
        return {**val, "ade": ade, "wsade": ade}

    monkeypatch.setattr(training, "evaluate_loss", scripted)
    s = train(
        _cfg(epochs=6, patience=3), _tracks(), tmp_path / "run", progress=False, log=lambda m: None
    )
    assert s["epochs_done"] == 5 and s["best_epoch"] == 2 and s["best_val_ade"] == 2.0
    assert (
        "no better validation ade in 3 epochs after epoch 2 (stopped after epoch 5)"
        == s["stopped_early"]
    )
    last, _ = read_tensors(tmp_path / "run" / "last.safetensors")
    best, _ = read_tensors(tmp_path / "run" / "best.safetensors")
    assert last["training"]["stopped_early"] == s["stopped_early"]
    assert (
        best["training"]["epochs_done"] == 2
    )  # best.safetensors is the weights of epoch 2, not of the last
    assert {"ade_vehicle", "ade_pedestrian", "ade_bicycle"} <= set(s["history"][0])


def test_resume_refuses_other_settings_naming_what_differs(tmp_path):
    """Issue 23, 9: a resume at another obs, or on other data, mixed settings in one run."""
    import pytest

    from tpsim.errors import TpsimError

    quiet = {"progress": False, "log": lambda m: None}
    train(_cfg(epochs=1), _tracks(), tmp_path / "r", **quiet)
    before = (tmp_path / "r" / "last.safetensors").read_bytes()
    with pytest.raises(
        TpsimError, match=r"cannot resume a run with other settings \(obs 4 -> 5[;)]"
    ):
        train(_cfg(epochs=2, obs=5), _tracks(), tmp_path / "r", resume=True, **quiet)
    with pytest.raises(TpsimError, match=r"lr 0.01 -> 0.001"):
        train(_cfg(epochs=2, lr=1e-3), _tracks(), tmp_path / "r", resume=True, **quiet)
    other = [make_tracks(seed=i + 10, n_frames=30, source=f"tiny_{i}_frame.txt") for i in range(3)]
    with pytest.raises(TpsimError, match=r"--data source 1: rows \d+ -> \d+"):
        train(_cfg(epochs=2), other, tmp_path / "r", resume=True, **quiet)
    assert (
        tmp_path / "r" / "last.safetensors"
    ).read_bytes() == before  # refused before anything is written
    assert (
        train(_cfg(epochs=2), _tracks(), tmp_path / "r", resume=True, **quiet)["epochs_done"] == 2
    )  # epochs may grow


def test_every_number_of_the_training_config_is_checked():
    """Issue 23, 16: TrainConfig goes through tpsim.config; out-of-range values are refused naming
    the key."""
    import math

    import pytest

    from tpsim.errors import TpsimError

    for kw, msg in (
        ({"obs": 5000}, r"obs: must be in \[1, 1000\]"),
        ({"lr": math.inf}, "lr: must be a finite"),
        ({"weights": (1e308, 0.5)}, r"weights\[0\]: must be in \[0, 1\]"),
        ({"observation_max_level": 1e9}, r"observation_max_level: must be in \[0, 10\]"),
        (
            {"hparams": {"node_hidden": 10**9}},
            r"'hparams.node_hidden' is 1000000000, not an integer in \[1, 4096\]",
        ),
        ({"seed": -1}, r"seed: must be in \[0, 2147483647\]"),
        ({"ema": 1.0}, r"ema: must be in \(0, 1\)"),
        ({"lr_schedule": "linear"}, "lr_schedule"),
        ({"patience": 0}, r"patience: must be in \[1, 100000\]"),
        ({"warmup_batches": -1}, r"warmup_batches: must be in \[0, "),
        ({"lr_min_ratio": 2.0}, "lr_min_ratio"),
    ):
        with pytest.raises(TpsimError, match=msg):
            TrainConfig(**kw)
    assert TrainConfig.from_dict({"obs": 6}).obs == 6
    with pytest.raises(TpsimError, match="training config: nosuch: unknown key"):
        TrainConfig.from_dict({"nosuch": 1})
