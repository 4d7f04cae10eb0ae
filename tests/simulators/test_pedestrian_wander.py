"""highway-env pedestrians wandering off their route (``pedestrian_wander``), on a hand-made
route."""

from __future__ import annotations

import numpy as np
import pytest

from tpsim.simulators.highway.pedestrian import Pedestrian, PedestrianRoute, Wander

DT = 0.1  # [s] highway-env's integration step at simulation_frequency 10


def _walk(wander: Wander | None, seed: int = 0, steps: int = 300) -> np.ndarray:
    """Positions [steps, 2] of a walker at 1.4 m/s on a 60 m straight route along x, then north."""
    route = PedestrianRoute(np.array([[0.0, 0.0], [40.0, 0.0], [40.0, -20.0]]), {})
    p = Pedestrian(None, route, 1.4, wander=wander, rng=np.random.default_rng(seed))  # type: ignore[arg-type]
    out = []
    for _ in range(steps):
        p.step(DT)
        out.append(np.array(p.position, dtype=float))
    return np.array(out)


def test_no_wander_walks_the_route_exactly() -> None:
    a = _walk(None)
    b = _walk(Wander(sigma=0.0))
    np.testing.assert_array_equal(a, b)
    first = a[: int(40 / 1.4 / DT) - 1]
    assert np.all(first[:, 1] == 0.0)  # on the first leg y stays 0


def test_wander_drifts_off_the_route_within_bounds_and_reaches_the_end() -> None:
    w = Wander(sigma=0.35, tau=3.0, max_offset=1.0)
    a = _walk(w, seed=1, steps=600)
    leg = a[: int(38 / 1.4 / DT)]  # clear of the corner
    lateral = np.abs(leg[:, 1])
    assert lateral.max() > 0.1  # it does wander (the test is not vacuous)
    assert lateral.max() <= 1.0 + 1e-9
    # heading changes between 0.5 s frames, as the realism report measures them
    frames = leg[::5]
    d = np.diff(frames, axis=0)
    turn = np.abs(np.diff(np.unwrap(np.arctan2(d[:, 1], d[:, 0]))))
    assert np.median(turn) > 0.01
    # it still reaches the end of its route, within the offset bound
    assert np.linalg.norm(a[-1] - np.array([40.0, -20.0])) < 1.0
    np.testing.assert_array_equal(a, _walk(w, seed=1, steps=600))  # same seed, same path
    assert not np.array_equal(a, _walk(w, seed=2, steps=600))


def test_wander_needs_a_generator() -> None:
    route = PedestrianRoute(np.array([[0.0, 0.0], [10.0, 0.0]]), {})
    with pytest.raises(ValueError, match="random generator"):
        Pedestrian(None, route, 1.4, wander=Wander(sigma=0.2))  # type: ignore[arg-type]


@pytest.mark.parametrize("value", [[-0.1, 2.0], [0.3, 0.0], [2.0, 2.0], [0.3], [float("nan"), 2.0]])
def test_bad_pedestrian_wander_is_an_error_naming_the_key(value: list) -> None:
    from tpsim.errors import TpsimError
    from tpsim.simulators.highway.scenario_envs import resolve_config

    with pytest.raises(TpsimError, match="pedestrian_wander"):
        resolve_config({"pedestrian_wander": value}, "hw-intersection")
    assert resolve_config({}, "hw-intersection")["pedestrian_wander"] == [
        0.0,
        2.0,
    ]  # off by default


def test_a_pausing_walker_stands_once_then_walks_on() -> None:
    route = PedestrianRoute(np.array([[0.0, 0.0], [40.0, 0.0]]), {})
    p = Pedestrian(None, route, 1.4, pause=(10.0, 5.0))  # type: ignore[arg-type]
    xs = []
    for _ in range(400):
        p.step(DT)
        xs.append(float(p.position[0]))
    xs = np.array(xs)
    still = np.flatnonzero((np.diff(xs) == 0.0) & (xs[1:] < 40.0))  # (it stands at the end too)
    assert len(still) == pytest.approx(5.0 / DT, abs=2)  # 5 s standing, once
    assert xs[still[0]] == pytest.approx(10.0, abs=0.2) and p.finished
