"""Worker processes live no longer than their parent and leave no scratch folder behind.

A worker calls ``tie_to_parent(parent_pid)`` first. From then on:

- SIGINT is ignored: Ctrl-C reaches the whole process group, and the parent alone decides what
  happens (it stops its workers, cleans up and exits 130);
- SIGTERM raises ``WorkerStopped`` in the worker's main thread while it runs a task (inside
  ``call_until_stopped``), so every ``finally`` runs (libsumo is closed, scratch and partial
  folders are removed) before the worker leaves with ``os._exit``; an idle worker leaves at once;
- when the parent dies, even by SIGKILL, the worker gets that SIGTERM: from the kernel on Linux
  (``prctl(PR_SET_PDEATHSIG)``), and on every platform from a watchdog thread that notices the
  re-parenting (``os.getppid()`` changes).

Scratch folders are named ``tpsim-<kind>-<pid>-*`` after the worker that owns them, so the parent
removes what a worker that died without cleaning up (segfault, SIGKILL, timeout) left behind.
A process with no tpsim parent to clean up after it (a gym env in the user's own process) keeps
its scratch folder in a ``GuardedScratch``: a tiny janitor process removes the folder when its
owner ends, however it ends (SIGKILL included).
"""

from __future__ import annotations

import contextlib
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from types import FrameType
from typing import Any, TypeVar

_PR_SET_PDEATHSIG = 1  # linux/prctl.h
_WATCH_INTERVAL = 0.5  # [s] how often the watchdog checks the parent
STOP_GRACE = 5.0  # [s] from SIGTERM to SIGKILL for a worker that runs no worker of its own
_GRACE = 10.0  # [s] the watchdog waits this long for a clean stop before leaving anyway
EXIT_STOPPED = 128 + signal.SIGTERM

T = TypeVar("T")


class WorkerStopped(BaseException):
    """The worker was told to stop (SIGTERM) or its parent died; not an error of the task."""


_in_task = 0  # > 0 while ``call_until_stopped`` runs a task in this process


_stopping = (
    False  # a first SIGTERM is unwinding the task: later ones must not cut its cleanup short
)


def _stop(signum: int, frame: FrameType | None) -> None:
    global _stopping
    if _stopping:
        # the parent-death signal and the watchdog both send one; the watchdog's grace bounds the
        # wait
        return
    if _in_task:
        _stopping = True
        raise WorkerStopped()  # unwinds the task: its ``finally`` blocks clean up
    # idle (between tasks, starting up): nothing to clean, and no traceback from the pool's loop
    leave_now()


def _set_parent_death_signal(sig: int) -> bool:
    """Ask Linux to send ``sig`` when the parent dies; False where that is not available."""
    if not sys.platform.startswith("linux"):
        return False
    import ctypes

    try:
        libc = ctypes.CDLL(None, use_errno=True)
        return libc.prctl(_PR_SET_PDEATHSIG, int(sig), 0, 0, 0) == 0
    except (OSError, AttributeError):
        return False


def _watch(parent_pid: int) -> None:
    while os.getppid() == parent_pid:
        time.sleep(_WATCH_INTERVAL)
    os.kill(os.getpid(), signal.SIGTERM)
    time.sleep(_GRACE)
    os._exit(EXIT_STOPPED)


def tie_to_parent(parent_pid: int) -> None:
    """Make this (worker) process stop when ``parent_pid`` dies or sends SIGTERM (see the module
    docstring)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _stop)
    _set_parent_death_signal(signal.SIGTERM)
    if os.getppid() != parent_pid:  # the parent died before the death signal was armed
        os._exit(EXIT_STOPPED)
    threading.Thread(
        target=_watch, args=(parent_pid,), name="tpsim-parent-watchdog", daemon=True
    ).start()


def call_until_stopped(fn: Callable[..., T], /, *args: Any, **kwargs: Any) -> T:
    """``fn(*args, **kwargs)``; a ``WorkerStopped`` ends the process quietly once ``finally`` blocks
    ran.

    Executors (``ProcessPoolExecutor``) catch every exception of a task and send it back; a stopped
    worker must not report anything, nor take its next task.
    """
    global _in_task
    _in_task += 1
    try:
        return fn(*args, **kwargs)
    except WorkerStopped:
        leave_now()
        raise  # not reached
    finally:
        _in_task -= 1


def leave_now() -> None:
    """End a stopped worker at once, but release its multiprocessing semaphores first.

    ``os._exit`` skips the finalizers that unlink them; the resource tracker would then report
    "leaked semaphore objects" on the terminal after the command has already said it was
    interrupted.
    """
    import multiprocessing.util

    run_finalizers = getattr(
        multiprocessing.util, "_run_finalizers", None
    )  # what a normal exit runs
    if run_finalizers is not None:
        try:
            run_finalizers(0)
        except Exception:  # leaving anyway
            pass
    sys.stderr.flush()
    os._exit(EXIT_STOPPED)


@contextlib.contextmanager
def spawning_workers() -> Iterator[None]:
    """Around ``Process.start()``: children start with SIGINT ignored (a disposition they inherit).

    Without it a Ctrl-C that lands while a spawned child is still importing prints its traceback.
    Only the main thread may change signal handlers; elsewhere this does nothing.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


