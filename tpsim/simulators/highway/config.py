"""The configuration of tpsim's highway-env scenarios: tpsim's keys, their ranges, merging, density.

Configuration is highway-env style: an environment's ``default_config()`` (highway-env's keys
plus tpsim's ``TPSIM_DEFAULTS``) merged with the user's table through ``tpsim.config.merge``:
unknown keys are errors naming them, kinds are checked against the defaults, and every number
is finite and inside ``RANGES`` (``tpsim.config.DEFAULT_RANGE`` for highway-env's own keys).
highway-env is not imported here.
"""

from __future__ import annotations

from typing import Any

from tpsim.config import Range, deep_copy, merge
from tpsim.errors import TpsimError
from tpsim.format.tracks import FRAME_DT
from tpsim.simulators.base import (
    CLASS_DEMAND_RANGE,
    DENSITY_RANGE,
    DURATION_RANGE,
    SEED_RANGE,
    check_arrivals,
)

CAR_PATH = "tpsim.simulators.highway.vehicles.Car"

# Keys tpsim adds to every highway-env config (units in comments). Nested tables are closed:
# their keys are checked too.
TPSIM_DEFAULTS: dict[str, Any] = {
    "env": "",  # which highway-env environment: intersection | roundabout | highway | merge
    "seed": None,  # set from the scenario's common part (tpsim.simulators.base.CommonConfig)
    "duration": 60.0,  # [s] simulated time written by `tpsim generate` (common part too)
    "simulation_frequency": 10,  # [Hz] integration steps; a multiple of policy_frequency
    "policy_frequency": 2,  # [Hz] one env step = one 0.5 s frame (fixed)
    "other_vehicles_type": CAR_PATH,
    # highway-env >= 1.12: IDM also sees leaders on the next/previous lane segment, without
    # which followers run into vehicles just past a segment boundary (roundabout entries)
    "neighbour_vehicles_connected_lanes": True,
    "ego_policy": "idm",  # "idm": the ego is one more IDM car; "agent": env.step(action) drives it
    "spawn_probability": 0.6,  # [1/s] chance per second that a new vehicle enters
    # vehicles placed along the entry roads at reset (on top of highway-env's)
    "initial_flow_vehicles": 0,
    "vehicle_mix": {"car": 0.8, "truck": 0.1, "bus": 0.1},  # shares of new vehicles
    "desired_speed": {  # [m/s] range each new road user draws its cruising speed from
        "car": [8.0, 10.0],
        "truck": [6.0, 8.0],
        "bus": [6.0, 8.0],
        "bicycle": [4.0, 6.0],
    },
    "bicycles_per_minute": 4.0,  # [1/min] mean bicycle arrivals
    "pedestrians_per_minute": 10.0,  # [1/min] mean pedestrian arrivals
    "pedestrian_speed": [1.35, 0.12],  # [m/s] mean and standard deviation of walking speed
    # [rad, s] walkers drift off their route (pedestrian.Wander): std of the deviation of their
    # direction and its correlation (and return) time; 0 rad walks the route exactly (as before)
    "pedestrian_wander": [0.0, 2.0],
    # share of walkers who cross an arm away from its crosswalk, at an unmarked crossing point
    # (JAYWALK_DISTANCES from the crosswalk), accepting the same gaps (hw-intersection only)
    "pedestrian_jaywalk": 0.0,
    # [share, s] walkers who stand a while on their way (not on a crossing): the share, and the mean
    # of the (exponential) standing time; 0 walks on without stopping
    "pedestrian_pause": [0.0, 20.0],
    # per vehicle kind, IDM and tpsim parameters over the kind's own (vehicles.BEHAVIOUR_KEYS):
    # e.g. {car = {time_wanted = 1.2, accel_noise = 0.4}}; a key left out keeps the kind's value
    "idm": {"car": {}, "truck": {}, "bus": {}, "bicycle": {}},
    "sidewalk_offset": 6.5,  # [m] sidewalk centre line from the road axis (2.5 m beyond the kerb)
    "sidewalk_length": 60.0,  # [m] how far out pedestrians start and end their walk
    "crosswalk_distance": 13.5,  # [m] crosswalk centre from the junction centre (junctions only)
}
CLOSED_TABLES = ("vehicle_mix", "desired_speed", "idm")
# [unit] the keys of an ``idm`` kind table and their bounds (vehicles.BEHAVIOUR_KEYS says what each
# sets)
IDM_RANGES: dict[str, Range] = {
    "comfort_acc_max": Range(0.1, 10),  # [m/s^2] IDM's comfortable acceleration
    "comfort_acc_min": Range(-20, -0.1),  # [m/s^2] IDM's comfortable deceleration (negative)
    "time_wanted": Range(0.1, 5),  # [s] IDM's desired time gap
    "jam_gap": Range(0.5, 20),  # [m] bumper-to-bumper standstill gap
    "politeness": Range(0, 1),  # MOBIL
    "lane_offset": Range(-2, 2),  # [m] lateral target in the lane, + = right
    "accel_noise": Range(0, 5),  # [m/s^2] std of a drifting (Ornstein-Uhlenbeck) acceleration error
    "accel_noise_tau": Range(0.1, 30),  # [s] its correlation time
    "lateral_wander": Range(0, 2),  # [m] std of a drifting offset of the lateral target (weaving)
    "lateral_wander_tau": Range(0.1, 30),  # [s] its correlation time
}
JAYWALK_ENVS = ("intersection",)
# Keys of highway-env's own config a scenario file may not set: ``observation`` is the common
# [observation] table of every simulator (tpsim.simulators.base), not highway-env's agent view.
RESERVED = ("observation",)

