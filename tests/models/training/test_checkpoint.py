import json

import numpy as np
import pytest
import torch

from tests.models.conftest import TINY, TINY_BASE, make_tracks
from tpsim.cli.main import main
from tpsim.datasets.windows import cut_windows
from tpsim.errors import TpsimError
from tpsim.format.io import write_tracks
from tpsim.models.networks.zoo import build_model
from tpsim.models.predictors.learned import LearnedPredictor
from tpsim.models.predictors.registry import make_predictor, pretrained_path
from tpsim.models.training.checkpoint import load_model, make_header, read_tensors, save_checkpoint


class _Payload:
    """Runs code when unpickled (here a harmless print)."""

    def __reduce__(self):
        return (print, ("unpickled code ran",))


@pytest.mark.parametrize("kind,hp", [("tp-nosa", TINY), ("sl", TINY_BASE)])
def test_round_trip(tmp_path, kind, hp):
    torch.manual_seed(0)
    model = build_model(kind, hp)
    path = tmp_path / "m.safetensors"
    save_checkpoint(path, model, make_header(model, 4, 6, {"note": "x"}))
    loaded, header = load_model(path)
    assert header["kind"] == kind and header["hparams"] == model.hparams() and header["obs"] == 4
    assert header["class_map"]["3"] == "pedestrian" and "tpsim_version" in header
    s = cut_windows(make_tracks(), 4, 6)[0].scene()
    a = LearnedPredictor(model).predict(s, 6).mean
    b = make_predictor(str(path)).predict(s, 6).mean
    np.testing.assert_allclose(a, b, atol=1e-6)
    assert loaded.kind == kind


def test_weights_only_pt_accepted_and_pickle_refused(tmp_path):
    model = build_model("ed", TINY_BASE)
    good = tmp_path / "good.pt"
    torch.save(
        {"header": json.dumps(make_header(model, 4, 6)), "state_dict": model.state_dict()}, good
    )
    assert load_model(good)[1]["kind"] == "ed"
    bad = tmp_path / "bad.pt"
    torch.save({"header": "{}", "state_dict": model.state_dict(), "evil": _Payload()}, bad)
    with pytest.raises(TpsimError, match="pickle payload"):
        read_tensors(bad)
    assert main(["evaluate", "--model", str(bad), "--data", str(tmp_path)]) == 1


def test_not_a_checkpoint(tmp_path):
    p = tmp_path / "x.safetensors"
    p.write_bytes(b"garbage")
    with pytest.raises(TpsimError, match="not a safetensors checkpoint"):
        make_predictor(str(p))
    with pytest.raises(TpsimError, match="no shipped 'ed' checkpoint"):
        make_predictor("ed", 4, 6)


@pytest.mark.parametrize("obs", [4, 6])
def test_shipped_checkpoint_loads_and_predicts(obs):
    assert pretrained_path("trafficpredict", obs, 6).exists()
    p = make_predictor("trafficpredict", obs, 6)
    header, _ = read_tensors(pretrained_path("trafficpredict", obs, 6))
    assert (
        header["obs"] == obs
        and header["dtype"] == "float16"
        and header["training"]["data"]["train"]["files"]
    )
    s = cut_windows(make_tracks(), obs, 6)[0].scene()
    m = p.predict(s, 6).mean
    assert np.isfinite(m[s.current]).all()
    # a vehicle driving straight at 8 m/s is forecast ahead of its last position
    i = list(s.object_id).index(1)
    assert m[i, -1, 0] > s.positions[i, -1, 0] + 5


def test_cli_train_then_evaluate(tmp_path):
    data = tmp_path / "data"
    data.mkdir()
    for i in range(2):
        write_tracks(make_tracks(seed=i, source=f"t{i}"), data / f"t_{i}_frame.txt")
    out = tmp_path / "run"
    rc = main(
        [
            "train",
            "--model",
            "ed",
            "--data",
            str(data),
            "--split",
            "all",
            "--epochs",
            "1",
            "--out",
            str(out),
            "--no-progress",
        ]
    )
    assert rc == 0 and (out / "best.safetensors").exists()
    rc = main(
        [
            "evaluate",
            "--model",
            str(out / "best.safetensors"),
            "--data",
            str(data),
            "--out",
            str(tmp_path / "res"),
            "--no-progress",
            "--samples",
            "3",
        ]
    )
    assert rc == 0
    assert main(["train", "--model", "nope", "--data", str(data)]) == 1


def test_checkpoint_from_before_agent_frames_keeps_its_frame(tmp_path):
    """A header whose hparams predate agent frames loads as the scene-frame model it was trained
    as."""
    model = build_model("ed", {**TINY_BASE, "agent_frame": False, "correction_scale": 0.1})
    header = make_header(model, 4, 6)
    header["hparams"] = {
        k: v for k, v in header["hparams"].items() if k not in ("agent_frame", "correction_scale")
    }
    path = tmp_path / "old.safetensors"
    save_checkpoint(path, model, header)
    loaded, _ = load_model(path)
    assert loaded.config.agent_frame is False and loaded.config.correction_scale == 0.1
    fresh = tmp_path / "new.safetensors"
    save_checkpoint(
        fresh, build_model("ed", TINY_BASE), make_header(build_model("ed", TINY_BASE), 4, 6)
    )
    assert load_model(fresh)[0].config.agent_frame is True


def test_checkpoint_from_before_the_shared_base_keeps_independent_class_weights(tmp_path):
    model = build_model("trafficpredict", {**TINY, "shared_base": False})
    header = make_header(model, 4, 6)
    del header["hparams"]["shared_base"]
    path = tmp_path / "old.safetensors"
    save_checkpoint(path, model, header)
    loaded, _ = load_model(path)
    assert loaded.config.shared_base is False
    assert build_model("trafficpredict", TINY).config.shared_base is True


def test_shipped_checkpoints_stay_under_5_mb_in_total():
    total = sum(pretrained_path("trafficpredict", obs, 6).stat().st_size for obs in (4, 6))
    assert 0 < total < 5_000_000
