import numpy as np

from tpsim.envs.predictions import prediction_space
from tpsim.envs.road_users import A_MIN, action_to_accel
from tpsim.planning.closed_loop import evaluate, time_to_collision
from tpsim.planning.predictive import PredictiveSpeedPlanner


def _obs(agent_xy=None, cls=1, speed=8.0, moving=(0.0, 0.0)):
    space = prediction_space(k=2, pred=6, path_points=32, base=None)
    obs = {k: np.zeros(s.shape, dtype=s.dtype) for k, s in space.spaces.items()}
    obs["ego"][:] = [speed, 4.6, 1.8, 250.0]
    obs["ego_path"][:] = np.stack([2.5 * np.arange(32), np.zeros(32)], axis=1)
    if agent_xy is not None:
        t = 0.5 * np.arange(1, 7)[:, None]
        obs["pred_xy"][0] = np.asarray(agent_xy) + t * np.asarray(moving)
        obs["agent_xy"][0] = agent_xy
        obs["agent_size"][0] = [0.4, 0.5]
        obs["agent_class"][0, cls] = 1
        obs["valid"][0] = 1
    return obs


def test_free_road_accelerates_and_blocked_road_brakes():
    pl = PredictiveSpeedPlanner()
    assert action_to_accel(pl.act(_obs())) > 0
    assert pl.plan(_obs(agent_xy=(12.0, 0.0))) == A_MIN  # a pedestrian standing in the lane ahead
    assert pl.plan(_obs(agent_xy=(12.0, 6.0))) > 0  # beside the road: no conflict


def test_pedestrians_get_a_wider_margin_than_cars():
    pl = PredictiveSpeedPlanner()
    beside = (14.0, 2.0)  # clear of a car's 0.4 m lateral margin, inside a walker's 1.2 m
    assert pl.plan(_obs(agent_xy=beside, cls=0)) > pl.plan(_obs(agent_xy=beside, cls=1))


def test_crossing_walker_is_seen_only_with_its_predicted_motion():
    pl = PredictiveSpeedPlanner()
    static = _obs(agent_xy=(20.0, 6.0))  # seen as standing still: no conflict
    crossing = _obs(agent_xy=(20.0, 6.0), moving=(0.0, -2.5))  # walks into the lane
    assert pl.plan(crossing) < pl.plan(static)


def test_ttc_head_on():
    from tpsim.envs.road_users import RoadUsers

    u = RoadUsers(
        time=0.0,
        keys=("a",),
        object_type=np.array([1]),
        xy=np.array([[30.0, 0.0]]),
        heading=np.array([np.pi]),
        velocity=np.array([[-5.0, 0.0]]),
        length=np.array([4.6]),
        width=np.array([1.8]),
        ego_xy=np.zeros(2),
        ego_heading=0.0,
        ego_speed=5.0,
        ego_length=4.6,
        ego_width=1.8,
    )
    assert abs(time_to_collision(u) - (30.0 - 4.6) / 10.0) < 0.05


def test_oracle_has_no_more_collisions_than_no_prediction():
    # a fixed seed set at a high density, where the static assumption costs collisions
    kw = {"density": 2.0, "max_steps": 40}
    none, _ = evaluate("tpsim/Crossroad-v0", "none", 4, seed=0, **kw)
    oracle, _ = evaluate("tpsim/Crossroad-v0", "oracle", 4, seed=0, **kw)
    assert oracle["collision_rate"] <= none["collision_rate"]
    assert oracle["episodes"] == none["episodes"] == 4


def test_substeps_see_a_car_that_crosses_between_two_predicted_instants():
    from tpsim.planning.predictive import PlannerConfig

    # a car 5.6 m ahead crossing at 18 m/s: at the predicted instants (0.5 s, 1 s, ...) it is
    # 4.5 m or more beside the ego's path, in between it is in front of the ego
    obs = _obs(agent_xy=(5.6, 4.5), cls=0, speed=4.0, moving=(0.0, -18.0))
    obs["agent_size"][0] = [4.6, 1.8]
    obs["agent_heading"][0] = -np.pi / 2
    once, sub = PredictiveSpeedPlanner(), PredictiveSpeedPlanner(PlannerConfig(substeps=4))
    assert once.first_conflict(obs, 0.0) == float("inf")  # unseen between the samples
    assert sub.first_conflict(obs, 0.0) == 0.25
    # with one substep the checks are the predicted instants themselves, as before
    walker = _obs(agent_xy=(20.0, 6.0), moving=(0.0, -2.5))
    assert PredictiveSpeedPlanner(PlannerConfig(substeps=1)).plan(walker) == once.plan(walker)
    assert np.allclose(once.rollout(walker, 1.0)[2], sub.rollout(walker, 1.0, 4)[2][3::4])
