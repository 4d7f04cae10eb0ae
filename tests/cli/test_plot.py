from __future__ import annotations

from pathlib import Path

import pytest

from tests.sweep.fakes import fake_tracks
from tpsim.cli.main import main
from tpsim.format.io import write_tracks
from tpsim.sweep import resolve_sweep, run_sweep


def test_overlay_for_any_data(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    data = tmp_path / "data"
    write_tracks(fake_tracks(2.0, 0, 30.0), data / "a_0_frame.txt")
    png = tmp_path / "fig.png"
    assert (
        main(
            [
                "plot",
                "--model",
                "cv",
                "--model",
                "kalman",
                "--data",
                str(data),
                "--out",
                str(png),
                "--windows",
                "3",
            ]
        )
        == 0
    )
    assert png.stat().st_size > 10_000 and png.read_bytes()[:4] == b"\x89PNG"
    assert f"wrote {png}" in capsys.readouterr().out


def test_overlay_of_real_file(real_train: Path, tmp_path: Path) -> None:
    png = tmp_path / "real.png"
    src = sorted(real_train.glob("*.txt"))[0]
    assert main(["plot", "--model", "cv", "--data", str(src), "--out", str(png)]) == 0
    assert png.stat().st_size > 10_000


def test_redraw_a_sweep(tmp_path: Path) -> None:
    from tests.sweep.fakes import fake_generate

    out = tmp_path / "sw"
    sweep = resolve_sweep(
        {
            "scenarios": ["fakecross"],
            "densities": [1, 2],
            "duration": 30,
            "out": str(out),
            "real_data": False,
            "overlay_windows": 0,
            "workers": 1,
        }
    )
    run_sweep(sweep, generate=fake_generate, progress=False)
    redo = tmp_path / "redo"
    assert main(["plot", "--sweep", str(out), "--out", str(redo)]) == 0
    for name in ("error_vs_density_ade.png", "error_vs_horizon.png", "traffic_per_cell.png"):
        assert (redo / name).read_bytes() == (out / "plots" / name).read_bytes()


def test_plot_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["plot", "--model", "cv"]) == 1
    assert "give either --data DIR" in capsys.readouterr().err
    assert main(["plot", "--model", "nope", "--data", str(tmp_path)]) == 1
    assert "unknown model 'nope'" in capsys.readouterr().err
    assert main(["plot", "--sweep", str(tmp_path)]) == 1
    assert "not a sweep output folder" in capsys.readouterr().err
