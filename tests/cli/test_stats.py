"""``tpsim stats`` through the CLI entry point."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tpsim.cli.main import main


def test_stats_prints_and_writes_json(tiny_file: Path, tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    j = tmp_path / "s.json"
    assert main(["stats", str(tiny_file), str(tiny_file.parent), "--json", str(j)]) == 0
    out = capsys.readouterr().out
    assert "agents per frame (mean)" in out and "vehicle: speed median, moving [m/s]" in out
    data = json.loads(j.read_text())
    s = data[str(tiny_file)]
    assert s["agents_per_frame_max"] == 3 and s["classes"]["vehicle"]["speed_median"] == 4.0


def test_stats_on_missing_path_is_a_clear_error(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    assert main(["stats", str(tmp_path / "nothing")]) == 1
    assert "tpsim: error:" in capsys.readouterr().err
    (tmp_path / "empty").mkdir()
    assert main(["stats", str(tmp_path / "empty")]) == 1
    assert "no trajectory files" in capsys.readouterr().err
