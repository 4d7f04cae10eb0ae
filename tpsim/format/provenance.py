"""Where a result came from: the envelope every file under ``results/`` carries.

An envelope is a plain dict: the ``command`` that wrote the file, the git ``commit`` it ran at
(``dirty``: the tracked files outside ``results/`` had uncommitted changes), the ``versions`` of
the libraries that shape the numbers, the ``cpu`` model, the ``threads`` the run used, the ``date``
(UTC). A JSON result holds it under the key ``"envelope"``; a Markdown result as its first line,
``<!-- envelope: {...} -->`` (one line of JSON in an HTML comment: invisible when rendered, read
back by ``read_envelope``). A file that cannot hold one (a figure, a page, a CSV, a JSON list) is
covered by the envelope of a Markdown or JSON file in its folder or above that names it in
``files`` (globs relative to that file's folder), see ``covering_envelope``.

A backfilled envelope (``backfilled: true``) was added after the fact to a file whose run recorded
none: its commit and date are those of the commit that last wrote the file, and what was not
recorded (versions, CPU, threads) says ``"not recorded"``.
"""

from __future__ import annotations

import datetime
import fnmatch
import json
import os
import platform
import subprocess
import sys
from collections.abc import Sequence
from importlib import metadata
from pathlib import Path
from typing import Any

KEY = "envelope"
MD_PREFIX = "<!-- envelope: "
MD_SUFFIX = " -->"
NOT_RECORDED = "not recorded"
FIELDS = ("command", "commit", "date", "versions", "cpu", "threads")
# the distributions whose versions can move a result (numbers, timings, simulated traffic)
PACKAGES = (
    "tpsim",
    "numpy",
    "torch",
    "gymnasium",
    "highway-env",
    "eclipse-sumo",
    "libsumo",
    "sumolib",
    "matplotlib",
    "stable-baselines3",
    "ray",
)


def _git(root: Path, *args: str) -> str | None:
    try:
        done = subprocess.run(
            ["git", "-C", str(root), *args], capture_output=True, text=True, timeout=30
        )
    except (OSError, subprocess.SubprocessError):
        return None
    return done.stdout.strip() if done.returncode == 0 else None


def cpu_model() -> str:
    """The CPU's model name (``/proc/cpuinfo``; ``platform.processor()`` elsewhere)."""
    try:
        for line in (
            Path("/proc/cpuinfo").read_text(encoding="utf-8", errors="replace").splitlines()
        ):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or NOT_RECORDED


def versions() -> dict[str, str]:
    """Python's version and each installed distribution of ``PACKAGES`` (absent ones left out)."""
    from tpsim import __version__

    out = {
        "python": platform.python_version(),
        "tpsim": __version__,
    }  # the code run, not what pip installed
    for name in PACKAGES[1:]:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            continue
    return out


def _threads(threads: int | Sequence[int] | None) -> int | list[int] | str:
    if isinstance(threads, Sequence):
        return [int(t) for t in threads]
    if threads is not None:
        return int(threads)
    if "torch" in sys.modules:  # only ask a torch the run has loaded (importing it costs seconds)
        return int(sys.modules["torch"].get_num_threads())
    return NOT_RECORDED


def envelope(
    command: str,
    *,
    threads: int | Sequence[int] | None = None,
    files: Sequence[str] = (),
    root: str | os.PathLike[str] | None = None,
) -> dict[str, Any]:
    """The envelope of a result written now by ``command`` from the checkout at ``root`` (default:
    the working folder). ``threads``: what the run used, a count or the counts it compared
    (default: torch's, when torch is loaded); ``files``: globs of the other files this result
    stands for (figures, pages, tables)."""
    root = Path(root) if root is not None else Path.cwd()
    commit = _git(root, "rev-parse", "HEAD")
    status = _git(
        root, "status", "--porcelain", "--untracked-files=no", "--", ".", ":(exclude)results"
    )
    env: dict[str, Any] = {
        "command": command,
        "commit": commit or NOT_RECORDED,
        "dirty": bool(status) if status is not None else NOT_RECORDED,
        "date": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        "versions": versions(),
        "cpu": cpu_model(),
        "cpus": os.cpu_count() or NOT_RECORDED,
        "load_1min": round(os.getloadavg()[0], 2) if hasattr(os, "getloadavg") else NOT_RECORDED,
        "threads": _threads(threads),
    }
    if files:
        env["files"] = list(files)
    return env


def md_header(env: dict[str, Any]) -> str:
    """The one header line of a Markdown result (no newline)."""
    text = json.dumps(env, sort_keys=True, ensure_ascii=True, allow_nan=False)
    return MD_PREFIX + text.replace("-->", "--\\u003e") + MD_SUFFIX


