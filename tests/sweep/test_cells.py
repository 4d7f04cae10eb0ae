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
    record = json.loads((folder / "cell.json").read_text())
    assert record["key"] == CELL.key() and set(record["sha256"]) == {
        "metadata.json",
        "fakecross_0_frame.txt",
    }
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


def test_new_axes_in_name_and_key(tmp_path: Path) -> None:
    c = Cell("crossroad", 1.0, 2, 60.0, observation="apollo*2", pedestrians=0.5, bicycles=2.0)
    assert c.name == "crossroad_d1_oapollox2_p0.5_b2_s2"
    assert c.variant == "obs apollo*2, ped x0.5, bic x2"
    assert Cell("crossroad", 1.0, 2, 60.0, observation="cfg/my obs.toml").name.startswith(
        "crossroad_d1_omy-obs-"
    )
    key = c.key()
    assert (key["observation"], key["pedestrians"], key["bicycles"]) == ("apollo*2", 0.5, 2.0)
    # a cached folder of another multiplier is not reused, even under the same name
    cells = tmp_path / "out" / "cells"
    plain = Cell("fakecross", 1.0, 0, 20.0, pedestrians=2.0)
    folder, _ = ensure_cell(plain, cells, fake_generate)
    assert cached_cell(folder, plain)
    assert not cached_cell(folder, Cell("fakecross", 1.0, 0, 20.0, pedestrians=3.0))
    meta = json.loads((folder / "metadata.json").read_text())
    meta["pedestrians"] = 1.0  # the generator's record must agree with the key
    (folder / "metadata.json").write_text(json.dumps(meta))
    assert not cached_cell(folder, plain)


