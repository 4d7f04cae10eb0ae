"""Where the tasks run: a local process pool, or Ray tasks on a local instance or a cluster.

Both return the results in task order, so the tables built from them do not depend on the
executor or on which task finished first. The task function defaults to a sweep cell's
(``run_task``); any picklable module-level function of one argument runs the same way (the
closed-loop ladder's chunks, ``tpsim.planning.ladder.run_chunk``).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from tpsim.errors import TpsimError
from tpsim.sweep.evaluation import run_task

Progress = Callable[[dict[str, Any]], None]
TaskFn = Callable[[Any], dict[str, Any]]


def run_local(
    tasks: Sequence[Any], workers: int, on_done: Progress | None = None, fn: TaskFn = run_task
) -> list[dict[str, Any]]:
    """Run ``fn(task)`` for ``tasks`` in a ``ProcessPoolExecutor`` of ``workers`` spawned processes.

    Spawn, not fork: a forked child would inherit the parent's threads and simulator state. The
    workers are tied to this process (``tpsim.simulators.lifetime``): they ignore Ctrl-C and stop
    when it dies. On the first failure, or an interruption, the queued tasks are cancelled and
    the running ones are stopped (their partial cells are removed; complete cells stay cached),
    then the error is raised.
    """
    import multiprocessing
    import os
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

    from tpsim.simulators.lifetime import (
        STOP_GRACE,
        call_until_stopped,
        spawning_workers,
        stop_processes,
        tie_to_parent,
    )

    ctx = multiprocessing.get_context("spawn")
    results: list[dict[str, Any] | None] = [None] * len(tasks)
    pool = ProcessPoolExecutor(
        max_workers=workers, mp_context=ctx, initializer=tie_to_parent, initargs=(os.getpid(),)
    )
    try:
        with spawning_workers():  # the pool starts its processes on submit
            futures = {pool.submit(call_until_stopped, fn, t): i for i, t in enumerate(tasks)}
        pending = set(futures)
        while pending:
            done, pending = wait(pending, return_when=FIRST_COMPLETED)
            for f in done:
                result = f.result()  # raises the task's error
                results[futures[f]] = result
                if on_done is not None:
                    on_done(result)
    except BaseException:
        processes = list(
            getattr(pool, "_processes", {}).values()
        )  # the executor has no public handle
        pool.shutdown(wait=False, cancel_futures=True)
        stop_processes(
            processes, grace=2 * STOP_GRACE
        )  # each first stops its own simulation worker
        raise
    pool.shutdown(wait=True)
    return results  # type: ignore[return-value]


def run_ray(
    tasks: Sequence[Any],
    workers: int,
    address: str | None = None,
    on_done: Progress | None = None,
    fn: TaskFn = run_task,
) -> list[dict[str, Any]]:
    """Run ``fn(task)`` for ``tasks`` as Ray tasks (one CPU each) on ``address``, or on a local
    instance of ``workers`` CPUs.

    A Ray instance this function starts is shut down at the end; a cluster it only connected
    to is left running. The cluster's workers must have tpsim installed.
    """
    try:
        import ray
    except ImportError:
        raise TpsimError("the ray executor needs Ray: pip install 'tpsim[ray]'") from None
    started = False
    if not ray.is_initialized():
        quiet: dict[str, Any] = {"log_to_driver": False, "configure_logging": False}
        try:
            if address:
                ray.init(address=address, **quiet)
            else:
                ray.init(num_cpus=workers, include_dashboard=False, **quiet)
        except (ConnectionError, RuntimeError, ValueError) as exc:
            raise TpsimError(
                f"cannot start Ray{f' at {address}' if address else ''}: {exc}"
            ) from None
        started = True
    try:
        remote = ray.remote(num_cpus=1, max_retries=0)(fn)
        refs = [remote.remote(t) for t in tasks]
        index = {ref: i for i, ref in enumerate(refs)}
        results: list[dict[str, Any] | None] = [None] * len(tasks)
        pending = list(refs)
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            try:
                value = ray.get(done[0])
            except ray.exceptions.RayTaskError as exc:
                for ref in pending:
                    ray.cancel(ref)
                cause = getattr(exc, "cause", None)
                if isinstance(cause, TpsimError):
                    raise TpsimError(str(cause)) from None
                raise
            results[index[done[0]]] = value
            if on_done is not None:
                on_done(value)
        return results  # type: ignore[return-value]
    finally:
        if started:
            ray.shutdown()


def run_tasks(
    tasks: Sequence[Any],
    executor: str,
    workers: int,
    address: str | None = None,
    on_done: Progress | None = None,
    fn: TaskFn = run_task,
) -> list[dict[str, Any]]:
    """Dispatch to ``run_local`` or ``run_ray``."""
    if executor == "local":
        if address:
            raise TpsimError("--ray-address needs --executor ray")
        return run_local(tasks, workers, on_done, fn)
    if executor == "ray":
        return run_ray(tasks, workers, address, on_done, fn)
    raise TpsimError(f"unknown executor {executor!r} (choose local or ray)")
