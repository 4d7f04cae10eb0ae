"""Today's code beside the new: a ``git worktree`` of the commit before the speed work, and probes
(``speed_probe.py``) run against either tree in a fresh process.

``BASELINE`` is the commit the speed benchmarks compare against (the code of issue 25's figures).
The worktree is made under the system's temporary folder on first use and reused after; it is a
checkout of committed files only, so it cannot hold anything of this checkout.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[1]
BASELINE = (
    "6848237"  # the commit of results/model_speed.md's 104 s epoch and sumo_overhead's 1.32 x
)
PROBE = Path(__file__).with_name("speed_probe.py")


def baseline_tree(commit: str = BASELINE) -> Path:
    """A worktree of ``commit`` (made once, detached, under the temporary folder)."""
    tree = Path(tempfile.gettempdir()) / f"tpsim_{commit}"
    if not (tree / "tpsim" / "__init__.py").is_file():
        subprocess.run(
            ["git", "-C", str(REPO), "worktree", "add", "--detach", "--force", str(tree), commit],
            check=True,
            capture_output=True,
        )
    return tree


def probe(tree: Path, *args: str, timeout: float = 3600) -> dict[str, Any]:
    """Run ``speed_probe.py ARGS`` with ``tree``'s tpsim first on the import path, from a folder
    outside both trees (so that neither working folder shadows it); its JSON result."""
    # torch's OpenMP threads sleep when idle instead of spinning: on a machine shared with other
    # jobs a spinning thread takes the core another job needs (2 threads ran 7 x slower than 1
    # without this)
    env = {
        **os.environ,
        "PYTHONPATH": str(tree),
        "OMP_WAIT_POLICY": os.environ.get("OMP_WAIT_POLICY", "PASSIVE"),
    }
    with tempfile.TemporaryDirectory() as cwd:
        res = subprocess.run(
            [sys.executable, str(PROBE), *args],
            env=env,
            cwd=cwd,
            capture_output=True,
            text=True,
            timeout=timeout,
        )
    if res.returncode != 0:
        raise RuntimeError(f"probe {' '.join(args)} in {tree} failed:\n{res.stderr[-3000:]}")
    out = json.loads(res.stdout.strip().splitlines()[-1])
    if Path(out["tpsim"]).resolve() != tree.resolve():
        raise RuntimeError(f"probe imported tpsim from {out['tpsim']}, not {tree}")
    return out


def trees(commit: str = BASELINE) -> dict[str, Path]:
    """``{"today": a worktree of ``commit``, "new": this checkout}``."""
    return {"today": baseline_tree(commit), "new": REPO}


def main_base() -> str:
    """The short hash of the newest commit of ``main`` that this checkout has merged: today's code
    with everyone's changes but this branch's (behaviour fixes that landed since ``BASELINE``
    included)."""
    out = subprocess.run(
        ["git", "-C", str(REPO), "merge-base", "HEAD", "main"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout.strip()
    return out[:7]


def load_note() -> str:
    """The machine's load averages, for the results files (timings on a shared machine)."""
    try:
        one, five, fifteen = os.getloadavg()
    except OSError:
        return "load unknown"
    return (
        f"load averages {one:.1f} / {five:.1f} / {fifteen:.1f} (1 / 5 / 15 min) "
        f"on {os.cpu_count()} cores"
    )


def command(module: str) -> str:
    """How this benchmark was run, for its result's envelope: ``$BENCH_RUN`` (the Makefile's, e.g.
    ``nice -n 10`` or this machine's ``/work/bin/heavy --both``) before
    ``python -m benchmarks.<module> ARGS`` (this process's arguments; ``module`` when it was not
    run with ``-m``)."""
    from benchmarks._result import command_line

    runner = os.environ.get("BENCH_RUN", "").strip()
    line = command_line()
    if not line.startswith("python -m benchmarks."):
        line = f"python -m benchmarks.{module}"
    return f"{runner + ' ' if runner else ''}{line}"
