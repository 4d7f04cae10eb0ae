from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tpsim.errors import TpsimError
from tpsim.format.roadmap import RoadMap, read_roadmap


def test_round_trip(tmp_path: Path) -> None:
    m = RoadMap(
        areas=(("road", np.array([[0, 0], [10, 0], [10, 3.2]])),),
        lines=(("divider", np.array([[0, 1.0], [10, 1.0]])),),
        signals=np.array([[1.234, 5.678]]),
    )
    p = tmp_path / "road.json"
    p.write_text(m.to_json())
    back = read_roadmap(p)
    assert [k for k, _ in back.areas] == ["road"] and [k for k, _ in back.lines] == ["divider"]
    np.testing.assert_allclose(back.signals, [[1.23, 5.68]])
    assert back.to_json() == m.to_json()


def test_bad_map_is_one_clear_error(tmp_path: Path) -> None:
    p = tmp_path / "road.json"
    p.write_text('{"areas": [{"kind": "lava", "points": [[0, 0], [1, 1]]}]}')
    with pytest.raises(TpsimError, match="unknown area kind 'lava'"):
        read_roadmap(p)
    p.write_text('{"areas": [{"kind": "road", "points": [[0, "x"]]}]}')
    with pytest.raises(TpsimError, match="road.json: not a road map"):
        read_roadmap(p)
