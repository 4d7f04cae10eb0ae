"""Behaviour calibration: the profile distance, the search spaces' overlays, and a tiny search that
improves on its start point and gives the same fit for the same seed."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tpsim.calibration.profile import MISSING, distance, profile
from tpsim.calibration.report import render
from tpsim.calibration.search import Budget, calibrate_behaviour, run_trial, trial_profile
from tpsim.calibration.space import SPACES, Param, overlay_table, start_point
from tpsim.format.tracks import FRAME_DT, Tracks
from tpsim.observation import observation_from_spec
from tpsim.simulators.scenario import resolve_scenario
from tpsim.toml_writer import to_toml

TINY = """simulator = "sumo"
network = "crossroad"
warmup = 30.0
log_radius = 60.0
"""


def _walk(speed: float, n: int = 60, otype: int = 3, oid: int = 1) -> Tracks:
    t = np.arange(n) * FRAME_DT
    z = np.zeros(n)
    return Tracks.from_columns(
        frame=np.arange(n),
        object_id=np.full(n, oid),
        object_type=np.full(n, otype),
        x=speed * t + 0.05 * np.sin(t),
        y=z,
        z=z,
        length=z + 0.5,
        width=z + 0.5,
        height=z + 1.7,
        heading=z,
    )


def test_distance_is_zero_to_itself_and_counts_what_is_missing() -> None:
    a = profile([_walk(1.3), _walk(4.0, otype=4, oid=2)])
    d, parts = distance(a, a)
    assert d == 0.0 and parts["pedestrian"]["speed"] == 0.0
    faster = profile([_walk(2.6), _walk(4.0, otype=4, oid=2)])
    assert distance(faster, a)[1]["pedestrian"]["speed"] == pytest.approx(
        np.log(2.8 / 1.5), rel=0.02
    )
    no_bikes = profile([_walk(1.3)])
    assert (
        distance(no_bikes, a)[1]["bicycle"]["speed"] == MISSING
    )  # the real data has bicycles, this has none
    assert (
        distance(a, no_bikes)[1]["bicycle"]["speed"] == 0.0
    )  # the reference has none: nothing to match
    stopped = profile([_walk(0.0), _walk(4.0, otype=4, oid=2)])
    assert stopped.stop["pedestrian"] == 1.0 and a.stop["pedestrian"] == 0.0


def _path(x: np.ndarray, y: np.ndarray, otype: int = 3, oid: int = 1) -> Tracks:
    n = len(x)
    z = np.zeros(n)
    return Tracks.from_columns(
        frame=np.arange(n),
        object_id=np.full(n, oid),
        object_type=np.full(n, otype),
        x=x,
        y=y,
        z=z,
        length=z + 0.5,
        width=z + 0.5,
        height=z + 1.7,
        heading=z,
    )


def test_window_features_see_what_the_discriminator_sees() -> None:
    """A dead-straight walker at one speed neither varies nor bends; a weaving one bends, a
    surging one varies; a standing one has slow windows and none of the moving features."""
    t = np.arange(80) * FRAME_DT
    straight = profile([_path(1.3 * t, 0 * t)])
    weaving = profile([_path(1.3 * t, 0.4 * np.sin(1.5 * t))])
    surging = profile([_path(1.3 * t + 0.3 * np.sin(2.0 * t), 0 * t)])
    standing = profile([_path(0 * t, 0 * t)])
    assert straight.median("pedestrian", "win_speed") == pytest.approx(1.3, rel=1e-6)
    assert straight.median("pedestrian", "win_bend") < 1e-9
    assert straight.median("pedestrian", "win_cv") < 1e-9
    assert weaving.median("pedestrian", "win_bend") > 0.01
    assert surging.median("pedestrian", "win_cv") > 0.1
    assert surging.median("pedestrian", "win_bend") < 1e-9
    assert standing.median("pedestrian", "win_speed") == 0.0
    assert standing.quantiles["pedestrian"]["win_bend"] is None  # no moving window
    d = distance(weaving, straight)[1]["pedestrian"]
    assert d["win_bend"] > 1.0 and d["speed"] < 0.05


def test_the_slope_of_the_structure_function_separates_noise_from_manoeuvring() -> None:
    """White position noise: flat over the lags (slope ~0); a steady acceleration: |D2_L| grows
    as L^2, its square as L^4 (slope 4); and the distance counts the difference."""
    rng = np.random.default_rng(0)
    t = np.arange(400) * FRAME_DT
    noisy = profile([_path(5.0 * t + rng.normal(0, 0.1, len(t)), rng.normal(0, 0.1, len(t)), 1)])
    curving = profile([_path(20.0 * np.cos(0.15 * t), 20.0 * np.sin(0.15 * t), 1)])
    assert abs(noisy.slope("vehicle")) < 0.3
    assert curving.slope("vehicle") == pytest.approx(4.0, abs=0.1)
    assert distance(noisy, curving)[1]["vehicle"]["sf_slope"] == pytest.approx(
        abs(noisy.slope("vehicle") - 4.0) / 0.5, rel=0.05
    )


def test_seeds_of_the_search_and_of_the_check_never_meet() -> None:
    b = Budget(seed=0, runs=3)
    assert b.search_seeds == (1, 11, 21) and b.check_seeds == (2, 12, 22)
    assert Budget(seed=5).search_seeds == (6,) and Budget(seed=5).check_seeds == (7,)
    assert not set(b.search_seeds) & set(b.check_seeds)


def test_a_trial_pools_its_seeds(tmp_path: Path) -> None:
    scen = tmp_path / "tiny.toml"
    scen.write_text(TINY)
    one, _ = trial_profile(str(scen), None, (7,), minutes=0.5, observation="apollo", draws=1)
    two, _ = trial_profile(str(scen), None, (7, 17), minutes=0.5, observation="apollo", draws=1)
    other, _ = trial_profile(str(scen), None, (17,), minutes=0.5, observation="apollo", draws=1)
    for cls in ("vehicle", "pedestrian"):
        assert two.rows[cls] == one.rows[cls] + other.rows[cls] > one.rows[cls]


@pytest.mark.parametrize("scenario", ["crossroad", "hw-intersection"])
def test_every_corner_of_the_space_is_a_valid_overlay(scenario: str, tmp_path: Path) -> None:
    simulator = resolve_scenario(scenario, duration=10.0).simulator
    space = SPACES[simulator]
    obs = observation_from_spec("apollo")
    corners = {
        "start": start_point(space),
        "low": {p.key: p.choices[0] if p.choices else p.lo for p in space},
        "high": {p.key: p.choices[-1] if p.choices else p.hi for p in space},
    }
    for name, point in corners.items():
        path = tmp_path / f"{name}.toml"
        table = overlay_table(space, point, simulator, obs, scenario)
        path.write_text(to_toml(table))
        scen = resolve_scenario(
            scenario, duration=10.0, behaviour=path, observation="apollo"
        )  # bounds are the backend's
        assert scen.behaviour == str(path)
    start = overlay_table(space, start_point(space), simulator, obs)
    for cls in ("vehicle", "pedestrian", "bicycle"):  # scale 1 keeps the preset's noise
        assert start["observation"][cls]["sigma_along"] == pytest.approx(
            getattr(obs, cls).sigma_along, rel=1e-4
        )


SPACE = (
    Param("vtypes.car.sigma", 0.0, 1.0, 0.5),
    Param("vtypes.car.sigma_step", 0.1, 3.0, 0.1, log=True),
    Param("signals.program", choices=("static", "actuated"), start="static"),
)


def test_a_tiny_search_improves_and_is_deterministic(tmp_path: Path) -> None:
    scen = tmp_path / "tiny.toml"
    scen.write_text(TINY)
    # the "real" data: the same scenario with drivers who hold their dawdling for 1.5 s, observed
    target = {
        "simulator": "sumo",
        "vtypes": {"car": {"sigma": 0.9, "sigma_step": 1.5}},
        "signals": {"program": "actuated"},
    }
    real, _ = run_trial(str(scen), target, seed=7, minutes=1.0, observation="apollo", draws=1)
    budget = Budget(trials=5, seed=3, minutes=0.5, workers=2, draws=1)
    fits = [calibrate_behaviour(real, str(scen), budget=budget, space=SPACE) for _ in range(2)]
    a, b = fits
    assert a.losses == b.losses and a.point == b.point and a.table == b.table  # same seed, same fit
    assert len(a.losses) == 6 and a.losses[0] == a.start.loss
    assert a.best.profile.rows["vehicle"] > 0
    assert a.best.loss < a.start.loss  # better than where it started
    assert a.table["simulator"] == "sumo" and a.table["scenario"] == "tiny"
    assert (
        set(a.table) >= {"vtypes", "signals"} and "observation" not in a.table
    )  # the space scales no noise
    # the written overlay: a header saying how it was made, and a file generate accepts
    text = render(a, "tpsim calibrate --behaviour REAL ...")
    assert (
        text.startswith("# Behaviour overlay for tiny (sumo)")
        and "# command: tpsim calibrate --behaviour REAL" in text
    )
    path = tmp_path / "fitted.toml"
    path.write_text(text)
    scen_fitted = resolve_scenario(scen, duration=10.0, behaviour=path)
    assert scen_fitted.config[0].vtypes["car"].sigma == a.table["vtypes"]["car"]["sigma"]
