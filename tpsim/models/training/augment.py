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
from typing import TYPE_CHECKING

import numpy as np

from tpsim.datasets.windows import Window, cut_windows
from tpsim.format.tracks import Tracks

if TYPE_CHECKING:  # the observation model is imported when augmentation runs
    from tpsim.observation import ObservationConfig


def observed_windows(
    tracks: Tracks,
    config: ObservationConfig,
    seed: int,
    obs: int,
    pred: int,
    stride: int | None = None,
    exact_future: bool = True,
) -> list[Window]:
    """Windows of ``tracks`` observed through ``config`` (seeded by ``seed``); with ``exact_future``
    the future frames hold the exact positions of the observed rows (the ground truth to score
    against), otherwise the observed ones. ``stride`` as in ``cut_windows``."""
    from tpsim.observation import observe_with_truth

    o = observe_with_truth(tracks, config, seed)
    seen = cut_windows(o.tracks, obs, pred, stride=stride)
    if not exact_future:
        return seen
    exact = replace(o.tracks, x=o.truth.x, y=o.truth.y)
    return [
        replace(w, positions=np.concatenate([w.positions[:, :obs], e.positions[:, obs:]], axis=1))
        for w, e in zip(seen, cut_windows(exact, obs, pred, stride=stride), strict=True)
    ]


def noisy_windows(
    tracks: Sequence[Tracks],
    spec: str,
    max_level: float,
    obs: int,
    pred: int,
    rng: np.random.Generator,
    exact_share: float = 0.0,
) -> list[Window]:
    """Stride-1 windows of every file of ``tracks`` observed through ``spec`` (e.g. ``"apollo"``)
    at a level drawn per file from ``U(0, max_level)``, or left exact with probability
    ``exact_share``; future positions are the exact ones."""
    from tpsim.observation import observation_from_spec

    base = observation_from_spec(spec)
    out: list[Window] = []
    for t in tracks:
        level = float(rng.uniform(0.0, max_level))
        seed = int(rng.integers(0, 2**63 - 1))
        # drawn only when asked for, so that runs without it keep their random stream
        if exact_share > 0.0 and rng.random() < exact_share:
            out.extend(cut_windows(t, obs, pred, stride=1))
            continue
        out.extend(
            observed_windows(t, replace(base, level=base.level * level), seed, obs, pred, stride=1)
        )
    return out


def reflections(n: int, rng: np.random.Generator) -> np.ndarray:
    """``[n]`` bool: which of ``n`` training scenes to mirror (y -> -y about the scene's origin),
    each with probability 1/2."""
    return rng.random(n) < 0.5
