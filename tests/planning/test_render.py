from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tpsim.cli.main import main
from tpsim.planning.closed_loop import evaluate


def test_recorded_episode_frames() -> None:
    clips: list = []
    summary, logs = evaluate(
        "tpsim/Crossroad-v0", "cv", 2, seed=0, density=0.5, max_steps=6, render=1, clips=clips
    )
    assert len(clips) == 1  # only the first episode is recorded
    seed, frames, road = clips[0]
    assert seed == 0 and len(frames) == logs[0].steps == 6
    assert road is not None and any(
        k == "crossing" for k, _ in road.areas
    )  # the SUMO network's map
    for f in frames:
        n = len(f.xy)
        assert f.ego == n - 1 and f.object_id[f.ego] == 0
        np.testing.assert_allclose(f.plan[0], f.xy[f.ego])  # the plan starts at the ego
        assert f.predictions["cv"].shape == (n, 6, 2)
        assert np.isnan(f.predictions["cv"][f.ego]).all()  # nobody predicts the ego
    # the ego drives along its plan: the next frame's ego lies on the segment to the first planned
    # point
    a, b = frames[0], frames[1]
    step = np.linalg.norm(b.xy[b.ego] - a.xy[a.ego])
    assert step == pytest.approx(np.linalg.norm(a.plan[1] - a.plan[0]), abs=0.5)


def test_plan_eval_render_writes_clips(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from PIL import Image

    assert (
        main(
            [
                "plan-eval",
                "--env",
                "tpsim/Crossroad-v0",
                "--predictor",
                "cv",
                "--episodes",
                "2",
                "--render",
                "2",
                "--density",
                "0.5",
                "--max-steps",
                "4",
                "--out",
                str(tmp_path),
                "--name",
                "run",
                "--no-progress",
            ]
        )
        == 0
    )
    clips = sorted((tmp_path / "run_clips").glob("*.gif"))
    assert [c.name for c in clips] == ["seed0.gif", "seed1.gif"]
    with Image.open(clips[0]) as im:
        assert im.n_frames == 4
    assert "seed1.gif (4 frames)" in capsys.readouterr().out
