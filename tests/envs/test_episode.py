"""The ego-episode core every tpsim ego env shares: progress, time limit, reward, collision verdict,
info."""

from __future__ import annotations

import numpy as np
import pytest

from tpsim.envs.episode import EgoEpisode, EpisodeRules, ego_reward
from tpsim.envs.road_users import RoadUsers
from tpsim.format.tracks import AgentType


def _users(ego_x: float, ego_speed: float, other_x: float, other_v: float) -> RoadUsers:
    """The ego on the x axis heading +x, one car ahead (or behind) in the same lane."""
    return RoadUsers(
        time=0.0,
        keys=("car",),
        object_type=np.array([AgentType.SMALL_VEHICLE]),
        xy=np.array([[other_x, 0.0]]),
        heading=np.zeros(1),
        velocity=np.array([[other_v, 0.0]]),
        length=np.full(1, 4.6),
        width=np.full(1, 1.8),
        ego_xy=np.array([ego_x, 0.0]),
        ego_heading=0.0,
        ego_speed=ego_speed,
        ego_length=4.6,
        ego_width=1.8,
    )


RULES = EpisodeRules(v_ref=10.0, duration=2.0, comfort_weight=0.1, collision_penalty=10.0)


def test_progress_reward_and_truncation():
    ep = EgoEpisode(RULES, 100.0)
    r, term, trunc = ep.advance(5.0, 1.5, False, -1, False)
    assert (
        r == pytest.approx(5.0 / (10.0 * 0.5) - 0.1 * (1.5 / 3.0) ** 2) and not term and not trunc
    )
    for _ in range(2):
        r, term, trunc = ep.advance(5.0, -3.0, False, -1, False)
    assert ep.progress == 15.0 and ep.elapsed == 1.5 and not trunc
    r, term, trunc = ep.advance(5.0, 0.0, False, -1, False)
    assert trunc and not term and ep.info()["progress"] == 20.0


def test_arrival_terminates_and_a_collision_is_judged_on_the_true_boxes():
    ep = EgoEpisode(RULES, 10.0)
    assert ep.advance(10.0, 0.0, False, -1, True)[1] and ep.arrived
    # the ego drives into a car standing 4.7 m ahead: at fault (stopped track)
    ep = EgoEpisode(RULES, 100.0, _users(0.0, 5.0, 6.0, 0.0))
    r, term, _ = ep.advance(
        2.5, 0.0, True, int(AgentType.SMALL_VEHICLE), False, _users(1.5, 5.0, 6.0, 0.0)
    )
    info = ep.info()
    assert (
        term
        and info["collision"]
        and info["at_fault"]
        and info["collision_kind"] == "stopped_track"
    )
    assert r == pytest.approx(ego_reward(2.5, 0.0, True, 10.0, 0.5))
    # a car runs into the standing ego from behind: not the ego's fault (stopped ego)
    ep = EgoEpisode(RULES, 100.0, _users(0.0, 0.0, -6.0, 8.0))
    ep.advance(0.0, 0.0, True, int(AgentType.SMALL_VEHICLE), False, _users(0.0, 0.0, -4.5, 8.0))
    assert ep.info()["collision_kind"] == "stopped_ego" and not ep.info()["at_fault"]
    # a moving ego hit from behind: not at fault (active rear)
    ep = EgoEpisode(RULES, 100.0, _users(0.0, 4.0, -6.0, 10.0))
    ep.advance(2.0, 0.0, True, int(AgentType.SMALL_VEHICLE), False, _users(2.0, 4.0, -2.5, 10.0))
    assert ep.info()["collision_kind"] == "active_rear" and not ep.info()["at_fault"]
    # nobody to judge against: counted as the ego's
    ep = EgoEpisode(RULES, 100.0)
    ep.advance(1.0, 0.0, True, -1, False)
    assert ep.info()["collision_kind"] == "unknown" and ep.info()["at_fault"]


def test_observation_is_clipped_into_its_space():
    from tpsim.envs.episode import ego_space

    space = ego_space(15.0, 2.0)
    ep = EgoEpisode(RULES, 10.0)
    ep.advance(30.0, 2.0, False, -1, False)
    obs = ep.observation(space, 20.0)
    assert obs in space and obs[0] == 15.0 and obs[2] == 1.0
