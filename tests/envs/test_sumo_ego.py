"""``tpsim/Crossroad-v0``'s scratch folder (SUMO demand and statistics): named after its process and
removed after close, after an uncaught exception and after a SIGKILL of the process."""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import gymnasium as gym
import pytest

import tpsim  # noqa: F401  (registers the ids)

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = """
import sys, gymnasium as gym, tpsim
env = gym.make("tpsim/Crossroad-v0", config={"warmup": 5.0})
env.reset(seed=0)
print("ready", flush=True)
sys.stdin.readline()
if sys.argv[1] == "raise":
    raise RuntimeError("a bug in the agent")
import time; time.sleep(120)
"""


@pytest.fixture
def scratch(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("TMPDIR", str(tmp_path))
    monkeypatch.setattr(tempfile, "tempdir", None)
    return tmp_path


def test_close_removes_the_scratch_folder_named_after_the_process(scratch: Path) -> None:
    env = gym.make("tpsim/Crossroad-v0", config={"warmup": 5.0})
    env.reset(seed=0)
    (folder,) = scratch.iterdir()
    assert folder.name.startswith(f"tpsim-crossroad-{os.getpid()}-")
    env.close()
    assert list(scratch.iterdir()) == []


@pytest.mark.parametrize("ending", ["raise", "sigkill"])
def test_the_scratch_folder_goes_however_the_process_ends(scratch: Path, ending: str) -> None:
    proc = subprocess.Popen(
        [sys.executable, "-c", SCRIPT, ending],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env={**os.environ, "TMPDIR": str(scratch), "PYTHONPATH": str(ROOT)},
    )
    assert proc.stdout.readline().strip() == "ready", proc.stderr.read()
    assert [p.name.split("-")[2] for p in scratch.iterdir()] == [str(proc.pid)]
    if ending == "sigkill":
        proc.kill()
    else:
        proc.stdin.write("go\n")
        proc.stdin.flush()
    proc.wait(timeout=60)
    deadline = time.monotonic() + 10
    while list(scratch.iterdir()) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert list(scratch.iterdir()) == []
