"""Envelopes for result files that a benchmark's own writer does not stamp
(tpsim.format.provenance).

    python -m benchmarks.envelopes record --out results/inspect/tp_vs_cv -- tpsim inspect ... --out
    results/inspect/tp_vs_cv python -m benchmarks.envelopes backfill
    python -m benchmarks.envelopes check

``record`` runs a command (a ``tpsim`` command writing into ``results/``, say) and stamps what it
wrote under ``--out`` with an envelope made as it started: the command, commit, versions, CPU.
``backfill`` gives every file listed in ``BACKFILL`` that has no envelope yet one whose commit and
date are those of the commit that last wrote the file (git), whose command is the one the file or
the README named, and whose versions, CPU and threads are ``"not recorded"`` (with
``backfilled: true``): for results measured before envelopes existed, whose runs cost too much to
repeat for the sake of the header. ``check`` lists every file under ``results/`` without an
envelope or whose command names no committed script or command (what tests/test_results.py asserts).
"""

from __future__ import annotations

import argparse
import json
import re
import shlex
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

from benchmarks._result import RESULTS, ROOT, envelope
from tpsim.format import provenance

# path under results/ -> (command, index of a folder). Commands as the files or the README named
# them.
_ACCURACY = " ".join(
    [
        "python -m benchmarks.accuracy --settings 4/6 --threads 1 & python -m benchmarks.accuracy "
        "--settings 6/6 --threads 1;",
        "wait; python -m benchmarks.accuracy --settings 4/6 --models trafficpredict,ed --seeds "
        "1,2 --threads 1 &",
        "python -m benchmarks.accuracy --settings 6/6 --models trafficpredict,ed --seeds 1,2 "
        "--threads 1; wait",
    ]
)
BACKFILL: dict[str, tuple[str, str | None]] = {
    "apolloscape.md": (_ACCURACY, None),
    "apolloscape.json": (_ACCURACY, None),
    "tp_experiments.md": (
        "python -m benchmarks.tp_experiment MODEL --epochs E --max-batches B --set FIELD=VALUE; "
        "python -m benchmarks.frame_probe; python -m benchmarks.error_breakdown --models M,M2 "
        "(a write-up of the printed outputs, see the file)",
        None,
    ),
    "model_speed.md": ("nice -n 10 python -m benchmarks.model_speed --threads 1", None),
    "model_speed.json": ("nice -n 10 python -m benchmarks.model_speed --threads 1", None),
    "sumo_overhead.md": ("python -m benchmarks.sumo_overhead", None),
    "sumo_overhead.json": ("python -m benchmarks.sumo_overhead", None),
    "realism.md": ("nice -n 10 python -m benchmarks.realism", None),
    "realism.json": ("nice -n 10 python -m benchmarks.realism", None),
    "transfer.md": (
        "nice -n 10 python -m benchmarks.transfer --budget full --inputs-compare --ablations "
        '--ship "TP mix10, exact 0.3"',
        None,
    ),
    "transfer.json": (
        "nice -n 10 python -m benchmarks.transfer --budget full --inputs-compare --ablations "
        '--ship "TP mix10, exact 0.3"',
        None,
    ),
    "closed_loop.md": ("nice -n 10 python -m benchmarks.closed_loop --report", None),
    "closed_loop.json": ("nice -n 10 python -m benchmarks.closed_loop --report", None),
    "env_speed.md": ("nice -n 10 python -m benchmarks.env_speed", None),
    "env_speed.json": ("nice -n 10 python -m benchmarks.env_speed", None),
    "faults.md": (
        "python -m benchmarks.faults --runs 12 --seed 0 --max-delay 10 --baseline 2d64544",
        None,
    ),
    "faults.json": (
        "python -m benchmarks.faults --runs 12 --seed 0 --max-delay 10 --baseline 2d64544",
        None,
    ),
    "golden_drift.md": ("python -m benchmarks.golden_drift", None),
    "golden_drift.json": ("python -m benchmarks.golden_drift", None),
    "ppo_crossroad": (
        "nice -n 19 python examples/ppo_crossroad.py --timesteps 60000 --eval-episodes 50 "
        "--out results/ppo_crossroad",
        "ppo_crossroad.md",
    ),
    "sweeps/density": ("nice -n 10 tpsim sweep --config sweeps/density.toml", "report.md"),
    "sweeps/demo": ("make demo", "report.md"),
    "demo": ("make demo", None),
    "inspect/tp_vs_cv": (
        "tpsim inspect --model trafficpredict --versus cv --data "
        "../shared/data/apolloscape/prediction_train "
        "--split test --worst 12 --obs 4 --pred 6 --out results/inspect/tp_vs_cv",
        "cases.md",
    ),
}
# files whose figure the backfilled envelope stands for
FIGURES = {"closed_loop.md": ["closed_loop_ladder.png"], "realism.md": ["realism/*.png"]}
CELLS = "closed_loop/cells"


