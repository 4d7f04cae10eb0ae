"""``make_predictor``: names and checkpoint paths, and the horizon a checkpoint was trained for."""

from __future__ import annotations

from pathlib import Path

import pytest
import torch

from tests.models.conftest import TINY_BASE
from tpsim.cli.main import main
from tpsim.errors import TpsimError
from tpsim.models.networks.zoo import build_model
from tpsim.models.predictors.registry import make_predictor
from tpsim.models.training.checkpoint import make_header, save_checkpoint


@pytest.fixture
def o4p6(tmp_path: Path) -> Path:
    torch.manual_seed(0)
    model = build_model("ed", TINY_BASE)
    path = tmp_path / "ed_o4p6.safetensors"
    save_checkpoint(path, model, make_header(model, 4, 6))
    return path


def test_a_checkpoint_is_used_only_at_the_horizon_it_was_trained_for(o4p6: Path) -> None:
    """Issue 23, 9: a model trained at obs 4 was scored at --obs 6 without a word."""
    assert make_predictor(str(o4p6), 4, 6).name == "ed"
    with pytest.raises(
        TpsimError,
        match=r"ed_o4p6.safetensors: the checkpoint was trained with obs 4, not 6; pass --obs 4",
    ):
        make_predictor(str(o4p6), 6, 6)
    with pytest.raises(TpsimError, match=r"trained with pred 6, not 12; pass --pred 6"):
        make_predictor(str(o4p6), 4, 12)


def test_the_cli_refuses_another_obs_in_one_line(
    o4p6: Path, tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    data = tmp_path / "d.txt"
    data.write_text("0 1 1 0 0\n1 1 1 1 0\n")
    assert (
        main(
            [
                "predict",
                "--model",
                str(o4p6),
                "--data",
                str(data),
                "--obs",
                "6",
                "--out",
                str(tmp_path / "o.txt"),
            ]
        )
        == 1
    )
    err = capsys.readouterr().err
    assert (
        err.startswith("tpsim: error: ")
        and err.count("\n") == 1
        and "trained with obs 4, not 6" in err
    )
    assert not (tmp_path / "o.txt").exists()
