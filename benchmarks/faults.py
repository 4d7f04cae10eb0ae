"""Fault injection: start real ``tpsim generate`` / ``tpsim sweep`` runs, signal them at random points,
count what is left behind.

Each run starts the command in a process group of its own, with ``TMPDIR`` and ``--out`` in a fresh
folder, waits a random delay, then sends one of: SIGINT to the whole group (a terminal's Ctrl-C),
SIGTERM to the command, SIGKILL to the command. It then counts: the exit status (expected 130, 143,
-9), processes of the group still alive 15 s later, ``tpsim-*`` scratch folders in ``TMPDIR``,
leftovers in the output's parent (partial or hidden temporary folders; for a sweep also ``.partial``
cells), files written into ``--out`` after the command itself had died, and whether a traceback
was printed. ``--baseline REV`` runs the same schedule on the code of git revision ``REV``
(extracted with ``git archive``, the working tree is not touched) in the same session.

Command: python -m benchmarks.faults --runs 12 --seed 0 --baseline 2d64544
         (writes results/faults.md and results/faults.json)
"""

from __future__ import annotations

import argparse
import io
import os
import signal
import subprocess
import sys
import tarfile
import tempfile
import time
from collections import defaultdict
from pathlib import Path

import numpy as np

from benchmarks._result import ROOT, write_result

SIGNALS = {"SIGINT (group)": (signal.SIGINT, True, 130), "SIGTERM": (signal.SIGTERM, False, 143),
           "SIGKILL": (signal.SIGKILL, False, -signal.SIGKILL)}


def _command(kind: str, out: Path) -> list[str]:
    base = [sys.executable, "-m", "tpsim.cli.main"]
    if kind == "generate":
        return base + ["generate", "--scenario", "crossroad", "--duration", "1200", "--seed", "1", "--out", str(out),
                       "--no-progress"]
    return base + ["sweep", "--model", "cv", "--scenario", "crossroad", "--density", "0.5,1", "--seeds", "2",
                   "--duration", "600", "--workers", "2", "--no-real", "--out", str(out), "--no-progress"]


def _group_pids(pgid: int) -> list[int]:
    pids = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[2]) == pgid and fields[0] != "Z":
            pids.append(int(stat.parent.name))
    return pids


def _files(folder: Path) -> set[str]:
    return {str(p.relative_to(folder)) for p in folder.rglob("*") if p.is_file()} if folder.exists() else set()


