"""Walkers' drift off the line a simulator walks them along (numpy only; both backends use it).

Neither SUMO's pedestrian models (striping, JuPedSim) nor tpsim's highway-env walkers stray
from their path on their own; real walkers do. ``Wander`` is an Ornstein-Uhlenbeck deviation
psi of the walking direction (std ``sigma`` [rad], correlation time ``tau`` [s]); walking at
speed v, the offset from the path grows by v sin(psi) to the side, decays back with the same
``tau`` and never exceeds ``max_offset`` [m]. ``drift`` is one integration step (highway-env's
walkers call it at every simulation step); ``wander_tracks`` applies it after the fact to the
pedestrian rows of recorded ``Tracks`` (SUMO), at ``SUBSTEPS`` steps per frame.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from tpsim.format.tracks import FRAME_DT, AgentType, Tracks

SUBSTEPS = 5  # integration steps per 0.5 s frame in ``wander_tracks`` (0.1 s, SUMO's step)


@dataclass(frozen=True)
class Wander:
    """How a walker drifts: see the module docstring. ``sigma`` 0 walks the path exactly."""

    sigma: float = 0.0  # [rad]
    tau: float = 2.0  # [s]
    max_offset: float = 1.0  # [m]


def drift(
    w: Wander, offset: np.ndarray, psi: float, side: np.ndarray, speed: float, dt: float, z: float
) -> tuple[np.ndarray, float]:
    """One step of ``dt`` [s]: the new ``(offset [2] [m], psi [rad])`` of a walker at ``speed``
    [m/s] whose unit vector to its right (or left: the process is symmetric) is ``side``; ``z`` is a
    standard normal draw."""
    a = float(np.exp(-dt / w.tau))
    psi = psi * a + w.sigma * np.sqrt(1 - a * a) * z
    offset = offset + (speed * np.sin(psi) * side - offset / w.tau) * dt
    norm = float(np.linalg.norm(offset))
    if norm > w.max_offset:
        offset = offset * (w.max_offset / norm)
    return offset, psi


def wander_tracks(tracks: Tracks, w: Wander, rng: np.random.Generator) -> Tracks:
    """``tracks`` with every pedestrian track drifting off its recorded path (rows, order and every
    other column kept; the heading of a moving walker turns to its drifted motion). Tracks are
    taken in id order and draw from ``rng`` only while moving, so the same ``rng`` seed gives the
    same drift."""
    if w.sigma <= 0 or len(tracks) == 0:
        return tracks
    x, y, heading = tracks.x.copy(), tracks.y.copy(), tracks.heading.copy()
    walkers = np.flatnonzero(tracks.object_type == AgentType.PEDESTRIAN)
    ids = tracks.object_id[walkers]
    order = walkers[np.lexsort((tracks.frame[walkers], ids))]
    starts = np.flatnonzero(
        np.r_[True, tracks.object_id[order][1:] != tracks.object_id[order][:-1]]
    )
    dt = FRAME_DT / SUBSTEPS
    for rows in np.split(order, starts[1:]):
        offset, psi = np.zeros(2), 0.0
        px, py, frames = tracks.x[rows], tracks.y[rows], tracks.frame[rows]
        for i in range(1, len(rows)):
            step = np.array([px[i] - px[i - 1], py[i] - py[i - 1]])
            length = float(np.hypot(*step))
            if (
                frames[i] - frames[i - 1] == 1 and length > 1e-6
            ):  # standing (or after a gap): no drift
                u = step / length
                side = np.array([u[1], -u[0]])
                speed = length / FRAME_DT
                before = offset
                for _ in range(SUBSTEPS):
                    offset, psi = drift(
                        w, offset, psi, side, speed, dt, float(rng.standard_normal())
                    )
                moved = step + offset - before
                heading[rows[i]] = float(np.arctan2(moved[1], moved[0]))
            x[rows[i]] += offset[0]
            y[rows[i]] += offset[1]
    cols: dict[str, Any] = {**tracks.columns(), "x": x, "y": y, "heading": heading}
    return Tracks.from_columns(**cols)
