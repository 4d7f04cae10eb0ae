"""The nuPlan-style closed-loop score on constructed episodes, and its comfort measure."""

from __future__ import annotations

import numpy as np
import pytest

from tpsim.planning.score import MAX_JERK, comfort_share, episode_score


def _ep(**kw) -> dict:
    base = {
        "collision": False,
        "at_fault": False,
        "other_class": "",
        "progress": 100.0,
        "min_score_ttc": 5.0,
        "comfort": 1.0,
        "drivable": True,
    }
    return {**base, **kw}


def test_a_clean_episode_matching_the_reference_scores_one():
    assert episode_score(_ep(), 100.0)["score"] == 1.0


def test_multipliers_at_fault_drivable_and_progress():
    assert (
        episode_score(_ep(collision=True, at_fault=True, other_class="pedestrian"), 100.0)["score"]
        == 0.0
    )
    assert (
        episode_score(_ep(collision=True, at_fault=True, other_class="other"), 100.0)["score"]
        == 0.5
    )  # an object
    # hit from behind (not at fault): no multiplier
    assert (
        episode_score(_ep(collision=True, at_fault=False, other_class="vehicle"), 100.0)["score"]
        == 1.0
    )
    assert episode_score(_ep(drivable=False), 100.0)["score"] == 0.0
    assert (
        episode_score(_ep(progress=15.0), 100.0)["score"] == 0.0
    )  # under 20 % of the reference: no progress


def test_weighted_terms_ttc_progress_comfort():
    assert episode_score(_ep(min_score_ttc=0.5), 100.0)["score"] == pytest.approx(7 / 12)
    assert episode_score(_ep(progress=50.0), 100.0)["score"] == pytest.approx((5 + 2.5 + 2) / 12)
    assert episode_score(_ep(progress=150.0), 100.0)["progress"] == 1.0  # clipped
    assert episode_score(_ep(comfort=0.5), 100.0)["score"] == pytest.approx(11 / 12)
    assert episode_score(_ep(progress=1.0), 2.0)["progress"] == 1.0  # a reference that barely moved
    assert (
        episode_score(_ep(progress=60.0, route_length=120.0), None)["progress"] == 0.5
    )  # no reference: the route


def test_comfort_share_counts_jerk_and_lateral_acceleration():
    dt = 0.5
    v = np.full(10, 10.0)
    assert comfort_share(v, np.zeros(10), dt) == (1.0, 0.0, 0.0)
    # a brake from 10 to 7 m/s in one step: jerk 12 m/s^3 in, 12 out
    v2 = np.array([10, 10, 10, 7, 7, 7, 7, 7, 7, 7.0])
    share, jerk, _ = comfort_share(v2, np.zeros(10), dt)
    assert jerk == pytest.approx(12.0) and jerk > MAX_JERK and share == pytest.approx(7 / 9)
    # a 90-degree turn in 1 s at 10 m/s: lateral acceleration 15.7 m/s^2
    h = np.array(
        [0, 0, 0, np.pi / 4, np.pi / 2, np.pi / 2, np.pi / 2, np.pi / 2, np.pi / 2, np.pi / 2]
    )
    share, _, lat = comfort_share(v, h, dt)
    assert lat == pytest.approx(10 * (np.pi / 4) / dt) and share == pytest.approx(7 / 9)