def parse_md_header(line: str) -> dict[str, Any] | None:
    """The envelope in a Markdown result's first line, or None."""
    line = line.strip()
    if not (line.startswith(MD_PREFIX) and line.endswith(MD_SUFFIX)):
        return None
    try:
        env = json.loads(line[len(MD_PREFIX) : -len(MD_SUFFIX)])
    except ValueError:
        return None
    return env if isinstance(env, dict) else None


def read_envelope(path: str | os.PathLike[str]) -> dict[str, Any] | None:
    """The envelope a ``.md`` or ``.json`` file holds itself, or None."""
    path = Path(path)
    try:
        if path.suffix == ".md":
            with path.open(encoding="utf-8") as f:
                return parse_md_header(f.readline())
        if path.suffix == ".json":
            data = json.loads(path.read_text(encoding="utf-8"))
            env = data.get(KEY) if isinstance(data, dict) else None
            return env if isinstance(env, dict) else None
    except (OSError, ValueError):
        return None
    return None


def _indent(text: str) -> int | None:
    lines = text.splitlines()
    if len(lines) < 2:
        return None
    second = lines[1]
    return len(second) - len(second.lstrip(" ")) or None


def stamp(path: str | os.PathLike[str], env: dict[str, Any]) -> bool:
    """Put ``env`` into ``path`` (a ``.md`` header line, replacing one that is there, or the key of
    a JSON object, keeping its indent), atomically. False, and nothing written, for other files."""
    from tpsim.format.io import write_atomic
    from tpsim.format.jsonio import to_json

    path = Path(path)
    if path.suffix not in (".md", ".json"):
        return False
    text = path.read_text(encoding="utf-8")
    if path.suffix == ".md":
        lines = text.split("\n")
        if lines and parse_md_header(lines[0]) is not None:
            lines = lines[1:]
        write_atomic(path, (md_header(env) + "\n" + "\n".join(lines)).encode())
        return True
    if path.suffix == ".json":
        data = json.loads(text)
        if not isinstance(data, dict):
            return False
        data[KEY] = env
        write_atomic(path, to_json(data, _indent(text)).encode())
        return True
    return False


def covering_envelope(
    path: str | os.PathLike[str], top: str | os.PathLike[str]
) -> dict[str, Any] | None:
    """The envelope that stands for ``path``: its own, else that of a ``.md``/``.json`` file in its
    folder or a folder above it up to ``top`` whose ``files`` globs match it."""
    path, top = Path(path).resolve(), Path(top).resolve()
    own = read_envelope(path)
    if own is not None:
        return own
    folder = path.parent
    while True:
        for index in sorted([*folder.glob("*.md"), *folder.glob("*.json")]):
            if index == path:
                continue
            env = read_envelope(index)
            rel = path.relative_to(folder).as_posix()
            if env and any(fnmatch.fnmatchcase(rel, g) for g in env.get("files", [])):
                return env
        if folder == top or top not in folder.parents:
            return None
        folder = folder.parent


def stamp_folder(
    folder: str | os.PathLike[str],
    env: dict[str, Any],
    index: str | None = None,
    exclude: Sequence[str] = (),
    since: float | None = None,
) -> list[Path]:
    """Stamp every ``.md`` and JSON object under ``folder`` with ``env``; the other files (figures,
    pages, tables, JSON lists) are named, as globs by folder and suffix, in the ``files`` of the
    envelope of ``index`` (a ``.md`` file or JSON object in ``folder``, relative to it; default:
    the first ``.md`` by name). ``exclude``: globs, relative to ``folder``, of what to leave alone
    (a cache); ``since``: leave alone the files last modified before this time (``time.time()``),
    i.e. those an earlier run wrote. Returns the files stamped, the index first."""
    folder = Path(folder)
    rel = sorted(
        p.relative_to(folder).as_posix()
        for p in folder.rglob("*")
        if p.is_file() and (since is None or p.stat().st_mtime >= since)
    )
    rel = [r for r in rel if not any(fnmatch.fnmatchcase(r, g) for g in exclude)]
    if index is None:
        index = next((r for r in rel if r.endswith(".md")), None)
        if index is None:
            raise ValueError(f"{folder}: no .md file to index the others")
    others: list[str] = []
    stamped: list[Path] = []
    for r in rel:
        if r == index:
            continue
        if stamp(folder / r, {k: v for k, v in env.items() if k != "files"}):
            stamped.append(folder / r)
        else:
            parent, suffix = os.path.dirname(r), Path(r).suffix
            glob = f"{parent}/*{suffix}" if parent else (f"*{suffix}" if suffix else r)
            if glob not in others:
                others.append(glob)
    if not stamp(folder / index, {**env, "files": others} if others else env):
        raise ValueError(f"{folder / index}: an index must be a .md file or a JSON object")
    return [folder / index, *stamped]
