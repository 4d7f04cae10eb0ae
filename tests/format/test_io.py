from __future__ import annotations

import gzip
from pathlib import Path

import numpy as np
import pytest

from tpsim.format import FormatError, Tracks, read_folder, read_tracks, write_tracks
from tpsim.format.io import format_tracks, validate_paths


def test_read_tiny(tiny_file: Path) -> None:
    t = read_tracks(tiny_file)
    assert len(t) == 5 and t.has_box
    assert t.frame.tolist() == [0, 0, 1, 1, 1]
    assert t.object_id.tolist() == [1, 2, 1, 2, 7]
    assert t.object_type.tolist() == [1, 3, 1, 3, 4]
    assert t.x[2] == 12.0 and t.heading[4] == -3.0
    assert t.source == str(tiny_file)


@pytest.mark.parametrize("name", ["out.txt", "out.txt.gz"])
def test_round_trip_full(tiny_file: Path, tmp_path: Path, name: str) -> None:
    t = read_tracks(tiny_file)
    back = read_tracks(write_tracks(t, tmp_path / name))
    assert back.equals(t)


def test_round_trip_result_layout(tiny_file: Path, tmp_path: Path) -> None:
    t = read_tracks(tiny_file)
    p = write_tracks(t, tmp_path / "res.txt", layout="result")
    assert len(p.read_text().splitlines()[0].split()) == 5
    back = read_tracks(p)
    assert not back.has_box
    assert np.array_equal(back.x, t.x) and np.array_equal(back.object_id, t.object_id)


def test_round_trip_random_rows_on_mm_grid(tmp_path: Path) -> None:
    rng = np.random.default_rng(0)
    n = 500
    t = Tracks.from_columns(
        frame=rng.integers(0, 50, n),
        object_id=np.arange(n),
        object_type=rng.integers(1, 6, n),
        x=np.round(rng.uniform(-500, 500, n), 3),
        y=np.round(rng.uniform(-500, 500, n), 3),
        z=np.round(rng.uniform(0, 2, n), 3),
        length=np.round(rng.uniform(0.3, 12, n), 3),
        width=np.round(rng.uniform(0.3, 3, n), 3),
        height=np.round(rng.uniform(1, 4, n), 3),
        heading=np.round(rng.uniform(-3.14, 3.14, n), 3),
    )
    back = read_tracks(write_tracks(t, tmp_path / "r.txt"))
    assert back.equals(t)
    assert format_tracks(back) == format_tracks(t)


def test_gzip_written_deterministically(tiny_file: Path, tmp_path: Path) -> None:
    t = read_tracks(tiny_file)
    a = write_tracks(t, tmp_path / "a.txt.gz").read_bytes()
    b = write_tracks(t, tmp_path / "b.txt.gz").read_bytes()
    assert a == b
    assert gzip.decompress(a).decode() == format_tracks(t)


def test_blank_lines_are_skipped(tmp_path: Path) -> None:
    p = tmp_path / "e.txt"
    p.write_text("0 1 1 1 2\n\n1 1 1 2 2\n")
    assert len(read_tracks(p)) == 2
    p.write_bytes(b"0 1 1 1 2\r1 1 1 2 2\r")  # old Mac line ends
    assert len(read_tracks(p)) == 2


LINE = "0 1 1 10.0 20.0 1.0 4.5 1.8 1.5 0.0"


