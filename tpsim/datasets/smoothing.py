"""Smoothed tracks: a clean version of noisy recorded data, to score predictors on clean motion.

``smooth_tracks`` fits a local polynomial (Savitzky-Golay: degree ``degree`` over ``window``
frames centred on each row) to each agent's positions along every run of consecutive frames;
rows near a run's ends take the fit of the run's first or last full window, and a run shorter
than the window one fit of its own. Only x and y change. Scoring a predictor on windows cut from
smoothed tracks (observed and future frames alike) asks how well it extrapolates motion without
the recording's jitter, the situation of a clean perception stack or of simulator traffic.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from tpsim.format.tracks import Tracks


def smooth_tracks(tracks: Tracks, window: int = 7, degree: int = 2) -> Tracks:
    """``tracks`` with each agent's x, y smoothed along its runs of consecutive frames (see the
    module)."""
    if window < 1 or window % 2 == 0:
        raise ValueError(f"window must be a positive odd number of frames, not {window}")
    if not 0 <= degree < window:
        raise ValueError(f"degree must lie in 0..{window - 1}, not {degree}")
    xy = tracks.positions.copy()
    order = np.lexsort((tracks.frame, tracks.object_id))
    ids, frames = tracks.object_id[order], tracks.frame[order]
    # a run ends where the agent changes or a frame is skipped
    cut = np.nonzero((np.diff(ids) != 0) | (np.diff(frames) != 1))[0] + 1
    for run in np.split(order, cut):
        xy[run] = _smooth_run(xy[run], window, degree)
    return replace(tracks, x=xy[:, 0], y=xy[:, 1])


def _smooth_run(p: np.ndarray, window: int, degree: int) -> np.ndarray:
    """``[L, 2]`` positions of consecutive frames, smoothed."""
    n = len(p)
    if n <= degree:
        return p.copy()
    if n < window:
        return _fit(p, np.arange(n), min(degree, n - 1))
    half = window // 2
    t = np.arange(-half, half + 1, dtype=float)
    basis = np.vander(t, degree + 1, increasing=True)
    centre = np.linalg.pinv(basis)[0]  # the fitted value at t = 0 as weights on the window
    out = np.empty_like(p)
    for k in range(2):
        out[half : n - half, k] = np.convolve(p[:, k], centre[::-1], mode="valid")
    out[:half] = _fit(p[:window], np.arange(window), degree)[:half]
    out[n - half :] = _fit(p[n - window :], np.arange(window), degree)[window - half :]
    return out


def _fit(p: np.ndarray, t: np.ndarray, degree: int) -> np.ndarray:
    """The least-squares polynomial of ``degree`` through ``p`` ``[L, 2]`` at times ``t``, evaluated
    there."""
    basis = np.vander(t.astype(float), degree + 1, increasing=True)
    coef, *_ = np.linalg.lstsq(basis, p, rcond=None)
    return basis @ coef