def one_run(code: Path, kind: str, sig_name: str, delay: float) -> dict:
    """Run, signal after ``delay`` [s], and count what is left."""
    sig, to_group, expected = SIGNALS[sig_name]
    with tempfile.TemporaryDirectory(prefix="faults-") as tmp:
        tmp = Path(tmp)
        scratch, parent = tmp / "tmp", tmp / "runs"
        scratch.mkdir()
        parent.mkdir()
        out = parent / "out"
        env = {**os.environ, "TMPDIR": str(scratch), "PYTHONPATH": str(code)}
        err_file = open(tmp / "stderr.txt", "w+")  # a file, not a pipe: an orphaned worker must not block us
        proc = subprocess.Popen(_command(kind, out), cwd=tmp, env=env, stdout=subprocess.DEVNULL, stderr=err_file,
                                start_new_session=True, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
        t0 = time.monotonic()
        while time.monotonic() - t0 < delay and proc.poll() is None:
            time.sleep(0.02)
        finished_first = proc.poll() is not None
        if not finished_first:
            os.killpg(proc.pid, sig) if to_group else proc.send_signal(sig)
        proc.wait(timeout=300)
        at_exit = _files(out)
        deadline = time.monotonic() + 15
        while _group_pids(proc.pid) and time.monotonic() < deadline:
            time.sleep(0.1)
        left = _group_pids(proc.pid)
        for pid in left:  # leave the machine as it was
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        later = _files(out)
        err_file.seek(0)
        err = err_file.read()
        err_file.close()
        leftovers = [p.name for p in parent.iterdir() if p.name != "out" or (kind == "generate" and proc.returncode != 0)]
        partial = [p for p in later if ".partial" in p] if kind == "sweep" else []
        return {
            "kind": kind, "signal": sig_name, "delay_s": round(delay, 2), "finished_first": finished_first,
            "exit": proc.returncode, "exit_ok": finished_first or proc.returncode == expected,
            "processes_left": len(left), "scratch_left": len(list(scratch.iterdir())),
            "output_leftovers": len(leftovers) + len(partial), "written_after_death": len(later - at_exit),
            "traceback": "Traceback" in err,
            "stderr_tail": err.strip().splitlines()[-3:] if "Traceback" in err else [],
        }


def _extract(rev: str, dest: Path) -> Path:
    data = subprocess.run(["git", "archive", rev], cwd=ROOT, check=True, capture_output=True).stdout
    with tarfile.open(fileobj=io.BytesIO(data)) as tar:
        tar.extractall(dest, filter="data")
    return dest


def _table(runs: list[dict]) -> list[str]:
    groups: dict[tuple, list[dict]] = defaultdict(list)
    for r in runs:
        groups[(r["kind"], r["signal"])].append(r)
    lines = ["| command | signal | runs | finished first | expected exit | processes left | scratch folders left "
             "| output leftovers | files written after death | tracebacks |", "|---|---|---|---|---|---|---|---|---|---|"]
    for (kind, sig), rs in sorted(groups.items()):
        lines.append(
            f"| {kind} | {sig} | {len(rs)} | {sum(r['finished_first'] for r in rs)} | {sum(r['exit_ok'] for r in rs)}/{len(rs)} "
            f"| {sum(r['processes_left'] for r in rs)} | {sum(r['scratch_left'] for r in rs)} "
            f"| {sum(r['output_leftovers'] for r in rs)} | {sum(r['written_after_death'] for r in rs)} "
            f"| {sum(r['traceback'] for r in rs)} |"
        )
    tot = {k: sum(r[k] for r in runs) for k in ("processes_left", "scratch_left", "output_leftovers", "written_after_death", "traceback")}
    lines.append(f"| **all** | | {len(runs)} | {sum(r['finished_first'] for r in runs)} | "
                 f"{sum(r['exit_ok'] for r in runs)}/{len(runs)} | {tot['processes_left']} | {tot['scratch_left']} | "
                 f"{tot['output_leftovers']} | {tot['written_after_death']} | {tot['traceback']} |")
    return lines


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=12, help="signalled runs per code version")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--max-delay", type=float, default=8.0, help="[s] signals land uniformly in [0.3, this]")
    ap.add_argument("--baseline", default=None, help="git revision to run the same schedule on (e.g. 2d64544)")
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    kinds = ["generate", "sweep"]
    schedule = [(kinds[i % 2], list(SIGNALS)[int(rng.integers(len(SIGNALS)))], float(rng.uniform(0.3, args.max_delay)))
                for i in range(args.runs)]
    versions = {"this tree": ROOT}
    with tempfile.TemporaryDirectory(prefix="faults-base-") as base:
        if args.baseline:
            versions[f"baseline {args.baseline}"] = _extract(args.baseline, Path(base))
        results = {}
        for label, code in versions.items():
            results[label] = []
            for i, (kind, sig, delay) in enumerate(schedule):
                r = one_run(code, kind, sig, delay)
                results[label].append(r)
                print(f"[{label}] {i + 1}/{len(schedule)} {kind} {sig} at {delay:.1f} s: exit {r['exit']}, "
                      f"{r['processes_left']} processes, {r['scratch_left']} scratch, {r['output_leftovers']} leftovers",
                      flush=True)
    md = ["# Fault injection: killed and interrupted runs", "",
          f"{args.runs} runs per code version, alternating `tpsim generate` (SUMO crossroad, 1200 s) and `tpsim sweep` "
          f"(cv, crossroad, 2 densities x 2 seeds of 600 s, 2 workers); each gets one signal at a random delay in "
          f"[0.3, {args.max_delay:g}] s (same schedule for every version). Counted 15 s after the command ended.", ""]
    for label, runs in results.items():
        md += [f"## {label}", "", *_table(runs), ""]
    md += ["Columns: *expected exit* = 130 for SIGINT, 143 for SIGTERM, -9 for SIGKILL (or the run finished before "
           "the signal); *processes left* = processes of the command's group alive 15 s after it ended; *scratch "
           "folders* = `tpsim-*` folders in TMPDIR; *output leftovers* = hidden temporary or partial folders beside "
           "`--out` (and a partial generate output); *files written after death* = files that appeared in `--out` "
           "after the command had exited. A signal that lands while the interpreter is still importing, before "
           "tpsim's `main()` has installed its SIGTERM handler, ends the command with the default action (-15): it "
           "has no worker and no output yet.", ""]
    write_result("faults", {"schedule": schedule, "results": results}, "\n".join(md), indent=1)
    print("\n".join(md))


if __name__ == "__main__":
    main()