# [unit] bounds of tpsim's keys and of highway-env's keys that shape the traffic
RANGES: dict[str, Range] = {
    "seed": SEED_RANGE,
    "duration": DURATION_RANGE,  # [s]
    "simulation_frequency": Range(2, 1000),  # [Hz]
    "policy_frequency": Range(2, 2),  # [Hz]
    "spawn_probability": Range(0, 100),  # [1/s]
    "initial_flow_vehicles": Range(0, 1000),
    "vehicles_count": Range(0, 1000),
    "initial_vehicle_count": Range(0, 1000),
    "lanes_count": Range(1, 20),
    "vehicle_mix": Range(0, 1000),  # relative shares
    "desired_speed": Range(0, 100, lo_open=True),  # [m/s]
    "bicycles_per_minute": Range(0, 6000),  # [1/min]
    "pedestrians_per_minute": Range(0, 6000),  # [1/min]
    "pedestrian_speed": Range(0, 10),  # [m/s]
    "pedestrian_wander": Range(0, 60),  # [rad] and [s]; checked further in validate()
    "pedestrian_jaywalk": Range(0, 1),
    "pedestrian_pause": Range(0, 600),  # [share, s]; checked further in validate()
    "idm": Range(-20, 60),  # each key's own range: validate()
    "sidewalk_offset": Range(0, 100),  # [m]
    "sidewalk_length": Range(0, 10_000),  # [m]
    "crosswalk_distance": Range(0, 10_000),  # [m]
}
SCALED_BY_DENSITY = (
    "spawn_probability",
    "initial_flow_vehicles",
    "bicycles_per_minute",
    "pedestrians_per_minute",
    "vehicles_count",
    "initial_vehicle_count",
)
# arrivals per second per unit of these keys, bounded after density (spawn_probability is
# bounded by construction: at most one vehicle per frame)
ARRIVALS_PER_S = {"bicycles_per_minute": 1 / 60, "pedestrians_per_minute": 1 / 60}
# the rates that the common multipliers (``pedestrians``, ``bicycles``) scale on top of density
CLASS_RATES = {"pedestrians_per_minute": "pedestrians", "bicycles_per_minute": "bicycles"}
COUNTS = ("initial_flow_vehicles", "vehicles_count", "initial_vehicle_count")  # placed at reset
MAX_COUNT = 1000  # road users placed at reset per key after density


def merge_config(
    defaults: dict[str, Any],
    table: dict[str, Any],
    where: str,
    ranges: dict[str, Range] | None = None,
) -> dict[str, Any]:
    """``table`` merged over ``defaults`` with tpsim's checks (unknown keys, kinds, ranges);
    ``ranges`` bounds keys a caller adds (an env's own) beside ``RANGES``."""
    reserved = [k for k in RESERVED if k in table]
    if reserved:
        raise TpsimError(
            f"{where}: {reserved[0]}: not a highway-env key here (reserved for tpsim's common "
            "table)"
        )
    return merge(defaults, table, where, ranges={**RANGES, **(ranges or {})}, closed=CLOSED_TABLES)


