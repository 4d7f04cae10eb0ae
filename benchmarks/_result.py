"""What every benchmark shares: one timer and one writer of ``results/`` files with their envelope.

    from benchmarks._result import timed, write_result

    t = timed(read_folder, data, repeats=5)           # t.best, t.median, t.cpu_s, t.value ...
    write_result("io_speed", {"read_s": t.best}, markdown_text, threads=1)

``write_result`` writes ``results/<name>.json`` (the data plus ``"envelope"``) and, given text,
``results/<name>.md`` (the envelope's header line, then the text), atomically, relative to the
repository root whatever the working folder. The envelope (``tpsim.format.provenance``) records
the command (this process's own command line, as ``python -m benchmarks.<name> ARGS``), commit,
library versions, CPU model, threads and date.
"""

from __future__ import annotations

import os
import shlex
import statistics
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tpsim.format import provenance
from tpsim.format.io import write_atomic
from tpsim.format.jsonio import to_json

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "results"


@dataclass(frozen=True)
class Timing:
    """Seconds per repeat of one timed call: wall (``perf_counter``), CPU of the whole process
    (``process_time``, all threads) and CPU of the calling thread (``thread_time``: least
    disturbed by other jobs on a shared machine); ``value`` is what the last call returned."""

    wall_s: tuple[float, ...]
    cpu_s: tuple[float, ...]
    thread_cpu_s: tuple[float, ...]
    value: Any = None

    @property
    def best(self) -> float:
        """The fastest repeat's wall seconds."""
        return min(self.wall_s)

    @property
    def median(self) -> float:
        """The median wall seconds."""
        return statistics.median(self.wall_s)

    @property
    def best_cpu(self) -> float:
        """Process CPU seconds of the fastest (wall) repeat."""
        return self.cpu_s[self.wall_s.index(self.best)]

    @property
    def median_thread_cpu(self) -> float:
        """The median CPU seconds of the calling thread."""
        return statistics.median(self.thread_cpu_s)


def timed(
    fn: Callable[..., Any], *args: Any, repeats: int = 1, warmup: int = 0, **kwargs: Any
) -> Timing:
    """Call ``fn(*args, **kwargs)`` ``warmup`` times untimed, then ``repeats`` times timed."""
    for _ in range(warmup):
        fn(*args, **kwargs)
    wall, cpu, thread = [], [], []
    value = None
    for _ in range(max(1, repeats)):
        w0, c0, t0 = time.perf_counter(), time.process_time(), time.thread_time()
        value = fn(*args, **kwargs)
        thread.append(time.thread_time() - t0)
        cpu.append(time.process_time() - c0)
        wall.append(time.perf_counter() - w0)
    return Timing(tuple(wall), tuple(cpu), tuple(thread), value)


def command_line(argv: Sequence[str] | None = None) -> str:
    """This process's command, as one would type it in the repository root: ``python -m
    benchmarks.<name> ARGS`` for a benchmark run with ``-m`` (or as a script), else the argv."""
    name = None
    if argv is None:
        argv = sys.argv
        spec = getattr(sys.modules.get("__main__"), "__spec__", None)
        name = getattr(spec, "name", None)
    argv = list(argv)
    if not name and argv:
        script = Path(argv[0]).resolve()
        if script.parent == ROOT / "benchmarks" and script.suffix == ".py":
            name = f"benchmarks.{script.stem}"
    if name and name.startswith("benchmarks."):
        return shlex.join(["python", "-m", name, *argv[1:]])
    return shlex.join(argv)


def resolve(path: str | os.PathLike[str]) -> Path:
    """``path`` as given when absolute, else relative to the repository root (not the working
    folder)."""
    path = Path(path)
    return path if path.is_absolute() else ROOT / path


def envelope(
    command: str | None = None,
    *,
    threads: int | Sequence[int] | None = None,
    files: Sequence[str] = (),
) -> dict[str, Any]:
    """The envelope of a result of this run (``command`` defaults to ``command_line()``)."""
    return provenance.envelope(command or command_line(), threads=threads, files=files, root=ROOT)


def write_result(
    name: str | os.PathLike[str],
    data: dict[str, Any],
    markdown: str | None = None,
    *,
    out: str | os.PathLike[str] = RESULTS,
    command: str | None = None,
    threads: int | Sequence[int] | None = None,
    files: Sequence[str] = (),
    env: dict[str, Any] | None = None,
    indent: int | None = 2,
) -> Path:
    """Write ``<out>/<name>.json`` (``data`` plus ``"envelope"``) and, when ``markdown`` is given,
    ``<out>/<name>.md`` (the envelope's header line, then ``markdown``), each atomically; ``out``
    relative to the repository root. ``env`` (from ``envelope()`` at the run's start, say) replaces
    the one made now; ``files``: globs of the figures or tables, relative to ``out``, that the two
    stand for. Returns the JSON path."""
    folder = resolve(out)
    folder.mkdir(parents=True, exist_ok=True)
    env = dict(env) if env is not None else envelope(command, threads=threads, files=files)
    if files:
        env["files"] = list(files)
    if provenance.KEY in data:
        raise ValueError(f"write_result: the data already holds a key {provenance.KEY!r}")
    path = folder / f"{name}.json"
    write_atomic(path, to_json({**data, provenance.KEY: env}, indent).encode())
    if markdown is not None:
        write_atomic(
            folder / f"{name}.md",
            (provenance.md_header(env) + "\n" + markdown.rstrip("\n") + "\n").encode(),
        )
    return path


def read_result(path: str | os.PathLike[str]) -> dict[str, Any]:
    """A result JSON's data without its envelope ({} when the file does not exist), for merging
    what a new run adds into what an earlier run wrote."""
    import json

    path = resolve(path)
    if not path.exists():
        return {}
    data = json.loads(path.read_text(encoding="utf-8"))
    data.pop(provenance.KEY, None)
    return data
