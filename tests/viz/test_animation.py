from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tpsim.datasets.windows import cut_windows
from tpsim.errors import TpsimError
from tpsim.format.tracks import Tracks
from tpsim.models.predictors.registry import make_predictor
from tpsim.viz.animation import frames_from_tracks, write_clip


def test_predictions_are_refreshed_every_frame(scene: Tracks) -> None:
    cv = make_predictor("cv")
    frames = frames_from_tracks(scene, {"cv": cv}, obs=4, pred=6)
    assert [f.frame for f in frames] == list(range(10))
    for f in frames[:3]:  # fewer than 4 observed frames: nothing to predict from
        assert np.isnan(f.predictions["cv"]).all()
    for f in frames[3:]:
        w = cut_windows(scene.select(scene.frame >= f.frame - 3), 4, 1, stride=1, min_scored=0)
        expect = cv.predict(w[0].scene(), 6).mean if w else None
        if expect is not None:
            np.testing.assert_allclose(f.predictions["cv"], expect)
    # the last frame has no future but is predicted too; the turning bicycle's forecast goes +y
    # there
    last = frames[-1].predictions["cv"][2]
    assert np.all(np.diff(last[:, 1]) > 0) and np.allclose(np.diff(last[:, 0]), 0)
    sliced = frames_from_tracks(scene, {"cv": cv}, start=5, n=3)
    assert [f.frame for f in sliced] == [5, 6, 7]
    np.testing.assert_allclose(sliced[0].predictions["cv"], frames[5].predictions["cv"])


def test_gif_and_mp4(scene: Tracks, tmp_path: Path) -> None:
    from PIL import Image

    frames = frames_from_tracks(scene, {"cv": make_predictor("cv")})
    gif = write_clip(frames, tmp_path / "c.gif", ids=True, size=3, dpi=60)
    with Image.open(gif) as im:
        assert im.n_frames == 10
    again = write_clip(frames, tmp_path / "d.gif", ids=True, size=3, dpi=60)
    assert gif.read_bytes() == again.read_bytes()
    mp4 = write_clip(frames, tmp_path / "c.mp4", size=3, dpi=60)
    assert mp4.read_bytes()[4:8] == b"ftyp"
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "c.gif",
        "c.mp4",
        "d.gif",
    ]  # no temporary left
    with pytest.raises(TpsimError, match="unknown clip format '.avi'"):
        write_clip(frames, tmp_path / "c.avi")


def test_mp4_without_an_encoder_says_how_to_get_one(
    scene: Tracks, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import sys

    monkeypatch.setitem(
        sys.modules, "imageio_ffmpeg", None
    )  # as if the video extra were not installed
    frames = frames_from_tracks(scene, {})
    with pytest.raises(TpsimError, match=r"pip install 'tpsim\[video\]'"):
        write_clip(frames, tmp_path / "c.mp4")
    assert not list(tmp_path.iterdir())


def test_signal_colours_follow_the_frame(scene: Tracks, tmp_path: Path) -> None:
    from tests.viz.test_maps import fake_sumo_run
    from tpsim.viz.maps import map_for_run, signal_colours, signal_states

    run = fake_sumo_run(tmp_path)
    road, states = map_for_run(run), signal_states(run)
    frames = frames_from_tracks(
        scene, {}, start=0, n=3, signals=lambda f: signal_colours(road, states, f)
    )
    assert frames[0].signals.count("limegreen") == 6 and "limegreen" not in frames[1].signals
    assert set(frames[2].signals) == {"gold"}
    write_clip(frames, tmp_path / "s.gif", road=road, size=3, dpi=60)
