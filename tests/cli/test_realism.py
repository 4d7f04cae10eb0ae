"""``tpsim realism`` through the CLI entry point on tiny hand-made folders."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from tpsim.cli.main import main
from tpsim.cli.realism import parse_source


def _write_folder(folder: Path, files: int, seed: int, noise: float) -> Path:
    """``files`` one-minute files of 40 frames: 4 agents of each of the types 1, 3, 4 walking with
    noise."""
    folder.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(seed)
    for i in range(files):
        lines = []
        for obj in range(12):
            otype = (1, 3, 4)[obj % 3]
            speed = {1: 2.0, 3: 0.6, 4: 1.5}[otype]
            ang = rng.uniform(0, 2 * np.pi) + np.cumsum(rng.normal(0, 0.1, 40))
            pos = rng.uniform(0, 60, 2) + np.cumsum(
                speed * np.stack([np.cos(ang), np.sin(ang)], 1), 0
            )
            pos += rng.normal(0, noise, pos.shape)
            lines += [
                f"{f} {obj + 1} {otype} {x:.3f} {y:.3f} 0 4 2 1.5 {a:.3f}"
                for f, ((x, y), a) in enumerate(zip(pos, ang, strict=True))
            ]
        (folder / f"f{i}.txt").write_text(
            "\n".join(sorted(lines, key=lambda s: int(s.split()[0]))) + "\n"
        )
    return folder


@pytest.fixture
def data(tmp_path: Path) -> tuple[Path, Path, Path]:
    real = _write_folder(tmp_path / "real", 5, 0, 0.05)  # split train = files 0-3, test = file 4
    sim = [_write_folder(tmp_path / f"sim_s{s}", 2, 10 + s, 0.0) for s in (1, 2)]
    return real, sim[0], sim[1]


def _strict(path: Path) -> dict:
    def refuse(name: str) -> None:
        raise AssertionError(f"non-strict JSON constant {name}")

    return json.loads(path.read_text(), parse_constant=refuse)


def test_realism_writes_three_levels_with_replicates(
    data: tuple[Path, Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    real, _, _ = data
    out = tmp_path / "report"
    argv = [
        "realism",
        str(real),
        f"sim={tmp_path}/sim_s{{seed}}",
        "--seeds",
        "1,2",
        "--out",
        str(out),
        "--max-windows",
        "20",
        "--models",
        "cv,kalman,still",
    ]
    assert main(argv) == 0
    doc = _strict(out / "realism.json")
    assert [s["label"] for s in doc["sources"]] == ["real test split (ceiling)", "sim"]
    assert doc["sources"][1]["replicates"] == 2 and doc["sources"][1]["paths"][1].endswith("sim_s2")
    assert doc["reference"] == {"label": "real train", "files": 4}
    feats = doc["features"]["sources"]["sim"]
    assert len(feats) == 2 and 0 < feats[0]["likelihood"]["speed"]["pedestrian"] <= 1
    assert len(feats[0]["structure"]["classes"]["vehicle"]["median_square"]) == 6
    assert set(doc["discriminator"]) == {"gbt", "mlp"}
    disc = doc["discriminator"]["gbt"]["sim"][0]
    assert set(disc) == {"motion", "motion+box"} and disc["motion"]["vehicle"]["n_per_side"] == 20
    assert len(disc["motion"]["vehicle"]["fold_auc"]) == 5
    prof = doc["models"]
    assert prof["predictors"] == ["cv", "kalman", "still"]
    assert prof["sources"]["sim"][1]["ratio_to_cv"]["cv"] == 1.0
    md = (out / "realism.md").read_text()
    for part in (
        "## Features",
        "## Discriminator",
        "## Models",
        "Structure function, pedestrian",
        "kalman / CV",
        "±",
    ):
        assert part in md
    figs = sorted(p.name for p in (out / "figures").iterdir())
    assert "structure.png" in figs and "cv_error.png" in figs
    assert "wrote" in capsys.readouterr().out
    first = (out / "realism.json").read_bytes()
    assert main(argv) == 1  # exists: refused without --overwrite, untouched
    assert "--overwrite" in capsys.readouterr().err and (out / "realism.json").read_bytes() == first


def test_realism_one_level_and_split_all(data: tuple[Path, Path, Path], tmp_path: Path) -> None:
    real, s1, _ = data
    out = tmp_path / "r"
    assert (
        main(
            [
                "realism",
                str(real),
                str(s1),
                "--out",
                str(out),
                "--split",
                "all",
                "--levels",
                "features",
                "--no-figures",
            ]
        )
        == 0
    )
    doc = _strict(out / "realism.json")
    assert [s["label"] for s in doc["sources"]] == [
        str(s1)
    ]  # no ceiling when the reference is every file
    assert "discriminator" not in doc and "models" not in doc and not (out / "figures").exists()
    first = (out / "realism.json").read_bytes()
    assert (
        main(
            [
                "realism",
                str(real),
                str(s1),
                "--out",
                str(out),
                "--split",
                "all",
                "--levels",
                "features",
                "--no-figures",
                "--overwrite",
            ]
        )
        == 0
    )
    assert (out / "realism.json").read_bytes() == first  # deterministic


@pytest.mark.parametrize(
    "extra, message",
    [
        (["--levels", "features,vibes"], "unknown level"),
        (["--split", "dev"], "unknown split"),
        (["--classifier", "svm"], "unknown 'svm'"),
        (["--models", "cv,nosuchmodel"], "unknown model"),
        (["--seeds", "1,x"], "--seeds"),
    ],
)
def test_bad_options_are_one_line_errors(
    data: tuple[Path, Path, Path],
    tmp_path: Path,
    extra: list[str],
    message: str,
    capsys: pytest.CaptureFixture,
) -> None:
    real, s1, _ = data
    out = tmp_path / "bad"
    assert main(["realism", str(real), str(s1), "--out", str(out), *extra]) == 1
    err = capsys.readouterr().err
    assert err.startswith("tpsim: error:") and message in err and len(err.strip().splitlines()) == 1
    assert not out.exists()


def test_bad_paths_leave_nothing(
    data: tuple[Path, Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    real, s1, _ = data
    out = tmp_path / "none"
    assert main(["realism", str(tmp_path / "nowhere"), str(s1), "--out", str(out)]) == 1
    assert "nowhere" in capsys.readouterr().err
    assert main(["realism", str(real), str(tmp_path / "missing_sim"), "--out", str(out)]) == 1
    assert "missing_sim" in capsys.readouterr().err
    assert main(["realism", str(real), f"x={tmp_path}/sim_s{{seed}}", "--out", str(out)]) == 1
    assert "--seeds" in capsys.readouterr().err
    bad = tmp_path / "broken"
    bad.mkdir()
    (bad / "b.txt").write_text("0 1 1 0.0 zero\n")
    assert main(["realism", str(real), str(bad), "--out", str(out), "--levels", "features"]) == 1
    err = capsys.readouterr().err
    assert "b.txt:1" in err and "position_y" in err
    assert not out.exists() and not [p for p in tmp_path.iterdir() if p.name.startswith(".none")]


def test_parse_source() -> None:
    assert parse_source("runs/a", None) == ("runs/a", ["runs/a"])
    assert parse_source("A=x,y", None) == ("A", ["x", "y"])
    assert parse_source("A=r_{seed}", [1, 2]) == ("A", ["r_1", "r_2"])
