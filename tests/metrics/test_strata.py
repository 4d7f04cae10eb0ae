from __future__ import annotations

import math

import numpy as np
import pytest

from tpsim.datasets import cut_windows
from tpsim.datasets.proximity import PAIR_RADIUS, default_radius, pair_name
from tpsim.datasets.windows import Window
from tpsim.format import Tracks
from tpsim.metrics import STRATA, StrataMetric, evaluate_windows, strata_errors, window_strata
from tpsim.metrics.strata import STOPPED_SPEED, TURNING_ANGLE
from tpsim.models import make_predictor

OBS, PRED = 4, 6
T = OBS + PRED


def _window(
    paths: list[np.ndarray], types: list[int], present: list[np.ndarray] | None = None
) -> Window:
    """A window of agents with positions ``[T, 2]`` each (NaN rows where ``present`` is False)."""
    pos = np.stack([np.asarray(p, dtype=float) for p in paths])
    pres = np.ones(pos.shape[:2], dtype=bool) if present is None else np.stack(present)
    pos[~pres] = np.nan
    otype = np.asarray(types)
    return Window(
        source="made.txt",
        start_frame=0,
        obs=OBS,
        pred=PRED,
        object_id=np.arange(len(paths)),
        object_type=otype,
        positions=pos,
        heading=np.full(pres.shape, np.nan),
        present=pres,
        scored=pres.all(axis=1) & np.isin(otype, [1, 2, 3, 4]),
        extent=100.0,
    )


def _line(v: tuple[float, float], start: tuple[float, float] = (0.0, 0.0)) -> np.ndarray:
    """``[T, 2]``: constant velocity ``v`` [m/frame] from ``start``."""
    return np.asarray(start) + np.arange(T)[:, None] * np.asarray(v)


def _far(k: int) -> tuple[float, float]:
    return (1000.0 * (k + 1), 0.0)  # far apart: no interaction


def test_stopped_uses_net_displacement_not_jitter() -> None:
    jitter = np.zeros((T, 2)) + _far(0)
    jitter[:, 1] = 0.2 * (-1) ** np.arange(T)  # 0.4 m steps = 0.8 m/s step speed, but standing
    w = _window([jitter, _line((0.5, 0.0), _far(1)), _line((0.22, 0.0), _far(2))], [1, 1, 1])
    s = window_strata(w)
    assert s.stopped.tolist() == [True, False, True]
    assert s.speed[1] == pytest.approx(1.0)  # 0.5 m per 0.5 s frame
    # the threshold is a parameter: a lower one makes the slow car move
    assert window_strata(w, stopped_speed=0.4).stopped.tolist() == [True, False, False]
    assert STOPPED_SPEED == 0.5


def test_turning_compares_observed_and_future_direction() -> None:
    turn = np.zeros((T, 2))
    turn[:OBS] = _line((1.0, 0.0))[:OBS]  # east while observed, then north
    turn[OBS:] = turn[OBS - 1] + np.arange(1, PRED + 1)[:, None] * np.array([0.0, 1.0])
    slight = np.zeros((T, 2))
    a = 0.5 * TURNING_ANGLE
    slight[:OBS] = _line((1.0, 0.0))[:OBS]
    slight[OBS:] = slight[OBS - 1] + np.arange(1, PRED + 1)[:, None] * np.array(
        [math.cos(a), math.sin(a)]
    )
    start = np.zeros((T, 2))
    start[OBS:] = np.arange(1, PRED + 1)[:, None] * np.array([0.0, 1.5])  # waits, then drives off
    paths = [turn + _far(0), slight + _far(1), start + _far(2), _line((1.0, 1.0), _far(3))]
    s = window_strata(_window(paths, [1, 1, 1, 4]))
    assert s.heading_change[0] == pytest.approx(math.pi / 2)
    assert s.heading_change[1] == pytest.approx(a)
    assert s.heading_change[2] == 0.0  # no observed direction: straight, not a turn
    assert s.heading_change[3] == pytest.approx(0.0, abs=1e-12)
    assert s.turning.tolist() == [True, False, False, False]
    assert s.stopped.tolist() == [False, False, False, False]