def _git(*args: str) -> str:
    return subprocess.run(
        ["git", "-C", str(ROOT), *args], capture_output=True, text=True, check=True
    ).stdout.strip()


def tracked_files() -> set[str]:
    """Committed and not-ignored files of the checkout, relative to its root."""
    return set(_git("ls-files", "--cached", "--others", "--exclude-standard").splitlines())


def result_files(results: Path = RESULTS) -> list[Path]:
    """Every file under ``results`` that a check covers: tracked or untracked, not git-ignored, not
    a dot-file (``.gitignore``)."""
    root = results.resolve()
    try:
        rel = _git(
            "ls-files", "--cached", "--others", "--exclude-standard", "--", str(root)
        ).splitlines()
        files = [ROOT / r for r in rel]
    except (OSError, subprocess.CalledProcessError):  # not a git checkout
        files = [p for p in root.rglob("*") if p.is_file()]
    return sorted(
        p
        for p in files
        if p.is_file() and not any(part.startswith(".") for part in p.relative_to(root).parts)
    )


def backfill_envelope(path: Path, command: str, files: list[str] | None = None) -> dict[str, Any]:
    """The envelope of a result written before envelopes: commit and date from git, the rest not
    recorded."""
    commit, date = (
        _git("log", "-1", "--format=%H %cI", "--", str(path)).split()
        or (provenance.NOT_RECORDED,) * 2
    )
    env: dict[str, Any] = {
        "command": command,
        "commit": commit,
        "date": date,
        "backfilled": True,
        "versions": provenance.NOT_RECORDED,
        "cpu": provenance.NOT_RECORDED,
        "threads": provenance.NOT_RECORDED,
        "note": "added after the run by python -m benchmarks.envelopes backfill: commit and date "
        "are those of the "
        "commit that last wrote the file; the run recorded no versions, CPU or threads",
    }
    if files:
        env["files"] = files
    return env


def _cell_command(cell: Path) -> str:
    c = json.loads(cell.read_text(encoding="utf-8"))
    return (
        f"nice -n 10 python -m benchmarks.closed_loop --env {c['env']} --density "
        f"{float(c['density']):g} "
        f"--episodes {c['episodes']} --predictor {c['predictor']}"
    )


def backfill(results: Path = RESULTS) -> list[str]:
    """Stamp every file of ``BACKFILL`` (and every closed-loop cell) that has no envelope; returns
    what it did."""
    done = []
    for rel, (command, index) in BACKFILL.items():
        path = results / rel
        if not path.exists():
            continue
        if path.is_dir():
            missing = [
                p for p in result_files(path) if provenance.covering_envelope(p, path) is None
            ]
            if (
                missing
            ):  # a folder one command wrote: one envelope, from the last commit that touched it
                provenance.stamp_folder(
                    path, backfill_envelope(path, command), index=index, exclude=("cells/*",)
                )
                done.append(f"{rel}/ ({len(missing)} files without one)")
        elif provenance.read_envelope(path) is None:
            provenance.stamp(path, backfill_envelope(path, command, FIGURES.get(rel)))
            done.append(rel)
    for cell in sorted((results / CELLS).glob("*.json")):
        if provenance.read_envelope(cell) is None:
            provenance.stamp(cell, backfill_envelope(cell, _cell_command(cell)))
            done.append(str(cell.relative_to(results)))
    return done


# --- what a command may name ------------------------------------------------------------------

_SEPARATORS = re.compile(r"\s*(?:&&|\|\||;|&|\|)\s*")
_PREFIXES = {"nice", "timeout", "/work/bin/heavy", "env"}


def _cli_commands() -> set[str]:
    import typer.main

    from tpsim.cli.main import app

    return set(typer.main.get_command(app).commands)  # type: ignore[attr-defined]


def _make_targets() -> set[str]:
    text = (ROOT / "Makefile").read_text(encoding="utf-8")
    return set(re.findall(r"^([A-Za-z0-9_.-]+):", text, flags=re.M))


