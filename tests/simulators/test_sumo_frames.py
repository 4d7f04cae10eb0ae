"""The one SUMO frame reader (recorder and ego env): bulk subscriptions give what the per-agent
getters give."""

from __future__ import annotations

import numpy as np

from tpsim.simulators.sumo.convert import sumo_to_centre


def test_the_reader_matches_libsumo_getters_and_skips_nothing():
    import libsumo

    from tpsim.envs.sumo_ego import CrossroadEnv
    from tpsim.simulators.sumo.frames import FrameReader

    env = CrossroadEnv({"density": 1.0, "warmup": 60.0})
    try:
        env.reset(seed=2)
        reader = FrameReader(libsumo, speed=True)
        for _ in range(3):
            env.step(np.zeros(1, np.float32))
            fr = reader.read()
            vids, pids = libsumo.vehicle.getIDList(), libsumo.person.getIDList()
            assert sorted(fr.ids) == sorted([*vids, *pids]) and len(pids) > 0
            for i, aid in enumerate(fr.ids):
                dom = libsumo.person if fr.person[i] else libsumo.vehicle
                x, y = dom.getPosition(aid)
                length = libsumo.vehicletype.getLength(dom.getTypeID(aid))
                cx, cy, h = sumo_to_centre(
                    np.array([x]),
                    np.array([y]),
                    np.array([dom.getAngle(aid)]),
                    np.array([length]),
                    not fr.person[i],
                )
                np.testing.assert_allclose(
                    [fr.x[i], fr.y[i], fr.heading[i]], [cx[0], cy[0], h[0]], atol=1e-9
                )
                assert fr.speed[i] == dom.getSpeed(aid) and fr.length[i] == length
    finally:
        env.close()
