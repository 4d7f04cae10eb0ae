"""A WOSAC-style likelihood score: how likely the real values of a feature are under the
histogram of the synthetic ones.

As the Waymo Open Sim Agents Challenge's metrics do (``histogram_estimate`` of its
``sim_agents_metrics/estimators.py``): the candidate (synthetic) samples of one feature and class
are counted into fixed bins, each bin gets a pseudo-count (``PSEUDOCOUNT``, the challenge's
0.1), the counts are normalised to a categorical distribution, every reference (real) value is
scored by the log-probability of its bin, and the score is ``exp(mean log-probability)``, in
(0, 1]. Values outside the bins are clipped into the first or last one.

Differences from WOSAC, and why: WOSAC scores each logged agent under 32 rollouts of the same
scene; tpsim's synthetic traffic is not a rollout of the real scenes, so the histogram pools all
agents of a class (a distributional score). The features are heavy-tailed (the real CV one-step
error has its median at 0.3 m and its p99 at 7 m), so the bins are geometric from a small
positive edge to a large one, with one more bin [0, first edge) for exact zeros, instead of
WOSAC's linear bins; the integer gap count has one bin per count.

The score depends on the bins; it means most beside the same feature's ceiling (a second real
sample under the same bins): ``log(score / ceiling)`` is the mean log-probability lost, an
estimate of the KL divergence of the real distribution from the synthetic one up to the
difference of the two real samples.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from tpsim.datasets.realism import CLASSES, Samples

PSEUDOCOUNT = 0.1  # per bin, as WOSAC's challenge configuration
BINS = 24  # geometric bins between the first and the last positive edge


def geometric_edges(first: float, last: float, bins: int = BINS) -> np.ndarray:
    """Edges ``0, first, ..., last`` (``bins`` geometric bins after the zero bin)."""
    return np.r_[0.0, np.geomspace(first, last, bins + 1)]


# feature -> bin edges (its unit), for the features of tpsim.datasets.realism and |D2_L| of
# tpsim.datasets.structure (key "d2")
EDGES: dict[str, np.ndarray] = {
    "speed": geometric_edges(0.5, 40.0),  # [m/s] moving steps only: >= 0.5
    "accel": geometric_edges(0.02, 60.0),  # [m/s^2]
    "heading_rate": geometric_edges(0.002, 2 * math.pi),  # [rad/s]
    "cv_error": geometric_edges(0.005, 15.0),  # [m]
    "nn_distance": geometric_edges(0.5, 100.0),  # [m]
    "duration": geometric_edges(0.5, 60.0),  # [s] one frame to a whole file
    "gaps": np.arange(-0.5, 11.0),  # one bin per count 0 .. 10
    "d2": geometric_edges(0.005, 30.0),  # [m] |second difference| at any lag
}


def histogram_log_likelihood(
    values: np.ndarray, candidate: np.ndarray, edges: np.ndarray, pseudocount: float = PSEUDOCOUNT
) -> np.ndarray:
    """Log-probability of each of ``values`` under the smoothed histogram of ``candidate`` over
    ``edges``."""
    edges = np.asarray(edges, dtype=np.float64)
    nb = len(edges) - 1
    if nb < 1:
        raise ValueError("edges must hold at least two values")

    def bins_of(x: np.ndarray) -> np.ndarray:
        return np.clip(
            np.searchsorted(edges, np.asarray(x, dtype=np.float64).ravel(), side="right") - 1,
            0,
            nb - 1,
        )

    counts = np.bincount(bins_of(candidate), minlength=nb).astype(np.float64) + pseudocount
    return np.log(counts / counts.sum())[bins_of(values)]


def likelihood_score(
    values: np.ndarray, candidate: np.ndarray, edges: np.ndarray, pseudocount: float = PSEUDOCOUNT
) -> float:
    """``exp(mean log-likelihood)`` of ``values`` under ``candidate``'s histogram; NaN when either
    is empty."""
    if len(values) == 0 or len(candidate) == 0:
        return float("nan")
    return float(np.exp(np.mean(histogram_log_likelihood(values, candidate, edges, pseudocount))))


def feature_likelihoods(
    reference: Samples, candidate: Samples, edges: Mapping[str, np.ndarray] = EDGES
) -> dict[str, dict[str, float]]:
    """Per feature of ``reference`` (that has edges) and class: the score of the reference's values
    under the candidate's histogram (``{feature: {class: score}}``)."""
    return {
        f: {c: likelihood_score(reference[f][c], candidate[f][c], edges[f]) for c in CLASSES}
        for f in reference
        if f in edges
    }


def d2_likelihoods(
    reference: Mapping[int, Mapping[str, np.ndarray]],
    candidate: Mapping[int, Mapping[str, np.ndarray]],
    edges: np.ndarray = EDGES["d2"],
) -> dict[int, dict[str, float]]:
    """Per lag and class the score of the reference's ``|D2_L|`` under the candidate's
    (``tpsim.datasets.structure.d2_samples``)."""
    return {
        lag: {c: likelihood_score(reference[lag][c], candidate[lag][c], edges) for c in CLASSES}
        for lag in reference
    }
