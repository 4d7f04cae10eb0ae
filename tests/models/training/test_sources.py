from __future__ import annotations

import numpy as np
import pytest

from tests.models.conftest import make_tracks
from tpsim.errors import TpsimError
from tpsim.models.training.sources import mixed_order, parse_weights, split_source


def test_split_source_by_file_when_there_are_enough_files() -> None:
    files = [make_tracks(seed=i, source=f"f{i}.txt") for i in range(9)]
    train, val = split_source(files[::-1], 8)
    assert [t.source for t in val] == ["f7.txt"] and len(train) == 8


def test_split_source_by_time_for_a_small_source() -> None:
    t = make_tracks(n_frames=40, source="gen.txt")
    train, val = split_source([t], 8)
    assert train[0].frames.max() == 34 and val[0].frames.min() == 35  # the last 5 of 40 frames
    assert len(train[0]) + len(val[0]) == len(t) and val[0].source == "gen.txt#val"
    assert split_source([t], 1) == ([t], [])


def test_parse_weights() -> None:
    assert parse_weights("3,1", 2) == (0.75, 0.25)
    assert parse_weights(None, 3) is None
    for bad, msg in (
        ("1", "1 weight"),
        ("a,b", "numbers"),
        ("0,0", "not all 0"),
        ("-1,2", r"\[0\]: must be in \[0, 1000000\]"),
        ("1e308,1e308", r"\[0\]: must be in"),
        ("1,,2", "empty item"),
        ("inf,1", "finite"),
    ):
        with pytest.raises(TpsimError, match=msg):
            parse_weights(bad, 2)
    assert parse_weights("1e6,1e6", 2) == (
        0.5,
        0.5,
    )  # large weights normalise (1e308 gave [0.0, 0.0])


def test_mixed_order_gives_each_source_its_share() -> None:
    rng = np.random.default_rng(0)
    order = mixed_order([100, 3], (0.7, 0.3), 40, rng)
    assert len(order) == 40
    assert (order < 100).sum() == 28 and (
        order >= 100
    ).sum() == 12  # the small source is cycled through
    assert set(order[order >= 100]) == {100, 101, 102}
    assert len(set(order[order < 100])) == 28  # no repeat while a source has windows left
    np.testing.assert_array_equal(
        mixed_order([5, 5], None, 10, np.random.default_rng(1)),
        np.random.default_rng(1).permutation(10),
    )
    with pytest.raises(TpsimError, match="no training window"):
        mixed_order([5, 0], (0.5, 0.5), 10, rng)
