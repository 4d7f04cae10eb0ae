"""tpsim stats computations on hand-made tracks with known answers."""

from __future__ import annotations

import math

import numpy as np

from tpsim.datasets.stats import compute_stats, stats_markdown
from tpsim.format.tracks import Tracks


def _tracks() -> Tracks:
    # car 1 drives at 10 m/s for 4 frames; pedestrian 2 walks 1 m/s for 3 frames then stands;
    # bicycle 3 appears in frame 0 and frame 2 only (a gap: no speed step)
    rows = []
    for f in range(4):
        rows.append((f, 1, 1, 5.0 * f, 0.0))
        rows.append((f, 2, 3, 0.5 * min(f, 2), 10.0))
    rows += [(0, 3, 4, 0.0, 20.0), (2, 3, 4, 4.0, 20.0)]
    a = np.array(rows, dtype=float)
    return Tracks.from_columns(
        frame=a[:, 0],
        object_id=a[:, 1],
        object_type=a[:, 2],
        x=a[:, 3],
        y=a[:, 4],
        length=np.ones(len(a)),
    )


def test_known_answers() -> None:
    s = compute_stats([_tracks()])
    assert s.files == 1 and s.frames == 4 and s.rows == 10
    assert s.agents_per_frame_mean == 2.5 and s.agents_per_frame_max == 3
    car, ped, bike = s.classes["vehicle"], s.classes["pedestrian"], s.classes["bicycle"]
    assert car.tracks == 1 and car.rows == 4 and math.isclose(car.share, 0.4)
    assert car.speed_median == 10.0 and car.speed_p90 == 10.0 and car.moving_steps == 3
    assert car.track_duration_mean == 2.0 and math.isclose(car.track_path_mean, 15.0)
    assert ped.speed_median == 1.0 and ped.moving_steps == 2  # the standing step is left out
    assert math.isclose(ped.track_path_mean, 1.0)
    assert bike.moving_steps == 0 and math.isnan(bike.speed_median)
    assert math.isclose(bike.track_path_mean, 4.0)  # the gap is bridged for the path length
    assert s.classes["other"].tracks == 0


def test_files_are_separate_tracks_and_markdown_has_a_column_each() -> None:
    t = _tracks()
    s = compute_stats([t, t])
    assert s.files == 2 and s.classes["vehicle"].tracks == 2 and s.frames == 8
    md = stats_markdown({"a": s, "b": compute_stats([t])})
    assert md.startswith("| statistic | a | b |")
    assert "| agents per frame (mean) | 2.50 | 2.50 |" in md
    d = s.to_dict()
    assert d["classes"]["bicycle"]["speed_median"] is None  # NaN -> null in JSON


def test_empty_input() -> None:
    s = compute_stats([Tracks.empty()])
    assert s.rows == 0 and s.agents_per_frame_mean == 0.0