def scaled(
    config: dict[str, Any],
    density: float,
    where: str = "scenario",
    pedestrians: float = 1.0,
    bicycles: float = 1.0,
) -> dict[str, Any]:
    """``config`` with vehicle spawning and pedestrian/bicycle rates multiplied by ``density``, and
    the pedestrian / bicycle rates further by ``pedestrians`` / ``bicycles``.

    Refuses (naming the key) a result over ``MAX_ARRIVALS_PER_S`` arrivals per second or
    ``MAX_COUNT`` road users placed at reset.
    """
    DENSITY_RANGE.check(density, f"{where}: density")
    factors = {"pedestrians": pedestrians, "bicycles": bicycles}
    for name, value in factors.items():
        CLASS_DEMAND_RANGE.check(value, f"{where}: {name}")
    out = deep_copy(config)
    for key in SCALED_BY_DENSITY:
        if key in out:
            v = out[key] * density * (factors[CLASS_RATES[key]] if key in CLASS_RATES else 1.0)
            out[key] = int(round(v)) if isinstance(config[key], int) else float(v)
            if key in ARRIVALS_PER_S:
                check_arrivals(out[key] * ARRIVALS_PER_S[key], key, density, where)
            elif key in COUNTS and out[key] > MAX_COUNT:
                raise TpsimError(
                    f"{where}: {key}: at density {density:g} this places {out[key]} road users "
                    f"(at most {MAX_COUNT})"
                )
    return out


def validate(c: dict[str, Any], where: str) -> None:
    """Checks across keys that ``merge`` cannot make one key at a time."""
    if c["policy_frequency"] != 2:
        raise TpsimError(f"{where}: policy_frequency must be 2 (frames are {FRAME_DT} s apart)")
    if c["simulation_frequency"] <= 0 or c["simulation_frequency"] % c["policy_frequency"]:
        raise TpsimError(f"{where}: simulation_frequency must be a positive multiple of 2")
    if not c["duration"] > 0:
        raise TpsimError(f"{where}: duration must be positive, not {c['duration']}")
    if c["seed"] is not None and (
        isinstance(c["seed"], bool) or not isinstance(c["seed"], int) or c["seed"] < 0
    ):
        raise TpsimError(f"{where}: seed must be a non-negative integer, not {c['seed']!r}")
    if c["ego_policy"] not in ("idm", "agent"):
        raise TpsimError(f"{where}: ego_policy must be 'idm' or 'agent', not {c['ego_policy']!r}")
    mix = c["vehicle_mix"]
    if any(v < 0 for v in mix.values()) or sum(mix.values()) <= 0:
        raise TpsimError(f"{where}: vehicle_mix shares must be >= 0 and not all zero")
    for kind, rng in c["desired_speed"].items():
        if len(rng) != 2 or not 0 < rng[0] <= rng[1]:
            raise TpsimError(
                f"{where}: desired_speed.{kind} must be [low, high] with 0 < low <= high"
            )
    ps = c["pedestrian_speed"]
    if len(ps) != 2 or ps[0] <= 0 or ps[1] < 0:
        raise TpsimError(f"{where}: pedestrian_speed must be [mean > 0, std >= 0]")
    for kind, table in c["idm"].items():
        if not isinstance(table, dict):
            raise TpsimError(f"{where}: idm.{kind}: expected a table, found {table!r}")
        for key, value in table.items():
            rng = IDM_RANGES.get(key)
            if rng is None:
                raise TpsimError(
                    f"{where}: idm.{kind}.{key}: unknown key (known: "
                    f"{', '.join(sorted(IDM_RANGES))})"
                )
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise TpsimError(f"{where}: idm.{kind}.{key}: expected a number, found {value!r}")
            rng.check(value, f"{where}: idm.{kind}.{key}")
    if c["pedestrian_jaywalk"] > 0 and c["env"] not in JAYWALK_ENVS:
        raise TpsimError(
            f"{where}: pedestrian_jaywalk: only {', '.join(JAYWALK_ENVS)} has crossings to "
            "jaywalk beside"
        )
    pp = c["pedestrian_pause"]
    if len(pp) != 2 or not (0 <= pp[0] <= 1 and pp[1] >= 1):
        raise TpsimError(
            f"{where}: pedestrian_pause must be [share in [0, 1], mean >= 1 s], not {pp!r}"
        )
    pw = c["pedestrian_wander"]
    if len(pw) != 2 or not (0 <= pw[0] <= 1.5 and pw[1] > 0):
        raise TpsimError(
            f"{where}: pedestrian_wander must be [sigma in [0, 1.5] rad, tau > 0 s], not {pw!r}"
        )
