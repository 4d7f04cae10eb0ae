from tpsim.envs.highway import IntersectionPredictEnv


def test_junction_traffic_yields_to_the_ego_only_when_asked():
    for flag in (True, False):
        env = IntersectionPredictEnv({"yield_to_ego": flag})
        env.reset(seed=0)
        road, ego = env.road, env.vehicle
        leader = road.neighbour_vehicles(ego)[0]
        others = [
            v for v in road.vehicles if v is not ego and v is not leader and hasattr(v, "lane")
        ]
        assert others
        got = [road.respect_priorities(ego, v) for v in others] + [
            road.respect_priorities(v, ego) for v in others
        ]
        if flag:
            assert all(y is not ego for y in got)
        else:
            # highway-env's own rule makes the ego the yielding one for some pairs (the test is not
            # vacuous)
            assert any(y is ego for y in got)
        env.close()


def test_no_vehicle_yields_to_its_follower():
    """The follower yields (the ego too: highway-env never stops it); a leader stopped for its
    follower held both for good (seed 17 timed out behind a bus that yielded to the ego)."""
    env = IntersectionPredictEnv({"yield_to_ego": True})
    env.reset(seed=17)
    road, ego = env.road, env.vehicle
    pairs = []
    for _ in range(12):
        env.step(env.action_space.sample() * 0 + 0.2)
        pairs += [(v, road.neighbour_vehicles(v)[0]) for v in road.vehicles if hasattr(v, "lane")]
    pairs = [(v, f) for v, f in pairs if f is not None]
    assert any(v is ego for v, _ in pairs)  # the ego follows someone at some point
    for follower, leader in pairs:
        assert road.respect_priorities(leader, follower) is follower
        assert road.respect_priorities(follower, leader) is follower
    env.close()
