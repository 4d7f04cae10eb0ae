"""Hostile trajectory files and values: one ``FILE:LINE: what`` error each; writers refuse what
readers refuse."""

from __future__ import annotations

import gzip
import json
import os
import re
from pathlib import Path

import numpy as np
import pytest

from tpsim.errors import FormatError
from tpsim.format.io import (
    MAX_ABS,
    MAX_ID,
    check_output_folder,
    read_tracks,
    validate_paths,
    write_atomic,
    write_tracks,
)
from tpsim.format.jsonio import to_json, write_json
from tpsim.format.tracks import Tracks

ROW = "0 1 1 10.000 20.000 1.000 4.500 1.800 1.500 0.000\n"


def _row(frame: str = "0", oid: str = "1", x: str = "10.0", heading: str = "0.0") -> str:
    return f"{frame} {oid} 1 {x} 20.0 1.0 4.5 1.8 1.5 {heading}\n"


def _bad_gzip(p: Path) -> None:
    data = gzip.compress((ROW * 200).encode())
    p.write_bytes(data[:20] + bytes(64) + data[84:])


def _truncated_gzip(p: Path) -> None:
    p.write_bytes(gzip.compress((ROW * 200).encode())[:-30])


TEXT_CASES = {
    "x 1e308": ([_row(x="1e308")], "position_x 1e+308 is beyond the bound of +-1e+07"),
    "x just beyond the bound": ([_row(x="10000000.5")], "position_x 1e+07 is beyond"),
    "x -1e8": ([_row(x="-1e8")], "position_x -1e+08 is beyond"),
    "heading 1e9": ([_row(heading="1e9")], "heading 1e+09 is beyond"),
    "frame 2^32": (
        [_row(frame=str(2**32))],
        f"frame_id 4294967296 is beyond the supported bound {MAX_ID}",
    ),
    "frame 1e19": (
        [_row(frame="10000000000000000000")],
        "frame_id 10000000000000000000 is beyond the supported bound",
    ),
    "object id 2^32": (
        [_row(oid=str(2**32))],
        "object_id 4294967296 is beyond the supported bound",
    ),
    "two large distinct ids": (
        [_row(oid=str(2**32)), _row(oid=str(2**33))],
        "object_id 4294967296 is beyond",
    ),
    "object type 1e30": (["0 1 1e30 1 2 3 4 5 6 0\n"], "object_type 1e+30 is unknown"),
    "negative frame": ([_row(frame="-1")], "frame_id must be a non-negative integer"),
}


@pytest.mark.parametrize("case", list(TEXT_CASES))
def test_hostile_values_are_refused_with_the_line(tmp_path: Path, case: str) -> None:
    rows, message = TEXT_CASES[case]
    p = tmp_path / "f.txt"
    p.write_text(_row(frame="0", oid="9") + "".join(rows))
    with pytest.raises(FormatError) as info:
        read_tracks(p)
    assert message in str(info.value) and str(info.value).startswith(f"{p}:2: ")


def test_largest_supported_ids_are_read_exactly(tmp_path: Path) -> None:
    """At the bound: no false 'appears twice' (the old packed key overflowed), ids exact."""
    p = tmp_path / "f.txt"
    p.write_text(
        _row(frame=str(MAX_ID - 1), oid=str(MAX_ID))
        + _row(frame=str(MAX_ID - 1), oid=str(MAX_ID - 1))
        + _row(frame=str(MAX_ID), oid=str(MAX_ID))
        + _row(frame=str(MAX_ID), oid="0", x=str(-MAX_ABS))
    )
    t = read_tracks(p)
    assert (
        sorted(t.object_id.tolist()) == [0, MAX_ID - 1, MAX_ID, MAX_ID] and t.frame.max() == MAX_ID
    )
    assert t.x.min() == -MAX_ABS


def test_a_real_duplicate_among_large_ids_is_still_found(tmp_path: Path) -> None:
    p = tmp_path / "f.txt"
    p.write_text(_row(frame=str(MAX_ID), oid=str(MAX_ID)) * 2)
    with pytest.raises(FormatError, match=f"object_id {MAX_ID} appears twice in frame {MAX_ID}"):
        read_tracks(p)


@pytest.mark.parametrize("damage", [_bad_gzip, _truncated_gzip])
def test_corrupt_gzip_is_one_line(tmp_path: Path, damage) -> None:
    p = tmp_path / "f.txt.gz"
    damage(p)
    with pytest.raises(FormatError, match=r"f\.txt\.gz: cannot read: ") as info:
        read_tracks(p)
    assert "\n" not in str(info.value)
    count, errors = validate_paths([tmp_path])
    assert count == 1 and len(errors) == 1


def test_folder_without_trajectory_files_is_an_error(tmp_path: Path) -> None:
    (tmp_path / "notes.md").write_text("no data here")
    count, errors = validate_paths([tmp_path])
    assert count == 0 and "no trajectory files" in str(errors[0])


def _tracks(**overrides: float) -> Tracks:
    cols = {
        "frame": [0, 1],
        "object_id": [1, 1],
        "object_type": [1, 1],
        "x": [0.0, 1.0],
        "y": [0.0, 0.0],
    }
    for k, v in overrides.items():
        cols[k] = [cols[k][0], v]
    return Tracks.from_columns(**{k: np.asarray(v) for k, v in cols.items()})


