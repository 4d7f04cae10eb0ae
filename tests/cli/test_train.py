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
        write_tracks(
            make_tracks(seed=i, source=f"tiny_{i}_frame.txt"), folder / f"tiny_{i}_frame.txt"
        )
    return folder


@pytest.mark.parametrize(
    "flags", [[], ["--scene-frame", "--paper-loss", "--ema", "0.9"], ["--swa-start", "2"]]
)
def test_train_then_evaluate(
    tiny_folder: Path, tmp_path: Path, flags: list[str], capsys: pytest.CaptureFixture[str]
) -> None:
    torch.set_num_threads(1)
    out = tmp_path / "run"
    args = [
        "train",
        "--model",
        "ed",
        "--data",
        str(tiny_folder),
        "--split",
        "all",
        "--epochs",
        "2",
        "--max-batches",
        "2",
        "--threads",
        "1",
        "--out",
        str(out),
        "--no-progress",
        *flags,
    ]
    assert main(args) == 0
    cfg = json.loads((out / "config.json").read_text())
    assert cfg["max_batches"] == 2
    assert cfg["nll_trains_mean"] == ("--paper-loss" in flags)
    assert cfg["hparams"].get("agent_frame", True) == ("--scene-frame" not in flags)
    assert cfg["ema"] == (0.9 if "--ema" in flags else None)
    assert (out / "last.ema.safetensors").exists() == ("--ema" in flags)
    assert cfg["swa_start"] == (2 if "--swa-start" in flags else None)
    assert (out / "last.swa.safetensors").exists() == ("--swa-start" in flags)
    log = json.loads((out / "log.json").read_text())
    assert [h["batches"] for h in log["history"]] == [2, 2]
    capsys.readouterr()
    assert (
        main(
            [
                "evaluate",
                "--model",
                str(out / "best.safetensors"),
                "--data",
                str(tiny_folder),
                "--no-progress",
                "--out",
                str(tmp_path / "eval"),
            ]
        )
        == 0
    )
    assert "WSADE" in capsys.readouterr().out


def test_train_unknown_model_is_one_line_error(
    tiny_folder: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["train", "--model", "nope", "--data", str(tiny_folder)]) != 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "unknown model 'nope'" in err[0]


def test_independent_class_weights_flag(tiny_folder: Path, tmp_path: Path) -> None:
    from tpsim.models.training.checkpoint import load_model

    torch.set_num_threads(1)
    out = tmp_path / "run"
    assert (
        main(
            [
                "train",
                "--model",
                "tp-nocl",
                "--data",
                str(tiny_folder),
                "--split",
                "all",
                "--epochs",
                "1",
                "--max-batches",
                "1",
                "--threads",
                "1",
                "--out",
                str(out),
                "--no-progress",
                "--no-shared-base",
            ]
        )
        == 0
    )
    model, _ = load_model(out / "best.safetensors")
    assert model.config.shared_base is False and model.node_lstm.x2g.shared_weight is None


def test_train_mixes_sources(
    tiny_folder: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    torch.set_num_threads(1)
    gen = tmp_path / "gen"
    write_tracks(make_tracks(n_frames=40, seed=7, source="g.txt"), gen / "g.txt")
    out = tmp_path / "mix"
    base = [
        "train",
        "--model",
        "ed",
        "--data",
        str(tiny_folder),
        "--data",
        str(gen),
        "--split",
        "all",
        "--epochs",
        "1",
        "--max-batches",
        "3",
        "--threads",
        "1",
        "--out",
        str(out),
        "--no-progress",
    ]
    assert main([*base, "--weights", "1"]) == 2  # a usage error
    assert "1 weight(s) for 2 --data source(s)" in capsys.readouterr().err
    assert (
        main(
            [*base, "--weights", "0.7,0.3", "--observation", "apollo", "--scene-frame", "--reflect"]
        )
        == 0
    )
    log = json.loads((out / "log.json").read_text())
    assert [s["path"] for s in log["sources"]] == [str(tiny_folder), str(gen)] and log[
        "weights"
    ] == [0.7, 0.3]
    cfg = json.loads((out / "config.json").read_text())
    assert cfg["reflect"] and cfg["observation"] == "apollo" and cfg["weights"] == [0.7, 0.3]
    assert main([*base, "--observation", "nosuchpreset"]) == 1
    assert "nosuchpreset" in capsys.readouterr().err


def test_train_a_direct_model_with_cosine_schedule_and_patience(
    tiny_folder: Path, tmp_path: Path
) -> None:
    torch.set_num_threads(1)
    out = tmp_path / "run"
    assert (
        main(
            [
                "train",
                "--model",
                "res-mlp",
                "--data",
                str(tiny_folder),
                "--split",
                "all",
                "--epochs",
                "3",
                "--max-batches",
                "2",
                "--threads",
                "1",
                "--out",
                str(out),
                "--no-progress",
                "--lr-schedule",
                "cosine",
                "--warmup",
                "1",
                "--patience",
                "2",
            ]
        )
        == 0
    )
    cfg = json.loads((out / "config.json").read_text())
    assert (cfg["lr_schedule"], cfg["warmup_batches"], cfg["patience"]) == ("cosine", 1, 2)
    log = json.loads((out / "log.json").read_text())
    assert log["history"][-1]["lr"] < log["history"][1]["lr"]
    assert (
        main(
            [
                "train",
                "--model",
                "res-mlp",
                "--data",
                str(tiny_folder),
                "--out",
                str(tmp_path / "x"),
                "--lr-schedule",
                "linear",
            ]
        )
        == 2
    )  # a usage error, before any work
    for flag, value in (("--warmup", "-1"), ("--patience", "0"), ("--patience", "100001")):
        assert (
            main(
                [
                    "train",
                    "--model",
                    "res-mlp",
                    "--data",
                    str(tiny_folder),
                    "--out",
                    str(tmp_path / "x"),
                    flag,
                    value,
                ]
            )
            == 2
        )
    assert not (tmp_path / "x").exists()


def test_schedule_flags_declare_the_training_configs_bounds() -> None:
    """The CLI's copies of TrainConfig's schedule bounds (the CLI module does not import torch)
    agree."""
    import typing

    from tpsim.cli import train as cli
    from tpsim.models.training.loop import TrainConfig

    hints = typing.get_type_hints(TrainConfig, include_extras=True)
    assert typing.get_args(hints["lr_schedule"]) == cli.LR_SCHEDULES
    assert typing.get_args(hints["warmup_batches"])[1].hi == cli.WARMUP_MAX
    patience = typing.get_args(typing.get_args(hints["patience"])[0])[1]
    assert (patience.lo, patience.hi) == (1, cli.PATIENCE_MAX)


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}


