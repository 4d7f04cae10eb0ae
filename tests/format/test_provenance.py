"""Envelopes: made, written into Markdown and JSON, read back, and found for files that cannot hold
one."""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

import pytest

from tpsim.format import provenance


def _env(command: str = "python -m benchmarks.io_speed") -> dict:
    return provenance.envelope(command, threads=1)


def test_an_envelope_has_every_field_and_is_strict_json() -> None:
    env = _env()
    assert all(f in env for f in provenance.FIELDS)
    assert env["threads"] == 1 and env["versions"]["python"]
    json.dumps(env, allow_nan=False)


def test_threads_may_be_the_counts_a_run_compared() -> None:
    assert provenance.envelope("x", threads=[1, 2])["threads"] == [1, 2]


def test_the_markdown_header_is_one_line_that_reads_back() -> None:
    env = {**_env(), "command": "a --> b"}  # an HTML comment must not end inside the header
    line = provenance.md_header(env)
    assert "\n" not in line and line.count("-->") == 1
    assert provenance.parse_md_header(line) == env


def test_stamp_puts_the_envelope_into_markdown_and_json_and_replaces_an_old_one(
    tmp_path: Path,
) -> None:
    md, js, lst = tmp_path / "r.md", tmp_path / "r.json", tmp_path / "rows.json"
    md.write_text("# Title\n\ntext\n")
    js.write_text(json.dumps({"a": 1}, indent=1) + "\n")
    lst.write_text("[1, 2]\n")
    first, second = _env("one"), _env("two")
    assert provenance.stamp(md, first) and provenance.stamp(js, first)
    assert not provenance.stamp(lst, first)  # a JSON list cannot hold a key: it needs an index
    assert provenance.stamp(md, second)
    assert md.read_text().splitlines()[1:] == ["# Title", "", "text"]
    assert provenance.read_envelope(md)["command"] == "two"
    assert provenance.read_envelope(js)["command"] == "one"
    assert json.loads(js.read_text())["a"] == 1 and js.read_text().startswith(
        '{\n "a"'
    )  # indent kept


def test_a_file_without_an_envelope_reads_none(tmp_path: Path) -> None:
    (tmp_path / "r.md").write_text("<!-- produced by: x -->\n# r\n")
    (tmp_path / "r.json").write_text('{"a": 1}')
    (tmp_path / "bad.json").write_text("{not json")
    assert all(
        provenance.read_envelope(tmp_path / n) is None
        for n in ("r.md", "r.json", "bad.json", "none.md")
    )


def test_a_figure_is_covered_by_an_index_above_it_that_names_it(tmp_path: Path) -> None:
    (tmp_path / "figs").mkdir()
    fig, other = tmp_path / "figs" / "a.png", tmp_path / "figs" / "b.gif"
    fig.write_bytes(b"png")
    other.write_bytes(b"gif")
    (tmp_path / "report.md").write_text(
        provenance.md_header({**_env(), "files": ["figs/*.png"]}) + "\n# r\n"
    )
    assert provenance.covering_envelope(fig, tmp_path)["files"] == ["figs/*.png"]
    assert provenance.covering_envelope(other, tmp_path) is None


def test_stamp_folder_stamps_what_a_run_wrote_and_indexes_the_rest(tmp_path: Path) -> None:
    start = time.time()
    old = tmp_path / "old.md"
    old.write_text("# from an earlier run\n")
    os.utime(old, (start - 100, start - 100))
    (tmp_path / "plots").mkdir()
    (tmp_path / "cells").mkdir()
    for name, text in {
        "report.md": "# r\n",
        "table.json": '{"rows": []}',
        "details.json": "[1]",
        "table.csv": "a,b\n",
        "plots/x.png": "png",
        "cells/c.txt": "cache",
    }.items():
        (tmp_path / name).write_text(text)
    stamped = provenance.stamp_folder(
        tmp_path, _env("make demo"), index="report.md", exclude=("cells/*",), since=start
    )
    assert [p.name for p in stamped] == ["report.md", "table.json"]
    assert provenance.read_envelope(old) is None  # left alone: an earlier run wrote it
    assert sorted(provenance.read_envelope(tmp_path / "report.md")["files"]) == [
        "*.csv",
        "*.json",
        "plots/*.png",
    ]
    for name in ("details.json", "table.csv", "plots/x.png"):
        assert provenance.covering_envelope(tmp_path / name, tmp_path)["command"] == "make demo"
    assert provenance.covering_envelope(tmp_path / "cells" / "c.txt", tmp_path) is None


def test_stamp_folder_needs_an_index_that_can_hold_an_envelope(tmp_path: Path) -> None:
    (tmp_path / "a.png").write_bytes(b"png")
    with pytest.raises(ValueError, match="no .md file"):
        provenance.stamp_folder(tmp_path, _env())
