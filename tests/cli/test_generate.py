"""``tpsim generate`` through the CLI entry point: exit codes and messages."""

from __future__ import annotations

from pathlib import Path

import pytest

from tpsim.cli.main import main


def test_generate_writes_valid_files_and_refuses_to_overwrite(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    out = tmp_path / "run"
    args = [
        "generate",
        "--scenario",
        "crossroad",
        "--duration",
        "20",
        "--seed",
        "4",
        "--out",
        str(out),
        "--no-progress",
    ]
    assert main(args) == 0
    assert (out / "crossroad_0_frame.txt").exists() and (out / "scenario.toml").exists()
    assert main(["validate", str(out)]) == 0
    capsys.readouterr()
    assert main(args) == 1
    assert "output folder exists (pass --overwrite" in capsys.readouterr().err
    assert main([*args, "--overwrite", "--density", "0.5"]) == 0


def test_unknown_scenario_and_listing(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    assert main(["generate", "--scenario", "atlantis", "--out", str(tmp_path / "x")]) == 1
    err = capsys.readouterr().err
    assert (
        err.startswith("tpsim: error: unknown scenario 'atlantis' (known: ") and "crossroad" in err
    )
    assert "Traceback" not in err
    assert main(["generate", "--list"]) == 0
    assert "crossroad" in capsys.readouterr().out.split()
