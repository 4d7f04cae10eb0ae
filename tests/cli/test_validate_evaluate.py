from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tpsim.cli.main import main


def run_cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "tpsim.cli.main", *args], capture_output=True, text=True, timeout=120
    )


def test_validate_corrupted_copy_of_real_file(real_train: Path, tmp_path: Path) -> None:
    src = sorted(real_train.glob("*.txt"))[0]
    bad = tmp_path / src.name
    lines = src.read_text().splitlines()
    parts = lines[99].split()
    parts[4] = "12.3.4"
    lines[99] = " ".join(parts)
    bad.write_text("\n".join(lines) + "\n")
    r = run_cli("validate", str(bad))
    assert r.returncode == 1
    assert r.stderr.strip() == f"tpsim: error: {bad}:100: position_y is not a number: '12.3.4'"
    assert "Traceback" not in r.stderr


def test_validate_ok_and_folder(
    real_train: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["validate", str(real_train)]) == 0
    assert "53 files valid" in capsys.readouterr().out
    shutil.copy(sorted(real_train.glob("*.txt"))[0], tmp_path / "a.txt")
    (tmp_path / "b.txt").write_text("0 1 1 1 1\n0 1 1 1 1\n")
    assert main(["validate", str(tmp_path)]) == 1
    assert "b.txt:2: object_id 1 appears twice in frame 0" in capsys.readouterr().err


def test_evaluate_writes_results(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    data = tmp_path / "d.txt"
    data.write_text(
        "".join(
            f"{f} 1 1 {2.0 * f:.3f} 0 0 4 2 1.5 0\n{f} 2 3 0 {0.5 * f:.3f} 0 .5 .5 1.7 0\n"
            for f in range(12)
        )
    )
    rc = main(
        [
            "evaluate",
            "--model",
            "cv",
            "--data",
            str(data),
            "--obs",
            "4",
            "--pred",
            "4",
            "--out",
            str(tmp_path / "res"),
            "--name",
            "x",
            "--export",
            str(tmp_path / "pred.txt"),
            "--no-progress",
        ]
    )
    assert rc == 0
    out = capsys.readouterr().out
    assert "WSADE 0.000 m" in out
    d = json.loads((tmp_path / "res" / "x.json").read_text())
    assert d["groups"]["total"]["count"] == 4 and d["windows"] == 2
    assert (tmp_path / "res" / "x.md").read_text().startswith("# cv")
    assert main(["validate", str(tmp_path / "pred.txt")]) == 0


def test_evaluate_missing_data_says_how_to_get_it(tmp_path: Path) -> None:
    r = run_cli("evaluate", "--data", str(tmp_path / "none"))
    assert (
        r.returncode == 1 and "download the ApolloScape" in r.stderr and "Traceback" not in r.stderr
    )


def test_evaluate_real_cv_6_6(
    real_train: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    rc = main(
        [
            "evaluate",
            "--model",
            "cv",
            "--data",
            str(real_train),
            "--split",
            "test",
            "--obs",
            "6",
            "--pred",
            "6",
            "--out",
            str(tmp_path),
            "--no-progress",
        ]
    )
    assert rc == 0
    out = capsys.readouterr().out
    assert "WSADE" in out and "WSFDE" in out
    d = json.loads((tmp_path / "cv_test_o6p6.json").read_text())
    assert d["sources"] == 10 and d["wsade"] > 0


def _tiny(tmp_path: Path) -> Path:
    data = tmp_path / "d.txt"
    data.write_text(
        "".join(
            f"{f} 1 1 {2.0 * f:.3f} 0 0 4 2 1.5 0\n{f} 2 3 0 {0.5 * f:.3f} 0 .5 .5 1.7 0\n"
            for f in range(12)
        )
    )
    return data


def test_evaluate_checks_every_output_before_the_work(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    import tpsim.metrics.evaluation

    data = _tiny(tmp_path)

    def no_work(*args: object, **kwargs: object) -> None:
        raise AssertionError("evaluated although an output is refused")

    monkeypatch.setattr(tpsim.metrics.evaluation, "evaluate_windows", no_work)
    (tmp_path / "pred.txt").write_text("precious")
    cases = {
        "an unwritable --out": (["--out", "/proc/tpsim-test/res"], "cannot write --out"),
        "an unwritable --export": (
            ["--out", str(tmp_path / "r"), "--export", "/proc/tpsim-test/p.txt"],
            "cannot write --export",
        ),
        "an existing --export": (
            ["--out", str(tmp_path / "r"), "--export", str(tmp_path / "pred.txt")],
            "exists (pass --overwrite",
        ),
        "the input as --export": (
            ["--out", str(tmp_path / "r"), "--export", str(data), "--overwrite"],
            "is the input file",
        ),
    }
    for case, (extra, fragment) in cases.items():
        assert (
            main(["evaluate", "--model", "cv", "--data", str(data), "--no-progress", *extra]) == 1
        ), case
        err = capsys.readouterr()
        assert fragment in err.err and ".tmp" not in err.err and "WSADE" not in err.out, (case, err)
    assert (tmp_path / "pred.txt").read_text() == "precious" and not (tmp_path / "r").exists()


@pytest.mark.parametrize("folder", ["a generate run", "a train run", "a sweep", "any folder"])
def test_evaluate_out_refuses_folders_tpsim_did_not_make_for_results(
    tmp_path: Path, folder: str, capsys: pytest.CaptureFixture[str]
) -> None:
    data = _tiny(tmp_path)
    out = tmp_path / "out"
    out.mkdir()
    marker = {
        "a generate run": "metadata.json",
        "a train run": "config.json",
        "a sweep": "sweep.toml",
        "any folder": "notes.txt",
    }[folder]
    (out / marker).write_text("precious")
    (out / "cv_all_o4p6.json").write_text("precious")  # what evaluate would replace
    assert (
        main(["evaluate", "--model", "cv", "--data", str(data), "--out", str(out), "--no-progress"])
        == 1
    )
    assert "not an output folder tpsim wrote" in capsys.readouterr().err
    assert sorted(p.name for p in out.iterdir()) == sorted([marker, "cv_all_o4p6.json"])
    assert (out / "cv_all_o4p6.json").read_text() == "precious"


def test_evaluate_reruns_into_its_results_folder(tmp_path: Path) -> None:
    data = _tiny(tmp_path)
    args = [
        "evaluate",
        "--model",
        "cv",
        "--data",
        str(data),
        "--out",
        str(tmp_path / "res"),
        "--no-progress",
    ]
    assert main(args) == 0 and main([*args, "--name", "other"]) == 0 and main(args) == 0
    assert sorted(p.name for p in (tmp_path / "res").iterdir()) == [
        "cv_all_o4p6.json",
        "cv_all_o4p6.md",
        "other.json",
        "other.md",
    ]


def test_validate_of_a_fifo_says_what_it_is(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Issue 23, 21: a FIFO was reported as "no such file"."""
    import os

    fifo = tmp_path / "pipe.txt"
    os.mkfifo(fifo)
    assert main(["validate", str(fifo)]) == 1
    assert capsys.readouterr().err == f"tpsim: error: {fifo}: not a regular file or a folder\n"
    assert main(["validate", str(tmp_path / "nothing.txt")]) == 1
    assert "no such file or folder" in capsys.readouterr().err
