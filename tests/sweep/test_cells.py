from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.sweep.fakes import CALLS_FILE, failing_generate, fake_generate
from tpsim.sweep.cells import Cell, cached_cell, ensure_cell

CELL = Cell(scenario="fakecross", density=0.5, seed=3, duration=20.0)


def calls(root: Path) -> list[str]:
    f = root / CALLS_FILE
    return f.read_text().split() if f.exists() else []


def test_cell_name_and_key() -> None:
    assert CELL.name == "fakecross_d0.5_s3"
    assert Cell("scenarios/crossroad.toml", 2.0, 0, None).name == "crossroad_d2_s0"
    key = Cell("crossroad", 1.0, 0, 60.0).key()
    assert key["scenario_sha256"] and len(key["scenario_sha256"]) == 64  # the scenario file's hash
    assert CELL.key()["scenario_sha256"] is None


def test_generated_once_then_reused(tmp_path: Path) -> None:
    cells = tmp_path / "out" / "cells"
    folder, reused = ensure_cell(CELL, cells, fake_generate)
    assert not reused and folder == cells / CELL.name
    assert json.loads((folder / "cell.json").read_text()) == CELL.key()
    folder2, reused2 = ensure_cell(CELL, cells, fake_generate)
    assert reused2 and folder2 == folder
    assert calls(tmp_path / "out") == [CELL.name]
    assert sorted(p.name for p in cells.iterdir()) == [CELL.name]  # no temporary left


def test_other_metadata_is_regenerated(tmp_path: Path) -> None:
    cells = tmp_path / "out" / "cells"
    ensure_cell(CELL, cells, fake_generate)
    other = Cell(CELL.scenario, CELL.density, CELL.seed, 30.0)  # same folder name, other duration
    assert other.name == CELL.name and not cached_cell(cells / CELL.name, other)
    _, reused = ensure_cell(other, cells, fake_generate)
    assert not reused and cached_cell(cells / CELL.name, other)
    meta = json.loads((cells / CELL.name / "metadata.json").read_text())
    assert meta["duration_s"] == 30.0


def test_tampered_metadata_is_not_trusted(tmp_path: Path) -> None:
    cells = tmp_path / "out" / "cells"
    folder, _ = ensure_cell(CELL, cells, fake_generate)
    meta = json.loads((folder / "metadata.json").read_text())
    meta["seed"] = 4
    (folder / "metadata.json").write_text(json.dumps(meta))
    assert not cached_cell(folder, CELL)
    (folder / "metadata.json").unlink()
    assert not cached_cell(folder, CELL)


def test_crash_mid_generation_leaves_no_cell(tmp_path: Path) -> None:
    cells = tmp_path / "out" / "cells"
    with pytest.raises(RuntimeError, match="simulated crash"):
        ensure_cell(CELL, cells, failing_generate)
    assert list(cells.iterdir()) == []
    _, reused = ensure_cell(CELL, cells, fake_generate)
    assert not reused


def test_half_written_temporary_folder_is_removed(tmp_path: Path) -> None:
    cells = tmp_path / "out" / "cells"
    # what a killed run leaves: a partial folder with a truncated file and no cell.json
    partial = cells / f".{CELL.name}.abc123.partial" / CELL.name
    partial.mkdir(parents=True)
    (partial / "fakecross_0_frame.txt").write_text("0 1 1 3.0")
    folder, reused = ensure_cell(CELL, cells, fake_generate)
    assert not reused and cached_cell(folder, CELL)
    assert sorted(p.name for p in cells.iterdir()) == [CELL.name]


def test_generator_code_change_invalidates(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import tpsim.sweep.cells as cells_mod

    cells = tmp_path / "out" / "cells"
    folder, _ = ensure_cell(CELL, cells, fake_generate)
    assert len(CELL.key()["generator_sha256"]) == 64
    monkeypatch.setattr(cells_mod, "generator_fingerprint", lambda: "0" * 64)
    assert not cached_cell(folder, CELL)
    _, reused = ensure_cell(CELL, cells, fake_generate)
    assert not reused and cached_cell(folder, CELL)
