"""Realism features and the exact 1-D Wasserstein distance on hand-made tracks with known
answers."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from tpsim.datasets.realism import (
    CLASSES,
    FEATURES,
    compare,
    feature_samples,
    nearest_neighbour,
    realism_markdown,
    wasserstein_1d,
)
from tpsim.format.tracks import FRAME_DT, Tracks


def _tracks(rows: list[tuple[int, int, int, float, float]]) -> Tracks:
    a = np.array(rows, dtype=float)
    return Tracks.from_columns(
        frame=a[:, 0],
        object_id=a[:, 1],
        object_type=a[:, 2],
        x=a[:, 3],
        y=a[:, 4],
        length=np.ones(len(a)),
    )


def test_wasserstein_known_values() -> None:
    assert wasserstein_1d([0.0], [3.0]) == 3.0
    assert wasserstein_1d([0.0, 1.0], [0.0]) == 0.5
    assert wasserstein_1d([0.0, 1.0], [0.0, 0.0, 1.0, 1.0]) == 0.0
    assert math.isclose(
        wasserstein_1d([0.0, 1.0, 3.0], [5.0, 6.0, 8.0]), 5.0
    )  # a shift moves all mass
    # mass 1/2 moves from 0 to 2 and 1/2 stays at 1 -> 1.0; scipy's documented example gives 5.0
    assert math.isclose(wasserstein_1d([0.0, 1.0], [1.0, 2.0]), 1.0)
    assert math.isclose(wasserstein_1d([0, 1, 3], [5, 6, 8]), wasserstein_1d([5, 6, 8], [0, 1, 3]))
    assert math.isnan(wasserstein_1d([], [1.0]))


def test_wasserstein_matches_the_quantile_formula() -> None:
    # with equal sample counts W1 is the mean gap between the sorted samples
    rng = np.random.default_rng(0)
    u, v = rng.normal(size=200), rng.exponential(size=200)
    assert math.isclose(
        wasserstein_1d(u, v), float(np.mean(np.abs(np.sort(u) - np.sort(v)))), rel_tol=1e-12
    )


def test_features_of_a_constructed_track() -> None:
    # pedestrian 1 walks 1 m/s east for 2 steps, turns 90 degrees and walks 1 m/s north for 2 steps,
    # then is missing in frame 5 and seen again in frame 6 (one gap); car 2 stands 3 m north of the
    # pedestrian's start for frames 0-1
    ped = [
        (0, 1, 3, 0.0, 0.0),
        (1, 1, 3, 0.5, 0.0),
        (2, 1, 3, 1.0, 0.0),
        (3, 1, 3, 1.0, 0.5),
        (4, 1, 3, 1.0, 1.0),
        (6, 1, 3, 1.0, 2.0),
    ]
    car = [(0, 2, 1, 0.0, 3.0), (1, 2, 1, 0.0, 3.0)]
    s = feature_samples([_tracks(ped + car)])
    p = {name: s[name]["pedestrian"] for name in FEATURES}
    np.testing.assert_allclose(p["speed"], [1.0, 1.0, 1.0, 1.0])
    # triples centred on frames 1, 2, 3: straight, the corner (|dv| = sqrt(2) m/s), straight after
    # it
    np.testing.assert_allclose(np.sort(p["cv_error"]), [0.0, 0.0, math.sqrt(2) * FRAME_DT])
    np.testing.assert_allclose(np.sort(p["accel"]), [0.0, 0.0, math.sqrt(2) / FRAME_DT])
    np.testing.assert_allclose(np.sort(p["heading_rate"]), [0.0, 0.0, (math.pi / 2) / FRAME_DT])
    np.testing.assert_allclose(p["duration"], [7 * FRAME_DT])
    np.testing.assert_allclose(p["gaps"], [1.0])
    np.testing.assert_allclose(s["speed"]["vehicle"], [])  # standing car: no moving step
    np.testing.assert_allclose(s["heading_rate"]["vehicle"], [])
    np.testing.assert_allclose(s["cv_error"]["vehicle"], [])  # only one step: no triple
    np.testing.assert_allclose(s["gaps"]["vehicle"], [0.0])
    np.testing.assert_allclose(
        p["nn_distance"], [3.0, math.hypot(0.5, 3.0)]
    )  # alone from frame 2 on
    np.testing.assert_allclose(s["nn_distance"]["vehicle"], [3.0, math.hypot(0.5, 3.0)])
    assert len(s["speed"]["bicycle"]) == 0


def test_nearest_neighbour_picks_the_closest_of_several() -> None:
    t = _tracks(
        [(0, 1, 1, 0.0, 0.0), (0, 2, 3, 4.0, 0.0), (0, 3, 4, 0.0, 1.0), (1, 1, 1, 9.0, 9.0)]
    )
    d, c = nearest_neighbour(t)
    np.testing.assert_allclose(d, [1.0, 4.0, 1.0])  # frame 1 has one agent: none
    np.testing.assert_array_equal(c, [0, 1, 2])


def test_compare_and_strict_json() -> None:
    a = _tracks([(f, 1, 3, 0.5 * f, 0.0) for f in range(5)])
    b = _tracks([(f, 1, 3, 1.0 * f, 0.0) for f in range(5)])
    r = compare({"ref": feature_samples([a]), "fast": feature_samples([b])}, "ref")
    assert r.sources == ("ref", "fast")
    assert r.get("ref", "pedestrian", "speed").w1 == 0.0
    assert math.isclose(r.get("fast", "pedestrian", "speed").w1, 1.0)  # 2 m/s vs 1 m/s
    assert math.isclose(r.get("fast", "pedestrian", "speed").median, 2.0)
    assert r.get("fast", "vehicle", "speed").n == 0 and math.isnan(
        r.get("fast", "vehicle", "speed").w1
    )
    data = r.to_dict()
    text = json.dumps(data, allow_nan=False)  # NaN would raise here
    assert json.loads(text)["summaries"]["fast"]["vehicle"]["speed"]["median"] is None
    md = realism_markdown(r)
    assert (
        all(f"**{c}**" in md for c in CLASSES)
        and "| moving speed [m/s] | 1.00 / 1.00 | 2.00 / 2.00 | 1.00 |" in md
        and "\\|acceleration\\|" in md
    )


@pytest.mark.parametrize("shift", [0.0, 2.5])
def test_w1_of_a_shifted_copy_is_the_shift(shift: float) -> None:
    a = _tracks([(f, 1, 1, 3.0 * f + 0.1 * f * f, 0.0) for f in range(8)])
    b = _tracks([(f, 1, 1, (3.0 + shift * FRAME_DT) * f + 0.1 * f * f, 0.0) for f in range(8)])
    r = compare({"a": feature_samples([a]), "b": feature_samples([b])}, "a")
    assert math.isclose(r.get("b", "vehicle", "speed").w1, shift, abs_tol=1e-9)
    assert math.isclose(r.get("b", "vehicle", "cv_error").w1, 0.0, abs_tol=1e-9)  # same curvature
