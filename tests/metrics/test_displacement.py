from __future__ import annotations

import math

import numpy as np
import pytest

from tpsim.metrics import DisplacementMetric, displacement_errors, weighted_score


def test_displacement_errors_hand_computed() -> None:
    pred = np.array([[[0.0, 0.0], [3.0, 4.0]]])
    truth = np.zeros((1, 2, 2))
    assert displacement_errors(pred, truth).tolist() == [[0.0, 5.0]]


def test_ade_fde_per_category_and_total() -> None:
    m = DisplacementMetric(pred=2)
    # vehicle errors [1, 3], small and big vehicle pooled; pedestrian [2, 2]; bicycle [0, 4]; type 5
    # ignored
    errors = np.array([[1.0, 3.0], [1.0, 3.0], [2.0, 2.0], [0.0, 4.0], [100.0, 100.0]])
    m.update(errors, np.array([1, 2, 3, 4, 5]), scale=np.array([10.0, 10.0, 10.0, 10.0, 10.0]))
    r = m.compute()
    assert r["vehicle"]["ade"] == 2.0 and r["vehicle"]["fde"] == 3.0 and r["vehicle"]["count"] == 2
    assert r["pedestrian"]["ade"] == 2.0 and r["pedestrian"]["fde"] == 2.0
    assert r["bicycle"]["ade"] == 2.0 and r["bicycle"]["fde"] == 4.0
    assert r["total"]["count"] == 4 and r["total"]["ade"] == 2.0 and r["total"]["fde"] == 3.0
    assert r["vehicle"]["ade_norm"] == pytest.approx(0.2)
    assert r["total"]["per_step"] == [1.0, 3.0]


def test_streaming_equals_one_shot() -> None:
    rng = np.random.default_rng(1)
    e, t = rng.uniform(0, 5, (40, 3)), rng.integers(1, 5, 40)
    a, b = DisplacementMetric(3), DisplacementMetric(3)
    a.update(e, t)
    b.update(e[:13], t[:13])
    b.update(e[13:], t[13:])
    ra, rb = a.compute(), b.compute()
    for g in ra:
        assert ra[g]["count"] == rb[g]["count"]
        assert ra[g]["per_step"] == pytest.approx(rb[g]["per_step"], rel=1e-12)


def test_weighted_score_challenge_weights() -> None:
    assert weighted_score({"vehicle": 1.0, "pedestrian": 2.0, "bicycle": 3.0}) == pytest.approx(
        0.2 + 1.16 + 0.66
    )
    # a missing class is left out and the other weights rescaled
    assert weighted_score(
        {"vehicle": 1.0, "pedestrian": math.nan, "bicycle": 3.0}
    ) == pytest.approx((0.2 + 0.66) / 0.42)
    assert math.isnan(weighted_score({}))


def test_empty_category_is_nan() -> None:
    m = DisplacementMetric(2)
    m.update(np.ones((1, 2)), np.array([1]))
    r = m.compute()
    assert math.isnan(r["pedestrian"]["ade"]) and r["pedestrian"]["count"] == 0
