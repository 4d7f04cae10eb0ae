"""Scratch folders of a worker are removed on every exit path; only the dead worker's own go."""

from __future__ import annotations

import ctypes
import os
import tempfile
import time
from pathlib import Path

import pytest

from tpsim.simulators.lifetime import remove_scratch, scratch_dir
from tpsim.simulators.process import SimulationCrashed, run_in_process


def _scratch_then(how: str) -> str:
    """Make a scratch folder like the SUMO runner, then end as ``how`` says."""
    with scratch_dir("sumo") as d:
        (Path(d) / "demand.rou.xml").write_text("<routes/>")
        if how == "exit":
            os._exit(3)
        if how == "segfault":
            ctypes.string_at(0)
        if how == "hang":
            time.sleep(60)
        if how == "raise":
            raise ValueError("bad scenario")
        return d


@pytest.fixture
def scratch(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("TMPDIR", str(tmp_path))  # the spawned worker's temporary folder
    monkeypatch.setattr(tempfile, "tempdir", None)  # and ours, re-read from TMPDIR
    return tmp_path


@pytest.mark.parametrize(
    "how,error",
    [
        ("return", None),
        ("raise", ValueError),
        ("exit", SimulationCrashed),
        ("segfault", SimulationCrashed),
        ("hang", SimulationCrashed),
    ],
)
def test_no_scratch_folder_survives_the_worker(
    scratch: Path, how: str, error: type[BaseException] | None
) -> None:
    if error is None:
        assert Path(run_in_process(_scratch_then, how)).name.startswith("tpsim-sumo-")
    else:
        with pytest.raises(error):
            # only the hanging worker needs the short timeout; a loaded machine takes seconds to
            # spawn
            run_in_process(_scratch_then, how, timeout=1.5 if how == "hang" else 120)
    assert list(scratch.iterdir()) == []


def test_remove_scratch_takes_only_that_pid(scratch: Path) -> None:
    for name in (
        "tpsim-sumo-123-a",
        "tpsim-crossroad-123-b",
        "tpsim-sumo-1234-c",
        "tpsim-sumo-12-d",
        "other-123-e",
    ):
        (scratch / name).mkdir()
    assert remove_scratch(123) == 2
    assert sorted(p.name for p in scratch.iterdir()) == [
        "other-123-e",
        "tpsim-sumo-12-d",
        "tpsim-sumo-1234-c",
    ]


def test_a_killed_writers_hidden_folder_is_removed_by_the_next_write(tmp_path: Path) -> None:
    import numpy as np

    from tpsim.format.tracks import Tracks
    from tpsim.simulators.recording import write_run

    dead = tmp_path / ".run.999999999.abc123.tmp"  # no such pid: a writer SIGKILLed mid-write
    alive = tmp_path / f".run.{os.getpid()}.def456.tmp"  # a writer still at work
    for d in (dead, alive):
        d.mkdir()
        (d / "run_0_frame.txt").write_text("0 1 1 0")
    tracks = Tracks.from_columns(
        frame=np.array([0, 1]),
        object_id=np.array([1, 1]),
        object_type=np.array([1, 1]),
        x=np.array([0.0, 1.0]),
        y=np.array([0.0, 0.0]),
    )
    write_run(tmp_path / "run", tracks, {}, prefix="run")
    assert sorted(p.name for p in tmp_path.iterdir()) == [alive.name, "run"]
