"""Fault injection: start real tpsim commands, signal them at random points, count what is left
behind.

Commands: ``generate`` (SUMO crossroad into a new folder), ``sweep`` (a new sweep), ``sweep-rerun``
(a second model into a complete sweep: its cells are reused, its tables, plots and report
rewritten), ``train-overwrite`` (``train --overwrite`` over a complete run), ``render`` (a clip of a
SUMO run) and ``predict`` (TrafficPredict on the challenge's test file). Each run starts the command
in a process group of its own, with ``TMPDIR`` and ``--out`` in a fresh folder (the state a rerun
replaces is copied in first), waits a random delay, then sends one of: SIGINT to the whole group (a
terminal's Ctrl-C), SIGTERM to the command, SIGKILL to the command. It then counts: the exit status
(expected 130, 143, -9), processes of the group still alive 15 s later, entries left in ``TMPDIR``
(``tpsim-*`` scratch folders, ``torchinductor_*``), leftovers beside the output (hidden temporary
files or folders, ``.partial`` cells; a partial new output), files written into ``--out`` after the
command had died, whether a traceback was printed, and the state of the output: for a rerun, the
previous output whole (*old*), the new one complete (*new*), or *mixed* / *lost*; for a new file,
*none* or *complete*, else *partial*. ``--baseline REV`` runs the same schedule on the code of git
revision ``REV`` (extracted with ``git archive``; the working tree is not touched) in the same
session.

Command: python -m benchmarks.faults --runs 24 --seed 0 --baseline 6848237
         (writes results/faults.md and results/faults.json; about an hour; on the shared machine
         through /work/bin/heavy)
"""

from __future__ import annotations

import argparse
import io
import json
import os
import shutil
import signal
import subprocess
import sys
import tarfile
import tempfile
import time
from collections import Counter, defaultdict
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from benchmarks._result import ROOT, write_result
from tpsim.datasets.splits import apollo_dir

SIGNALS = {
    "SIGINT (group)": (signal.SIGINT, True, 130),
    "SIGTERM": (signal.SIGTERM, False, 143),
    "SIGKILL": (signal.SIGKILL, False, -signal.SIGKILL),
}
SWEEP = [
    "sweep",
    "--scenario",
    "crossroad",
    "--density",
    "1",
    "--seeds",
    "1",
    "--duration",
    "60",
    "--workers",
    "2",
    "--no-real",
    "--no-progress",
]
SWEEP_RESULTS = ("table.csv", "table.json", "details.json", "sweep.toml", "report.md", "plots")
TRAIN = ["train", "--model", "ed", "--split", "train", "--threads", "1", "--no-progress"]
BAD_STATES = {"mixed", "lost", "partial"}


def _tpsim(code: Path, args: list[str], cwd: Path, env: dict[str, str]) -> None:
    subprocess.run(
        [sys.executable, "-m", "tpsim.cli.main", *args],
        cwd=cwd,
        env={**env, "PYTHONPATH": str(code)},
        check=True,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )


def _snapshot(folder: Path, names: tuple[str, ...] | None = None) -> dict[str, bytes]:
    files = [p for p in folder.rglob("*") if p.is_file()]
    if names is not None:
        files = [p for p in files if p.relative_to(folder).parts[0] in names]
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(files)}


@dataclass(frozen=True)
class Kind:
    """One command under test: how to prepare its fixtures (once per code version), its command
    line, the state a run replaces (copied into the run's folder), and how to read the output
    afterwards."""

    command: Callable[[Path, Path], list[str]]  # (out, fixtures) -> tpsim arguments
    # signals land in [5 %, 100 %] of an uninterrupted run's wall time (else [0.3, max-delay] s)
    prepare: Callable[[Path, Path, dict[str, str]], None] = lambda code, fix, env: None
    previous: str | None = None  # fixtures/<previous> is copied to --out before the run
    state: Callable[[Path, Path], str] = lambda out, fix: "-"
    timed: bool = True