def test_overwrite_keeps_the_old_run_until_the_new_one_is_complete(
    tiny_folder: Path,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    import tpsim.models.training.loop

    torch.set_num_threads(1)
    out = tmp_path / "run"
    base = [
        "train",
        "--model",
        "ed",
        "--split",
        "all",
        "--epochs",
        "1",
        "--max-batches",
        "1",
        "--threads",
        "1",
        "--out",
        str(out),
        "--no-progress",
    ]
    assert main([*base, "--data", str(tiny_folder)]) == 0
    old = _snapshot(out)
    short = tmp_path / "short"
    write_tracks(make_tracks(n_frames=5, source="s_0"), short / "s_0_frame.txt")
    # a user error found once training has started (the second source has no window)
    assert (
        main(
            [
                *base,
                "--data",
                str(tiny_folder),
                "--data",
                str(short),
                "--weights",
                "0.5,0.5",
                "--overwrite",
            ]
        )
        == 1
    )
    err = capsys.readouterr().err
    assert "no training window" in err and ".tmp" not in err, err
    assert _snapshot(out) == old
    real = tpsim.models.training.loop.train

    def interrupted(
        cfg, groups, folder, **kw
    ):  # Ctrl-C in the middle of an epoch, files already written
        Path(folder).mkdir(parents=True, exist_ok=True)
        (Path(folder) / "config.json").write_text("{}")
        raise KeyboardInterrupt

    monkeypatch.setattr(tpsim.models.training.loop, "train", interrupted)
    assert main([*base, "--data", str(tiny_folder), "--overwrite", "--seed", "1"]) == 130
    assert _snapshot(out) == old and sorted(p.name for p in tmp_path.iterdir()) == [
        "data",
        "run",
        "short",
    ]
    monkeypatch.setattr(tpsim.models.training.loop, "train", real)
    assert main([*base, "--data", str(tiny_folder), "--overwrite", "--seed", "1"]) == 0
    assert json.loads((out / "config.json").read_text())["seed"] == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == ["data", "run", "short"]


def test_train_leaves_no_torch_cache_in_tmpdir(tiny_folder: Path, tmp_path: Path) -> None:
    """torch creates $TMPDIR/torchinductor_<user> when an optimizer is first built (a fresh
    process)."""
    import os
    import subprocess
    import sys

    scratch = tmp_path / "tmp"
    scratch.mkdir()
    root = Path(__file__).resolve().parents[2]
    env = {k: v for k, v in os.environ.items() if k != "TORCHINDUCTOR_CACHE_DIR"}
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "tpsim.cli.main",
            "train",
            "--model",
            "ed",
            "--data",
            str(tiny_folder),
            "--split",
            "all",
            "--epochs",
            "1",
            "--max-batches",
            "1",
            "--threads",
            "1",
            "--out",
            str(tmp_path / "run"),
            "--no-progress",
        ],
        env={**env, "TMPDIR": str(scratch), "PYTHONPATH": str(root)},
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr
    assert list(scratch.iterdir()) == []


def test_resume_with_other_data_or_obs_is_refused(
    tiny_folder: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Issue 23, 9: `train --resume` at another obs or on other --data mixed two runs in one
    folder."""
    torch.set_num_threads(1)
    other = tmp_path / "other"
    other.mkdir()
    for i in range(3):
        write_tracks(
            make_tracks(seed=10 + i, source=f"o_{i}_frame.txt"), other / f"o_{i}_frame.txt"
        )
    out = tmp_path / "run"
    base = [
        "train",
        "--model",
        "ed",
        "--split",
        "all",
        "--max-batches",
        "1",
        "--threads",
        "1",
        "--out",
        str(out),
        "--no-progress",
    ]
    assert main([*base, "--data", str(tiny_folder), "--epochs", "1"]) == 0
    log = (out / "log.json").read_text()
    capsys.readouterr()
    assert main([*base, "--data", str(other), "--epochs", "2", "--resume"]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"--data source 1: path '{tiny_folder}' -> '{other}'" in err
    assert main([*base, "--data", str(tiny_folder), "--epochs", "2", "--obs", "3", "--resume"]) == 1
    assert "obs 4 -> 3" in capsys.readouterr().err
    assert (out / "log.json").read_text() == log  # the run is as it was
    assert main([*base, "--data", str(tiny_folder), "--epochs", "2", "--resume"]) == 0
