"""Confidence intervals of closed-loop figures: Wilson score intervals on rates, percentile
bootstrap intervals on means. Pure functions; the bootstrap takes its generator from the caller."""

from __future__ import annotations

import numpy as np

Z95 = 1.959963984540054  # two-sided 95 % standard-normal quantile


def wilson(successes: int, trials: int, z: float = Z95) -> tuple[float, float]:
    """The Wilson score interval ``(low, high)`` of a rate of ``successes`` out of ``trials``
    (``(0, 1)`` for no trials). Unlike the normal approximation it stays inside [0, 1] and is
    not empty at 0 of n."""
    if trials <= 0:
        return (0.0, 1.0)
    p = successes / trials
    den = 1.0 + z * z / trials
    centre = (p + z * z / (2 * trials)) / den
    half = z * np.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials)) / den
    lo = (
        0.0 if successes == 0 else max(0.0, centre - half)
    )  # exact at the bounds, no rounding residue
    hi = 1.0 if successes == trials else min(1.0, centre + half)
    return (float(lo), float(hi))


def bootstrap_mean(
    values: np.ndarray, rng: np.random.Generator, resamples: int = 2000, level: float = 0.95
) -> tuple[float, float]:
    """Percentile bootstrap interval ``(low, high)`` of the mean of ``values`` ``[n]``
    (resampling the n values with replacement ``resamples`` times)."""
    v = np.asarray(values, dtype=np.float64).reshape(-1)
    if v.size == 0:
        return (float("nan"), float("nan"))
    idx = rng.integers(0, v.size, size=(resamples, v.size))
    means = v[idx].mean(axis=1)
    a = (1.0 - level) / 2
    return (float(np.quantile(means, a)), float(np.quantile(means, 1.0 - a)))


def bootstrap_ratio(
    num: np.ndarray,
    den: np.ndarray,
    rng: np.random.Generator,
    resamples: int = 2000,
    level: float = 0.95,
) -> tuple[float, float]:
    """Percentile bootstrap interval of ``sum(num) / sum(den)`` over units ``[n]`` (e.g. the
    pooled error of episodes with ``den`` points each), resampling units with replacement."""
    a, b = (
        np.asarray(num, dtype=np.float64).reshape(-1),
        np.asarray(den, dtype=np.float64).reshape(-1),
    )
    keep = b > 0
    a, b = a[keep], b[keep]
    if a.size == 0:
        return (float("nan"), float("nan"))
    idx = rng.integers(0, a.size, size=(resamples, a.size))
    ratios = a[idx].sum(axis=1) / b[idx].sum(axis=1)
    q = (1.0 - level) / 2
    return (float(np.quantile(ratios, q)), float(np.quantile(ratios, 1.0 - q)))


def intervals_overlap(a: tuple[float, float], b: tuple[float, float]) -> bool:
    """Whether two ``(low, high)`` intervals share a point."""
    return a[0] <= b[1] and b[0] <= a[1]