def _prepare_run(code: Path, fix: Path, env: dict[str, str]) -> None:
    if not (fix / "run").exists():
        _tpsim(
            code,
            [
                "generate",
                "--scenario",
                "crossroad",
                "--duration",
                "120",
                "--seed",
                "1",
                "--out",
                str(fix / "run"),
                "--no-progress",
            ],
            fix,
            env,
        )


def _prepare_sweep(code: Path, fix: Path, env: dict[str, str]) -> None:
    _tpsim(code, [*SWEEP, "--model", "cv", "--out", str(fix / "sweep")], fix, env)


def _sweep_state(out: Path, fix: Path) -> str:
    if not out.is_dir():
        return "lost"
    now = _snapshot(out, SWEEP_RESULTS)
    if now == _snapshot(fix / "sweep", SWEEP_RESULTS):
        return "old"
    table, report = out / "table.csv", out / "report.md"
    plots = (
        sorted(p.name for p in (out / "plots").glob("*.png")) if (out / "plots").is_dir() else []
    )
    old_plots = sorted(p.name for p in (fix / "sweep" / "plots").glob("*.png"))
    new = (
        table.is_file()
        and ",kalman," in table.read_text()
        and report.is_file()
        and "kalman" in report.read_text()
        and plots == old_plots
        and all(n in now for n in ("table.json", "details.json", "sweep.toml"))
    )
    return "new" if new else "mixed"


def _prepare_train(code: Path, fix: Path, env: dict[str, str]) -> None:
    _tpsim(
        code,
        [*TRAIN, "--epochs", "1", "--max-batches", "5", "--seed", "0", "--out", str(fix / "train")],
        fix,
        env,
    )


def _train_state(out: Path, fix: Path) -> str:
    if not out.is_dir():
        return "lost"
    if _snapshot(out) == _snapshot(fix / "train"):
        return "old"
    try:
        seed = json.loads((out / "config.json").read_text())["seed"]
    except (OSError, ValueError, KeyError):
        return "mixed"
    return (
        "new"
        if seed == 1 and (out / "best.safetensors").is_file() and (out / "log.json").is_file()
        else "mixed"
    )


def _clip_state(out: Path, fix: Path) -> str:
    if not out.exists():
        return "none"
    from PIL import Image

    try:
        with Image.open(out) as im:
            return "complete" if im.n_frames == 120 else "partial"
    except Exception:
        return "partial"


def _result_state(out: Path, fix: Path) -> str:
    if not out.exists():
        return "none"
    from tpsim.errors import TpsimError
    from tpsim.format.io import read_tracks

    try:
        return (
            "complete" if len(read_tracks(out)) == 29_706 else "partial"
        )  # 415 sequences x 6 frames
    except TpsimError:
        return "partial"


TEST_FILE = apollo_dir() / "prediction_test" / "prediction_test.txt"
KINDS: dict[str, Kind] = {
    "generate": Kind(
        lambda out, fix: [
            "generate",
            "--scenario",
            "crossroad",
            "--duration",
            "1200",
            "--seed",
            "1",
            "--out",
            str(out),
            "--no-progress",
        ],
        timed=False,
    ),
    "sweep": Kind(
        lambda out, fix: [
            *SWEEP,
            "--model",
            "cv",
            "--duration",
            "600",
            "--density",
            "0.5,1",
            "--seeds",
            "2",
            "--out",
            str(out),
        ],
        timed=False,
    ),
    "sweep-rerun": Kind(
        lambda out, fix: [*SWEEP, "--model", "cv", "--model", "kalman", "--out", str(out)],
        prepare=_prepare_sweep,
        previous="sweep",
        state=_sweep_state,
    ),
    "train-overwrite": Kind(
        lambda out, fix: [
            *TRAIN,
            "--epochs",
            "3",
            "--max-batches",
            "40",
            "--seed",
            "1",
            "--overwrite",
            "--out",
            str(out),
        ],
        prepare=_prepare_train,
        previous="train",
        state=_train_state,
    ),
    "render": Kind(
        lambda out, fix: [
            "render",
            str(fix / "run"),
            "--model",
            "cv",
            "--frames",
            "120",
            "--out",
            str(out),
        ],
        prepare=_prepare_run,
        state=_clip_state,
    ),
    "predict": Kind(
        lambda out, fix: [
            "predict",
            "--model",
            "trafficpredict",
            "--data",
            str(TEST_FILE),
            "--out",
            str(out),
        ],
        state=_result_state,
    ),
}
OUT_NAME = {"render": "clip.gif", "predict": "result.txt"}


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
    return (
        {str(p.relative_to(folder)) for p in folder.rglob("*") if p.is_file()}
        if folder.exists()
        else set()
    )