@pytest.mark.parametrize(
    ("body", "line", "needle"),
    [
        ([LINE, "1 1 1 10.0 20.0 1.0 4.5 1.8 1.5"], 2, "expected 10 columns"),
        (["0 1 1 10.0"], 1, "expected 10 or 5 columns"),
        ([LINE, "1 1 1 abc 20.0 1.0 4.5 1.8 1.5 0.0"], 2, "position_x is not a number: 'abc'"),
        ([LINE, "1 1 1 10.0 nan 1.0 4.5 1.8 1.5 0.0"], 2, "position_y is nan"),
        ([LINE, "1 1 1 10.0 1.0 1.0 inf 1.8 1.5 0.0"], 2, "object_length is inf"),
        ([LINE, "1 1 9 10.0 1.0 1.0 4.5 1.8 1.5 0.0"], 2, "object_type 9 is unknown"),
        (
            [LINE, "1 2 1 1 1 1 1 1 1 1", "1 2 3 1 1 1 1 1 1 1"],
            3,
            "object_id 2 appears twice in frame 1 (first on line 2)",
        ),
        ([LINE, "3 2 1 1 1 1 1 1 1 1", "2 2 1 1 1 1 1 1 1 1"], 3, "frame_id 2 goes backwards"),
        ([LINE, "1.5 2 1 1 1 1 1 1 1 1"], 2, "frame_id must be a non-negative integer"),
        ([LINE, "1 -2 1 1 1 1 1 1 1 1"], 2, "object_id must be a non-negative integer"),
    ],
)
def test_validation_errors(tmp_path: Path, body: list[str], line: int, needle: str) -> None:
    p = tmp_path / "bad.txt"
    p.write_text("\n".join(body) + "\n")
    with pytest.raises(FormatError) as info:
        read_tracks(p)
    assert str(info.value).startswith(f"{p}:{line}: ")
    assert needle in str(info.value)
    assert info.value.line == line


def test_error_line_counts_blank_lines(tmp_path: Path) -> None:
    p = tmp_path / "bad.txt"
    p.write_text(f"{LINE}\n\n\n1 1 1 x 1 1 1 1 1 1\n")
    with pytest.raises(FormatError, match=r":4: position_x"):
        read_tracks(p)


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(FormatError, match="no such file"):
        read_tracks(tmp_path / "nope.txt")


def test_validate_paths_counts(tmp_path: Path, tiny_file: Path) -> None:
    (tmp_path / "bad.txt").write_text("0 1 1 1\n")
    count, errors = validate_paths([tmp_path])
    assert count == 2 and len(errors) == 1 and "bad.txt:1:" in str(errors[0])


def test_real_data_loads(real_train: Path) -> None:
    tracks = read_folder(real_train)
    assert len(tracks) == 53
    rows = sum(len(t) for t in tracks)
    assert rows == 71197
    for t in tracks:
        assert t.has_box and set(np.unique(t.object_type)) <= {1, 2, 3, 4, 5}
        assert np.all(np.diff(t.frame) >= 0)


def test_format_matches_one_value_at_a_time() -> None:
    """The block formatting writes what formatting each value alone writes (rounding, -0, big
    values)."""
    import numpy as np

    from tpsim.format.io import format_tracks
    from tpsim.format.tracks import Tracks

    rng = np.random.default_rng(0)
    n = 9000  # more than one block
    x = np.concatenate(
        [rng.normal(0, 100, n - 6), [-0.0004, -0.0, 0.0005, 1e6 + 0.0005, -2.0005, 0.0015]]
    )
    t = Tracks.from_columns(
        frame=rng.integers(0, 1200, n),
        object_id=rng.integers(1, 5000, n),
        object_type=rng.integers(1, 6, n),
        x=x,
        y=rng.normal(0, 1e4, n),
        length=rng.uniform(0, 12, n),
        width=rng.uniform(0, 3, n),
        height=rng.uniform(0, 4, n),
        heading=rng.uniform(-np.pi, np.pi, n),
    )
    for layout, decimals in (("full", 3), ("result", 3), ("full", 1), ("full", 6)):
        s = t.sorted()
        floats = (
            [s.x, s.y]
            if layout == "result"
            else [s.x, s.y, s.z, s.length, s.width, s.height, s.heading]
        )
        floats = [np.round(c, decimals) + 0.0 for c in floats]
        f = f"{{:.{decimals}f}}"
        ref = "".join(
            f"{r[0]} {r[1]} {r[2]} " + " ".join(f.format(v) for v in r[3:]) + "\n"
            for r in zip(
                s.frame.tolist(),
                s.object_id.tolist(),
                s.object_type.tolist(),
                *(c.tolist() for c in floats),
                strict=True,
            )
        )
        assert format_tracks(t, layout, decimals) == ref
