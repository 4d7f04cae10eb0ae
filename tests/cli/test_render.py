from __future__ import annotations

from pathlib import Path

import pytest

from tpsim.cli.main import main


def test_render_a_sumo_run_on_its_map(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from PIL import Image

    run = tmp_path / "cr"
    assert main(["generate", "--scenario", "crossroad", "--duration", "20", "--seed", "1", "--out", str(run),
                 "--no-progress"]) == 0
    gif = tmp_path / "cr.gif"
    assert main(["render", str(run), "--model", "cv", "--from", "10", "--frames", "8", "--ids", "--out", str(gif)]) == 0
    assert "(8 frames, on the road map)" in capsys.readouterr().out
    assert (run / "signals.json").is_file()  # the crossroad has a traffic light; its states are logged
    with Image.open(gif) as im:
        assert im.n_frames == 8


def test_render_errors(tiny_file: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["render", str(tmp_path / "nope"), "--out", str(tmp_path / "a.gif")]) == 1
    assert "no such file or folder" in capsys.readouterr().err
    assert main(["render", str(tiny_file.parent), "--out", str(tmp_path / "a.gif")]) == 1
    assert "not a run folder (no metadata.json)" in capsys.readouterr().err
    assert main(["render", str(tiny_file), "--out", str(tmp_path / "a.avi")]) == 1
    assert "unknown clip format '.avi'" in capsys.readouterr().err
    assert main(["render", str(tiny_file), "--from", "50", "--out", str(tmp_path / "a.gif")]) == 1
    assert "no frame in 50.." in capsys.readouterr().err
    assert main(["render", str(tiny_file), "--out", str(tmp_path / "a.gif")]) == 0
    assert "(2 frames, no map)" in capsys.readouterr().out
