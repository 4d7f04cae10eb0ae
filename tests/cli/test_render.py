from __future__ import annotations

from pathlib import Path

import pytest

from tpsim.cli.main import main


def test_render_a_sumo_run_on_its_map(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from PIL import Image

    run = tmp_path / "cr"
    assert (
        main(
            [
                "generate",
                "--scenario",
                "crossroad",
                "--duration",
                "20",
                "--seed",
                "1",
                "--out",
                str(run),
                "--no-progress",
            ]
        )
        == 0
    )
    gif = tmp_path / "cr.gif"
    assert (
        main(
            [
                "render",
                str(run),
                "--model",
                "cv",
                "--from",
                "10",
                "--frames",
                "8",
                "--ids",
                "--out",
                str(gif),
            ]
        )
        == 0
    )
    assert "(8 frames, on the road map)" in capsys.readouterr().out
    assert (
        run / "signals.json"
    ).is_file()  # the crossroad has a traffic light; its states are logged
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


def test_render_checks_its_out_first_and_needs_overwrite(
    tiny_file: Path,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    import tpsim.viz.animation

    gif = tmp_path / "a.gif"
    gif.write_bytes(b"precious")

    def no_work(*args: object, **kwargs: object) -> None:
        raise AssertionError("drew frames although --out is refused")

    monkeypatch.setattr(tpsim.viz.animation, "frames_from_tracks", no_work)
    assert main(["render", str(tiny_file), "--out", str(gif)]) == 1
    assert "a.gif: exists (pass --overwrite to replace it)" in capsys.readouterr().err
    assert main(["render", str(tiny_file), "--out", "/proc/tpsim-test/a.gif"]) == 1
    err = capsys.readouterr().err
    assert "cannot write --out" in err and ".tmp" not in err
    monkeypatch.undo()
    assert main(["render", str(tiny_file), "--out", str(gif), "--overwrite"]) == 0
    assert gif.read_bytes()[:6] == b"GIF89a"


def test_render_uses_a_temporary_name_of_its_own(tiny_file: Path, tmp_path: Path) -> None:
    """What another render at the same moment would hold (the old fixed name) is not touched."""
    (tmp_path / ".a.tmp.gif").mkdir()
    (tmp_path / ".a.gif.tmp.png").mkdir()
    assert main(["render", str(tiny_file), "--out", str(tmp_path / "a.gif")]) == 0
    assert sorted(p.name for p in tmp_path.iterdir() if p.name != tiny_file.name) == [
        ".a.gif.tmp.png",
        ".a.tmp.gif",
        "a.gif",
    ]


def test_two_renders_into_one_new_file_have_one_winner(tiny_file: Path, tmp_path: Path) -> None:
    import os
    import subprocess
    import sys

    other = tmp_path / "other.txt"
    other.write_text(tiny_file.read_text().replace("5.600", "6.600"))
    solo = {}
    for src in (tiny_file, other):
        solo[src] = tmp_path / f"solo_{src.stem}.gif"
        assert main(["render", str(src), "--out", str(solo[src])]) == 0
    out = tmp_path / "both.gif"
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[2])}
    procs = {
        src: subprocess.Popen(
            [sys.executable, "-m", "tpsim.cli.main", "render", str(src), "--out", str(out)],
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for src in (tiny_file, other)
    }
    ends = {src: (p.wait(timeout=120), p.stderr.read()) for src, p in procs.items()}
    winners = [src for src, (rc, _) in ends.items() if rc == 0]
    assert len(winners) == 1, ends
    loser = next(src for src in ends if src not in winners)
    assert ends[loser][0] == 1 and "both.gif: exists (pass --overwrite" in ends[loser][1]
    assert out.read_bytes() == solo[winners[0]].read_bytes()
