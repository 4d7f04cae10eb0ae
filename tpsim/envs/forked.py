"""Run a look into the future in a forked copy of this process, so the simulation itself is never touched.

SUMO's ``saveState``/``loadState`` round trip does not restore everything (in SUMO 1.28 the
vehicles' junction entry times, eclipse-sumo/sumo#18248): after a load, two vehicles that
merge inside the junction may both wait for the other for good, and an episode that loads a
state every step (the ``oracle``) freezes junction traffic that runs on without it. A fork
copies the whole simulator (libsumo lives in this process's memory) exactly; the child steps
its copy, writes the snapshots to a pipe and exits, and the parent's simulation is as it was.

The snapshots cross the pipe as an ``.npz`` archive read with ``allow_pickle=False``.
"""

from __future__ import annotations

import io
import os
from collections.abc import Callable

import numpy as np

from tpsim.envs.road_users import RoadUsers
from tpsim.errors import TpsimError

_ARRAYS = ("object_type", "xy", "heading", "velocity", "length", "width", "ego_xy")
_SCALARS = ("time", "ego_heading", "ego_speed", "ego_length", "ego_width", "stop_distance")


def can_fork() -> bool:
    """Whether this platform has ``os.fork`` (POSIX)."""
    return hasattr(os, "fork")


def encode(snaps: list[RoadUsers]) -> bytes:
    """``snaps`` as ``.npz`` bytes (keys must be strings)."""
    arrays: dict[str, np.ndarray] = {"n": np.array(len(snaps))}
    for i, u in enumerate(snaps):
        arrays[f"{i}.keys"] = np.array([str(k) for k in u.keys], dtype=np.str_)
        for name in _ARRAYS:
            arrays[f"{i}.{name}"] = np.asarray(getattr(u, name))
        arrays[f"{i}.scalars"] = np.array([float(getattr(u, name)) for name in _SCALARS])
        if u.ego_path is not None:
            arrays[f"{i}.ego_path"] = np.asarray(u.ego_path)
    buf = io.BytesIO()
    np.savez(buf, allow_pickle=False, **arrays)  # numbers only: nothing to unpickle on load
    return buf.getvalue()


def decode(data: bytes) -> list[RoadUsers]:
    """The snapshots ``encode`` wrote."""
    with np.load(io.BytesIO(data), allow_pickle=False) as z:
        out = []
        for i in range(int(z["n"])):
            scal = dict(zip(_SCALARS, z[f"{i}.scalars"].tolist(), strict=True))
            out.append(
                RoadUsers(
                    keys=tuple(str(k) for k in z[f"{i}.keys"]),
                    **{name: z[f"{i}.{name}"] for name in _ARRAYS},
                    ego_path=z[f"{i}.ego_path"] if f"{i}.ego_path" in z.files else None,
                    **scal,
                )
            )
    return out


def run_forked(fn: Callable[[], list[RoadUsers]], what: str) -> list[RoadUsers]:
    """``fn()`` run in a forked child; its snapshots. ``what`` names the caller in errors."""
    read_fd, write_fd = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: never return into the caller's code, never run exit handlers
        code = 1
        try:
            os.close(read_fd)
            data = encode(fn())
            with os.fdopen(write_fd, "wb") as f:
                f.write(data)
            code = 0
        finally:
            os._exit(code)
    os.close(write_fd)
    with os.fdopen(read_fd, "rb") as f:
        data = f.read()
    _, status = os.waitpid(pid, 0)
    if status != 0 or not data:
        raise TpsimError(f"{what}: the lookahead process failed (exit status {status})")
    return decode(data)