def one_run(code: Path, fix: Path, kind: str, sig_name: str | None, delay: float) -> dict:
    """Run, signal after ``delay`` [s] (``sig_name`` None: let it finish), and count what is
    left."""
    sig, to_group, expected = SIGNALS[sig_name] if sig_name is not None else (None, False, 0)
    spec = KINDS[kind]
    with tempfile.TemporaryDirectory(prefix="faults-") as tmp:
        tmp = Path(tmp)
        scratch, parent = tmp / "tmp", tmp / "runs"
        scratch.mkdir()
        parent.mkdir()
        out = parent / OUT_NAME.get(kind, "out")
        if spec.previous is not None:
            shutil.copytree(fix / spec.previous, out, symlinks=True)
        before = _files(out)
        env = {**os.environ, "TMPDIR": str(scratch), "PYTHONPATH": str(code)}
        env.pop("TORCHINDUCTOR_CACHE_DIR", None)
        err_file = open(
            tmp / "stderr.txt", "w+"
        )  # a file, not a pipe: an orphaned worker must not block us
        proc = subprocess.Popen(
            [sys.executable, "-m", "tpsim.cli.main", *spec.command(out, fix)],
            cwd=tmp,
            env=env,
            stdout=subprocess.DEVNULL,
            stderr=err_file,
            start_new_session=True,
            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
        )
        t0 = time.monotonic()
        while time.monotonic() - t0 < delay and proc.poll() is None:
            time.sleep(0.02)
        finished_first = proc.poll() is not None
        if not finished_first and sig is not None:
            os.killpg(proc.pid, sig) if to_group else proc.send_signal(sig)
        proc.wait(timeout=900)
        wall = time.monotonic() - t0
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
        fresh_folder = (
            kind == "generate"
        )  # an interrupted sweep keeps its complete cells, by design
        leftovers = [
            p.name
            for p in parent.iterdir()
            if p.name != out.name or (fresh_folder and proc.returncode != 0)
        ]
        partial = [p for p in later if ".partial" in p or "/." in f"/{p}"]
        state = spec.state(out, fix)
        return {
            "kind": kind,
            "signal": sig_name,
            "delay_s": round(delay, 2),
            "wall_s": round(wall, 2),
            "finished_first": finished_first,
            "exit": proc.returncode,
            "exit_ok": finished_first or proc.returncode == expected,
            "processes_left": len(left),
            "scratch_left": len(list(scratch.iterdir())),
            "scratch_names": sorted(
                p.name.split("-")[0] + "-" + p.name.split("-")[1] if "-" in p.name else p.name
                for p in scratch.iterdir()
            ),
            "output_leftovers": len(leftovers) + len(partial),
            "written_after_death": len(later - at_exit),
            "traceback": "Traceback" in err,
            "state": state,
            "bad_state": state in BAD_STATES,
            "files_before": len(before),
            "stderr_tail": err.strip().splitlines()[-3:] if "Traceback" in err else [],
        }


