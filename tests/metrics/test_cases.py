from __future__ import annotations

import math

import numpy as np
import pytest

from tpsim.datasets.windows import cut_windows
from tpsim.format.tracks import Tracks
from tpsim.metrics.cases import mine_cases, select_cases
from tpsim.metrics.query import parse_where
from tpsim.models.predictors.registry import make_predictor


def scene_tracks(turn_bike: bool = True) -> Tracks:
    """10 frames: a car at 10 m/s along +x, a pedestrian standing at (0, 3), a bicycle at 4 m/s
    that turns from +x to +y after the 4th frame."""
    rows = []
    for f in range(10):
        rows.append((f, 1, 1, 5.0 * f, 0.0))
        rows.append((f, 2, 3, 0.0, 3.0))
        if f < 4 or not turn_bike:
            rows.append((f, 3, 4, 2.0 * f, -10.0))
        else:
            rows.append((f, 3, 4, 6.0, -10.0 + 2.0 * (f - 3)))
    a = np.array(rows)
    return Tracks.from_columns(
        frame=a[:, 0],
        object_id=a[:, 1],
        object_type=a[:, 2],
        x=a[:, 3],
        y=a[:, 4],
        length=np.full(len(a), 2.0),
        source="scene_0_frame.txt",
    )


def mined(versus: str | None = None):  # noqa: ANN201
    windows = cut_windows(scene_tracks(), 4, 6)
    models = ["cv", "still"]
    preds = {m: make_predictor(m).predict_batch([w.scene() for w in windows], 6) for m in models}
    return mine_cases(windows, preds, versus=versus)


def test_rows_hold_each_agents_errors_and_situation() -> None:
    cases = {c.row["agent"]: c.row for c in mined()}
    car, ped, bike = cases[1], cases[2], cases[3]
    assert car["class"] == "vehicle" and ped["class"] == "pedestrian" and bike["class"] == "bicycle"
    assert car["ade_cv"] == pytest.approx(0.0, abs=1e-9)
    # CV keeps going +x while the bicycle goes +y: errors 2k*sqrt(2) at steps k = 1..6
    assert bike["ade_cv"] == pytest.approx(7 * math.sqrt(2))
    assert bike["fde_cv"] == pytest.approx(12 * math.sqrt(2))
    assert bike["ade"] == bike["ade_cv"]  # the first model's alias
    # speed and heading change as the error strata define them: net displacement over 4.5 s
    assert car["speed"] == pytest.approx(10.0) and bike["speed"] == pytest.approx(
        math.hypot(6, 12) / 4.5
    )
    assert bike["heading_change"] == pytest.approx(90.0) and car["heading_change"] == pytest.approx(
        0.0
    )
    assert ped["heading_change"] == 0.0 and ped["speed"] == 0.0  # standing: no direction
    assert ped["stratum"].startswith("stopped+straight+") and bike["stratum"].startswith(
        "moving+turning+"
    )
    assert ped["nn"] == pytest.approx(
        math.hypot(6.0, 13.0)
    )  # the bicycle at (6, -10) at the last observed frame
    assert car["nn"] == pytest.approx(math.hypot(9.0, 10.0))  # car (15, 0) to bicycle (6, -10)
    assert car["ade_still"] == pytest.approx(np.mean(5.0 * np.arange(1, 7)))
    assert (
        car["travel"] == pytest.approx(30.0)
        and car["travel_cv"] == pytest.approx(30.0)
        and car["travel_still"] == 0.0
    )
    assert bike["travel"] == pytest.approx(12.0) and bike["travel_cv"] == pytest.approx(12.0)


def test_selection_ranks_filters_and_compares() -> None:
    cases = mined(versus="still")
    # cv's ADE: bicycle 9.9 m, car and pedestrian 0 (ties by agent id)
    assert [c.row["agent"] for c in select_cases(cases)] == [3, 1, 2]
    # cv minus still: bicycle 9.9 - 7 m, pedestrian 0, car 0 - 17.5 m
    assert [c.row["agent"] for c in select_cases(cases, key="delta_ade")] == [3, 2, 1]
    assert cases[0].row["delta_ade"] == pytest.approx(-17.5)
    assert [c.row["agent"] for c in select_cases(cases, category="pedestrian")] == [2]
    assert [
        c.row["agent"] for c in select_cases(cases, where=parse_where("speed > 5", ["speed"]))
    ] == [1]
    assert len(select_cases(cases, worst=1)) == 1
    assert [c.row["agent"] for c in select_cases(cases, stratum="turning")] == [3]
    assert [c.row["agent"] for c in select_cases(cases, stratum="stopped")] == [2]
    assert len(select_cases(cases, stratum="all")) == 3
