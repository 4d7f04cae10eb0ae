"""The observation model on hand-made tracks: statistics, recorder, ids, determinism."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from tpsim.format import Tracks, read_tracks, write_tracks
from tpsim.observation import (
    ClassNoise,
    ObservationConfig,
    RecorderConfig,
    observation_from_spec,
    observe,
    observe_with_truth,
)


def _lines(
    n_agents: int, n_frames: int, *, speed: float = 0.0, heading: float = 0.0, otype: int = 1
) -> Tracks:
    """``n_agents`` agents 10 m apart driving at ``speed`` [m/s] along ``heading`` for
    ``n_frames``."""
    f, i = np.meshgrid(np.arange(n_frames), np.arange(1, n_agents + 1), indexing="ij")
    f, i = f.ravel(), i.ravel()
    d = speed * f * 0.5
    return Tracks.from_columns(
        frame=f,
        object_id=i,
        object_type=np.full(len(f), otype),
        x=d * np.cos(heading),
        y=10.0 * i + d * np.sin(heading),
        z=np.zeros(len(f)),
        length=np.full(len(f), 4.0),
        width=np.full(len(f), 2.0),
        height=np.full(len(f), 1.5),
        heading=np.full(len(f), heading),
    )


def _config(**noise: float) -> ObservationConfig:
    return ObservationConfig(vehicle=ClassNoise(**noise), pedestrian=ClassNoise(**noise))


def test_none_is_the_identity():
    t = _lines(3, 10, speed=5.0)
    assert observe(t, observation_from_spec("none"), 0) is t
    assert observe(t, observation_from_spec("apollo*0"), 0) is t
    obs = observe_with_truth(t, observation_from_spec("none"), 0)
    assert obs.id_map == {1: 1, 2: 2, 3: 3}


def test_ar1_noise_along_and_across_the_heading():
    t = _lines(400, 60, heading=np.pi / 2)  # standing, heading +y: along = y, across = x
    obs = observe_with_truth(t, _config(sigma_along=0.3, sigma_across=0.1, rho=0.8), 7)
    ex, ey = obs.tracks.x - obs.truth.x, obs.tracks.y - obs.truth.y
    assert np.std(ey) == pytest.approx(0.3, rel=0.05)
    assert np.std(ex) == pytest.approx(0.1, rel=0.05)
    ey = ey.reshape(60, 400)  # rows sorted by (frame, id)
    lag1 = np.corrcoef(ey[1:].ravel(), ey[:-1].ravel())[0, 1]
    assert lag1 == pytest.approx(0.8, abs=0.03)
    assert np.array_equal(obs.tracks.object_id, obs.truth.object_id)  # no fragmentation asked


def test_time_jitter_grows_with_speed_along_the_motion():
    cfg = _config(time_jitter=0.1)
    for speed in (2.0, 8.0):
        obs = observe_with_truth(_lines(200, 30, speed=speed), cfg, 3)
        ex, ey = obs.tracks.x - obs.truth.x, obs.tracks.y - obs.truth.y
        assert np.std(ex) == pytest.approx(speed * 0.1, rel=0.08)
        assert np.abs(ey).max() < 1e-9


def test_heading_flips_follow_the_markov_chain_and_size_jitter():
    t = _lines(300, 80)
    obs = observe_with_truth(t, _config(flip_on=0.05, flip_off=0.15, size_sigma=0.1), 1)
    flipped = np.abs(np.cos(obs.tracks.heading) + 1) < 1e-9
    assert flipped.mean() == pytest.approx(0.25, abs=0.03)  # stationary share on / (on + off)
    f = flipped.reshape(80, 300)
    stay = (f[1:] & f[:-1]).sum() / f[:-1].sum()
    assert stay == pytest.approx(0.85, abs=0.03)
    assert np.std(obs.tracks.length / 4.0) == pytest.approx(0.1, rel=0.1)


def test_fragments_and_misses_keep_the_truth_mapping():
    t = _lines(50, 40, speed=3.0)
    cfg = replace(
        _config(fragment_rate=0.1, miss_rate=0.1, sigma_along=0.2),
        recorder=RecorderConfig(reid_after=1.0),
    )
    obs = observe_with_truth(t, cfg, 5)
    assert len(obs.tracks) == pytest.approx(0.9 * len(t), rel=0.05)
    assert len(obs.id_map) > 50 * (1 + 39 * 0.1) * 0.8  # cuts plus re-ids after misses
    true_of = np.array([obs.id_map[i] for i in obs.tracks.object_id])
    assert np.array_equal(true_of, obs.truth.object_id)
    assert min(obs.id_map) == 1 and min(k for k in obs.id_map if obs.id_map[k] != k) > 50
    # truth rows are the input's rows
    key = {
        (int(f), int(i)): (x, y) for f, i, x, y in zip(t.frame, t.object_id, t.x, t.y, strict=True)
    }
    assert all(
        key[(int(f), int(i))] == (x, y)
        for f, i, x, y in zip(
            obs.truth.frame, obs.truth.object_id, obs.truth.x, obs.truth.y, strict=True
        )
    )
    # each observed id is one contiguous stretch of one true track
    for oid in np.unique(obs.tracks.object_id)[:20]:
        assert len(np.unique(obs.truth.object_id[obs.tracks.object_id == oid])) == 1


def test_fixed_recorder_range_and_occlusion():
    # recorder at the origin; a truck at 10 m on +x hides a pedestrian at 20 m behind it,
    # not one at 20 m on +y; an agent at 80 m is out of range
    rows = [
        (1, 2, 10.0, 0.0, 12.0, 2.5),
        (2, 3, 20.0, 0.0, 0.5, 0.5),
        (3, 3, 0.0, 20.0, 0.5, 0.5),
        (4, 1, 80.0, 0.0, 4.0, 2.0),
    ]
    t = Tracks.from_columns(
        frame=np.zeros(4),
        object_id=[r[0] for r in rows],
        object_type=[r[1] for r in rows],
        x=[r[2] for r in rows],
        y=[r[3] for r in rows],
        z=np.zeros(4),
        length=[r[4] for r in rows],
        width=[r[5] for r in rows],
        height=np.ones(4),
        heading=np.full(4, np.pi / 2),
    )
    rec = RecorderConfig(mode="fixed", range=60.0, position=(0.0, 0.0))
    seen = observe(t, ObservationConfig(recorder=rec), 0).object_id.tolist()
    assert seen == [1, 2, 3]
    seen = observe(
        t, ObservationConfig(recorder=replace(rec, occlusion=True)), 0
    ).object_id.tolist()
    assert seen == [1, 3]


def test_moving_recorder_rides_a_vehicle_and_drops_it():
    t = _lines(6, 40, speed=5.0)  # agents 10 m apart side by side, all present throughout
    rec = RecorderConfig(mode="moving", range=25.0)
    egos = set()
    for seed in range(6):
        obs = observe_with_truth(t, ObservationConfig(recorder=rec), seed)
        ids = set(obs.id_map.values())
        # seen = exactly the agents within 25 m (two neighbours each side) of one ego, not the ego
        (e,) = [e for e in range(1, 7) if ids == {j for j in range(1, 7) if 0 < abs(j - e) <= 2}]
        assert len(obs.tracks) == 40 * len(ids)
        egos.add(e)
    assert len(egos) > 1  # the ride is drawn from the generator


def test_moving_recorder_prefers_a_driving_car_and_changes_after_a_ride():
    driving = _lines(2, 40, speed=8.0)  # ids 1, 2 drive
    parked = Tracks.from_columns(
        **{**_lines(1, 40).columns(), "object_id": np.full(40, 3), "y": np.full(40, 15.0)}
    )
    t = Tracks.concat([driving, parked])
    for seed in range(5):  # the parked car (id 3) never carries the recorder
        obs = observe_with_truth(t, ObservationConfig(recorder=RecorderConfig(mode="moving")), seed)
        assert 3 in obs.id_map.values() and len(set(obs.id_map.values())) == 2
    rides = [
        observe_with_truth(
            t, ObservationConfig(recorder=RecorderConfig(mode="moving", ride=5.0)), s
        )
        for s in range(3)
    ]
    # with 5-frame rides both drivers carry it in turn: every true id is missing in some frames
    for obs in rides:
        per_id = {i: int((obs.truth.object_id == i).sum()) for i in (1, 2, 3)}
        assert (
            per_id[3] == 40
            and 0 < per_id[1] < 40
            and 0 < per_id[2] < 40
            and per_id[1] + per_id[2] == 40
        )


def test_same_seed_same_bytes(tmp_path: Path):
    t = _lines(20, 30, speed=6.0)
    cfg = observation_from_spec("apollo*2")
    write_tracks(observe(t, cfg, 11), tmp_path / "a.txt")
    write_tracks(observe(t, cfg, 11), tmp_path / "b.txt")
    write_tracks(observe(t, cfg, 12), tmp_path / "c.txt")
    assert (tmp_path / "a.txt").read_bytes() == (tmp_path / "b.txt").read_bytes()
    assert (tmp_path / "a.txt").read_bytes() != (tmp_path / "c.txt").read_bytes()
    assert len(read_tracks(tmp_path / "a.txt")) > 0


def test_five_column_tracks_stay_five_column():
    t = Tracks.from_columns(
        frame=np.arange(10),
        object_id=np.ones(10),
        object_type=np.full(10, 3),
        x=np.arange(10) * 0.7,
        y=np.zeros(10),
    )
    obs = observe(t, _config(sigma_along=0.1, sigma_across=0.1), 0)
    assert not obs.has_box and len(obs) == 10 and not np.allclose(obs.y, 0)