def _extract(rev: str, dest: Path) -> Path:
    data = subprocess.run(["git", "archive", rev], cwd=ROOT, check=True, capture_output=True).stdout
    with tarfile.open(fileobj=io.BytesIO(data)) as tar:
        tar.extractall(dest, filter="data")
    return dest


COUNTS = (
    "processes_left",
    "scratch_left",
    "output_leftovers",
    "written_after_death",
    "traceback",
    "bad_state",
)


def _table(runs: list[dict]) -> list[str]:
    groups: dict[tuple, list[dict]] = defaultdict(list)
    for r in runs:
        groups[(r["kind"], r["signal"])].append(r)
    lines = [
        "| command | signal | runs | finished first | expected exit | processes left | TMPDIR "
        "entries left "
        "| output leftovers | files written after death | tracebacks | output states | lost, "
        "mixed or partial |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]

    def row(label: str, sig: str, rs: list[dict]) -> str:
        states = (
            ", ".join(
                f"{k} {n}" for k, n in sorted(Counter(r["state"] for r in rs).items()) if k != "-"
            )
            or "-"
        )
        tot = {k: sum(r[k] for r in rs) for k in COUNTS}
        return (
            f"| {label} | {sig} | {len(rs)} | {sum(r['finished_first'] for r in rs)} | "
            f"{sum(r['exit_ok'] for r in rs)}/{len(rs)} | {tot['processes_left']} | "
            f"{tot['scratch_left']} | "
            f"{tot['output_leftovers']} | {tot['written_after_death']} | {tot['traceback']} | "
            f"{states} | "
            f"{tot['bad_state']} |"
        )

    for (kind, sig), rs in sorted(
        groups.items(), key=lambda kv: (list(KINDS).index(kv[0][0]), kv[0][1])
    ):
        lines.append(row(kind, sig, rs))
    lines.append(row("**all**", "", runs))
    return lines


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--runs",
        type=int,
        default=24,
        help="signalled runs per code version (the commands in turn)",
    )
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument(
        "--max-delay",
        type=float,
        default=10.0,
        help="[s] generate and sweep get their signal uniformly in [0.3, this]",
    )
    ap.add_argument(
        "--baseline", default=None, help="git revision to run the same schedule on (e.g. 6848237)"
    )
    ap.add_argument("--kinds", default=",".join(KINDS), help="commands to run, comma-separated")
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    kinds = args.kinds.split(",")
    # (command, signal, u): u in [0, 1] places the signal in the run (see Kind.timed), the same for
    # every version
    schedule = [
        (
            kinds[i % len(kinds)],
            list(SIGNALS)[int(rng.integers(len(SIGNALS)))],
            float(rng.uniform()),
        )
        for i in range(args.runs)
    ]
    versions = {"this tree": ROOT}
    results: dict[str, list[dict]] = {}
    references: dict[str, dict[str, dict]] = {}
    with tempfile.TemporaryDirectory(prefix="faults-base-") as base:
        if args.baseline:
            versions[f"baseline {args.baseline}"] = _extract(args.baseline, Path(base) / "code")
        for label, code in versions.items():
            fix = Path(base) / f"fixtures-{len(results)}"
            fix.mkdir()
            env = {**os.environ, "TMPDIR": str(fix)}
            reference: dict[str, dict] = {}
            for kind in dict.fromkeys(
                kinds
            ):  # each version prepares its own fixtures with its own code
                KINDS[kind].prepare(code, fix, env)
                if KINDS[
                    kind
                ].timed:  # one uninterrupted run: its wall time, and a check of the "new" state
                    reference[kind] = one_run(code, fix, kind, None, 0.0)
                    print(
                        f"[{label}] reference {kind}: {reference[kind]['wall_s']:.1f} s, exit "
                        f"{reference[kind]['exit']}, "
                        f"state {reference[kind]['state']}",
                        flush=True,
                    )
            results[label] = []
            references[label] = reference
            for i, (kind, sig, u) in enumerate(schedule):
                delay = (
                    (0.05 + 0.95 * u) * reference[kind]["wall_s"]
                    if kind in reference
                    else 0.3 + u * (args.max_delay - 0.3)
                )
                r = one_run(code, fix, kind, sig, delay)
                results[label].append(r)
                print(
                    f"[{label}] {i + 1}/{len(schedule)} {kind} {sig} at {delay:.1f} s: exit "
                    f"{r['exit']}, "
                    f"{r['processes_left']} processes, {r['scratch_left']} TMPDIR entries "
                    f"{r['scratch_names']}, "
                    f"{r['output_leftovers']} leftovers, state {r['state']}",
                    flush=True,
                )
    md = [
        "# Fault injection: killed and interrupted runs",
        "",
        f"{args.runs} runs per code version, the commands in turn: `tpsim generate` (SUMO "
        "crossroad, 1200 s, new "
        "folder), `tpsim sweep` (cv, crossroad, 2 densities x 2 seeds of 600 s, 2 workers, new "
        "folder), a sweep rerun "
        "(a second model, kalman, into a complete one-cell sweep: cells reused, results "
        "rewritten), `tpsim train "
        "--overwrite` (ed on the real train split, 3 epochs of 40 batches, over a complete run of "
        "another seed), "
        "`tpsim render` (cv predictions, 120 frames of a SUMO run, new GIF) and `tpsim predict` "
        "(TrafficPredict on "
        "prediction_test.txt, new file). Each gets one signal at a random point: generate and "
        "sweep in "
        f"[0.3, {args.max_delay:g}] s (they run for minutes), the others in [5 %, 100 %] of the "
        "wall time of an "
        "uninterrupted run of the same command by the same code version just before (the same "
        "schedule for every "
        "version). Counted 15 s after the command ended.",
        "",
    ]
    for label, runs in results.items():
        ref = references[label]
        md += [
            f"## {label}",
            "",
            "Uninterrupted runs: "
            + "; ".join(
                f"{k} {r['wall_s']:.1f} s (exit {r['exit']}, {r['state']}, {r['scratch_left']} "
                "TMPDIR entries)"
                for k, r in ref.items()
            )
            + ".",
            "",
            *_table(runs),
            "",
        ]
    md += [
        "Columns: *expected exit* = 130 for SIGINT, 143 for SIGTERM, -9 for SIGKILL (or the run "
        "finished before "
        "the signal); *processes left* = processes of the command's group alive 15 s after it "
        "ended; *TMPDIR "
        "entries* = `tpsim-*` scratch folders and torch's `torchinductor_*` left in TMPDIR; "
        "*output leftovers* = "
        "hidden temporary files or folders beside or inside `--out`, `.partial` cells, and a "
        "partial new "
        "generate or sweep folder; *files written after death* = files that appeared in `--out` "
        "after the command "
        "had exited; *output states*: for the sweep rerun and `train --overwrite`, *old* (the "
        "previous output, "
        "byte for byte), *new* (the new output, complete), *mixed* (parts of both) or *lost* (no "
        "output at all); "
        "for render and predict, *none* or *complete* (a GIF of 120 frames, a result of 29,706 "
        "rows) or "
        "*partial*. A SIGKILL cannot be cleaned up after by the process itself: the hidden "
        "temporary it leaves "
        "beside `--out` (named with its pid) is removed by the next write there. A signal that "
        "lands while the "
        "interpreter is still importing, before tpsim's `main()` has installed its SIGTERM "
        "handler, ends the "
        "command with the default action (-15): it has no worker and no output yet.",
        "",
    ]
    write_result(
        "faults",
        {"schedule": schedule, "references": references, "results": results},
        "\n".join(md),
        indent=1,
    )
    print("\n".join(md))


if __name__ == "__main__":
    main()
