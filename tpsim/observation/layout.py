"""Rows of ``Tracks`` grouped by track: the index arrays every vectorised step of the model
shares."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tpsim.format.tracks import Tracks


@dataclass(frozen=True)
class TrackLayout:
    """Rows in track order (sorted by object_id, then frame), all arrays ``[M]`` in that order.

    ``order`` maps track-order position -> row of the original ``Tracks``. ``rank`` is the
    0-based position of a row within its track, ``gap`` the frame difference to the previous
    row of the same track (0 at a track's first row). ``by_rank`` lists, for each rank k, the
    track-order positions of rank k: the recursions (AR(1), Markov chains) run one rank at a
    time over all tracks at once.
    """

    order: np.ndarray  # int64 [M]
    start: np.ndarray  # bool [M], first row of a track
    rank: np.ndarray  # int64 [M]
    gap: np.ndarray  # int64 [M], frames since the previous row of the track (0 at a start)
    by_rank: tuple[np.ndarray, ...]  # by_rank[k]: int64 positions of the rows with rank k

    @classmethod
    def of(cls, tracks: Tracks) -> TrackLayout:
        """The layout of ``tracks``."""
        order = np.lexsort((tracks.frame, tracks.object_id))
        oid, frame = tracks.object_id[order], tracks.frame[order]
        m = len(order)
        start = np.ones(m, dtype=bool)
        start[1:] = oid[1:] != oid[:-1]
        pos = np.arange(m)
        first = np.maximum.accumulate(np.where(start, pos, 0)) if m else pos
        rank = pos - first
        gap = np.zeros(m, dtype=np.int64)
        gap[1:] = np.where(start[1:], 0, frame[1:] - frame[:-1])
        by_rank_order = np.argsort(rank, kind="stable")
        counts = np.bincount(rank) if m else np.zeros(0, dtype=np.int64)
        by_rank = tuple(np.split(by_rank_order, np.cumsum(counts)[:-1])) if m else ()
        return cls(order=order, start=start, rank=rank, gap=gap, by_rank=by_rank)


def ar1(layout: TrackLayout, rho: np.ndarray, white: np.ndarray) -> np.ndarray:
    """Unit-variance AR(1) noise per track: e_k = a e_{k-1} + sqrt(1 - a^2) w_k, a = rho^gap.

    ``rho`` and ``white`` are ``[M]`` in track order (``white`` standard normal); a track's first
    row is ``w_0``, so the process is stationary with variance 1 and frame gaps decorrelate it
    as an Ornstein-Uhlenbeck process sampled at the frame times would be.
    """
    out = white.copy()
    a = np.where(layout.start, 0.0, rho**layout.gap)
    for k in range(1, len(layout.by_rank)):
        p = layout.by_rank[k]
        out[p] = ar1_step(out[p - 1], a[p], white[p])
    return out


def ar1_step(prev: np.ndarray, a: np.ndarray, white: np.ndarray) -> np.ndarray:
    """One step of the unit-variance AR(1) of ``ar1``: ``a * prev + sqrt(1 - a^2) * white``
    (``a = rho^gap``; ``a = 0`` starts a track at ``white``). The online observer
    (``tpsim.observation.online``) takes the same step once per frame."""
    return a * prev + np.sqrt(1.0 - a * a) * white


def markov_flip(
    layout: TrackLayout, on: np.ndarray, off: np.ndarray, uniform: np.ndarray
) -> np.ndarray:
    """A two-state Markov chain per track (bool ``[M]``, True = flipped), one step per frame.

    ``on`` / ``off`` [1/frame] are the probabilities to enter / leave the flipped state, ``uniform``
    are U(0, 1) draws in track order. A track starts in the chain's stationary distribution;
    over a gap of g frames a step is taken as g single-frame steps would be (closed form).
    """
    pi = flip_stationary(on, off)
    state = uniform < pi
    total = on + off
    for k in range(1, len(layout.by_rank)):
        p = layout.by_rank[k]
        state[p] = flip_step(state[p - 1], pi[p], (1.0 - total[p]) ** layout.gap[p], uniform[p])
    return state


def flip_stationary(on: np.ndarray, off: np.ndarray) -> np.ndarray:
    """The flip chain's stationary P(flipped) ``on / (on + off)`` (0 where both are 0)."""
    total = on + off
    return np.divide(on, total, out=np.zeros_like(on), where=total > 0)


def flip_step(prev: np.ndarray, pi: np.ndarray, lam: np.ndarray, uniform: np.ndarray) -> np.ndarray:
    """The flip chain's next state from ``prev`` (bool): ``lam = (1 - on - off)^gap`` is the memory
    left after the gap, ``uniform`` U(0, 1) draws. Shared by ``markov_flip`` and the online
    observer."""
    return uniform < pi + (prev.astype(np.float64) - pi) * lam


def velocity(x: np.ndarray, frame: np.ndarray, lay: TrackLayout) -> np.ndarray:
    """Finite-difference velocity [m/frame] per row in track order (central inside a track,
    one-sided at its ends, 0 for one-row tracks)."""
    m = len(x)
    pos = np.arange(m)
    end = np.ones(m, dtype=bool)
    end[:-1] = lay.start[1:]
    hi = np.where(end, pos, np.minimum(pos + 1, m - 1))
    lo = np.where(lay.start, pos, np.maximum(pos - 1, 0))
    span = (frame[hi] - frame[lo]).astype(np.float64)
    return np.divide(x[hi] - x[lo], span, out=np.zeros(m), where=span > 0)
