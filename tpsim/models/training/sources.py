"""Training on several sources: validation carved from each, and epochs that mix them by weight.

A source is the list of files of one ``--data`` argument (the real train split, a ``tpsim
generate`` folder, a sweep cell). Each source gives its own validation part, so a small
synthetic folder is validated on too; with ``weights`` every epoch draws that share of its
windows from each source (a source with fewer windows than its share is cycled through).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from tpsim.config import Range, split_numbers
from tpsim.errors import TpsimError
from tpsim.format.tracks import Tracks


def split_source(tracks: Sequence[Tracks], val_every: int) -> tuple[list[Tracks], list[Tracks]]:
    """(train, validation) files of one source.

    With at least ``val_every`` files, every ``val_every``-th file by sorted source name validates;
    with fewer but at least two, the last file; with one (a short generated run) the last
    ``1 / val_every`` of its frames validates and the rest trains, so that every source is validated
    on.
    """
    order = sorted(range(len(tracks)), key=lambda i: tracks[i].source)
    if val_every <= 1:
        return [tracks[i] for i in order], []
    if len(tracks) >= val_every:
        val = [tracks[i] for k, i in enumerate(order) if k % val_every == val_every - 1]
        return [tracks[i] for k, i in enumerate(order) if k % val_every != val_every - 1], val
    if len(tracks) >= 2:
        return [tracks[i] for i in order[:-1]], [tracks[order[-1]]]
    train, val = [], []
    for i in order:
        t = tracks[i]
        frames = t.frames
        if len(frames) == 0:
            continue
        cut = frames[0] + int(round((frames[-1] - frames[0] + 1) * (1 - 1 / val_every)))
        train.append(replace(t.select(t.frame < cut), source=t.source))
        val.append(replace(t.select(t.frame >= cut), source=f"{t.source}#val"))
    return train, val


WEIGHT_RANGE = Range(
    0, 1e6
)  # one source's weight before normalising (bounded: a sum never overflows)


def parse_weights(text: str | None, n_sources: int) -> tuple[float, ...] | None:
    """``"0.7,0.3"`` -> ``(0.7, 0.3)`` normalised to sum 1; one weight per source, each in
    ``WEIGHT_RANGE``, some > 0."""
    if text is None:
        return None
    w = split_numbers(text, "--weights", WEIGHT_RANGE)
    if len(w) != n_sources:
        raise TpsimError(f"--weights {text!r}: {len(w)} weight(s) for {n_sources} --data source(s)")
    total = math.fsum(w)
    if total <= 0:
        raise TpsimError(f"--weights {text!r}: weights must be >= 0 and not all 0")
    return tuple(v / total for v in w)


def mixed_order(
    counts: Sequence[int], weights: Sequence[float] | None, total: int, rng: np.random.Generator
) -> np.ndarray:
    """``[total]`` indices into the concatenated windows of all sources for one epoch.

    Without ``weights``: a permutation of every window (``total`` at most their number). With
    ``weights``: source ``s`` gets ``round(weights[s] * total)`` places (largest remainders), filled
    from successive permutations of its own windows, and the places are shuffled together.
    """
    n = int(sum(counts))
    if weights is None:
        return rng.permutation(n)[:total]
    share = np.asarray(weights, dtype=float) * total
    places = np.floor(share).astype(int)
    for s in np.argsort(-(share - places), kind="stable")[: total - int(places.sum())]:
        places[s] += 1
    offsets = np.concatenate([[0], np.cumsum(counts)[:-1]])
    parts = []
    for s, k in enumerate(places):
        if k == 0:
            continue
        if counts[s] == 0:
            raise TpsimError(f"source {s + 1} has no training window but weight {weights[s]:.3f}")
        reps = -(-int(k) // int(counts[s]))
        idx = np.concatenate([rng.permutation(int(counts[s])) for _ in range(reps)])[:k]
        parts.append(offsets[s] + idx)
    return rng.permutation(np.concatenate(parts)) if parts else np.zeros(0, dtype=np.int64)
