"""``OnlineObserver``: the observation model run causally, one frame at a time (perception in the
loop).

A closed loop cannot degrade a finished track file: the planner must act on what a perception
stack reports *now*, from what it saw so far. ``OnlineObserver.observe`` takes the true road
users of one frame and returns what the stack reports for it, carrying per road user the same
processes as the offline model (``tpsim.observation.model``), with the same parameters
(``ObservationConfig``, level included) and the same per-row functions (``noisy_pose``,
``ar1_step``, ``flip_step``):

- the AR(1) position noise along / across the heading, one step per frame, its amplitude times
  ``1 + range_gain * range`` from the recorder; time jitter and outliers along the motion;
- heading noise and the pi-flip Markov chain; box-size jitter;
- independent misses; the range limit, optional occlusion (behind a larger box, as seen from the
  recorder); fragmentation (``fragment_rate``) and re-identification after ``reid_after`` frames
  unseen: the road user continues under a new observed key ``(true key, segment)``.

In the loop the recorder is the ego (a perception stack rides its own car): ranges are measured
from ``recorder_xy``. A config whose recorder mode is ``none`` sees everything, at range 0, as
offline. Velocities are what a tracker reports: the difference of the last two observed
positions of the same observed key (zero on a new key).

Why the offline model is not this observer run over a track (its outputs would change):
offline draws every noise term for all rows of a file at once (a fixed order, so that changing
one parameter does not reshuffle the others, and that order is pinned by shipped files); its
time jitter uses the central-difference velocity (the next frame too); and its ``moving``
recorder picks the vehicle to ride by the distance it drives during the coming ride. None of
that is causal. Both share the per-row processes and parameters; only the driver differs.

Every draw comes from the observer's generator in a fixed order (per frame: seven normals and
four uniforms for each true road user, in input order), so the same seed and the same truth give
the same perception.
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Sequence
from dataclasses import dataclass, fields

import numpy as np

from tpsim.format.tracks import CATEGORY_NAMES, FRAME_DT, Tracks, category_of
from tpsim.observation.config import ClassNoise, ObservationConfig
from tpsim.observation.layout import ar1_step, flip_stationary, flip_step
from tpsim.observation.model import RowDraws, noisy_pose
from tpsim.observation.recorder import occluded


@dataclass(frozen=True, eq=False)
class Perceived:
    """What the stack reports for one frame, ``S`` observed road users.

    ``rows`` ``[S]`` index the true road users passed in; ``keys`` are the observed keys
    ``(true key, segment)``; ``xy`` ``[S, 2]`` [m], ``heading`` ``[S]`` [rad], ``length`` /
    ``width`` ``[S]`` [m], ``velocity`` ``[S, 2]`` [m/s] (tracker estimate).
    """

    rows: np.ndarray
    keys: tuple[tuple[Hashable, int], ...]
    xy: np.ndarray
    heading: np.ndarray
    length: np.ndarray
    width: np.ndarray
    velocity: np.ndarray


class OnlineObserver:
    """The observation model ``config`` applied frame by frame; ``reset(seed)`` starts an
    episode."""

    def __init__(
        self,
        config: ObservationConfig,
        seed: int | np.random.SeedSequence = 0,
        frame_dt: float = FRAME_DT,
    ) -> None:
        self.config = config
        self.frame_dt = frame_dt
        table = [config.noise(c) for c in range(len(CATEGORY_NAMES))]
        self._names = [f.name for f in fields(ClassNoise)]
        tab = np.array(
            [[getattr(t, name) for name in self._names] for t in table], dtype=np.float64
        )  # [4, F]
        on, off = tab[:, self._names.index("flip_on")], tab[:, self._names.index("flip_off")]
        # per category: the flip chain's stationary P(flipped) and its one-frame memory
        self._table = np.column_stack([tab, flip_stationary(on, off), 1.0 - on - off])
        self.reset(seed)

    @property
    def is_identity(self) -> bool:
        """True when every road user is reported exactly (``config.is_identity``)."""
        return self.config.is_identity

    def reset(self, seed: int | np.random.SeedSequence) -> None:
        """Forget every road user and reseed (a new episode)."""
        self._rng = np.random.default_rng(seed)
        self._frame = -1
        self._slot: dict[Hashable, int] = {}
        n = 64
        self._al, self._ac = np.zeros(n), np.zeros(n)
        self._flip = np.zeros(n, dtype=bool)
        self._present = np.zeros(n, dtype=np.int64)  # last frame the road user existed
        self._seen = np.full(n, -1, dtype=np.int64)  # last frame it was seen (-1: never)
        self._segment = np.zeros(n, dtype=np.int64)
        self._last_xy = np.zeros((n, 2))  # last observed position

    def _slots(self, keys: Sequence[Hashable]) -> tuple[np.ndarray, np.ndarray]:
        """Slot per key and whether it is new (slots allocated on first sight)."""
        new = np.zeros(len(keys), dtype=bool)
        out = np.empty(len(keys), dtype=np.int64)
        for j, k in enumerate(keys):
            s = self._slot.get(k)
            if s is None:
                s = self._slot[k] = len(self._slot)
                new[j] = True
            out[j] = s
        need = len(self._slot)
        if need > len(self._al):
            grow = max(need, 2 * len(self._al)) - len(self._al)
            self._al, self._ac = (
                np.concatenate([self._al, np.zeros(grow)]),
                np.concatenate([self._ac, np.zeros(grow)]),
            )
            self._flip = np.concatenate([self._flip, np.zeros(grow, dtype=bool)])
            self._present = np.concatenate([self._present, np.zeros(grow, dtype=np.int64)])
            self._seen = np.concatenate([self._seen, np.full(grow, -1, dtype=np.int64)])
            self._segment = np.concatenate([self._segment, np.zeros(grow, dtype=np.int64)])
            self._last_xy = np.concatenate([self._last_xy, np.zeros((grow, 2))])
        return out, new

    def observe(
        self,
        keys: Sequence[Hashable],
        object_type: np.ndarray,
        xy: np.ndarray,
        heading: np.ndarray,
        length: np.ndarray,
        width: np.ndarray,
        velocity: np.ndarray,
        recorder_xy: np.ndarray | None = None,
    ) -> Perceived:
        """The report for the next frame of the true road users ``keys`` (``N``; arrays ``[N]`` /
        ``[N, 2]``, velocity [m/s]) seen from ``recorder_xy`` ``[2]`` [m] (the ego)."""
        self._frame += 1
        f = self._frame
        n = len(keys)
        xy = np.asarray(xy, dtype=np.float64).reshape(n, 2)
        heading = np.asarray(heading, dtype=np.float64)
        length, width = np.asarray(length, dtype=np.float64), np.asarray(width, dtype=np.float64)
        if self.is_identity or n == 0:
            vel = np.asarray(velocity, dtype=np.float64).reshape(n, 2)
            return Perceived(
                np.arange(n), tuple((k, 0) for k in keys), xy, heading, length, width, vel
            )
        slots, new = self._slots(keys)
        cols = self._table[category_of(np.asarray(object_type))].T  # [F + 2, N]
        p = dict(zip(self._names, cols, strict=False))
        pi, memory = cols[-2], cols[-1]
        w = self._rng.standard_normal((7, n))
        u = self._rng.random((4, n))
        gap = np.where(new, 0, f - self._present[slots])
        a = np.where(new, 0.0, p["rho"] ** gap)
        unit_al = ar1_step(self._al[slots], a, w[0])
        unit_ac = ar1_step(self._ac[slots], a, w[1])
        flipped = np.where(new, u[1] < pi, flip_step(self._flip[slots], pi, memory**gap, u[1]))
        self._al[slots], self._ac[slots], self._flip[slots], self._present[slots] = (
            unit_al,
            unit_ac,
            flipped,
            f,
        )
        rec = self.config.recorder
        if rec.mode == "none" or recorder_xy is None:
            rng_m = np.zeros(n)
        else:
            rng_m = np.hypot(xy[:, 0] - recorder_xy[0], xy[:, 1] - recorder_xy[1])
        v_frame = np.asarray(velocity, dtype=np.float64).reshape(n, 2) * self.frame_dt  # [m/frame]
        ox, oy, oh, grow = noisy_pose(
            xy[:, 0],
            xy[:, 1],
            heading,
            v_frame[:, 0],
            v_frame[:, 1],
            unit_al,
            unit_ac,
            rng_m,
            flipped,
            RowDraws(w[2], w[3], w[4], w[5], w[6], u[0]),
            p,
        )
        seen = u[2] >= p["miss_rate"]
        if rec.range is not None:  # None: unlimited
            seen &= rng_m <= rec.range
        if rec.occlusion and rec.mode != "none" and recorder_xy is not None and seen.sum() > 1:
            seen &= ~self._occluded(xy, heading, length, width, recorder_xy, seen)
        rows = np.flatnonzero(seen)
        s = slots[rows]
        before = self._seen[s]
        cut = (before >= 0) & (
            (u[3][rows] < p["fragment_rate"][rows])
            | (f - before > (math.inf if rec.reid_after is None else rec.reid_after))
        )
        self._segment[s] += cut
        same = (before >= 0) & ~cut
        obs_xy = np.empty((len(rows), 2))
        obs_xy[:, 0], obs_xy[:, 1] = ox[rows], oy[rows]
        dt = np.maximum(f - before, 1)[:, None] * self.frame_dt
        vel = np.where(same[:, None], (obs_xy - self._last_xy[s]) / dt, 0.0)
        self._seen[s], self._last_xy[s] = f, obs_xy
        seg = self._segment[s].tolist()
        return Perceived(
            rows,
            tuple((keys[r], g) for r, g in zip(rows.tolist(), seg, strict=True)),
            obs_xy,
            oh[rows],
            length[rows] * grow[rows],
            width[rows] * grow[rows],
            vel,
        )

    @staticmethod
    def _occluded(
        xy: np.ndarray,
        heading: np.ndarray,
        length: np.ndarray,
        width: np.ndarray,
        recorder_xy: np.ndarray,
        candidates: np.ndarray,
    ) -> np.ndarray:
        n = len(xy)
        t = Tracks.from_columns(
            frame=np.zeros(n, dtype=np.int64),
            object_id=np.arange(1, n + 1),
            object_type=np.ones(n, dtype=np.int64),
            x=xy[:, 0],
            y=xy[:, 1],
            z=np.zeros(n),
            length=length,
            width=width,
            height=np.ones(n),
            heading=heading,
            sort=False,
        )
        return occluded(
            t, np.full(n, float(recorder_xy[0])), np.full(n, float(recorder_xy[1])), candidates
        )
