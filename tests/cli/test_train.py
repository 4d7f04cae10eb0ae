"""`tpsim train` end to end on a tiny hand-made folder, then `tpsim evaluate` on its checkpoint."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import torch

from tests.models.conftest import make_tracks
from tpsim.cli.main import main
from tpsim.format.io import write_tracks


@pytest.fixture
def tiny_folder(tmp_path: Path) -> Path:
    folder = tmp_path / "data"
    folder.mkdir()
    for i in range(3):
        write_tracks(make_tracks(seed=i, source=f"tiny_{i}_frame.txt"), folder / f"tiny_{i}_frame.txt")
    return folder


@pytest.mark.parametrize("flags", [[], ["--scene-frame", "--paper-loss", "--ema", "0.9"]])
def test_train_then_evaluate(tiny_folder: Path, tmp_path: Path, flags: list[str], capsys: pytest.CaptureFixture[str]) -> None:
    torch.set_num_threads(1)
    out = tmp_path / "run"
    args = ["train", "--model", "ed", "--data", str(tiny_folder), "--split", "all", "--epochs", "2",
            "--max-batches", "2", "--threads", "1", "--out", str(out), "--no-progress", *flags]
    assert main(args) == 0
    cfg = json.loads((out / "config.json").read_text())
    assert cfg["max_batches"] == 2
    assert cfg["nll_trains_mean"] == ("--paper-loss" in flags)
    assert cfg["hparams"].get("agent_frame", True) == ("--scene-frame" not in flags)
    assert cfg["ema"] == (0.9 if "--ema" in flags else None)
    assert (out / "last.ema.safetensors").exists() == ("--ema" in flags)
    log = json.loads((out / "log.json").read_text())
    assert [h["batches"] for h in log["history"]] == [2, 2]
    capsys.readouterr()
    assert main(["evaluate", "--model", str(out / "best.safetensors"), "--data", str(tiny_folder), "--no-progress",
                 "--out", str(tmp_path / "eval")]) == 0
    assert "WSADE" in capsys.readouterr().out


def test_train_unknown_model_is_one_line_error(tiny_folder: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["train", "--model", "nope", "--data", str(tiny_folder)]) != 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "unknown model 'nope'" in err[0]


def test_independent_class_weights_flag(tiny_folder: Path, tmp_path: Path) -> None:
    from tpsim.models.checkpoint import load_model

    torch.set_num_threads(1)
    out = tmp_path / "run"
    assert main(["train", "--model", "tp-nocl", "--data", str(tiny_folder), "--split", "all", "--epochs", "1",
                 "--max-batches", "1", "--threads", "1", "--out", str(out), "--no-progress", "--no-shared-base"]) == 0
    model, _ = load_model(out / "best.safetensors")
    assert model.config.shared_base is False and model.node_lstm.x2g.shared_weight is None


def test_train_mixes_sources(tiny_folder: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    torch.set_num_threads(1)
    gen = tmp_path / "gen"
    write_tracks(make_tracks(n_frames=40, seed=7, source="g.txt"), gen / "g.txt")
    out = tmp_path / "mix"
    base = ["train", "--model", "ed", "--data", str(tiny_folder), "--data", str(gen), "--split", "all", "--epochs", "1",
            "--max-batches", "3", "--threads", "1", "--out", str(out), "--no-progress"]
    assert main([*base, "--weights", "1"]) == 1
    assert "1 weight(s) for 2 --data source(s)" in capsys.readouterr().err
    assert main([*base, "--weights", "0.7,0.3", "--observation", "apollo", "--scene-frame", "--reflect"]) == 0
    log = json.loads((out / "log.json").read_text())
    assert [s["path"] for s in log["sources"]] == [str(tiny_folder), str(gen)] and log["weights"] == [0.7, 0.3]
    cfg = json.loads((out / "config.json").read_text())
    assert cfg["reflect"] and cfg["observation"] == "apollo" and cfg["weights"] == [0.7, 0.3]
    assert main([*base, "--observation", "nosuchpreset"]) == 1
    assert "nosuchpreset" in capsys.readouterr().err


def test_train_a_direct_model_with_cosine_schedule_and_patience(tiny_folder: Path, tmp_path: Path) -> None:
    torch.set_num_threads(1)
    out = tmp_path / "run"
    assert main(["train", "--model", "res-mlp", "--data", str(tiny_folder), "--split", "all", "--epochs", "3",
                 "--max-batches", "2", "--threads", "1", "--out", str(out), "--no-progress", "--lr-schedule", "cosine",
                 "--warmup", "1", "--patience", "2"]) == 0
    cfg = json.loads((out / "config.json").read_text())
    assert (cfg["lr_schedule"], cfg["warmup_batches"], cfg["patience"]) == ("cosine", 1, 2)
    log = json.loads((out / "log.json").read_text())
    assert log["history"][-1]["lr"] < log["history"][1]["lr"]
    assert main(["train", "--model", "res-mlp", "--data", str(tiny_folder), "--out", str(tmp_path / "x"),
                 "--lr-schedule", "linear"]) == 1
