"""The ladder's statistics (Spearman, paired bootstrap), consistency and WSADE, and a chunked cell
round trip."""

from __future__ import annotations

import numpy as np
import pytest

from tpsim.planning.ladder import (
    assemble,
    cell_json,
    chunks,
    paired_difference,
    ranks,
    read_cell,
    spearman,
)
from tpsim.planning.loop_ade import ForecastConsistency, weighted_ade


def test_ranks_and_spearman():
    np.testing.assert_array_equal(ranks([3.0, 1.0, 2.0, 2.0]), [4.0, 1.0, 2.5, 2.5])
    assert spearman([1, 2, 3, 4], [10, 20, 30, 40]) == pytest.approx(1.0)
    assert spearman([1, 2, 3, 4], [4, 3, 2, 1]) == pytest.approx(-1.0)
    assert np.isnan(spearman([1, 2, 3], [5, 5, 5]))


def test_paired_difference_sees_a_small_consistent_shift():
    rng = np.random.default_rng(0)
    a = rng.normal(size=300)
    m, lo, hi = paired_difference(a + 0.1, a, np.random.default_rng(1))
    assert m == pytest.approx(0.1) and lo == pytest.approx(0.1) and hi == pytest.approx(0.1)
    m, lo, hi = paired_difference(a, rng.normal(size=300), np.random.default_rng(1))
    assert lo < 0 < hi


def test_forecast_consistency_and_weighted_ade():
    fc = ForecastConsistency()
    path = np.stack([np.arange(1, 7) * 1.0, np.zeros(6)], axis=1)
    fc.update({"a": path})
    # one step later the same instants are one index earlier: a forecast shifted by 1 m is the same
    # forecast
    fc.update({"a": path + [1.0, 0.0], "b": path})
    assert fc.mean == pytest.approx(0.0) and fc.count == 5
    fc.update({"a": path + [4.0, 0.0]})
    assert fc.mean == pytest.approx((0 + 5 * 2.0) / 10)
    # vehicles 1 m, pedestrians 3 m, no bicycles: weights 0.20 / 0.58 renormalised
    assert weighted_ade(np.array([10.0, 30.0, 0, 0]), np.array([10, 10, 0, 0])) == pytest.approx(
        (0.2 * 1 + 0.58 * 3) / 0.78
    )


def test_a_chunked_cell_assembles_from_its_chunk_files(tmp_path, monkeypatch):
    """Chunks of two seeds each become one cell of four episodes (fake episodes, no simulator)."""
    import tpsim.planning.closed_loop as cl
    from tpsim.planning import ladder

    def fake_evaluate(env, predictor, n, seed, **kw):
        logs = [
            cl.EpisodeLog(
                seed=s,
                ttc=[float("inf"), 2.0],
                score_ttc=[float("inf")] * 2,
                speed=[5.0, 5.0, 5.0],
                heading=[0.0] * 3,
                accel=[0.0, 0.0],
                latency=[0.001, 0.001],
                progress=10.0 + s,
                route_length=20.0,
                steps=2,
                arrived=s % 2 == 0,
            )
            for s in range(seed, seed + n)
        ]
        return {"wall_s": 1.0}, logs

    monkeypatch.setattr(cl, "evaluate", fake_evaluate)
    tasks = chunks("tpsim/Crossroad-v0", "left_turn", "apollo", 1.0, "cv", 4, 2, tmp_path)
    assert [t.first for t in tasks] == [0, 2] and tasks[
        0
    ].cell == "Crossroad-v0_left_turn_apollo_d1_cv"
    for t in tasks:
        ladder.run_chunk(t)
    cell = assemble(tasks)
    assert cell["episodes"] == 4 and cell["route_completion"] == 0.5 and cell["wall_s"] == 2.0
    assert [e["seed"] for e in cell["episodes_detail"]] == [0, 1, 2, 3]
    assert (
        cell["episodes_detail"][3]["progress"] == 13.0
        and cell["episodes_detail"][0]["min_ttc"] == 2.0
    )
    # the cell file: one line per episode, read back to the same dicts, the envelope beside them
    path = tmp_path / "cell.json"
    path.write_text(cell_json(cell, {"command": "python -m benchmarks.closed_loop run"}))
    back = read_cell(path)
    import json

    from tpsim.format.jsonio import to_json

    assert back.pop("envelope") == {"command": "python -m benchmarks.closed_loop run"}
    assert back == json.loads(to_json(cell))  # NaN (no forecast scored) as null, as everywhere
    assert len(path.read_text().splitlines()) < len(cell) * 8 + len(cell["episodes_detail"]) + 5


def test_consistency_of_toy_predictors_on_a_straight_drive():
    """CV on an agent driving straight at constant speed keeps its forecast of every instant (jitter
    0); CV plus independent 1 m noise per axis moves it by sqrt(pi) * 1 m on average (the distance
    between two draws), and the measure finds both."""
    from tpsim.datasets.windows import Scene
    from tpsim.models.predictors.noisy import NoisyPredictor
    from tpsim.models.predictors.physics import ConstantVelocity

    def scene(t: int) -> Scene:
        frames = np.arange(t - 3, t + 1)[None, :, None] * np.array(
            [4.0, 1.0]
        )  # [1, 4, 2]: 8 m/s along (2, 0.5)
        return Scene(
            positions=frames,
            present=np.ones((1, 4), bool),
            object_type=np.array([1]),
            object_id=np.array([7]),
            heading=np.full((1, 4), np.arctan2(1.0, 4.0)),
        )

    jitter = {}
    for name, p in (
        ("cv", ConstantVelocity()),
        ("noisy", NoisyPredictor(ConstantVelocity(), 1.0, seed=3)),
    ):
        fc = ForecastConsistency()
        for t in range(3, 400):
            fc.update({7: p.predict(scene(t), 6).mean[0]})
        jitter[name] = fc.mean
    assert jitter["cv"] == pytest.approx(0.0, abs=1e-9)
    assert jitter["noisy"] == pytest.approx(np.sqrt(np.pi), rel=0.05)