def command_problems(command: str, tracked: set[str] | None = None) -> list[str]:
    """Why ``command`` names no committed script or command ([] when every part does). A part is
    ``python -m benchmarks.NAME ...`` or ``python PATH.py`` (a committed file), ``tpsim COMMAND``
    (a command of the CLI) or ``make TARGET`` (a target of the Makefile), after ``nice``,
    ``timeout`` or environment assignments; parts are joined by ``;``, ``&``, ``&&`` or ``|``, and
    a bracketed remark is ignored."""
    tracked = tracked_files() if tracked is None else tracked
    command = re.sub(r"\([^()]*\)", " ", command)
    problems = []
    for part in _SEPARATORS.split(command.strip()):
        try:
            words = shlex.split(part)
        except ValueError as exc:
            problems.append(f"{part!r}: {exc}")
            continue
        while words and (
            words[0] in _PREFIXES or "=" in words[0] or re.fullmatch(r"-n|-?\d+|--both", words[0])
        ):
            words = words[1:]
        if not words or words == ["wait"]:
            continue
        head, rest = Path(words[0]).name, words[1:]
        if re.fullmatch(r"python3?(\.\d+)?", head):
            if rest[:1] == ["-m"] and len(rest) > 1:
                module = rest[1]
                if module == "tpsim.cli.main":
                    head, rest = "tpsim", rest[2:]
                elif f"{module.replace('.', '/')}.py" not in tracked:
                    problems.append(f"{part!r}: module {module} is not a committed file")
                    continue
                else:
                    continue
            elif rest and rest[0] in tracked:
                continue
            else:
                problems.append(
                    f"{part!r}: {rest[0] if rest else 'python'} is not a committed script"
                )
                continue
        if head == "tpsim":
            if not rest or rest[0] not in _cli_commands():
                problems.append(
                    f"{part!r}: not a tpsim command ({', '.join(sorted(_cli_commands()))})"
                )
        elif head == "make":
            if not rest or rest[0] not in _make_targets():
                problems.append(f"{part!r}: not a target of the Makefile")
        else:
            problems.append(f"{part!r}: not a committed script or command")
    return problems


def check(results: Path = RESULTS, tracked: set[str] | None = None) -> list[str]:
    """Every problem with the envelopes of the files under ``results`` ([] when there is none)."""
    tracked = tracked_files() if tracked is None else tracked
    problems = []
    for path in result_files(results):
        rel = path.relative_to(results)
        env = provenance.covering_envelope(path, results)
        if env is None:
            problems.append(
                f"{rel}: no envelope (none of its own, and no .md/.json above names it in 'files')"
            )
            continue
        missing = [f for f in provenance.FIELDS if f not in env]
        if missing:
            problems.append(f"{rel}: the envelope lacks {', '.join(missing)}")
        if not isinstance(env.get("command"), str) or not env["command"].strip():
            problems.append(f"{rel}: the envelope has no command")
            continue
        problems += [f"{rel}: {p}" for p in command_problems(env["command"], tracked)]
    return problems


def record(out: Path, command: list[str], index: str | None) -> int:
    """Run ``command``, then stamp what it wrote under ``out`` with the envelope made as it
    started."""
    env = envelope(shlex.join(command))
    env["recorded_by"] = "python -m benchmarks.envelopes record"
    argv = list(command)
    if (
        argv and argv[0] == "tpsim"
    ):  # this interpreter's tpsim (the checkout's), not whichever is on PATH
        argv = [sys.executable, "-m", "tpsim.cli.main", *argv[1:]]
    start = time.time()
    rc = subprocess.run(argv, cwd=ROOT).returncode
    if rc == 0:
        stamped = provenance.stamp_folder(out, env, index=index, exclude=("cells/*",), since=start)
        print(f"stamped {len(stamped)} files under {out}")
    return rc


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="what", required=True)
    rec = sub.add_parser("record", help="run a command and stamp what it wrote under --out")
    rec.add_argument("--out", type=Path, required=True)
    rec.add_argument(
        "--index",
        default=None,
        help="the .md that names the other files [default: the first by name]",
    )
    rec.add_argument("command", nargs=argparse.REMAINDER)
    sub.add_parser("backfill", help="stamp the listed results that have no envelope (from git)")
    sub.add_parser("check", help="list result files without a valid envelope")
    args = ap.parse_args(argv)
    if args.what == "record":
        command = args.command[1:] if args.command[:1] == ["--"] else args.command
        if not command:
            ap.error("record: give the command after --")
        return record(args.out if args.out.is_absolute() else ROOT / args.out, command, args.index)
    if args.what == "backfill":
        for line in backfill():
            print(f"backfilled {line}")
    problems = check()
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    raise SystemExit(main())
