"""Crafted checkpoints: every one is refused with one line before any model is built from it."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path

import pytest
import torch
from safetensors.torch import save

from tests.models.conftest import TINY_BASE
from tpsim.cli.main import main
from tpsim.errors import TpsimError
from tpsim.models.networks.zoo import build_model
from tpsim.models.training.checkpoint import load_model, make_header


def _model_and_header() -> tuple[dict[str, torch.Tensor], dict]:
    torch.manual_seed(0)
    model = build_model("ed", TINY_BASE)
    header = {**make_header(model, 4, 6), "dtype": "float32"}
    return {k: v.detach().clone().contiguous() for k, v in model.state_dict().items()}, header


def _safetensors(
    header_text: str, tensors: dict[str, torch.Tensor] | None = None
) -> Callable[[Path], Path]:
    def make(tmp: Path) -> Path:
        p = tmp / "m.safetensors"
        p.write_bytes(
            save(
                tensors if tensors is not None else _model_and_header()[0],
                metadata={"tpsim": header_text},
            )
        )
        return p

    return make


def _header(**changes: object) -> str:
    header = _model_and_header()[1]
    for key, value in changes.items():
        if key.startswith("hp_"):
            header["hparams"] = {**header["hparams"], key[3:]: value}
        else:
            header[key] = value
    return json.dumps(header)


def _tensors(fn: Callable[[dict[str, torch.Tensor]], None]) -> dict[str, torch.Tensor]:
    t = _model_and_header()[0]
    fn(t)
    return t


def _pt(obj_fn: Callable[[], object]) -> Callable[[Path], Path]:
    def make(tmp: Path) -> Path:
        p = tmp / "m.pt"
        torch.save(obj_fn(), p)
        return p

    return make


def _text_pt(tmp: Path) -> Path:
    p = tmp / "m.pt"
    p.write_text("this is not a checkpoint\n")
    return p


def _set(t: dict[str, torch.Tensor], key: str, value: torch.Tensor) -> None:
    t[key] = value


def _first(t: dict[str, torch.Tensor]) -> str:
    return sorted(t)[0]


CASES = {
    "header is a JSON list": (_safetensors("[1, 2, 3]"), "header is a JSON list, not a table"),
    "header is null": (_safetensors("null"), "header is a JSON null, not a table"),
    "header not JSON": (_safetensors("{not json"), "corrupt tpsim header"),
    "wrong format": (_safetensors(_header(format="other/9")), "unsupported checkpoint format"),
    "unknown kind": (_safetensors(_header(kind="gpt")), "header field 'kind' is 'gpt'"),
    "hparams a list": (
        _safetensors(_header(hparams=[8, 8])),
        "'hparams' is a JSON list, not a table",
    ),
    "hparams a string": (
        _safetensors(_header(hparams="big")),
        "'hparams' is a JSON string, not a table",
    ),
    "negative size": (
        _safetensors(_header(hp_hidden=-8)),
        "'hparams.hidden' is -8, not an integer in [1, 4096]",
    ),
    "huge size": (_safetensors(_header(hp_hidden=1_000_000)), "'hparams.hidden' is 1000000"),
    "float size": (_safetensors(_header(hp_hidden=8.5)), "'hparams.hidden' is 8.5"),
    "bool size": (_safetensors(_header(hp_hidden=True)), "'hparams.hidden' is True"),
    "string flag": (
        _safetensors(_header(hp_agent_frame="yes")),
        "'hparams.agent_frame' is 'yes', not true/false",
    ),
    "nan scale": (
        _safetensors(_header(hp_correction_scale=float("nan"))),
        "'hparams.correction_scale' is nan",
    ),
    "negative scale": (
        _safetensors(_header(hp_correction_scale=-1.0)),
        "'hparams.correction_scale' is -1.0",
    ),
    "unknown hparam": (_safetensors(_header(hp_layers=3)), "unknown hyper-parameter 'layers'"),
    "obs zero": (_safetensors(_header(obs=0)), "'obs' is 0, not an integer in [1, 1000]"),
    "pred huge": (_safetensors(_header(pred=10**12)), "'pred' is 1000000000000"),
    "training a list": (_safetensors(_header(training=[])), "'training' is a JSON list"),
    "bad dtype field": (_safetensors(_header(dtype="int8")), "header field 'dtype' is 'int8'"),
    "header and weights of a larger model": (
        _safetensors(_header(hp_hidden=16)),
        "weights do not match model 'ed'",
    ),
    "nan weights": (
        _safetensors(_header(), _tensors(lambda t: t[_first(t)].view(-1)[0].fill_(float("nan")))),
        "holds NaN or infinite weights",
    ),
    "inf weights": (
        _safetensors(_header(), _tensors(lambda t: t[_first(t)].view(-1)[-1].fill_(float("inf")))),
        "holds NaN or infinite weights",
    ),
    "int weights": (
        _safetensors(
            _header(), _tensors(lambda t: _set(t, _first(t), t[_first(t)].to(torch.int64)))
        ),
        "has dtype torch.int64",
    ),
    "float64 weights": (
        _safetensors(_header(), _tensors(lambda t: _set(t, _first(t), t[_first(t)].double()))),
        "has dtype torch.float64",
    ),
    "float16 weights, float32 header": (
        _safetensors(_header(), _tensors(lambda t: _set(t, _first(t), t[_first(t)].half()))),
        "has dtype torch.float16",
    ),
    "missing tensor": (_safetensors(_header(), _tensors(lambda t: t.pop(_first(t)))), "missing"),
    "extra tensor": (
        _safetensors(_header(), _tensors(lambda t: _set(t, "zzz", torch.zeros(2)))),
        "unexpected zzz",
    ),
    "wrong shape": (
        _safetensors(_header(), _tensors(lambda t: _set(t, _first(t), torch.zeros(3, 3)))),
        "has shape (3, 3)",
    ),
    "no tensors at all": (_safetensors(_header(), {}), "no table of tensors"),
    "plain text .pt": (_text_pt, "not a PyTorch checkpoint"),
    ".pt holding a list": (_pt(lambda: [1, 2]), "a .pt checkpoint must hold"),
    ".pt non-tensor state_dict": (
        _pt(lambda: {"header": _header(), "state_dict": {"w": [1.0, 2.0]}}),
        "state_dict entry 'w' is a list, not a tensor",
    ),
    ".pt header null": (
        _pt(lambda: {"header": "null", "state_dict": _model_and_header()[0]}),
        "header is a JSON null",
    ),
}


@pytest.mark.parametrize("case", list(CASES))
def test_hostile_checkpoint_is_refused(tmp_path: Path, case: str) -> None:
    make, message = CASES[case]
    path = make(tmp_path)
    with pytest.raises(TpsimError) as info:
        load_model(path)
    assert message in str(info.value) and "\n" not in str(info.value)


def test_the_unmodified_fixture_loads(tmp_path: Path) -> None:
    """The cases above differ from a loadable checkpoint only in what they break."""
    model, header = load_model(_safetensors(_header())(tmp_path))
    assert header["kind"] == "ed" and model.config.hidden == 8


@pytest.mark.parametrize(
    "case", ["header is a JSON list", "huge size", "plain text .pt", "nan weights"]
)
def test_cli_gives_one_line(tmp_path: Path, case: str, capsys: pytest.CaptureFixture) -> None:
    path = CASES[case][0](tmp_path)
    assert main(["evaluate", "--model", str(path), "--data", str(tmp_path), "--no-progress"]) == 1
    err = capsys.readouterr().err
    assert err.startswith("tpsim: error: ") and err.count("\n") == 1 and "Traceback" not in err