@pytest.mark.parametrize(
    "column,value",
    [
        ("x", np.nan),
        ("x", np.inf),
        ("y", -np.inf),
        ("x", 2e7),
        ("y", -1e300),
        ("object_id", 2**32),
        ("frame", 2**40),
    ],
)
def test_writer_refuses_what_the_reader_refuses(tmp_path: Path, column: str, value: float) -> None:
    out = tmp_path / "out.txt"
    with pytest.raises(FormatError, match="not written"):
        write_tracks(_tracks(**{column: value}), out, layout="result")
    assert list(tmp_path.iterdir()) == []
    write_tracks(_tracks(), out, layout="result")  # the same rows without the bad value are fine
    assert len(read_tracks(out)) == 2


def test_json_is_strict() -> None:
    data = {
        "a": float("nan"),
        "b": [float("inf"), -float("inf"), 1.5],
        "c": np.float32(np.nan),
        "d": np.arange(2),
        "e": {"f": np.int64(3)},
    }
    text = to_json(data)

    def no_constants(name: str) -> None:
        raise AssertionError(f"non-standard JSON constant {name}")

    assert json.loads(text, parse_constant=no_constants) == {
        "a": None,
        "b": [None, None, 1.5],
        "c": None,
        "d": [0, 1],
        "e": {"f": 3},
    }


@pytest.mark.parametrize("umask", [0o022, 0o027, 0o077])
def test_outputs_respect_the_umask(tmp_path: Path, umask: int) -> None:
    old = os.umask(umask)
    try:
        write_atomic(tmp_path / "a.bin", b"x")
        write_json(tmp_path / "b.json", {"k": 1})
        write_tracks(_tracks(), tmp_path / "c.txt")
    finally:
        os.umask(old)
    for name in ("a.bin", "b.json", "c.txt"):
        assert (tmp_path / name).stat().st_mode & 0o777 == 0o666 & ~umask, name


def test_output_folder_checks(tmp_path: Path) -> None:
    f = tmp_path / "file"
    f.write_text("precious")
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    (foreign / "thesis.tex").write_text("precious")
    ours = tmp_path / "ours"
    ours.mkdir()
    (ours / "metadata.json").write_text("{}")
    cases = {
        f: "exists and is not a folder",
        f / "sub": "is not a folder",
        foreign: "not an output folder tpsim wrote (no metadata.json)",
    }
    for out, message in cases.items():
        with pytest.raises(FormatError, match=re.escape(message)):
            check_output_folder(out, overwrite=True, marker="metadata.json")
    with pytest.raises(FormatError, match="pass --overwrite"):
        check_output_folder(ours, overwrite=False, marker="metadata.json")
    assert check_output_folder(ours, overwrite=True, marker="metadata.json") == ours
    assert check_output_folder(tmp_path / "new" / "deeper", overwrite=False, marker="metadata.json")
    assert f.read_text() == "precious" and (foreign / "thesis.tex").read_text() == "precious"
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "file",
        "foreign",
        "ours",
    ]  # no probe left


@pytest.mark.skipif(
    os.geteuid() == 0 and not Path("/proc/self").is_dir(), reason="needs a place root cannot write"
)
def test_output_folder_in_an_unwritable_place(tmp_path: Path) -> None:
    # /proc refuses new entries even to root; a chmod'ed folder would not stop root
    with pytest.raises(FormatError, match="cannot write --out"):
        check_output_folder(Path("/proc/tpsim-test/out"), overwrite=False, marker="metadata.json")


@pytest.mark.parametrize("text", ["", "\n\n", "  \r\n\t\n"])
def test_a_file_without_rows_is_invalid(tmp_path: Path, text: str) -> None:
    p = tmp_path / "empty.txt"
    p.write_text(text)
    with pytest.raises(FormatError, match=re.escape(f"{p}: no trajectory rows")):
        read_tracks(p)
    count, errors = validate_paths([tmp_path])
    assert count == 1 and [str(e) for e in errors] == [
        f"{p}: no trajectory rows (the file is empty or holds blank lines only)"
    ]
    with pytest.raises(FormatError, match="not written: no rows"):
        write_tracks(Tracks.empty(), tmp_path / "out.txt")
    assert not (tmp_path / "out.txt").exists()


def test_a_huge_file_is_refused_before_it_is_read(tmp_path: Path) -> None:
    from tpsim.format.io import MAX_FILE_BYTES

    p = tmp_path / "sparse.txt"
    with open(p, "wb") as fh:  # a sparse file: 1 GiB on paper, nothing on disk
        fh.write(ROW.encode())
        fh.truncate(2**30)
    with pytest.raises(
        FormatError, match=re.escape(f"{p}: larger than {MAX_FILE_BYTES // 2**20} MiB of text")
    ):
        read_tracks(p)


def test_a_huge_gzip_is_refused_while_it_is_read(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import tpsim.format.io

    monkeypatch.setattr(tpsim.format.io, "MAX_FILE_BYTES", 10 * len(ROW))
    p = tmp_path / "bomb.txt.gz"
    p.write_bytes(
        gzip.compress((ROW * 11).encode())
    )  # small on disk, beyond the bound once inflated
    with pytest.raises(FormatError, match="larger than"):
        read_tracks(p)
    rows = "".join(_row(frame=str(f)) for f in range(10))
    monkeypatch.setattr(tpsim.format.io, "MAX_FILE_BYTES", len(rows))
    p.write_bytes(gzip.compress(rows.encode()))  # exactly at the bound: read
    assert len(read_tracks(p)) == 10


def test_nul_bytes_are_named_with_their_line(tmp_path: Path) -> None:
    p = tmp_path / "nul.txt"
    p.write_bytes((ROW + ROW.replace("0 1", "1 1", 1)).encode() + bytes(100))
    with pytest.raises(FormatError, match=re.escape(f"{p}:3: holds a NUL byte")):
        read_tracks(p)
