"""Golden checksums: the crossroad and hw-intersection as shipped before issue 14 write today's bytes.

The scenario files are copies of the shipped ones before the behaviour options of issue 14
existed (the shipped files may opt in to them since). The behaviour options of issue 14 (driver imperfection, lateral dynamics, pedestrian wander, ...)
are scenario keys whose code defaults keep today's behaviour; this pins that. Each track file
is hashed as written (values rounded to 1 mm). A change of SUMO or highway-env version may move
these bytes too: then re-pin them, after checking that no tpsim default changed.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import pytest

from tpsim.format.io import find_track_files
from tpsim.simulators.scenario import generate_scenario

CROSSROAD = """\
simulator = "sumo"
network = "crossroad"
duration = 600.0
warmup = 120.0
step_length = 0.1
seed = 0
lateral_resolution = 0.8
pedestrian_model = "striping"
log_radius = 60.0
log_centre = [0.0, 0.0]
[demand]
vehicles_per_hour = 650.0
bus_share = 0.04
truck_share = 0.06
bicycles_per_hour = 220.0
pedestrians_crossing_per_hour = 110.0
pedestrians_along_per_hour = 80.0
[vtypes.car]
speed_factor = 0.8
speed_dev = 0.25
[vtypes.bicycle]
speed_factor = 0.8
max_speed = 6.5
[vtypes.pedestrian]
speed_factor = 1.0
max_speed = 1.5
"""
HW_INTERSECTION = """\
simulator = "highway-env"
env = "intersection"
duration = 60.0
initial_vehicle_count = 10
spawn_probability = 0.6
bicycles_per_minute = 4.0
pedestrians_per_minute = 10.0
crosswalk_distance = 13.5
[vehicle_mix]
car = 0.8
truck = 0.1
bus = 0.1
"""
# scenario -> (file text, duration [s], seed, sha256 of the track files' bytes in name order)
GOLDEN = {
    "crossroad": (CROSSROAD, 30.0, 3, "a45ed15a4303d4de52511448526b663168d821a3d82eba38cbe44860f39c204b"),
    "hw-intersection": (HW_INTERSECTION, 12.0, 3, "b226d22efc4adb3aff5bdd3f7f4e6dc43ab5f03237fc5f025410fac2609f18bd"),
}


def _digest(out: Path) -> str:
    h = hashlib.sha256()
    for p in sorted(find_track_files(out), key=lambda p: p.name):
        h.update(p.name.encode() + b"\0" + p.read_bytes())
    return h.hexdigest()


@pytest.mark.parametrize("name", sorted(GOLDEN))
def test_shipped_scenario_writes_todays_bytes(name: str, tmp_path: Path) -> None:
    text, duration, seed, expected = GOLDEN[name]
    scenario = tmp_path / f"{name}.toml"
    scenario.write_text(text)
    out = generate_scenario(scenario, duration=duration, seed=seed, out=tmp_path / name, progress=False)
    assert _digest(out) == expected
