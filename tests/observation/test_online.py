"""The online (causal, per-frame) observer: its processes, statistics, ids and determinism."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from tpsim.observation import ClassNoise, ObservationConfig, RecorderConfig, observation_from_spec
from tpsim.observation.layout import ar1_step, flip_step
from tpsim.observation.online import OnlineObserver


def _frame(n: int, t: int, speed: float = 0.0) -> dict:
    """``n`` cars 10 m apart along y, driving +x at ``speed`` [m/s], at frame ``t``."""
    x = np.full(n, speed * 0.5 * t)
    return {
        "keys": [f"car{i}" for i in range(n)],
        "object_type": np.ones(n, dtype=np.int64),
        "xy": np.stack([x, 10.0 * np.arange(n)], axis=1),
        "heading": np.zeros(n),
        "length": np.full(n, 4.0),
        "width": np.full(n, 2.0),
        "velocity": np.tile([speed, 0.0], (n, 1)),
    }


def _run(obs: OnlineObserver, frames: int, n: int = 50, speed: float = 0.0, recorder=None) -> list:
    return [obs.observe(**_frame(n, t, speed), recorder_xy=recorder) for t in range(frames)]


def _cfg(recorder: RecorderConfig | None = None, **noise: float) -> ObservationConfig:
    return ObservationConfig(vehicle=ClassNoise(**noise), recorder=recorder or RecorderConfig())


def test_none_reports_the_truth():
    o = OnlineObserver(observation_from_spec("none"))
    p = o.observe(**_frame(3, 0, 5.0))
    assert p.keys == (("car0", 0), ("car1", 0), ("car2", 0))
    np.testing.assert_array_equal(p.xy, _frame(3, 0, 5.0)["xy"])


def test_same_seed_same_perception_other_seed_other():
    cfg = observation_from_spec("apollo")
    a, b, c = (_run(OnlineObserver(cfg, seed), 30, 20, 8.0, np.zeros(2)) for seed in (3, 3, 4))
    for pa, pb in zip(a, b, strict=True):
        assert pa.keys == pb.keys
        np.testing.assert_array_equal(pa.xy, pb.xy)
        np.testing.assert_array_equal(pa.heading, pb.heading)
    assert any(
        not np.array_equal(pa.xy, pc.xy)
        for pa, pc in zip(a, c, strict=False)
        if len(pa.xy) == len(pc.xy)
    )
    # reset starts the same noise again
    o = OnlineObserver(cfg, 3)
    _run(o, 5, 20, 8.0, np.zeros(2))
    o.reset(3)
    again = _run(o, 30, 20, 8.0, np.zeros(2))
    np.testing.assert_array_equal(again[-1].xy, a[-1].xy)


def test_ar1_noise_has_the_stationary_spread_and_the_lag_one_correlation():
    o = OnlineObserver(_cfg(sigma_along=0.3, sigma_across=0.1, rho=0.8), 0)
    frames = _run(o, 400, 50)
    err = np.stack([f.xy - _frame(50, 0)["xy"] for f in frames])  # [T, N, 2]; heading 0: along = x
    assert abs(err[..., 0].std() - 0.3) < 0.02 and abs(err[..., 1].std() - 0.1) < 0.007
    e = err[..., 0]
    r1 = np.mean(e[1:] * e[:-1]) / np.mean(e * e)
    assert abs(r1 - 0.8) < 0.03


def test_the_processes_are_the_offline_models_steps():
    """One frame of the online AR(1) and flip chain is the offline recursion's step."""
    prev, w = np.array([0.5, -1.0]), np.array([0.2, 0.3])
    np.testing.assert_allclose(
        ar1_step(prev, np.array([0.8, 0.0]), w), [0.8 * 0.5 + 0.6 * 0.2, 0.3]
    )
    assert flip_step(np.array([True]), np.array([0.5]), np.array([1.0]), np.array([0.99]))[
        0
    ]  # full memory: stays
    assert not flip_step(np.array([False]), np.array([0.5]), np.array([1.0]), np.array([0.0]))[0]


def test_flips_misses_fragments_and_velocities():
    cfg = _cfg(flip_on=0.1, flip_off=0.1, miss_rate=0.2, fragment_rate=0.05)
    o = OnlineObserver(cfg, 1)
    frames = _run(o, 300, 40, speed=6.0)
    seen = np.mean([len(f.keys) / 40 for f in frames])
    assert abs(seen - 0.8) < 0.02
    flipped = np.concatenate([np.abs(np.abs(f.heading) - np.pi) < 1e-9 for f in frames])
    assert abs(flipped.mean() - 0.5) < 0.05
    segments = {k for f in frames for k in f.keys}
    assert len(segments) > 40 + 300 * 40 * 0.8 * 0.05 * 0.7  # fragments continue under new keys
    assert all(k[0].startswith("car") for k in segments)  # the true key stays recoverable
    # a tracker's velocity: exact for a key seen in consecutive frames (no position noise), 0 when
    # new
    last = {}
    for t, f in enumerate(frames):
        for k, v in zip(f.keys, f.velocity, strict=True):
            if k in last and last[k] == t - 1:
                np.testing.assert_allclose(v, [6.0, 0.0], atol=1e-9)
            elif k not in last:
                np.testing.assert_array_equal(v, [0.0, 0.0])
            last[k] = t


def test_range_and_reidentification_after_a_long_gap():
    rec = RecorderConfig(mode="moving", range=25.0, reid_after=3.0)
    o = OnlineObserver(replace(_cfg(rec, sigma_along=0.01), level=1.0), 0)
    near = o.observe(**_frame(5, 0), recorder_xy=np.zeros(2))
    assert [k for k, _ in near.keys] == [
        "car0",
        "car1",
        "car2",
    ]  # 0, 10, 20 m; 30 and 40 m out of range
    for _ in range(5):  # the ego drives away: car0 out of range for 5 frames
        o.observe(**_frame(5, 0), recorder_xy=np.array([0.0, 60.0]))
    back = o.observe(**_frame(5, 0), recorder_xy=np.zeros(2))
    assert ("car0", 1) in back.keys  # unseen for longer than reid_after: a new key
