"""``tpsim predict`` against the challenge's rules for a result file."""

from __future__ import annotations

from collections import defaultdict
from pathlib import Path

import numpy as np
import pytest

from tpsim.cli.main import main
from tpsim.datasets.splits import apollo_dir
from tpsim.format.io import read_tracks


def check_submission(test_file: Path, result: Path, pred: int) -> int:
    """Assert the challenge's structure; returns the number of sequences.

    Written independently of tpsim's sequence code: a sequence is a run of consecutive frame ids;
    each of the ``pred`` frames after it must hold exactly the objects (ids and types) of its last
    frame, with finite positions, and nothing else may be in the result.
    """
    frames: dict[int, dict[int, int]] = defaultdict(dict)
    for line in test_file.read_text().splitlines():
        if line.strip():
            f, i, typ = (int(float(v)) for v in line.split()[:3])
            frames[f][i] = typ
    ordered = sorted(frames)
    last_frames = [
        f for k, f in enumerate(ordered) if k + 1 == len(ordered) or ordered[k + 1] != f + 1
    ]
    expected = {
        (f + s, i): typ
        for f in last_frames
        for i, typ in frames[f].items()
        for s in range(1, pred + 1)
    }
    got: dict[tuple[int, int], int] = {}
    for line in result.read_text().splitlines():
        parts = line.split()
        assert len(parts) == 5, line
        assert np.isfinite([float(parts[3]), float(parts[4])]).all(), line
        key = (int(parts[0]), int(parts[1]))
        assert key not in got, f"duplicate row {line}"
        got[key] = int(parts[2])
    assert got == expected
    return len(last_frames)


def _fixture(tmp_path: Path) -> Path:
    lines = []
    for k in range(4):
        f0 = 30 + 12 * k
        for t in range(6):
            lines.append(f"{f0 + t} 1 1 {3.0 * t:.3f} {k:.3f} 0 4 2 1.5 0")
            lines.append(f"{f0 + t} {2 + k} 3 1.000 {0.7 * t:.3f} 0 .5 .5 1.7 1.57")
            if t >= 3:  # an agent that appears late in the sequence
                lines.append(f"{f0 + t} 20 4 {-1.0 * t:.3f} 2.000 0 1.8 .6 1.5 3.14")
    p = tmp_path / "test.txt"
    p.write_text("\n".join(lines) + "\n")
    return p


@pytest.mark.parametrize("model", ["cv", "trafficpredict"])
def test_predict_tiny_fixture_follows_the_challenge_rules(model: str, tmp_path: Path) -> None:
    data = _fixture(tmp_path)
    out = tmp_path / "res" / "result.txt"
    assert main(["predict", "--model", model, "--data", str(data), "--out", str(out)]) == 0
    assert check_submission(data, out, 6) == 4
    again = tmp_path / "again.txt"
    assert main(["predict", "--model", model, "--data", str(data), "--out", str(again)]) == 0
    assert again.read_bytes() == out.read_bytes()
    assert main(["validate", str(out)]) == 0
    assert len(read_tracks(out).frames) == 24


def test_predict_folder_writes_one_result_per_file(tmp_path: Path) -> None:
    data = _fixture(tmp_path)
    folder = tmp_path / "in"
    folder.mkdir()
    (folder / "a.txt").write_text(data.read_text())
    (folder / "b.txt").write_text(data.read_text())
    assert (
        main(
            [
                "predict",
                "--model",
                "cv",
                "--data",
                str(folder),
                "--obs",
                "4",
                "--pred",
                "3",
                "--out",
                str(tmp_path / "o"),
            ]
        )
        == 0
    )
    for name in ("a", "b"):
        assert check_submission(folder / f"{name}.txt", tmp_path / "o" / f"{name}_pred.txt", 3) == 4


