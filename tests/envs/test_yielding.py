from tpsim.envs.highway import IntersectionPredictEnv


def test_junction_traffic_yields_to_the_ego_only_when_asked():
    for flag in (True, False):
        env = IntersectionPredictEnv({"yield_to_ego": flag})
        env.reset(seed=0)
        road, ego = env.road, env.vehicle
        others = [v for v in road.vehicles if v is not ego and hasattr(v, "lane")]
        assert others
        got = [road.respect_priorities(ego, v) for v in others] + [road.respect_priorities(v, ego) for v in others]
        if flag:
            assert all(y is not ego for y in got)
        else:
            # highway-env's own rule makes the ego the yielding one for some pairs (the test is not vacuous)
            assert any(y is ego for y in got)
        env.close()
