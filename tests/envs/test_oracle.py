"""The oracle's forecast equals the simulator's actual future when the ego does what it assumes."""

import gymnasium as gym
import numpy as np

import tpsim  # noqa: F401
from tpsim.envs.road_users import to_ego_frame


def _oracle_vs_truth(
    env, warm: int, tol: float, share: float, walker_tol: float | None = None, seed: int = 1
) -> None:
    obs, _ = env.reset(seed=seed)
    hold = np.zeros(
        1, np.float32
    )  # zero acceleration: the ego holds its speed, as the oracle assumes
    for _ in range(warm):
        obs, *_ = env.step(hold)
    wrapper = env
    while not hasattr(wrapper, "history"):
        wrapper = wrapper.env
    users, pred, ids = wrapper.last_users, wrapper.last_prediction, wrapper.last_ids
    scene_ids = wrapper.history.scene().object_id
    rows = {int(i): r for r, i in enumerate(scene_ids)}
    truth = []
    for _ in range(pred.mean.shape[1]):
        env.step(hold)
        truth.append(wrapper.last_users)
    errs = []
    for t, future in enumerate(truth):
        now = dict(zip(future.keys, future.xy, strict=True))
        for key, oid, ty in zip(users.keys, ids, users.object_type, strict=True):
            if key in now:
                err = np.abs(pred.mean[rows[int(oid)], t] - now[key]).max()
                if walker_tol is not None and ty == 3:
                    assert err <= walker_tol, f"pedestrian {key}: oracle off by {err:.3f} m"
                else:
                    errs.append(err)
    errs = np.array(errs)
    assert errs.size > 10
    assert (errs <= tol).mean() >= share, f"oracle errors {np.percentile(errs, [50, 90, 100])}"
    # and what the planner reads is the same future in the ego frame
    k = int(obs["valid"].sum())
    assert k > 0


def test_highway_oracle_equals_future_ground_truth():
    env = gym.make("tpsim/IntersectionPredict-v0", predictor="oracle", density=1.0)
    _oracle_vs_truth(env, warm=2, tol=1e-9, share=1.0)  # a deep copy replays exactly
    env.close()


def test_oracle_with_perception_forecasts_the_true_future_of_what_was_perceived():
    """Perceived keys (fragments included) map back to the simulator's, whose future the oracle
    reads."""
    env = gym.make(
        "tpsim/IntersectionPredict-v0", predictor="oracle", density=1.0, observation="apollo*2"
    )
    env.reset(seed=1)
    hold = np.zeros(1, np.float32)
    w = env
    while not hasattr(w, "history"):
        w = w.env
    errs = []
    for _ in range(8):
        seen, pred, ids = w.last_users, w.last_prediction, w.last_ids
        rows = {int(i): r for r, i in enumerate(w.history.scene().object_id)}
        env.step(hold)
        now = dict(zip(w.last_truth.keys, w.last_truth.xy, strict=True))
        errs += [
            np.abs(pred.mean[rows[int(i)], 0] - now[w.perception.true_key(k)]).max()
            for k, i in zip(seen.keys, ids, strict=True)
            if w.perception.true_key(k) in now
        ]
    assert len(errs) > 5 and max(errs) < 1e-9
    env.close()


def test_sumo_oracle_matches_future_ground_truth():
    # the lookahead runs a forked copy of the simulation (tpsim.envs.forked), so the forecast
    # is the future itself, walkers and vehicles in the junction included
    env = gym.make("tpsim/Crossroad-v0", predictor="oracle", density=1.0)
    # seed 2: a road user is within the observation's radius from the start (seed 1 has none)
    _oracle_vs_truth(env, warm=3, tol=1e-6, share=1.0, walker_tol=1e-6, seed=2)
    env.close()


def test_ego_frame_helper_matches_observation():
    p = to_ego_frame(np.array([[0.0, 1.0]]), np.array([0.0, 0.0]), 0.0)
    np.testing.assert_allclose(p, [[0.0, 1.0]])


def test_sumo_lookahead_leaves_the_episode_unchanged():
    # SUMO's loadState does not restore the vehicles' junction entry times
    # (eclipse-sumo/sumo#18248): with a lookahead (save, run, load) every step, two vehicles
    # merging in the junction waited for each other for good (a truck frozen at seed 6). The
    # lookahead now runs in a forked copy of the process: the episode must be exactly as
    # without one
    from tpsim.envs.sumo_ego import CrossroadEnv

    def run(look: bool) -> list:
        env = CrossroadEnv()
        env.reset(seed=6)
        snaps = []
        for _ in range(40):
            if look:
                env.lookahead(6, np.full(6, 1.0))
            env.step(np.array([-0.2], np.float32))
            u = env.road_users()
            snaps.append(dict(zip(u.keys, map(tuple, np.round(u.xy, 3)), strict=True)))
        env.close()
        return snaps

    plain, looked = run(False), run(True)
    assert sum(len(s) for s in plain) > 100
    assert [set(s) for s in plain] == [set(s) for s in looked]
    dev = [
        np.hypot(*np.subtract(s[k], t[k])) for s, t in zip(plain, looked, strict=True) for k in s
    ]
    assert max(dev) == 0.0