def test_interacting_uses_the_class_pair_radius() -> None:
    r_pp, r_vp = PAIR_RADIUS[("pedestrian", "pedestrian")], PAIR_RADIUS[("vehicle", "pedestrian")]
    ped = _line((0.0, 0.0))
    paths = [
        ped,
        ped + (r_pp - 0.5, 0.0),  # two pedestrians just inside their radius
        ped + (0.0, 500.0),
        ped + (r_pp + 0.5, 500.0),  # two just outside it
        ped + (0.0, 900.0),
        ped + (r_vp - 0.5, 900.0),  # a pedestrian and a car inside theirs
    ]
    s = window_strata(_window(paths, [3, 3, 3, 3, 3, 1]))
    assert s.interacting.tolist() == [True, True, False, False, True, True]
    assert s.proximity[0] == pytest.approx((r_pp - 0.5) / r_pp)
    # the same two pedestrians 6 m apart are within a car's (larger) radius
    s2 = window_strata(_window(paths[2:4], [1, 3]))
    assert s2.interacting.tolist() == [True, True]
    r = default_radius()
    assert np.array_equal(r, r.T) and pair_name(1, 0) == pair_name(0, 1) == "vehicle-pedestrian"


def test_unscored_context_counts_only_where_present() -> None:
    car = _line((1.0, 0.0))
    near_late = car + (0.0, 3.0)  # 3 m beside the car, but only in the last two frames
    near_absent = car + (0.0, 3.0)
    pres_late = np.zeros(T, dtype=bool)
    pres_late[-2:] = True
    s = window_strata(_window([car, near_late], [1, 5], [np.ones(T, dtype=bool), pres_late]))
    assert s.interacting.tolist() == [True] and len(s.speed) == 1  # the context agent is not scored
    # the same agent with no frame in common: NaN positions never count as near
    gone = np.zeros(T, dtype=bool)
    w = _window([car, near_absent], [1, 5], [np.ones(T, dtype=bool), gone])
    assert window_strata(w).interacting.tolist() == [False]
    assert window_strata(w).proximity[0] == math.inf


def _scene_tracks() -> Tracks:
    """A parked car, a moving car, a pedestrian walking beside the parked car, over 20 frames."""
    f = np.arange(20)
    n = len(f)
    rows = dict(
        frame=np.r_[f, f, f],
        object_id=np.r_[np.full(n, 1), np.full(n, 2), np.full(n, 3)],
        object_type=np.r_[np.full(n, 1), np.full(n, 1), np.full(n, 3)],
        x=np.r_[np.zeros(n), 5.0 * f, 0.5 * f],
        y=np.r_[np.zeros(n), np.full(n, 200.0), np.full(n, 2.0)],
    )
    return Tracks.from_columns(**rows, length=np.ones(3 * n), source="scene.txt")


def test_strata_errors_split_the_overall_metric() -> None:
    ws = cut_windows(_scene_tracks(), OBS, PRED)
    preds: list = []
    overall = evaluate_windows(make_predictor("still"), ws, predictions=preds)
    res = strata_errors(ws, [p.mean for p in preds], PRED)
    assert set(res) == set(STRATA)
    for g in ("vehicle", "pedestrian", "total"):
        assert res["all"][g]["ade"] == pytest.approx(overall.groups[g]["ade"])
        for a, b in (("moving", "stopped"), ("straight", "turning"), ("interacting", "free")):
            assert res[a][g]["count"] + res[b][g]["count"] == res["all"][g]["count"]
    # still is exact on the parked car and wrong on the moving one (5 m per frame)
    assert res["stopped"]["vehicle"]["ade"] == 0.0 and res["stopped"]["vehicle"]["count"] == len(ws)
    assert res["moving"]["vehicle"]["ade"] == pytest.approx(5.0 * np.arange(1, PRED + 1).mean())
    # the pedestrian walks 2 m beside the parked car: interacting with it, and the car with it
    assert res["interacting"]["pedestrian"]["count"] == len(ws)
    assert res["interacting"]["vehicle"]["count"] == len(ws) and res["free"]["vehicle"][
        "count"
    ] == len(ws)
    assert math.isnan(res["turning"]["total"]["ade"]) and res["turning"]["total"]["count"] == 0


def test_streaming_equals_one_shot() -> None:
    ws = cut_windows(_scene_tracks(), OBS, PRED)
    preds: list = []
    evaluate_windows(make_predictor("cv"), ws, predictions=preds)
    one = strata_errors(ws, [p.mean for p in preds], PRED)
    m = StrataMetric(PRED)
    for w, p in zip(ws[::-1], preds[::-1], strict=True):
        m.update(w, p.mean)
    two = m.compute()
    for name in STRATA:
        for g in one[name]:
            assert one[name][g]["count"] == two[name][g]["count"]
            assert one[name][g]["ade"] == pytest.approx(two[name][g]["ade"], nan_ok=True)
