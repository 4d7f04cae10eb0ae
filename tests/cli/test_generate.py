"""``tpsim generate`` through the CLI entry point: exit codes and messages."""

from __future__ import annotations

import json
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


def test_class_demand_flags_reach_the_run(tmp_path: Path) -> None:
    out = tmp_path / "run"
    args = ["generate", "-s", "crossroad", "--duration", "20", "--seed", "4", "--no-progress"]
    assert main([*args, "--pedestrians", "0", "--bicycles", "2", "--out", str(out)]) == 0
    from tpsim.format.io import read_tracks
    from tpsim.simulators.scenario import load_scenario

    types = set(read_tracks(out / "crossroad_0_frame.txt").object_type.tolist())
    assert 3 not in types and 4 in types  # no pedestrian, bicycles still there
    table = load_scenario(out / "scenario.toml")[2]
    assert (table["pedestrians"], table["bicycles"]) == (0.0, 2.0)
    meta = json.loads((out / "metadata.json").read_text())
    assert (meta["pedestrians"], meta["bicycles"]) == (0.0, 2.0)


@pytest.mark.parametrize(
    ("flag", "value", "message"),
    [
        ("--pedestrians", "-1", "Invalid value for '--pedestrians': -1 is not a finite number in"),
        ("--bicycles", "nan", "Invalid value for '--bicycles': nan is not a finite number in"),
        ("--bicycles", "101", "Invalid value for '--bicycles': 101 is not a finite number in"),
    ],
)
def test_class_demand_flags_refuse_bad_values(
    tmp_path: Path, capsys: pytest.CaptureFixture, flag: str, value: str, message: str
) -> None:
    out = tmp_path / "run"
    assert main(["generate", "-s", "crossroad", flag, value, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert message in err and "[0, 100]" in err and "Traceback" not in err
    assert not out.exists()
