"""Fit the position-noise parameters of one class by indirect inference.

The real tracks are smoothed into stand-ins for the true paths; the model degrades those
stand-ins, and its parameters are chosen so that the degraded data's second differences (the
constant-velocity one-step errors) match the real data's: their median and 90th percentile along
and across the heading in cells of speed x range, and their lag-1 autocorrelation within tracks.
Common random numbers (one seed for every evaluation) keep the objective smooth enough for a
Nelder-Mead search (a small one, written here: numpy has none and this layer imports only numpy).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from tpsim.format.tracks import Tracks
from tpsim.observation.config import ClassNoise, ObservationConfig
from tpsim.observation.features import Residuals, SecondDifferences, residuals, second_differences
from tpsim.observation.model import observe_with_truth

SPEED_BINS = (0.0, 0.5, 3.0, 8.0, np.inf)  # [m/s] of the smoothed path
RANGE_BINS = (0.0, 20.0, 35.0, np.inf)  # [m] from the recorder (proxy)
MIN_CELL = 80  # real samples a cell needs to enter the objective
AUTOCORR_WEIGHT = 10.0
OVERALL_WEIGHT = 10.0  # the pooled CV one-step error quantiles: the figure the model must get right
# its body and its tail: with the median and p90 alone the search is free to put the mass above p90
# into rare, huge outliers (metres), which is what a Wasserstein distance to the real data punishes
POOLED_QUANTILES = (50, 75, 90, 95, 99)
_EPS = 1e-3  # [m] keeps log quantiles finite

# the fitted parameters, their bounds (a search outside them finds degenerate fits, e.g. rare
# kilometre-sized outliers) and where the search starts
FITTED = (
    ("sigma_along", 0.0, 3.0, 0.1),  # [m]
    ("sigma_across", 0.0, 3.0, 0.08),  # [m]
    ("rho", 0.0, 0.99, 0.8),
    ("range_gain", 0.0, 0.3, 0.02),  # [1/m]
    ("time_jitter", 0.0, 0.5, 0.03),  # [s]
    ("outlier_rate", 0.0, 0.5, 0.05),
    ("outlier_sigma", 0.0, 10.0, 1.0),  # [m]
    ("outlier_time", 0.0, 2.0, 0.1),  # [s]
)
_LO = np.array([f[1] for f in FITTED])
_HI = np.array([f[2] for f in FITTED])
_START = np.log((np.array([f[3] for f in FITTED]) - _LO) / (_HI - np.array([f[3] for f in FITTED])))


def _starts() -> list[np.ndarray]:
    weak = _START.copy()
    weak[2] = np.log((0.4 - _LO[2]) / (_HI[2] - 0.4))
    return [_START.copy(), weak]


def _with_noise(field: str, noise: ClassNoise) -> ObservationConfig:
    """The default observation config with ``noise`` for the class ``field`` (vehicle, pedestrian,
    ...)."""
    change: dict[str, Any] = {field: noise}
    return replace(ObservationConfig(), **change)


def _noise(theta: np.ndarray) -> ClassNoise:
    """Parameters from the unconstrained search vector (a scaled logistic per parameter)."""
    v = _LO + (_HI - _LO) / (1.0 + np.exp(-theta))
    return ClassNoise(**{f[0]: float(x) for f, x in zip(FITTED, v, strict=True)})


def _lag1(d: SecondDifferences | Residuals, v: np.ndarray) -> float:
    """Autocorrelation of ``v`` between consecutive frames of the same track (clipped at its
    q95)."""
    nxt = (d.track[1:] == d.track[:-1]) & (d.frame[1:] - d.frame[:-1] == 1)
    if nxt.sum() < 10:
        return 0.0
    lim = np.percentile(np.abs(v), 95) + _EPS
    w = np.clip(v, -lim, lim)
    a, b = w[:-1][nxt], w[1:][nxt]
    return float(np.corrcoef(a, b)[0, 1])


def summary(
    d: SecondDifferences, res: Residuals, cells: list[tuple[int, int]] | None = None
) -> tuple[np.ndarray, list[tuple[int, int]]]:
    """The statistics vector and its cells: log median and p90 of |along| and |across| second
    differences per cell, the log ``POOLED_QUANTILES`` of the pooled 2-D error, the lag-1
    autocorrelations of along and across; then the same (pooled) of the smoothing residuals
    ``res``, which pin down the noise's level and correlation (second differences see only its
    fast part).

    ``cells`` None picks the (speed bin, range bin) cells holding at least ``MIN_CELL`` samples.
    """
    sb = np.digitize(d.speed, SPEED_BINS) - 1
    rb = np.digitize(d.range, RANGE_BINS) - 1
    if cells is None:
        cells = [
            (i, j)
            for i in range(len(SPEED_BINS) - 1)
            for j in range(len(RANGE_BINS) - 1)
            if ((sb == i) & (rb == j)).sum() >= MIN_CELL
        ]
    out: list[float] = []
    for i, j in cells:
        m = (sb == i) & (rb == j)
        for v in (d.along[m], d.across[m]):
            q = np.percentile(np.abs(v), [50, 90]) if len(v) else np.zeros(2)
            out.extend(np.log(q + _EPS))
    out.extend(np.log(np.percentile(np.hypot(d.along, d.across), POOLED_QUANTILES) + _EPS))
    out.extend([_lag1(d, d.along), _lag1(d, d.across)])
    for v in (res.along, res.across):
        out.extend(np.log(np.percentile(np.abs(v), [50, 90]) + _EPS))
    out.extend([_lag1(res, res.along), _lag1(res, res.across)])
    return np.array(out), cells


def _weights(n_cells: int) -> np.ndarray:
    lag = [AUTOCORR_WEIGHT, AUTOCORR_WEIGHT]
    return np.r_[
        np.ones(4 * n_cells), np.full(len(POOLED_QUANTILES), OVERALL_WEIGHT), lag, np.ones(4), lag
    ]


def nelder_mead(
    f: Callable[[np.ndarray], float],
    x0: np.ndarray,
    step: float = 0.5,
    iters: int = 200,
    tol: float = 1e-4,
) -> tuple[np.ndarray, float]:
    """Minimise ``f`` from ``x0`` (standard reflection / expansion / contraction / shrink)."""
    n = len(x0)
    simplex = np.vstack([x0, x0 + step * np.eye(n)])
    vals = np.array([f(x) for x in simplex])
    for _ in range(iters):
        order = np.argsort(vals, kind="stable")
        simplex, vals = simplex[order], vals[order]
        if vals[-1] - vals[0] < tol:
            break
        centre = simplex[:-1].mean(axis=0)
        xr = centre + (centre - simplex[-1])
        fr = f(xr)
        if fr < vals[0]:
            xe = centre + 2.0 * (centre - simplex[-1])
            fe = f(xe)
            simplex[-1], vals[-1] = (xe, fe) if fe < fr else (xr, fr)
        elif fr < vals[-2]:
            simplex[-1], vals[-1] = xr, fr
        else:
            xc = centre + 0.5 * (simplex[-1] - centre)
            fc = f(xc)
            if fc < vals[-1]:
                simplex[-1], vals[-1] = xc, fc
            else:
                simplex[1:] = simplex[0] + 0.5 * (simplex[1:] - simplex[0])
                vals[1:] = [f(x) for x in simplex[1:]]
    best = int(np.argmin(vals))
    return simplex[best], float(vals[best])


@dataclass(frozen=True)
class PositionFit:
    """The fitted position noise of one class and how well its statistics match."""

    noise: ClassNoise
    loss: float
    cells: list[tuple[int, int]]
    real: np.ndarray  # statistics vector of the real data
    fitted: np.ndarray  # the same of the degraded stand-ins


def fit_position(
    real: Tracks, proxy: Tracks, ranges: np.ndarray, category: int, seed: int, iters: int = 200
) -> PositionFit:
    """Position-noise parameters of ``category`` so that ``observe(proxy)`` looks like ``real``.

    ``real`` and ``proxy`` (its smoothed paths) are row-aligned tracks of that class only, ids
    unique over all files, ``ranges`` ``[M]`` the rows' distances to the recorder proxy.
    """
    target, cells = summary(second_differences(real, proxy, ranges), residuals(real))
    w = _weights(len(cells))
    field = ("vehicle", "pedestrian", "bicycle", "other")[category]

    def loss(theta: np.ndarray) -> float:
        cfg = _with_noise(field, _noise(theta))
        obs = observe_with_truth(proxy, cfg, seed, ranges=ranges)
        stats, _ = summary(
            second_differences(obs.tracks, obs.truth, ranges), residuals(obs.tracks), cells
        )
        return float(np.sum(w * (stats - target) ** 2))

    # two starts (a strongly and a weakly correlated noise: the search meets local minima along
    # the sigma-rho ridge), then a restart from the better end point
    fits = [nelder_mead(loss, start, iters=iters) for start in _starts()]
    theta, best = nelder_mead(loss, min(fits, key=lambda f: f[1])[0], iters=max(1, iters // 2))
    noise = _noise(theta)
    cfg = _with_noise(field, noise)
    obs = observe_with_truth(proxy, cfg, seed, ranges=ranges)
    fitted, _ = summary(
        second_differences(obs.tracks, obs.truth, ranges), residuals(obs.tracks), cells
    )
    return PositionFit(noise=noise, loss=best, cells=cells, real=target, fitted=fitted)
