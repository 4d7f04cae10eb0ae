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
    last_frames = [f for k, f in enumerate(ordered) if k + 1 == len(ordered) or ordered[k + 1] != f + 1]
    expected = {(f + s, i): typ for f in last_frames for i, typ in frames[f].items() for s in range(1, pred + 1)}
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
    assert main(["predict", "--model", "cv", "--data", str(folder), "--obs", "4", "--pred", "3", "--out", str(tmp_path / "o")]) == 0
    for name in ("a", "b"):
        assert check_submission(folder / f"{name}.txt", tmp_path / "o" / f"{name}_pred.txt", 3) == 4


def test_predict_bad_input_leaves_no_output(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    data = _fixture(tmp_path)
    out = tmp_path / "result.txt"
    assert main(["predict", "--model", "cv", "--data", str(data), "--pred", "7", "--out", str(out)]) == 1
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
    assert main(["predict", "--model", "trafficpredict", "--data", str(test_file), "--out", str(out)]) == 0
    assert check_submission(test_file, out, 6) == 415
    assert len(read_tracks(out).frames) == 415 * 6
    assert main(["validate", str(out)]) == 0


@pytest.mark.parametrize("out", ["two.txt/x.txt", "/dev/null"])
def test_an_out_under_a_file_says_so(tmp_path: Path, out: str, capsys: pytest.CaptureFixture[str],
                                     monkeypatch: pytest.MonkeyPatch) -> None:
    """Issue 23, 21: both said "File exists"; the message names the part of --out that is not a folder."""
    monkeypatch.chdir(tmp_path)
    Path("two.txt").write_text("0 1 1 0 0\n1 1 1 1 0\n")
    assert main(["predict", "--model", "cv", "--data", "two.txt", "--out", out]) == 1
    err = capsys.readouterr().err
    blocker = "two.txt" if out.startswith("two") else "/dev/null"
    assert err.startswith("tpsim: error: ") and err.count("\n") == 1
    assert f"cannot create its folder: {blocker} is not a folder" in err and "File exists" not in err
    assert Path("two.txt").read_text() == "0 1 1 0 0\n1 1 1 1 0\n"


def test_a_failed_write_names_the_file(tmp_path: Path) -> None:
    """Issue 23, 21: under `ulimit -f` the error was "File too large" with no path."""
    import resource
    import subprocess
    import sys

    data = tmp_path / "d.txt"
    data.write_text("".join(f"{f} {i} 1 {i * 3 + f * 0.5:.3f} 0 0 4 2 1.5 0\n" for f in range(6) for i in range(30)))

    def small_files() -> None:
        resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))

    res = subprocess.run([sys.executable, "-m", "tpsim.cli.main", "predict", "--model", "cv", "--data", str(data),
                          "--pred", "100", "--out", str(tmp_path / "out.txt")],
                         capture_output=True, text=True, preexec_fn=small_files, timeout=120)
    assert res.returncode == 1 and res.stderr == f"tpsim: error: {tmp_path / 'out.txt'}: File too large\n", res.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["d.txt"]  # no partial file, no temporary