def test_predict_bad_input_leaves_no_output(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    data = _fixture(tmp_path)
    out = tmp_path / "result.txt"
    assert (
        main(["predict", "--model", "cv", "--data", str(data), "--pred", "7", "--out", str(out)])
        == 1
    )
    assert "overlap the next sequence" in capsys.readouterr().err
    bad = tmp_path / "bad.txt"
    bad.write_text("0 1 1 1.0 x\n")
    assert main(["predict", "--model", "cv", "--data", str(bad), "--out", str(out)]) == 1
    assert f"{bad}:1: position_y is not a number" in capsys.readouterr().err
    assert not out.exists() and not list(tmp_path.glob(".result*"))


def test_predict_challenge_test_file(tmp_path: Path) -> None:
    test_file = apollo_dir() / "prediction_test" / "prediction_test.txt"
    if not test_file.is_file():
        pytest.skip(f"{test_file} not present")
    out = tmp_path / "result.txt"
    assert (
        main(["predict", "--model", "trafficpredict", "--data", str(test_file), "--out", str(out)])
        == 0
    )
    assert check_submission(test_file, out, 6) == 415
    assert len(read_tracks(out).frames) == 415 * 6
    assert main(["validate", str(out)]) == 0


def _one_line(capsys: pytest.CaptureFixture[str], *fragments: str) -> str:
    err = capsys.readouterr().err
    assert err.startswith("tpsim: error: ") and err.count("\n") == 1, err
    for f in fragments:
        assert f in err, (f, err)
    return err


def _predict(data: Path, out: Path, *extra: str) -> int:
    return main(
        [
            "predict",
            "--model",
            "cv",
            "--data",
            str(data),
            "--obs",
            "4",
            "--pred",
            "3",
            "--out",
            str(out),
            *extra,
        ]
    )


def test_two_inputs_that_would_write_one_result_are_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    import gzip

    folder = tmp_path / "in"
    folder.mkdir()
    text = _fixture(tmp_path).read_text()
    (folder / "a.txt").write_text(text)
    (folder / "a.txt.gz").write_bytes(gzip.compress(text.encode()))
    assert _predict(folder, tmp_path / "o") == 1
    _one_line(capsys, "a.txt and", "a.txt.gz would both write", "a_pred.txt")
    assert not (tmp_path / "o").exists()
    (folder / "a.txt.gz").rename(folder / "b.txt.gz")
    assert _predict(folder, tmp_path / "o") == 0
    rows = capsys.readouterr().out
    written = sum(len(read_tracks(p)) for p in (tmp_path / "o").iterdir())
    assert f", {written} rows ->" in rows and sorted(
        p.name for p in (tmp_path / "o").iterdir()
    ) == ["a_pred.txt", "b_pred.txt"]


def test_output_paths_are_refused_before_any_work(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    import tpsim.models.predictors.forecast

    data = _fixture(tmp_path)
    original = data.read_bytes()
    (tmp_path / "r.txt").write_text("precious")

    def no_work(*args: object, **kwargs: object) -> None:
        raise AssertionError("predicted although --out is refused")

    monkeypatch.setattr(tpsim.models.predictors.forecast, "forecast_tracks", no_work)
    cases = {
        "the input itself": (data, "is the input file"),
        "an existing file": (tmp_path / "r.txt", "exists (pass --overwrite to replace it)"),
        "an unwritable place": (Path("/proc/tpsim-test/r.txt"), "cannot write --out"),
        "a name too long": (tmp_path / ("r" * 256 + ".txt"), "name too long"),
        "a device": (Path("/dev/null"), "exists"),
    }
    for case, (out, fragment) in cases.items():
        assert _predict(data, out) == 1, case
        err = _one_line(capsys, fragment)
        assert ".tmp" not in err, err
    assert data.read_bytes() == original and (tmp_path / "r.txt").read_text() == "precious"
    assert _predict(data, Path("/dev/null"), "--overwrite") == 1
    _one_line(capsys, "not a regular file")


def test_a_folder_needs_a_folder_out_and_in_place_reruns_skip_their_results(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    folder = tmp_path / "in"
    folder.mkdir()
    (folder / "a.txt").write_text(_fixture(tmp_path).read_text())
    assert _predict(folder, tmp_path / "res.txt") == 1
    _one_line(capsys, "must be a folder when --data is a folder")
    assert not (tmp_path / "res.txt").exists()
    assert _predict(folder, folder) == 0
    first = (folder / "a_pred.txt").read_bytes()
    assert (
        _predict(folder, folder) == 1
    )  # the result is there: not read as an input, not replaced silently
    _one_line(capsys, "a_pred.txt: exists (pass --overwrite")
    assert _predict(folder, folder, "--overwrite") == 0
    assert (
        sorted(p.name for p in folder.iterdir()) == ["a.txt", "a_pred.txt"]
        and (folder / "a_pred.txt").read_bytes() == first
    )


def test_an_empty_input_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    empty = tmp_path / "empty.txt"
    empty.write_text("\n\n")
    assert _predict(empty, tmp_path / "r.txt") == 1
    _one_line(capsys, f"{empty}: no trajectory rows")
    assert not (tmp_path / "r.txt").exists()


def test_a_long_input_name_fails_before_the_work(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    folder = tmp_path / "in"
    folder.mkdir()
    (folder / ("x" * 248 + ".txt")).write_text(
        _fixture(tmp_path).read_text()
    )  # its result name has 257 bytes
    assert _predict(folder, tmp_path / "o") == 1
    _one_line(capsys, "name too long (257 bytes")
    assert not (tmp_path / "o").exists()


def test_a_symlinked_out_is_written_through(tmp_path: Path) -> None:
    data = _fixture(tmp_path)
    (tmp_path / "results").mkdir()
    target = tmp_path / "results" / "r.txt"
    target.write_text("old")
    link = tmp_path / "latest.txt"
    link.symlink_to(target)
    assert _predict(data, link, "--overwrite") == 0
    assert link.is_symlink() and check_submission(data, target, 3) == 4


@pytest.mark.parametrize("out", ["two.txt/x.txt", "/dev/null"])
def test_an_out_under_a_file_says_so(
    tmp_path: Path, out: str, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """Issue 23, 21: both said "File exists"; the message says what --out is."""
    monkeypatch.chdir(tmp_path)
    Path("two.txt").write_text("0 1 1 0 0\n1 1 1 1 0\n")
    assert main(["predict", "--model", "cv", "--data", "two.txt", "--out", out]) == 1
    err = capsys.readouterr().err
    assert err.startswith("tpsim: error: ") and err.count("\n") == 1
    said = (
        "cannot create --out: two.txt is not a folder"
        if out.startswith("two")
        else "exists and is not a regular file"
    )
    assert said in err and "File exists" not in err
    assert Path("two.txt").read_text() == "0 1 1 0 0\n1 1 1 1 0\n"


def test_a_failed_write_names_the_file(tmp_path: Path) -> None:
    """Issue 23, 21: under `ulimit -f` the error was "File too large" with no path."""
    import resource
    import subprocess
    import sys

    data = tmp_path / "d.txt"
    data.write_text(
        "".join(
            f"{f} {i} 1 {i * 3 + f * 0.5:.3f} 0 0 4 2 1.5 0\n" for f in range(6) for i in range(30)
        )
    )

    def small_files() -> None:
        resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))

    res = subprocess.run(
        [
            sys.executable,
            "-m",
            "tpsim.cli.main",
            "predict",
            "--model",
            "cv",
            "--data",
            str(data),
            "--pred",
            "100",
            "--out",
            str(tmp_path / "out.txt"),
        ],
        capture_output=True,
        text=True,
        preexec_fn=small_files,
        timeout=120,
    )
    assert (
        res.returncode == 1
        and res.stderr == f"tpsim: error: {tmp_path / 'out.txt'}: cannot write: File too large\n"
    ), res.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["d.txt"]  # no partial file, no temporary
