"""Executor dispatch and errors (the identical-tables check runs both executors in
tests/cli/test_sweep.py)."""

from __future__ import annotations

import sys

import pytest

from tpsim.errors import TpsimError
from tpsim.sweep.executors import run_tasks


def test_missing_ray_is_a_clear_error(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "ray", None)  # makes `import ray` fail
    with pytest.raises(TpsimError, match=r"the ray executor needs Ray: pip install 'tpsim\[ray\]'"):
        run_tasks([], "ray", 1)


def test_ray_address_needs_the_ray_executor() -> None:
    with pytest.raises(TpsimError, match="--ray-address needs --executor ray"):
        run_tasks([], "local", 1, address="127.0.0.1:6379")


def test_unknown_executor() -> None:
    with pytest.raises(TpsimError, match="unknown executor 'dask'"):
        run_tasks([], "dask", 1)


def square(x: int) -> dict:
    """A task function other than a sweep cell's (module level: the spawned workers import it)."""
    return {"x": x, "y": x * x}


def test_any_task_function_runs_in_task_order() -> None:
    out = run_tasks([3, 1, 2], "local", 2, fn=square)
    assert [r["y"] for r in out] == [9, 1, 4]
