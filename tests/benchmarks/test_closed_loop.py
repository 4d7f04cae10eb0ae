"""benchmarks/closed_loop.py's run command on fake episodes (no simulator): a finished cell file
(or one of more seeds) is kept when its chunks are gone, and a cell grown to more seeds runs only
its new chunks."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import tpsim.planning.closed_loop as cl
import tpsim.sweep.executors as executors
from benchmarks import closed_loop
from tpsim.planning.ladder import read_cell


def _fake(monkeypatch: Any) -> list[int]:
    """Episodes without a simulator, and the chunks run in this process; returns the first seed
    of every chunk evaluated."""
    ran: list[int] = []

    def evaluate(env: str, predictor: str, n: int, seed: int, **kw: Any) -> tuple[dict, list]:
        ran.append(seed)
        logs = [
            cl.EpisodeLog(
                seed=s,
                ttc=[2.0],
                score_ttc=[2.0],
                speed=[5.0, 5.0],
                heading=[0.0, 0.0],
                accel=[0.0],
                latency=[0.001],
                progress=10.0,
                route_length=20.0,
                steps=1,
                arrived=True,
            )
            for s in range(seed, seed + n)
        ]
        return {"wall_s": 1.0}, logs

    def run_tasks(tasks, executor, workers, address=None, on_done=None, fn=None):
        out = [fn(t) for t in tasks]
        for r in out:
            on_done(r)
        return out

    monkeypatch.setattr(cl, "evaluate", evaluate)
    monkeypatch.setattr(executors, "run_tasks", run_tasks)
    return ran


def _run(tmp_path: Path, episodes: int, *extra: str) -> int:
    return closed_loop.main(
        [
            "run",
            "--env",
            "tpsim/StreetPredict-v0",
            "--family",
            "pedestrian_stepout",
            "--observation",
            "apollo",
            "--predictor",
            "cv",
            "--episodes",
            str(episodes),
            "--chunk",
            "2",
            "--chunks",
            str(tmp_path / "chunks"),
            "--cells",
            str(tmp_path / "cells"),
            *extra,
        ]
    )


def test_a_finished_cell_is_kept_and_a_grown_one_runs_its_new_chunks(tmp_path, monkeypatch):
    import shutil

    ran = _fake(monkeypatch)
    cell = tmp_path / "cells" / "StreetPredict-v0_pedestrian_stepout_apollo_d1_cv.json"
    assert _run(tmp_path, 4) == 0 and ran == [0, 2]
    assert read_cell(cell)["episodes"] == 4
    shutil.rmtree(tmp_path / "chunks")  # scratch: gone, the cell file stays the result
    assert _run(tmp_path, 4) == 0 and ran == [0, 2]  # kept, nothing run
    assert _run(tmp_path, 4, "--overwrite") == 0 and ran == [0, 2, 0, 2]
    assert _run(tmp_path, 6) == 0 and ran == [0, 2, 0, 2, 4]  # the chunks there are reused
    back = read_cell(cell)
    assert back["episodes"] == 6
    assert [e["seed"] for e in back["episodes_detail"]] == list(range(6))
    shutil.rmtree(tmp_path / "chunks")
    assert _run(tmp_path, 4) == 0 and ran == [0, 2, 0, 2, 4]  # a cell of more seeds is kept
    assert read_cell(cell)["episodes"] == 6