def scratch_dir(kind: str) -> tempfile.TemporaryDirectory[str]:
    """A temporary folder ``tpsim-<kind>-<pid>-*`` owned by this process (see
    ``remove_scratch``)."""
    return tempfile.TemporaryDirectory(prefix=f"tpsim-{kind}-{os.getpid()}-")


# The janitor waits for end of file on its stdin, which comes when its owner closes the pipe or
# dies (the kernel closes the owner's descriptors), then removes the folder. ``-S``: no site
# import, so it starts in milliseconds; SIGINT ignored: Ctrl-C reaches the whole process group.
_JANITOR = (
    "import shutil, signal, sys\nsignal.signal(signal.SIGINT, signal.SIG_IGN)\n"
    "sys.stdin.buffer.read()\nshutil.rmtree(sys.argv[1], ignore_errors=True)\n"
)


class GuardedScratch:
    """A scratch folder ``tpsim-<kind>-<pid>-*`` of this process, removed on every exit path.

    ``cleanup()`` (e.g. an env's ``close``) removes it; so do garbage collection and the
    interpreter's exit (``tempfile.TemporaryDirectory``) after an exception nobody caught; and a
    janitor process removes it when this process is killed (SIGKILL leaves no chance to clean up).
    """

    def __init__(self, kind: str) -> None:
        self._dir = scratch_dir(kind)
        self.path = Path(self._dir.name)
        try:
            self._janitor: subprocess.Popen[bytes] | None = subprocess.Popen(
                [sys.executable, "-S", "-c", _JANITOR, str(self.path)],
                stdin=subprocess.PIPE,
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
            )
        except (
            OSError
        ):  # no janitor (a sandbox without process creation): the other paths still clean up
            self._janitor = None

    def cleanup(self) -> None:
        """Remove the folder now and let the janitor go."""
        self._dir.cleanup()
        if self._janitor is not None:
            with contextlib.suppress(OSError):
                self._janitor.stdin.close()  # type: ignore[union-attr]
            try:
                self._janitor.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self._janitor.kill()
                self._janitor.wait()
            self._janitor = None


def remove_scratch(pid: int) -> int:
    """Delete the scratch folders of process ``pid`` (which must have exited); returns how many."""
    pattern = re.compile(rf"tpsim-[a-z]+-{pid}-.+")
    removed = 0
    for path in Path(tempfile.gettempdir()).glob(f"tpsim-*-{pid}-*"):
        if pattern.fullmatch(path.name) and path.is_dir():
            shutil.rmtree(path, ignore_errors=True)
            removed += 1
    return removed


def stop_process(proc: Any, grace: float = STOP_GRACE) -> None:
    """SIGTERM a ``multiprocessing.Process``, SIGKILL it after ``grace`` [s], then remove its
    scratch folders."""
    stop_processes([proc], grace)


def stop_processes(procs: Sequence[Any], grace: float = STOP_GRACE) -> None:
    """``stop_process`` for several processes at once: one SIGTERM each, one shared ``grace`` [s].

    A worker that runs a simulation worker of its own needs more than ``STOP_GRACE``: it first
    stops that one, and a worker SIGKILLed half-way leaves its semaphores to the resource tracker,
    which reports them as leaked on the user's terminal.
    """
    started = [p for p in procs if p.pid is not None]
    for p in started:
        if p.is_alive():
            p.terminate()
    deadline = time.monotonic() + grace
    for p in started:
        p.join(max(0.0, deadline - time.monotonic()))
    for p in started:
        if p.is_alive():
            p.kill()
        p.join()
        remove_scratch(p.pid)
