from __future__ import annotations

from collections import Counter
from pathlib import Path

import numpy as np

from tpsim.simulators.sumo.roadmap import sumo_roadmap
from tpsim.simulators.sumo.tools import nets_dir


def test_sumo_crossroad_map() -> None:
    m = sumo_roadmap(str(nets_dir() / "crossroad.net.xml"))
    kinds = Counter(k for k, _ in m.areas)
    # 4 arms x 2 directions x 2 car lanes; one bike lane and one sidewalk per arm side; 4 crossings
    assert (
        kinds["road"] == 16
        and kinds["bike"] == 8
        and kinds["sidewalk"] == 8
        and kinds["crossing"] == 4
    )
    assert kinds["walkingarea"] == 8 and kinds["junction"] >= 1
    assert len(m.signals) == 12  # 3 signal-controlled lanes entering from each arm
    assert np.abs(m.signals).max() < 15  # all at the central junction
    lo, hi = m.bounds()
    np.testing.assert_allclose(lo, [-120, -120], atol=3)
    np.testing.assert_allclose(hi, [120, 120], atol=3)


def test_highway_intersection_map(tmp_path: Path) -> None:
    from tpsim.simulators.highway import make_env
    from tpsim.simulators.highway.roadmap import highway_roadmap
    from tpsim.viz.maps import map_for_run

    env = make_env("hw-intersection", seed=0)
    m = highway_roadmap(env)
    env.close()
    kinds = Counter(k for k, _ in m.areas)
    assert (
        kinds["road"] >= 8 and kinds["crossing"] == 4 and kinds["sidewalk"] >= 8
    )  # 2 per arm at least
    assert {k for k, _ in m.lines} <= {"divider", "border"} and m.lines
    (tmp_path / "road.json").write_text(m.to_json())
    assert map_for_run(tmp_path).to_json() == m.to_json()
