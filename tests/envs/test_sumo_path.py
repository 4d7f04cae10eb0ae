"""The route polyline the SUMO ego env gives the planner is the path SUMO drives the ego on."""

import numpy as np

from tpsim.envs.sumo_ego import CrossroadEnv


def _distance_to_polyline(p: np.ndarray, line: np.ndarray) -> float:
    a, b = line[:-1], line[1:]
    ab = b - a
    u = np.clip(((p - a) * ab).sum(axis=1) / np.maximum((ab * ab).sum(axis=1), 1e-12), 0.0, 1.0)
    return float(np.linalg.norm(a + u[:, None] * ab - p, axis=1).min())


def test_turning_ego_stays_on_its_route_polyline():
    # a left turn runs over two internal lanes (it waits at an internal junction); the path
    # (a centre on a curve lies up to ~0.3 m inside the lane centre line, hence 0.5 m)
    # once skipped the second and cut the corner by metres, so the planner misplaced the ego
    import libsumo

    env = CrossroadEnv(
        {"density": 0.05, "scenario_family": "left_turn"}
    )  # nearly empty: nothing to stop for
    try:
        for seed in range(40):
            env.reset(seed=seed)
            lane = libsumo.vehicle.getLaneID("ego")
            left = [lk for lk in libsumo.lane.getLinks(lane) if lk[6] == "l" and lk[4]]
            if (
                left
                and libsumo.lane.getLinks(left[0][4])[0][4]
                and libsumo.vehicle.getRoute("ego")[1] == libsumo.lane.getEdgeID(left[0][0])
            ):
                break
        else:
            raise AssertionError("no seed gives a left turn through an internal junction")
        far, on_internal = 0.0, 0
        obs = None
        for _ in range(80):
            push = obs is None or obs[0] < 8.0  # drive on at about 8 m/s
            obs, _, term, trunc, _ = env.step(np.array([0.3 if push else 0.0], np.float32))
            if term or trunc:
                break
            on_internal += libsumo.vehicle.getLaneID("ego").startswith(":")
            far = max(far, _distance_to_polyline(env.road_users().ego_xy, env.route.points))
        assert on_internal >= 3  # it did drive through the junction
        assert far < 0.5, f"the ego was {far:.2f} m off its route polyline"
    finally:
        env.close()
