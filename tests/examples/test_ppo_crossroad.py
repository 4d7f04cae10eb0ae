"""Smoke test of examples/ppo_crossroad.py: a few hundred PPO steps through async SUMO envs."""

import importlib.util
import json
from pathlib import Path

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "ppo_crossroad.py"


def test_ppo_example_trains_both_variants_and_evaluates(tmp_path):
    spec = importlib.util.spec_from_file_location("ppo_crossroad", EXAMPLE)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    assert (
        mod.main(
            [
                "--timesteps",
                "200",
                "--n-envs",
                "2",
                "--eval-episodes",
                "1",
                "--seeds",
                "0,1",
                "--observation",
                "apollo",
                "--out",
                str(tmp_path),
            ]
        )
        == 0
    )
    data = json.loads((tmp_path / "ppo_crossroad.json").read_text())
    assert set(data["results"]) == {"with predictions", "without predictions"}
    for per_seed in data["results"].values():
        assert set(per_seed) == {"0", "1"}
        for r in per_seed.values():
            assert 0.0 <= r["route_completion"] <= 1.0 and r["episodes"] == 1
    assert (tmp_path / "learning_curve.png").stat().st_size > 0
    # two single-seed runs combine into the same report
    assert (
        mod.main(["--combine", str(tmp_path), str(tmp_path), "--out", str(tmp_path / "both")]) == 0
    )
    both = json.loads((tmp_path / "both" / "ppo_crossroad.json").read_text())
    assert (
        both["results"] == data["results"]
        and "--combine" in (tmp_path / "both" / "ppo_crossroad.md").read_text()
    )
    assert data["envelope"]["command"].startswith(
        "python examples/ppo_crossroad.py --timesteps 200"
    )
    assert "--combine" in both["envelope"]["command"] and both["envelope"]["files"] == [
        "learning_curve.png"
    ]
    assert data["envelope"]["files"] == ["learning_curve.png"]  # the figure is covered by it
    assert (tmp_path / "ppo_crossroad.md").read_text().startswith("<!-- envelope: ")


def test_without_predictions_the_observation_is_smaller():
    import gymnasium as gym

    spec = importlib.util.spec_from_file_location("ppo_crossroad", EXAMPLE)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    with_p = mod.observation_wrapper(True)(gym.make(mod.ENV_ID, predictor="cv"))
    without = mod.observation_wrapper(False)(gym.make(mod.ENV_ID, predictor="cv"))
    k, pred = 8, 6
    assert (
        with_p.observation_space.shape[0] - without.observation_space.shape[0]
        == k * pred * 2 + k * pred * 3 + 1
    )
    with_p.close()
    without.close()
