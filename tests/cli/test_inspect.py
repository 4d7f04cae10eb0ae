from __future__ import annotations

import csv
from pathlib import Path

import pytest

from tests.sweep.fakes import fake_tracks
from tpsim.cli.main import main
from tpsim.format.io import write_tracks


@pytest.fixture
def data(tmp_path: Path) -> Path:
    d = tmp_path / "data"
    write_tracks(fake_tracks(2.0, 0, 30.0), d / "a_0_frame.txt")
    write_tracks(fake_tracks(2.0, 1, 30.0), d / "b_0_frame.txt")
    return d


def read_csv(path: Path) -> list[dict[str, str]]:
    with path.open() as fh:
        return list(csv.DictReader(fh))


def test_worst_versus(data: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "insp"
    assert (
        main(
            [
                "inspect",
                "--model",
                "cv",
                "--versus",
                "still",
                "--data",
                str(data),
                "--worst",
                "4",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    assert "4 cases" in capsys.readouterr().out
    rows = read_csv(out / "cases.csv")
    assert len(rows) == 4
    assert list(rows[0])[:5] == ["rank", "file", "frame", "agent", "class"]
    assert {
        "ade_cv",
        "fde_cv",
        "ade_still",
        "fde_still",
        "delta_ade",
        "speed",
        "heading_change",
        "nn",
    } <= set(rows[0])
    delta = [float(r["delta_ade"]) for r in rows]
    assert delta == sorted(delta, reverse=True)
    for r in rows:
        assert float(r["delta_ade"]) == pytest.approx(
            float(r["ade_cv"]) - float(r["ade_still"]), abs=2e-3
        )
        assert (out / r["figure"]).read_bytes()[:4] == b"\x89PNG"
    page = (out / "index.html").read_text()
    assert page.count("<tr>") == 5 and page.count("<img ") == 4
    assert "| 1 |" in (out / "cases.md").read_text()
    # rerunning replaces the folder (an inspect output) in place
    assert (
        main(
            [
                "inspect",
                "--model",
                "cv",
                "--data",
                str(data),
                "--class",
                "pedestrian",
                "--where",
                "ade > 0.05 and speed > 0.1",
                "--max-figures",
                "2",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    rows = read_csv(out / "cases.csv")
    assert (
        main(
            [
                "inspect",
                "--model",
                "cv",
                "--data",
                str(data),
                "--stratum",
                "moving",
                "--max-figures",
                "0",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    moving = read_csv(out / "cases.csv")
    assert moving and all(
        r["stratum"].startswith("moving+") and float(r["speed"]) >= 0.5 for r in moving
    )
    # (the CSV rounds to 1 mm, so a value just above the bound may read as the bound)
    assert rows and all(
        r["class"] == "pedestrian" and float(r["ade_cv"]) >= 0.05 and float(r["speed"]) >= 0.1
        for r in rows
    )


def test_same_input_same_bytes(data: Path, tmp_path: Path) -> None:
    outs = [tmp_path / "one", tmp_path / "two"]
    for out in outs:
        assert (
            main(
                [
                    "inspect",
                    "--model",
                    "kalman",
                    "--data",
                    str(data),
                    "--worst",
                    "3",
                    "--max-figures",
                    "1",
                    "--where",
                    "frame >= 6",
                    "--out",
                    str(out),
                ]
            )
            == 0
        )
    files = sorted(p.relative_to(outs[0]) for p in outs[0].rglob("*") if p.is_file())
    assert [str(f) for f in files] == [
        "cases.csv",
        "cases.md",
        "figures/case_001.png",
        "index.html",
    ]
    for f in files:  # the page and the markdown name their --out in the command they quote
        a, b = ((o / f).read_bytes().replace(str(o).encode(), b"OUT") for o in outs)
        assert a == b, f
    assert all(int(r["frame"]) >= 6 for r in read_csv(outs[0] / "cases.csv"))


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--where", "ade >> 3"], "--where: expected a number"),
        (["--where", "wsade > 3"], "--where: unknown field 'wsade'"),
        (["--class", "truck"], "--class: unknown class 'truck'"),
        (
            ["--stratum", "wobbly"],
            "--stratum: unknown stratum 'wobbly' (choose from moving, stopped",
        ),
        (["--model", "nope"], "unknown model 'nope'"),
    ],
)
def test_bad_input_leaves_nothing(
    data: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], args: list[str], message: str
) -> None:
    out = tmp_path / "insp"
    assert main(["inspect", "--model", "cv", "--data", str(data), "--out", str(out), *args]) == 1
    err = capsys.readouterr().err
    assert err.startswith("tpsim: error: ") and message in err and err.count("\n") == 1
    assert not out.exists() and [p.name for p in tmp_path.iterdir()] == ["data"]


def test_refuses_a_foreign_folder(
    data: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["inspect", "--model", "cv", "--data", str(data), "--out", str(data)]) == 1
    assert "is not an inspect output folder" in capsys.readouterr().err


def test_real_test_split_trafficpredict_versus_cv(real_train: Path, tmp_path: Path) -> None:
    out = tmp_path / "insp"
    assert (
        main(
            [
                "inspect",
                "--model",
                "trafficpredict",
                "--versus",
                "cv",
                "--data",
                str(real_train),
                "--split",
                "test",
                "--worst",
                "3",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    rows = read_csv(out / "cases.csv")
    assert len(rows) == 3 and all(float(r["delta_ade"]) > 0 for r in rows)
    assert all(r["file"].startswith("result_") for r in rows)
