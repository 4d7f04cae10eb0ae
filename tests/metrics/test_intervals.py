import numpy as np

from tpsim.metrics.intervals import bootstrap_mean, intervals_overlap, wilson


def test_wilson_known_values():
    lo, hi = wilson(0, 100)
    assert lo == 0.0 and abs(hi - 0.0370) < 1e-3  # the rule of three is 0.03; Wilson gives 0.037
    lo, hi = wilson(50, 100)
    assert abs(lo - 0.4038) < 1e-3 and abs(hi - 0.5962) < 1e-3
    assert wilson(0, 0) == (0.0, 1.0)


def test_wilson_narrows_with_more_trials():
    a, b = wilson(5, 50), wilson(50, 500)
    assert b[1] - b[0] < a[1] - a[0]
    assert a[0] < 0.1 < a[1] and b[0] < 0.1 < b[1]


def test_bootstrap_is_seeded_and_covers_the_mean():
    v = np.random.default_rng(1).normal(3.0, 1.0, 200)
    a = bootstrap_mean(v, np.random.default_rng(0))
    assert a == bootstrap_mean(v, np.random.default_rng(0))
    assert a[0] < v.mean() < a[1]
    assert 0.2 < a[1] - a[0] < 0.4  # about 2 * 1.96 / sqrt(200)


def test_overlap():
    assert intervals_overlap((0.0, 0.1), (0.05, 0.2))
    assert not intervals_overlap((0.0, 0.1), (0.11, 0.2))


def test_bootstrap_ratio_brackets_the_pooled_ratio():
    from tpsim.metrics.intervals import bootstrap_ratio

    rng = np.random.default_rng(2)
    num, den = rng.uniform(0, 10, 50) * np.arange(1, 51), np.arange(1, 51).astype(float)
    lo, hi = bootstrap_ratio(num, den, np.random.default_rng(0))
    assert lo <= num.sum() / den.sum() <= hi
