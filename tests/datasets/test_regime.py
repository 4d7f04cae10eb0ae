from __future__ import annotations

import math

import numpy as np
import pytest

from tpsim.datasets.proximity import PAIR_RADIUS
from tpsim.datasets.regime import PAIRS, encounter_counts, row_speeds, traffic_regime
from tpsim.format import Tracks


def _tracks(agents: list[tuple[int, int, np.ndarray, np.ndarray]]) -> Tracks:
    """``(object_id, object_type, frames [F], xy [F, 2])`` per agent."""
    cols: dict[str, list] = {k: [] for k in ("frame", "object_id", "object_type", "x", "y")}
    for oid, otype, frames, xy in agents:
        cols["frame"] += list(frames)
        cols["object_id"] += [oid] * len(frames)
        cols["object_type"] += [otype] * len(frames)
        cols["x"] += list(xy[:, 0])
        cols["y"] += list(xy[:, 1])
    return Tracks.from_columns(
        **{k: np.array(v) for k, v in cols.items()}, length=np.ones(len(cols["frame"]))
    )


def test_row_speeds_constant_velocity_jitter_and_gaps() -> None:
    f = np.arange(10)
    moving = np.stack([3.0 * f, np.zeros(10)], axis=1)  # 3 m per frame = 6 m/s
    jitter = np.stack([np.zeros(10), 0.3 * (-1.0) ** f], axis=1) + (
        500.0,
        0.0,
    )  # 1.2 m/s step speed, standing
    gappy_f = np.array([0, 1, 5, 6])
    gappy = np.stack([2.0 * gappy_f, np.zeros(4)], axis=1) + (0.0, 900.0)  # 4 m/s across a gap
    t = _tracks(
        [
            (1, 1, f, moving),
            (2, 1, f, jitter),
            (3, 1, gappy_f, gappy),
            (4, 1, np.array([3]), np.zeros((1, 2))),
        ]
    )
    s = row_speeds(t)
    assert np.allclose(s[t.object_id == 1], 6.0)
    assert (s[t.object_id == 2] < 0.5).all()
    assert np.allclose(s[t.object_id == 3], 4.0)
    assert np.isnan(s[t.object_id == 4]).all()


def test_stopped_share_speed_and_jammed() -> None:
    f = np.arange(20)
    stand = np.zeros((20, 2))
    drive = np.stack([2.5 * f, np.full(20, 100.0)], axis=1)  # 5 m/s
    half = traffic_regime([_tracks([(1, 1, f, stand), (2, 2, f, drive)])])
    assert half.stopped_share == pytest.approx(0.5) and not half.jammed
    assert half.vehicle_moving_speed_median == pytest.approx(5.0)
    assert half.minutes == pytest.approx(20 * 0.5 / 60)
    jam = traffic_regime(
        [_tracks([(1, 1, f, stand), (2, 2, f, drive), (3, 1, f, stand + (0.0, 300.0))])]
    )
    assert jam.jammed and jam.stopped_share == pytest.approx(2 / 3)
    # pedestrians and bicycles do not enter the vehicle figures
    peds = traffic_regime([_tracks([(1, 3, f, stand)])])
    assert peds.vehicle_frames == 0 and math.isnan(peds.stopped_share) and not peds.jammed


def test_encounters_count_onsets_per_class_pair() -> None:
    r = PAIR_RADIUS[("pedestrian", "pedestrian")]
    f = np.arange(12)
    # a pedestrian walks past a standing one, turns round and passes again: two onsets
    x = np.r_[np.linspace(-20, 20, 6), np.linspace(20, -20, 6)]
    walker = np.stack([x, np.zeros(12)], axis=1)
    stander = np.zeros((12, 2)) + (0.0, r / 2)
    car_near = np.zeros((12, 2)) + (
        0.0,
        500.0,
    )  # a parked car with a pedestrian beside it, whole time
    ped_near = car_near + (PAIR_RADIUS[("vehicle", "pedestrian")] - 1.0, 0.0)
    other = np.zeros((12, 2)) + (0.0, r / 4)  # type 5 right beside the stander: never counted
    t = _tracks(
        [
            (9, 3, f, walker),
            (2, 3, f, stander),
            (1, 3, f, ped_near),
            (7, 1, f, car_near),
            (5, 5, f, other),
        ]
    )
    c = encounter_counts(t)
    assert set(c) == set(PAIRS)
    assert c["pedestrian-pedestrian"] == 2 and c["vehicle-pedestrian"] == 1
    assert sum(c.values()) == 3
    reg = traffic_regime([t])
    assert reg.encounters_per_minute["pedestrian-pedestrian"] == pytest.approx(2 / (12 * 0.5 / 60))
