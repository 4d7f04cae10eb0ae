"""The WOSAC-style likelihood: known bin probabilities, higher for a matching sample."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tpsim.datasets.likelihood import (
    EDGES,
    PSEUDOCOUNT,
    feature_likelihoods,
    geometric_edges,
    histogram_log_likelihood,
    likelihood_score,
)
from tpsim.datasets.realism import CLASSES, FEATURES


def test_log_likelihood_is_the_smoothed_bin_probability() -> None:
    edges = np.array([0.0, 1.0, 2.0, 3.0])
    cand = np.array([0.5, 0.5, 1.5, 9.0])  # 9 is clipped into the last bin
    ll = histogram_log_likelihood(np.array([0.2, 1.2, 2.5, -4.0]), cand, edges)
    total = 4 + 3 * PSEUDOCOUNT
    expect = np.log(np.array([2, 1, 1, 2]) + PSEUDOCOUNT) - math.log(
        total
    )  # -4 is clipped into the first bin
    np.testing.assert_allclose(ll, expect)
    assert math.isclose(
        likelihood_score(np.array([0.2, 1.2]), cand, edges), math.exp(expect[:2].mean())
    )
    assert math.isnan(likelihood_score(np.array([]), cand, edges))
    with pytest.raises(ValueError, match="edges"):
        histogram_log_likelihood(cand, cand, np.array([1.0]))


def test_edges_cover_every_feature_with_a_zero_bin() -> None:
    e = geometric_edges(0.01, 10.0, bins=3)
    np.testing.assert_allclose(e, [0.0, 0.01, 0.1, 1.0, 10.0])
    assert set(FEATURES) <= set(EDGES)
    assert all(np.all(np.diff(v) > 0) for v in EDGES.values())


def test_a_matching_sample_scores_higher() -> None:
    rng = np.random.default_rng(0)
    real = rng.lognormal(-1.2, 1.0, 5000)  # like a CV one-step error [m]
    same = rng.lognormal(-1.2, 1.0, 5000)
    smoother = rng.lognormal(-3.0, 0.6, 5000)  # a far cleaner simulator
    exact = np.zeros(5000)
    edges = EDGES["cv_error"]
    scores = [likelihood_score(real, c, edges) for c in (same, smoother, exact)]
    assert scores[0] > scores[1] > scores[2]
    assert scores[0] > 0.9 * likelihood_score(
        real, real, edges
    )  # as good as the sample itself, up to noise
    samples = {f: {c: real for c in CLASSES} for f in FEATURES}
    far = {f: {c: smoother for c in CLASSES} for f in FEATURES}
    out = feature_likelihoods(samples, far)
    assert set(out) == set(FEATURES) and out["cv_error"]["vehicle"] == pytest.approx(scores[1])
