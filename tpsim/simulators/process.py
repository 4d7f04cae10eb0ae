"""Run a function in a worker process of its own, so that a simulator crash cannot take the caller.

libsumo holds one simulation per process, is not thread-safe, and a fatal error inside SUMO
aborts the whole Python process. ``run_in_process`` runs ``fn`` in a fresh *spawn* process
(nothing inherited from the caller: no libsumo state, no threads, no locks) and turns every
way the worker can die into an exception in the caller:

- ``fn`` raises: the same exception is raised here (re-created from its class and message if
  it cannot be pickled), with the worker's traceback text attached as ``__cause__``;
- the worker dies (segfault, abort, ``os._exit``, killed): ``SimulationCrashed``;
- it runs past ``timeout``: the worker is killed and ``SimulationCrashed`` is raised;
- the caller is interrupted (Ctrl-C) or killed: the worker stops too
(``tpsim.simulators.lifetime``).

Whatever the ending, the worker's scratch folders (``lifetime.scratch_dir``) are removed.

The worker can report progress: when ``progress`` is given, ``fn`` receives a keyword argument
``report(advance: float)`` and the caller shows a tqdm bar.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import pickle
import queue
import signal
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from tpsim.errors import TpsimError
from tpsim.simulators.lifetime import (
    WorkerStopped,
    call_until_stopped,
    spawning_workers,
    stop_process,
    tie_to_parent,
)

_POLL = 0.1  # [s] how often the caller checks that the worker is still alive


class SimulationCrashed(TpsimError):
    """The worker process died (signal, non-zero exit) or timed out before returning a result."""


class RemoteTraceback(Exception):
    """Carries the worker's traceback text as the ``__cause__`` of a re-raised exception."""

    def __str__(self) -> str:
        return f"\n\nworker traceback:\n{self.args[0]}"


@dataclass(frozen=True)
class Progress:
    """A progress bar shown by the caller while the worker runs."""

    total: float
    desc: str = ""
    unit: str = "it"


def _worker(
    fn: Callable[..., Any], args: tuple, kwargs: dict, q: Any, with_report: bool, parent: int
) -> None:
    tie_to_parent(parent)
    call_until_stopped(_run_and_report, fn, args, kwargs, q, with_report)


def _run_and_report(
    fn: Callable[..., Any], args: tuple, kwargs: dict, q: Any, with_report: bool
) -> None:
    if with_report:
        kwargs = {**kwargs, "report": lambda advance: q.put(("progress", float(advance)))}
    try:
        result = fn(*args, **kwargs)
    except WorkerStopped:  # the caller stopped us or died: nobody to report to
        raise
    except BaseException as exc:  # everything goes back to the caller, nothing is swallowed
        tb = traceback.format_exc()
        try:
            payload = pickle.dumps(exc)
        except Exception:  # an exception that cannot cross the process boundary as it is
            payload = None
        q.put(("error", payload, type(exc).__name__, str(exc), tb))
        return
    q.put(("ok", result))


def _describe_exit(code: int | None) -> str:
    if code is None:
        return "did not exit"
    if code < 0:
        try:
            name = signal.Signals(-code).name
        except ValueError:
            name = f"signal {-code}"
        return f"was killed by {name}"
    return f"exited with status {code}"


def run_in_process(
    fn: Callable[..., Any],
    /,
    *args: Any,
    progress: Progress | None = None,
    show_progress: bool = True,
    timeout: float | None = None,
    what: str = "simulation",
    **kwargs: Any,
) -> Any:
    """Call ``fn(*args, **kwargs)`` in a spawned worker process and return its result.

    ``fn``, its arguments and its result must be picklable (``fn`` a module-level function).
    ``progress`` makes the worker's ``report`` calls drive a tqdm bar (hidden when
    ``show_progress`` is false); ``timeout`` [s] bounds the worker's wall time; ``what`` names
    the job in error messages. Raises ``SimulationCrashed`` when the worker dies or times out.
    """
    ctx = mp.get_context("spawn")
    q = ctx.Queue()
    proc = ctx.Process(
        target=_worker, args=(fn, args, kwargs, q, progress is not None, os.getpid()), daemon=True
    )
    bar = None
    if progress is not None and show_progress:
        from tqdm import tqdm

        bar = tqdm(total=progress.total, desc=progress.desc, unit=progress.unit, leave=False)
    start = time.monotonic()
    try:
        with spawning_workers():
            proc.start()
        while True:
            try:
                msg = q.get(timeout=_POLL)
            except queue.Empty:
                if not proc.is_alive():
                    # the worker may have put its last message just before exiting
                    try:
                        msg = q.get(timeout=_POLL)
                    except queue.Empty:
                        proc.join()
                        raise SimulationCrashed(
                            f"{what} worker {_describe_exit(proc.exitcode)} without a result "
                            "(a crash inside the simulator; no output was written)"
                        ) from None
                elif timeout is not None and time.monotonic() - start > timeout:
                    stop_process(proc, grace=0.0)
                    raise SimulationCrashed(
                        f"{what} worker timed out after {timeout:g} s and was killed"
                    ) from None
                else:
                    continue
            kind = msg[0]
            if kind == "progress":
                if bar is not None:
                    bar.update(msg[1])
                continue
            if kind == "ok":
                proc.join()
                return msg[1]
            _, payload, name, text, tb = msg
            proc.join()
            exc: BaseException | None = None
            if payload is not None:
                try:
                    exc = pickle.loads(payload)
                except Exception:  # a class whose constructor does not take its own args
                    exc = None
            if exc is None:
                exc = TpsimError(f"{what} worker raised {name}: {text}")
            raise exc from RemoteTraceback(tb)
    finally:
        if bar is not None:
            bar.close()
        stop_process(proc)  # a no-op for a worker that has returned, apart from its scratch folders
        q.close()