def _cut_at_line(path: Path) -> None:
    lines = path.read_text().splitlines(keepends=True)
    path.write_text("".join(lines[: len(lines) // 2]))


def _cut_mid_line(path: Path) -> None:
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2 + 3])


def _append_row(path: Path) -> None:
    path.write_text(path.read_text() + "99 1 1 0.000 0.000 0.000 4.000 2.000 1.500 0.000\n")


def _emptied(path: Path) -> None:
    path.write_text("")


@pytest.mark.parametrize(
    "damage", [_cut_at_line, _cut_mid_line, _append_row, _emptied, Path.unlink]
)
def test_damaged_cell_file_is_regenerated_to_the_same_bytes(tmp_path: Path, damage) -> None:
    cells = tmp_path / "out" / "cells"
    folder, _ = ensure_cell(CELL, cells, fake_generate)
    data_file = folder / "fakecross_0_frame.txt"
    original = data_file.read_bytes()
    assert len(original.splitlines()) >= 2, "the fixture must have lines to cut"
    damage(data_file)
    assert not cached_cell(folder, CELL)
    _, reused = ensure_cell(CELL, cells, fake_generate)
    assert not reused and data_file.read_bytes() == original and cached_cell(folder, CELL)


def test_cell_without_recorded_checksums_is_not_trusted(tmp_path: Path) -> None:
    """A cell.json from before checksums were recorded (the bare key) is regenerated."""
    cells = tmp_path / "out" / "cells"
    folder, _ = ensure_cell(CELL, cells, fake_generate)
    (folder / "cell.json").write_text(json.dumps(CELL.key()))
    assert not cached_cell(folder, CELL)


def test_observation_files_of_one_name_in_two_folders_are_two_cells(tmp_path: Path) -> None:
    from tpsim.observation.config import PRESETS_DIR

    for folder, level in (("a", "1"), ("b", "2")):
        (tmp_path / folder).mkdir()
        text = (PRESETS_DIR / "apollo.toml").read_text()
        (tmp_path / folder / "obs.toml").write_text(text + f"\n# variant {level}\n")
    a = Cell("fakecross", 1.0, 0, 20.0, observation=str(tmp_path / "a" / "obs.toml"))
    b = Cell("fakecross", 1.0, 0, 20.0, observation=str(tmp_path / "b" / "obs.toml"))
    assert a.name != b.name and a.key() != b.key()
    cells = tmp_path / "out" / "cells"
    for cell in (a, b):
        ensure_cell(cell, cells, fake_generate)
    assert all(
        ensure_cell(cell, cells, fake_generate)[1] for cell in (a, b)
    )  # both cached, side by side


def test_the_key_covers_every_file_the_scenario_reads(tmp_path: Path) -> None:
    """The network a scenario names (found through its resolved config), by content."""
    from tpsim.resources import data_dir

    net = tmp_path / "my.net.xml"
    net.write_bytes((data_dir("sumo_nets") / "crossroad.net.xml").read_bytes())
    scenario = tmp_path / "mine.toml"
    scenario.write_text(
        (data_dir("scenarios") / "crossroad.toml")
        .read_text()
        .replace('network = "crossroad"', 'network = "my.net.xml"')
    )
    cell = Cell(str(scenario), 1.0, 0, 30.0)
    before = cell.key()
    # the shipped crossroad names its behaviour overlay: it is read, so it is in the key
    names = sorted(name for name, _ in before["input_sha256"])
    assert names == ["crossroad-apollo.toml", "mine.toml", "my.net.xml"]
    plain = Cell(str(scenario), 1.0, 0, 30.0, behaviour="none")
    assert sorted(n for n, _ in plain.key()["input_sha256"]) == ["mine.toml", "my.net.xml"]
    assert plain.key()["behaviour"] == "none" and "behaviour" not in before
    assert plain.name == "mine_d1_hnone_s0" and cell.name == "mine_d1_s0"
    net.write_bytes(net.read_bytes().replace(b'speed="11.11"', b'speed="11.10"', 1))
    after = cell.key()
    assert (
        after["scenario_sha256"] == before["scenario_sha256"]
        and after["input_sha256"] != before["input_sha256"]
    )


def test_referenced_files_are_found_anywhere_in_a_config(tmp_path: Path) -> None:
    from dataclasses import dataclass

    from tpsim.simulators.scenario import referenced_files

    (tmp_path / "overlay.toml").write_text("x = 1")
    (tmp_path / "abs.xml").write_text("<a/>")

    @dataclass(frozen=True)
    class Inner:
        files: tuple = ("overlay.toml", "not-a-file.toml")

    config = {
        "inner": Inner(),
        "nested": [{"add": tmp_path / "abs.xml"}],
        "name": "crossroad",
        "n": 3,
    }
    assert referenced_files(config, tmp_path) == [
        (tmp_path / "abs.xml").resolve(),
        (tmp_path / "overlay.toml").resolve(),
    ]


def test_the_libraries_versions_are_in_the_key(monkeypatch: pytest.MonkeyPatch) -> None:
    import importlib.metadata

    import tpsim.sweep.cells as cells_mod

    assert {"eclipse-sumo", "highway-env", "numpy"} <= set(cells_mod.fingerprinted_libraries())
    real = importlib.metadata.version
    before = cells_mod.generator_fingerprint.__wrapped__()
    monkeypatch.setattr(
        importlib.metadata, "version", lambda d: "0.0-test" if d == "numpy" else real(d)
    )
    assert cells_mod.generator_fingerprint.__wrapped__() != before


def test_a_backend_declares_the_libraries_its_cells_depend_on(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """A new backend's distribution joins the key through its SIMULATORS entry alone."""
    import importlib.metadata

    import tpsim.sweep.cells as cells_mod
    from tpsim.simulators.base import SIMULATORS, Backend

    before = cells_mod.generator_fingerprint.__wrapped__()
    monkeypatch.setitem(
        SIMULATORS, "toy", Backend("tpsim.simulators.sumo.backend:SUMO", libraries=("toy-sim",))
    )
    assert cells_mod.fingerprinted_libraries()[-2:] == ("toy-sim", "numpy")
    with_toy = cells_mod.generator_fingerprint.__wrapped__()
    assert with_toy != before  # "toy-sim=none" is hashed in
    real = importlib.metadata.version
    monkeypatch.setattr(
        importlib.metadata, "version", lambda d: "9.9" if d == "toy-sim" else real(d)
    )
    assert cells_mod.generator_fingerprint.__wrapped__() != with_toy


def test_the_cache_key_is_the_one_cells_were_cached_under() -> None:
    """The key derived from CommonConfig's fields is, key for key, the hand-written one: a
    changed key would rerun every cached cell."""
    c = Cell("fakecross", 0.5, 3, 20.0, observation="apollo*2", pedestrians=0.5, bicycles=2.0)
    key = c.key()
    assert sorted(key) == sorted(
        [
            "scenario",
            "scenario_sha256",
            "input_sha256",
            "density",
            "seed",
            "duration",
            "observation",
            "observation_sha256",
            "pedestrians",
            "bicycles",
            "tpsim_version",
            "generator_sha256",
        ]
    )
    axes = ("scenario", "density", "seed", "duration", "observation", "pedestrians", "bicycles")
    assert [key[k] for k in axes] == ["fakecross", 0.5, 3, 20.0, "apollo*2", 0.5, 2.0]
    assert c.common() == {
        "seed": 3,
        "duration": 20.0,
        "density": 0.5,
        "pedestrians": 0.5,
        "bicycles": 2.0,
    }


def test_cell_and_sweep_cover_the_common_fields_they_derive() -> None:
    """A class demand added to CommonConfig needs a field in Cell, SweepTable and Sweep (the
    rest is derived); this names the one missing."""
    from dataclasses import fields

    from tpsim.simulators.base import CommonConfig
    from tpsim.sweep.cells import CELL_COMMON, CLASS_DEMANDS
    from tpsim.sweep.config import Sweep, SweepTable

    assert CLASS_DEMANDS == ("pedestrians", "bicycles")
    assert set(CELL_COMMON) == {f.name for f in fields(CommonConfig)} - {"simulator", "name"}
    assert set(CELL_COMMON) <= {f.name for f in fields(Cell)}
    for cls in (SweepTable, Sweep):
        assert set(CLASS_DEMANDS) <= {f.name for f in fields(cls)}, cls


def test_a_sweep_behaviour_reaches_every_cell() -> None:
    """``behaviour`` (sweep TOML or --behaviour) is every cell's overlay; without it each cell
    follows its scenario's own key (None)."""
    from tpsim.sweep.config import resolve_sweep
    from tpsim.sweep.run import cells_of

    plain = cells_of(resolve_sweep({"scenarios": ["crossroad"], "seeds": 2}))
    assert plain and all(c.behaviour is None for c in plain)
    none = cells_of(resolve_sweep({"scenarios": ["crossroad"], "seeds": 2, "behaviour": "none"}))
    assert [c.behaviour for c in none] == ["none", "none"]
    assert {c.name for c in none}.isdisjoint(c.name for c in plain)
