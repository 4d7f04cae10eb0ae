import json

import pytest

from tpsim.cli.main import main


def test_plan_eval_writes_results(tmp_path, capsys):
    rc = main(
        [
            "plan-eval",
            "--env",
            "tpsim/Crossroad-v0",
            "--predictor",
            "cv",
            "--episodes",
            "2",
            "--seed",
            "0",
            "--density",
            "1",
            "--max-steps",
            "12",
            "--out",
            str(tmp_path),
            "--name",
            "run",
            "--no-progress",
        ]
    )
    assert rc == 0
    data = json.loads((tmp_path / "run.json").read_text())
    assert data["episodes"] == 2 and data["predictor"] == "cv"
    assert set(data["collision_rate_by_class"]) == {"vehicle", "pedestrian", "bicycle", "other"}
    for rate in (
        "collision_rate",
        "at_fault_collision_rate",
        "route_completion",
        "hard_braking_rate",
    ):
        lo, hi = data[f"{rate}_ci95"]
        assert 0.0 <= lo <= data[rate] <= hi <= 1.0
    assert data["mean_progress_ci95"][0] <= data["mean_progress"] <= data["mean_progress_ci95"][1]
    assert data["loop_ade_points"] > 0 and data["loop_ade"] > 0
    assert "min TTC" in (tmp_path / "run.md").read_text()
    out = capsys.readouterr().out
    assert "at-fault collision rate" in out and "route completion" in out


@pytest.mark.parametrize("env", ["tpsim/Nope-v0", "CartPole-v1", "highway-v0"])
def test_plan_eval_unknown_env_is_a_one_line_error(tmp_path, capsys, env):
    """Another package's env (issue 23, 11: CartPole-v1 was an internal error, exit 70) is unknown
    too."""
    rc = main(["plan-eval", "--env", env, "--episodes", "1", "--out", str(tmp_path)])
    assert rc == 1
    err = capsys.readouterr().err
    assert err.startswith(f"tpsim: error: unknown env {env!r} (known: ") and err.count("\n") == 1
    assert "tpsim/Crossroad-v0" in err and "CartPole" not in err.split("known:")[1]
    assert not list(tmp_path.iterdir())


def test_plan_eval_with_perception_and_a_family(tmp_path):
    rc = main(
        [
            "plan-eval",
            "--env",
            "tpsim/Crossroad-v0",
            "--family",
            "left_turn",
            "--observation",
            "apollo",
            "--predictor",
            "kalman",
            "--episodes",
            "1",
            "--max-steps",
            "8",
            "--out",
            str(tmp_path),
            "--no-progress",
        ]
    )
    assert rc == 0
    data = json.loads((tmp_path / "plan_Crossroad-v0_left_turn_apollo_kalman_d1.json").read_text())
    assert data["observation"] == "apollo" and data["scenario_family"] == "left_turn"
    assert data["forecast_jitter"] > 0 and 0.0 <= data["mean_score"] <= 1.0
    assert (
        "produced by: tpsim plan-eval --env tpsim/Crossroad-v0 --family left_turn --observation "
        "apollo" in (tmp_path / "plan_Crossroad-v0_left_turn_apollo_kalman_d1.md").read_text()
    )


def test_plan_eval_unknown_family_or_observation_is_a_one_line_error(tmp_path, capsys):
    assert (
        main(
            [
                "plan-eval",
                "--family",
                "roundabout",
                "--episodes",
                "1",
                "--out",
                str(tmp_path),
                "--no-progress",
            ]
        )
        == 1
    )
    assert "--family 'roundabout' is not one of mixed, left_turn" in capsys.readouterr().err
    assert (
        main(
            [
                "plan-eval",
                "--observation",
                "nope",
                "--episodes",
                "1",
                "--out",
                str(tmp_path),
                "--no-progress",
            ]
        )
        == 1
    )
    assert "unknown observation preset 'nope'" in capsys.readouterr().err
    assert not list(tmp_path.iterdir())
