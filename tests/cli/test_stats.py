"""``tpsim stats`` through the CLI entry point."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tpsim.cli.main import main


def test_stats_prints_and_writes_json(
    tiny_file: Path, tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    j = tmp_path / "s.json"
    assert main(["stats", str(tiny_file), str(tiny_file.parent), "--json", str(j)]) == 0
    out = capsys.readouterr().out
    assert "agents per frame (mean)" in out and "vehicle: speed median, moving [m/s]" in out
    data = json.loads(j.read_text())
    s = data[str(tiny_file)]
    assert s["agents_per_frame_max"] == 3 and s["classes"]["vehicle"]["speed_median"] == 4.0


def test_stats_on_missing_path_is_a_clear_error(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    assert main(["stats", str(tmp_path / "nothing")]) == 1
    assert "tpsim: error:" in capsys.readouterr().err
    (tmp_path / "empty").mkdir()
    assert main(["stats", str(tmp_path / "empty")]) == 1
    assert "no trajectory files" in capsys.readouterr().err


def _write(path: Path, rows: list[tuple[int, int, int, float, float]]) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("".join(f"{f} {o} {t} {x:.3f} {y:.3f} 0 1 1 1 0\n" for f, o, t, x, y in rows))
    return path


def test_stats_against_prints_w1_writes_json_and_figures(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    # reference: 5 files (split train = 4 of them) of a pedestrian at 1 m/s; source: one at 2 m/s
    for i in range(5):
        _write(tmp_path / "real" / f"r{i}.txt", [(f, 1, 3, 0.5 * f, 0.0) for f in range(6)])
    src = _write(tmp_path / "sim" / "s.txt", [(f, 1, 3, 1.0 * f, 0.0) for f in range(6)])
    j, figs = tmp_path / "out" / "r.json", tmp_path / "figs"
    argv = [
        "stats",
        str(src),
        "--against",
        str(tmp_path / "real"),
        "--split",
        "train",
        "--json",
        str(j),
        "--figures",
        str(figs),
    ]
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert "CV one-step error [m]" in out and "W1" in out and "pedestrian" in out
    data = json.loads(j.read_text())
    ref = f"{tmp_path / 'real'} (train)"
    assert data["reference"] == ref and data["sources"] == [ref, str(src)]
    assert data["summaries"][str(src)]["pedestrian"]["speed"]["w1"] == pytest.approx(1.0)
    assert (
        data["summaries"][ref]["pedestrian"]["speed"]["n"] == 4 * 5
    )  # 4 train files, 5 steps each
    assert data["summaries"][str(src)]["vehicle"]["speed"]["median"] is None
    assert sorted(p.name for p in figs.iterdir()) == sorted(
        f"{n}.png"
        for n in ("speed", "accel", "heading_rate", "cv_error", "nn_distance", "duration", "gaps")
    )
    first = (figs / "speed.png").read_bytes()
    assert main(argv) == 1  # the --json file exists
    assert "r.json: exists (pass --overwrite" in capsys.readouterr().err
    assert main([*argv, "--overwrite"]) == 0  # the figures folder is --figures' own: replaced
    assert (figs / "speed.png").read_bytes() == first  # deterministic figures


def test_figures_refuse_a_folder_tpsim_did_not_make(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    for i in range(5):
        _write(tmp_path / "real" / f"r{i}.txt", [(f, 1, 3, 0.5 * f, 0.0) for f in range(6)])
    run = tmp_path / "run"  # a generate output: its files must not be replaced by figures
    run.mkdir()
    (run / "metadata.json").write_text("{}")
    (run / "speed.png").write_text("precious")
    for folder in (run, tmp_path / "real"):
        assert (
            main(
                [
                    "stats",
                    str(tmp_path / "real" / "r0.txt"),
                    "--against",
                    str(tmp_path / "real"),
                    "--figures",
                    str(folder),
                ]
            )
            == 1
        )
        assert (
            "not an output folder tpsim wrote (it holds other files than the feature PNGs)"
            in capsys.readouterr().err
        )
    assert (run / "speed.png").read_text() == "precious" and sorted(
        p.name for p in run.iterdir()
    ) == ["metadata.json", "speed.png"]


def test_stats_against_errors(
    tmp_path: Path, tiny_file: Path, capsys: pytest.CaptureFixture
) -> None:
    assert main(["stats", str(tiny_file), "--against", str(tmp_path / "nothing")]) == 1
    assert "nothing: no such file or folder" in capsys.readouterr().err
    assert main(["stats", str(tiny_file), "--against", str(tiny_file), "--split", "dev"]) == 1
    assert "unknown split 'dev'" in capsys.readouterr().err
    assert main(["stats", str(tiny_file), "--figures", str(tmp_path / "f")]) == 1
    assert "--figures needs --against" in capsys.readouterr().err
    assert not (tmp_path / "f").exists()
