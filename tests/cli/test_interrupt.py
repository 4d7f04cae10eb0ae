"""A real ``tpsim generate`` in a subprocess, interrupted or killed: exit code, processes and files
left."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


GENERATE = [
    "generate",
    "--scenario",
    "crossroad",
    "--duration",
    "3600",
    "--seed",
    "1",
    "--no-progress",
]
SWEEP = [
    "sweep",
    "--model",
    "cv",
    "--scenario",
    "crossroad",
    "--density",
    "1,2",
    "--seeds",
    "1",
    "--duration",
    "1800",
    "--workers",
    "2",
    "--no-real",
    "--no-progress",
]


def _start(tmp_path: Path, command: list[str] = GENERATE) -> tuple[subprocess.Popen, Path, Path]:
    """A long SUMO run in its own process group, once a worker is simulating."""
    scratch, out = tmp_path / "tmp", tmp_path / "runs" / "cross"
    scratch.mkdir()
    out.parent.mkdir()
    env = {**os.environ, "TMPDIR": str(scratch), "PYTHONPATH": str(ROOT)}
    proc = subprocess.Popen(
        [sys.executable, "-m", "tpsim.cli.main", *command, "--out", str(out)],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
        # as from a terminal: a shell's background job (how CI may run pytest) ignores SIGINT and
        # passes that on
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    deadline = time.monotonic() + 60
    while not list(
        scratch.glob("tpsim-sumo-*")
    ):  # the worker made its scratch folder: SUMO is running
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline, "the SUMO worker did not start"
        time.sleep(0.05)
    time.sleep(0.5)
    return proc, scratch, out


def _group_alive(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return False
    return True


def _wait_group_gone(pgid: int, timeout: float = 20.0) -> bool:
    deadline = time.monotonic() + timeout
    while _group_alive(pgid) and time.monotonic() < deadline:
        time.sleep(0.1)
    return not _group_alive(pgid)


def test_ctrl_c_exits_130_with_one_line_and_leaves_nothing(tmp_path: Path) -> None:
    proc, scratch, out = _start(tmp_path)
    os.killpg(
        proc.pid, signal.SIGINT
    )  # a terminal's Ctrl-C: every process of the group gets SIGINT
    _, err = proc.communicate(timeout=30)
    assert proc.returncode == 130
    assert err == "tpsim: interrupted\n"
    assert _wait_group_gone(proc.pid), "a worker outlived the interrupted command"
    assert list(out.parent.iterdir()) == []  # no output folder, no hidden temporary one
    assert list(scratch.iterdir()) == []


def test_sigterm_exits_143_and_leaves_nothing(tmp_path: Path) -> None:
    proc, scratch, out = _start(tmp_path)
    proc.terminate()
    _, err = proc.communicate(timeout=30)
    assert (proc.returncode, err) == (143, "tpsim: terminated\n")
    assert _wait_group_gone(proc.pid)
    assert list(out.parent.iterdir()) == []
    assert list(scratch.iterdir()) == []


def test_sigkill_of_the_parent_takes_its_sumo_worker_and_scratch_folder(tmp_path: Path) -> None:
    proc, scratch, out = _start(tmp_path)
    workers = _children(proc.pid)
    assert workers, "expected a SUMO worker process"
    proc.kill()
    proc.communicate(timeout=30)
    assert proc.returncode == -signal.SIGKILL
    assert _wait_group_gone(proc.pid), f"worker(s) {workers} outlived their SIGKILLed parent"
    assert list(scratch.iterdir()) == []
    assert list(out.parent.iterdir()) == []


def _children(pid: int) -> list[int]:
    """Pids whose parent is ``pid`` (from /proc)."""
    kids = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            kids.append(int(stat.parent.name))
    return kids


def _files(folder: Path) -> list[str]:
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*")) if folder.exists() else []


@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGINT])
def test_killed_or_interrupted_sweep_leaves_no_worker_and_writes_nothing_after(
    tmp_path: Path, sig: int
) -> None:
    proc, scratch, out = _start(tmp_path, SWEEP)
    if sig == signal.SIGINT:
        os.killpg(proc.pid, sig)
    else:
        proc.kill()
    _, err = proc.communicate(timeout=60)
    at_exit = _files(out)
    assert _wait_group_gone(proc.pid), "a sweep worker outlived its parent"
    assert _files(out) == at_exit, "something wrote into --out after the sweep had died"
    assert not any(".partial" in f for f in at_exit) or sig == signal.SIGKILL
    assert list(scratch.iterdir()) == []
    if sig == signal.SIGINT:
        assert (proc.returncode, err) == (130, "tpsim: interrupted\n")
        assert list(out.parent.iterdir()) == []  # no cell was complete: no folder
