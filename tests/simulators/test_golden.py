"""Golden runs: a short run of each backend, pinned by the SHA-256 of its trajectory files.

The scenarios are written out here with every behaviour key explicit, so that tuning the
shipped ``scenarios/*.toml`` does not move the pin; only a change of what the simulators do
with the same configuration does (and then the pin must be updated on purpose, saying why).
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import pytest

from tpsim.simulators.scenario import generate_scenario

SUMO_CROSSROAD = """
simulator = "sumo"
network = "crossroad"
description = "golden crossroad"
duration = 30.0
warmup = 120.0
step_length = 0.1
seed = 3
lateral_resolution = 0.8
pedestrian_model = "striping"
collision_action = "warn"
time_to_teleport = 120.0
log_radius = 60.0
log_centre = [0.0, 0.0]
random_demand = false

[demand]
vehicles_per_hour = 650.0
bus_share = 0.04
truck_share = 0.06
bicycles_per_hour = 220.0
pedestrians_crossing_per_hour = 110.0
pedestrians_along_per_hour = 80.0
od = []
pedestrian_od = []
max_od_pairs = 60

[vtypes.car]
length = 4.6
width = 1.8
height = 1.5
speed_factor = 0.8
speed_dev = 0.25
sigma = 0.5
car_follow_model = "Krauss"
lane_change_model = "SL2015"

[vtypes.bus]
length = 12.0
width = 2.5
height = 3.2
speed_factor = 0.8
speed_dev = 0.1
car_follow_model = "Krauss"
lane_change_model = "SL2015"

[vtypes.truck]
length = 8.0
width = 2.4
height = 3.0
speed_factor = 0.8
speed_dev = 0.1
car_follow_model = "Krauss"
lane_change_model = "SL2015"

[vtypes.bicycle]
length = 1.7
width = 0.65
height = 1.7
max_speed = 6.5
speed_factor = 0.8
speed_dev = 0.2
car_follow_model = "Krauss"
lane_change_model = "SL2015"
lat_alignment = "arbitrary"

[vtypes.pedestrian]
length = 0.4
width = 0.5
height = 1.7
max_speed = 1.5
speed_factor = 1.0
speed_dev = 0.2
car_follow_model = "Krauss"
lane_change_model = "SL2015"
"""

# tpsim's keys and the keys the scenario sets; the rest is highway-env's own default config
HW_INTERSECTION = """
simulator = "highway-env"
env = "intersection"
seed = 3
duration = 30.0
simulation_frequency = 10
policy_frequency = 2
other_vehicles_type = "tpsim.simulators.highway.vehicles.Car"
neighbour_vehicles_connected_lanes = true
ego_policy = "idm"
initial_vehicle_count = 10
spawn_probability = 0.6
initial_flow_vehicles = 0
bicycles_per_minute = 4.0
pedestrians_per_minute = 10.0
pedestrian_speed = [1.35, 0.12]
sidewalk_offset = 6.5
sidewalk_length = 60.0
crosswalk_distance = 13.5

[vehicle_mix]
car = 0.8
truck = 0.1
bus = 0.1

[desired_speed]
car = [8.0, 10.0]
truck = [6.0, 8.0]
bus = [6.0, 8.0]
bicycle = [4.0, 6.0]
"""

GOLDEN = {
    "crossroad": (SUMO_CROSSROAD, {
        # moved on purpose (2026-12-15): sumo_nets/crossroad.net.xml's internal junctions are sized for
        # 2.6 m wide vehicles (crossroad.netccfg), so waiting trucks and buses keep out of the oncoming lane
        "crossroad_0_frame.txt": "82d42585ab906c95927a238a152d4f35016f25fa0924f53bc952a9212a9751e6",
    }),
    "hw-intersection": (HW_INTERSECTION, {
        # moved on purpose (2026-12-15): exit queues no longer take vehicles on the same arm's entry lane
        # for leaders (road.MixedRoadMixin.neighbour_vehicles); drivers wait only for walkers on or
        # heading into their own lane of a crosswalk
        "hw-intersection_0_frame.txt": "52be5d36e884949a404b46cb4d73c85a51f941b3e1f8306df7739dd78600905b",
    }),
}


def _checksums(folder: Path) -> dict[str, str]:
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.glob("*_frame.txt"))}


@pytest.mark.parametrize("name", sorted(GOLDEN))
def test_trajectory_bytes_are_pinned(name: str, tmp_path: Path) -> None:
    text, expected = GOLDEN[name]
    scenario = tmp_path / f"{name}.toml"
    scenario.write_text(text)
    out = generate_scenario(scenario, density=1.0, out=tmp_path / "out", progress=False)
    assert _checksums(out) == expected


@pytest.mark.parametrize(("name", "drop_seed"), [("crossroad", False), ("hw-intersection", True)])
def test_resolved_scenario_replays_byte_identical(name: str, drop_seed: bool, tmp_path: Path) -> None:
    """``tpsim generate --scenario <run>/scenario.toml`` reruns the same traffic, at the run's
    density, and with the seed it drew when none was given."""
    import json

    text, _ = GOLDEN[name]
    if drop_seed:
        text = text.replace("seed = 3\n", "")
    scenario = tmp_path / f"{name}.toml"
    scenario.write_text(text)
    a = generate_scenario(scenario, density=1.5, duration=10.0, out=tmp_path / "a", progress=False)
    b = generate_scenario(a / "scenario.toml", out=tmp_path / "b", progress=False)
    assert _checksums(a) and _checksums(a) == _checksums(b)
    assert (a / "scenario.toml").read_bytes() == (b / "scenario.toml").read_bytes()
    meta_a, meta_b = (json.loads((d / "metadata.json").read_text()) for d in (a, b))
    for key in ("simulator", "seed", "density", "duration_s", "scenario"):
        assert meta_a[key] == meta_b[key], key
    assert meta_b["density"] == 1.5 and meta_b["duration_s"] == 10.0
    assert (meta_b["seed"] == 3) != drop_seed
