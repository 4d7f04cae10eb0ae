"""Training-time augmentation: observation noise at a random level, reflection of scenes.

``noisy_windows`` degrades each training file with the observation model at a level drawn
uniformly from ``[0, max_level]`` (once per file and epoch: a file is one minute of one scene)
and cuts its windows again. The observed frames come from the degraded tracks; the future frames
the loss compares with are the exact positions of the same rows, so a model learns to read the
noise off its observed track instead of predicting it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from tpsim.datasets.windows import Window, cut_windows
from tpsim.format.tracks import Tracks


def noisy_windows(
    tracks: Sequence[Tracks], spec: str, max_level: float, obs: int, pred: int, rng: np.random.Generator
) -> list[Window]:
    """Stride-1 windows of every file of ``tracks`` observed through ``spec`` (e.g. ``"apollo"``)
    at a level drawn per file from ``U(0, max_level)``; future positions are the exact ones."""
    from tpsim.observation import observation_from_spec, observe_with_truth

    base = observation_from_spec(spec)
    out: list[Window] = []
    for t in tracks:
        level = float(rng.uniform(0.0, max_level))
        seed = int(rng.integers(0, 2**63 - 1))
        o = observe_with_truth(t, replace(base, level=base.level * level), seed)
        exact = replace(o.tracks, x=o.truth.x, y=o.truth.y)
        for w, e in zip(cut_windows(o.tracks, obs, pred, stride=1), cut_windows(exact, obs, pred, stride=1), strict=True):
            pos = np.concatenate([w.positions[:, :obs], e.positions[:, obs:]], axis=1)
            out.append(replace(w, positions=pos))
    return out


def reflections(n: int, rng: np.random.Generator) -> np.ndarray:
    """``[n]`` bool: which of ``n`` training scenes to mirror (y -> -y about the scene's origin), each with probability 1/2."""
    return rng.random(n) < 0.5
