import json

from tpsim.cli.main import main


def test_plan_eval_writes_results(tmp_path, capsys):
    rc = main(["plan-eval", "--env", "tpsim/Crossroad-v0", "--predictor", "cv", "--episodes", "2", "--seed", "0",
               "--density", "0.5", "--max-steps", "10", "--out", str(tmp_path), "--name", "run", "--no-progress"])
    assert rc == 0
    data = json.loads((tmp_path / "run.json").read_text())
    assert data["episodes"] == 2 and data["predictor"] == "cv"
    assert set(data["collision_rate_by_class"]) == {"vehicle", "pedestrian", "bicycle", "other"}
    assert "min TTC" in (tmp_path / "run.md").read_text()
    assert "collision rate" in capsys.readouterr().out


def test_plan_eval_unknown_env_is_a_one_line_error(tmp_path, capsys):
    rc = main(["plan-eval", "--env", "tpsim/Nope-v0", "--episodes", "1", "--out", str(tmp_path)])
    assert rc == 1
    assert "unknown env" in capsys.readouterr().err
    assert not list(tmp_path.iterdir())
