"""run_in_process: results, exceptions, crashes and timeouts of a spawned worker."""

from __future__ import annotations

import ctypes
import math
import os
import time

import pytest

from tpsim.errors import TpsimError
from tpsim.simulators.process import SimulationCrashed, run_in_process
from tpsim.simulators.scenario import find_scenario


def test_returns_the_result() -> None:
    assert run_in_process(math.hypot, 3.0, 4.0) == 5.0


def test_worker_exception_is_reraised_with_its_type() -> None:
    with pytest.raises(ValueError, match="invalid literal"):
        run_in_process(int, "not a number")


def test_tpsim_error_stays_a_tpsim_error() -> None:
    with pytest.raises(TpsimError, match="unknown scenario 'no-such'"):
        run_in_process(find_scenario, "no-such")


def test_nonzero_exit_is_reported() -> None:
    with pytest.raises(SimulationCrashed, match="exited with status 3"):
        run_in_process(os._exit, 3, what="test")


def test_segfault_does_not_take_the_caller() -> None:
    with pytest.raises(SimulationCrashed, match="killed by SIGSEGV"):
        run_in_process(ctypes.string_at, 0)
    assert run_in_process(math.sqrt, 16.0) == 4.0  # the caller is fine and can go on


def test_timeout_kills_the_worker() -> None:
    start = time.monotonic()
    with pytest.raises(SimulationCrashed, match="timed out"):
        run_in_process(time.sleep, 30, timeout=1.0)
    assert time.monotonic() - start < 10
