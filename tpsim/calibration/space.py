"""The search spaces of behaviour calibration: which behaviour keys are fitted, their bounds and
start values, and how a point of the space becomes an overlay table (``tpsim.simulators.overlay``).

A ``Param`` names a key path of the overlay (``vtypes.car.sigma``, ``idm.bicycle.accel_noise``);
``also`` are keys set to the same value (buses and trucks share the cars' driver noise). Three
kinds of path are assembled from several parameters: ``KEY@low``/``KEY@width`` of a range list
(``desired_speed.car``), ``KEY@0``/``KEY@1`` of a pair (``pedestrian_wander``), and the
observation model's ``observation.CLASS.noise`` / ``.outliers``, multipliers of the named
preset's position-noise amplitudes (sigma_along, sigma_across, time_jitter) and outlier rate,
written out as that class's parameters. ``start`` is the value the scenario file runs with without an overlay
(its own key, else the simulator's default for the class), so the first trial is today's
behaviour. Bounds stay inside the backends' own ranges (a search outside them would be refused).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from tpsim.format.tracks import CATEGORY_NAMES
from tpsim.observation import ObservationConfig, config_to_table

NOISE_KEYS = ("sigma_along", "sigma_across", "time_jitter")  # scaled by observation.CLASS.noise
OUTLIER_KEYS = ("outlier_rate",)  # scaled by observation.CLASS.outliers


@dataclass(frozen=True)
class Param:
    """One fitted parameter: a float in [lo, hi] (``log``: sampled on a log scale) or one of ``choices``."""

    key: str
    lo: float = 0.0
    hi: float = 1.0
    start: float | str = 0.0
    log: bool = False
    choices: tuple[str, ...] = ()
    also: tuple[str, ...] = ()


def _obs_params() -> tuple[Param, ...]:
    return tuple(
        Param(f"observation.{c}.{k}", 0.2, 1.5, 1.0)
        for c in ("vehicle", "pedestrian", "bicycle")
        for k in ("noise", "outliers")
    )


_HEAVY = ("bus", "truck")
SUMO_SPACE: tuple[Param, ...] = (
    # cars (buses and trucks keep their own speeds and share the drivers' imperfections)
    Param("vtypes.car.speed_factor", 0.6, 1.5, 0.8),
    Param("vtypes.car.speed_dev", 0.05, 0.6, 0.25),
    Param("vtypes.car.accel", 1.0, 4.5, 2.6),  # SUMO's passenger defaults where crossroad sets none
    Param("vtypes.car.decel", 2.0, 7.5, 4.5),
    Param("vtypes.car.sigma", 0.0, 1.0, 0.5, also=tuple(f"vtypes.{k}.sigma" for k in _HEAVY)),
    Param(
        "vtypes.car.sigma_step",
        0.1,
        3.0,
        0.1,
        log=True,
        also=tuple(f"vtypes.{k}.sigma_step" for k in _HEAVY),
    ),
    Param("vtypes.car.tau", 0.5, 2.0, 1.0),
    Param("vtypes.car.min_gap", 1.0, 4.0, 2.5),
    Param("vtypes.car.lc_sigma", 0.0, 1.5, 0.5, also=tuple(f"vtypes.{k}.lc_sigma" for k in _HEAVY)),
    Param(
        "vtypes.car.impatience", 0.0, 1.0, 0.0, also=tuple(f"vtypes.{k}.impatience" for k in _HEAVY)
    ),
    Param("vtypes.car.jm_timegap_minor", 0.5, 3.0, 1.0),
    # riders: the real "bicyclists" are largely scooters and motorbikes (faster, weaving)
    Param("vtypes.bicycle.max_speed", 4.0, 14.0, 6.5),
    Param("vtypes.bicycle.speed_factor", 0.5, 1.5, 0.8),
    Param("vtypes.bicycle.speed_dev", 0.05, 0.6, 0.2),
    Param("vtypes.bicycle.accel", 0.5, 3.5, 1.2),
    Param("vtypes.bicycle.decel", 1.5, 6.0, 3.0),
    Param("vtypes.bicycle.sigma", 0.0, 1.0, 0.5),
    Param("vtypes.bicycle.sigma_step", 0.1, 3.0, 0.1, log=True),
    Param("vtypes.bicycle.lc_sigma", 0.0, 1.5, 0.5),
    Param("vtypes.bicycle.max_speed_lat", 0.3, 3.0, 1.0),
    # walkers
    Param("vtypes.pedestrian.max_speed", 1.0, 3.0, 1.5),
    Param("vtypes.pedestrian.speed_factor", 0.6, 1.4, 1.0),
    Param("vtypes.pedestrian.speed_dev", 0.05, 0.6, 0.2),
    Param("striping_dawdling", 0.0, 1.0, 0.2),
    Param("pedestrian_pause@0", 0.0, 0.6, 0.0),
    Param("pedestrian_pause@1", 5.0, 60.0, 20.0, log=True),
    Param("pedestrian_wander@0", 0.0, 1.0, 0.0),
    Param("pedestrian_wander@1", 0.5, 10.0, 2.0, log=True),
    # signal timing: the stop share
    Param("signals.program", choices=("static", "actuated"), start="static"),
    Param("signals.green_scale", 0.5, 2.0, 1.0),
    Param("signals.max_green", 20.0, 90.0, 60.0),
    *_obs_params(),
)

HIGHWAY_SPACE: tuple[Param, ...] = (
    Param("idm.car.comfort_acc_max", 1.0, 6.0, 3.0),  # highway-env's IDMVehicle values
    Param("idm.car.comfort_acc_min", -8.0, -1.0, -5.0),
    Param("idm.car.time_wanted", 0.5, 2.5, 1.5),
    Param("idm.car.accel_noise", 0.0, 2.0, 0.0, also=tuple(f"idm.{k}.accel_noise" for k in _HEAVY)),
    Param(
        "idm.car.accel_noise_tau",
        0.5,
        8.0,
        2.0,
        log=True,
        also=tuple(f"idm.{k}.accel_noise_tau" for k in _HEAVY),
    ),
    Param(
        "idm.car.lateral_wander",
        0.0,
        0.8,
        0.0,
        also=tuple(f"idm.{k}.lateral_wander" for k in _HEAVY),
    ),
    Param("desired_speed.car@low", 3.0, 12.0, 8.0),
    Param("desired_speed.car@width", 0.5, 8.0, 2.0),  # the range is [low, low + width]
    Param("desired_speed.bicycle@low", 2.0, 8.0, 4.0),
    Param("desired_speed.bicycle@width", 0.5, 8.0, 2.0),
    Param("idm.bicycle.comfort_acc_max", 0.5, 4.0, 1.0),
    Param("idm.bicycle.accel_noise", 0.0, 2.0, 0.0),
    Param("idm.bicycle.accel_noise_tau", 0.5, 8.0, 2.0, log=True),
    Param("idm.bicycle.lateral_wander", 0.0, 1.0, 0.0),
    Param("idm.bicycle.lateral_wander_tau", 0.5, 8.0, 4.0, log=True),
    Param("pedestrian_speed@0", 0.9, 2.0, 1.35),
    Param("pedestrian_speed@1", 0.05, 0.6, 0.12),
    Param("pedestrian_wander@0", 0.0, 1.0, 0.0),
    Param("pedestrian_wander@1", 0.5, 10.0, 2.0, log=True),
    Param("pedestrian_jaywalk", 0.0, 0.6, 0.0),
    Param("pedestrian_pause@0", 0.0, 0.6, 0.0),
    Param("pedestrian_pause@1", 5.0, 60.0, 20.0, log=True),
    *_obs_params(),
)

SPACES: dict[str, tuple[Param, ...]] = {"sumo": SUMO_SPACE, "highway-env": HIGHWAY_SPACE}


def start_point(space: tuple[Param, ...]) -> dict[str, float | str]:
    """The uncalibrated behaviour (the scenario file's own, SUMO's or highway-env's defaults) as a point of ``space``."""
    return {p.key: p.start for p in space}


def _set(table: dict[str, Any], key: str, value: Any) -> None:
    *parents, leaf = key.split(".")
    for part in parents:
        table = table.setdefault(part, {})
    table[leaf] = value


def _round(v: Any) -> Any:
    """Five significant digits: the file is read by people, and the fit is not more precise."""
    return float(f"{v:.5g}") if isinstance(v, float) else v


def overlay_table(
    space: tuple[Param, ...],
    point: dict[str, float | str],
    simulator: str,
    observation: ObservationConfig,
    scenario: str = "",
) -> dict[str, Any]:
    """The overlay table of ``point`` (``Param.key`` -> value): meta keys, behaviour keys and,
    when the space scales the observation model, ``[observation]`` with ``observation``'s
    parameters (``observation.name`` its preset) scaled per class."""
    table: dict[str, Any] = {"simulator": simulator}
    if scenario:
        table["scenario"] = scenario
    pairs: dict[str, dict[str, float]] = {}
    scales: dict[str, dict[str, float]] = {}
    for p in space:
        v = point[p.key]
        v = v if isinstance(v, str) else _round(float(v))
        if p.key.startswith("observation."):
            _, cls, what = p.key.split(".")
            scales.setdefault(cls, {})[what] = float(v)
        elif "@" in p.key:
            key, part = p.key.split("@")
            pairs.setdefault(key, {})[part] = float(v)  # a range's ends are numbers
        else:
            for k in (p.key, *p.also):
                _set(table, k, v)
    for key, ends in pairs.items():
        if "low" in ends:  # a range: [low, low + width]
            _set(table, key, [ends["low"], _round(ends["low"] + ends["width"])])
        else:
            _set(table, key, [ends["0"], ends["1"]])
    if scales:
        obs = config_to_table(observation)
        out: dict[str, Any] = {"preset": observation.name}
        for cls in CATEGORY_NAMES:
            if cls not in scales:
                continue
            noise = dict(obs[cls])
            for keys, what in ((NOISE_KEYS, "noise"), (OUTLIER_KEYS, "outliers")):
                for k in keys:
                    noise[k] = _round(
                        min(1.0, noise[k] * scales[cls].get(what, 1.0))
                        if k == "outlier_rate"
                        else noise[k] * scales[cls].get(what, 1.0)
                    )
            out[cls] = {k: noise[k] for k in (*NOISE_KEYS, *OUTLIER_KEYS)}
        table["observation"] = out
    return table
