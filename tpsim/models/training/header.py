"""The checkpoint header's schema, checked before anything is built from it.

A checkpoint is user input: its JSON header decides which model is built and how large. Every
field is checked for type and range here, and the tensors for type, dtype and finiteness; then
the model is built on PyTorch's ``meta`` device (no memory) and its parameter shapes are compared
with the stored tensors, so a header that asks for a huge model is refused before one byte is
allocated for it (the real model is only as large as the file).
"""

from __future__ import annotations

from typing import Any

import torch

from tpsim.config import Range, check_number
from tpsim.datasets.windows import HORIZON_RANGE
from tpsim.errors import TpsimError

FORMAT = "tpsim-checkpoint/1"  # the header's ``format`` field
HPARAM_INT = Range(1, 4096)  # sizes: hidden units, embeddings, grid cells per side
HPARAM_FLOAT = Range(1e-6, 1e4)  # scales and lengths (correction_scale, cell [m])
DTYPES = {"float32": torch.float32, "float16": torch.float16}


def check_header(src: str, header: Any) -> dict[str, Any]:
    """``header`` if it follows the schema, else a ``TpsimError`` naming ``src`` and the field."""
    from tpsim.models.networks.zoo import KINDS

    if not isinstance(header, dict):
        raise TpsimError(
            f"{src}: the checkpoint header is a JSON {_json_type(header)}, not a table"
        )
    if header.get("format") != FORMAT:
        raise TpsimError(
            f"{src}: unsupported checkpoint format {header.get('format')!r} (expected {FORMAT})"
        )
    kind = header.get("kind")
    if not isinstance(kind, str) or kind not in KINDS:
        raise TpsimError(f"{src}: header field 'kind' is {kind!r}, not one of {', '.join(KINDS)}")
    for key in ("obs", "pred"):
        if key in header:
            _number(src, key, header[key], HORIZON_RANGE, integer=True)
    for key in ("hparams", "training", "class_map"):
        if header.get(key) is not None and not isinstance(header[key], dict):
            raise TpsimError(
                f"{src}: header field {key!r} is a JSON {_json_type(header[key])}, not a table"
            )
    if "dtype" in header and header["dtype"] not in DTYPES:
        raise TpsimError(
            f"{src}: header field 'dtype' is {header['dtype']!r} (expected {' or '.join(DTYPES)})"
        )
    check_hparams(src, kind, header.get("hparams") or {})
    return header


def check_hparams(src: str, kind: str, hparams: dict[str, Any]) -> None:
    """Every hyper-parameter of ``hparams`` known to ``kind`` and of its default's type, sizes in
    ``HPARAM_INT`` and scales in ``HPARAM_FLOAT``, else a ``TpsimError`` naming ``src`` and the
    key."""
    from tpsim.models.networks.zoo import hparam_defaults

    defaults = hparam_defaults(kind)
    for key, value in hparams.items():
        if key not in defaults:
            raise TpsimError(
                f"{src}: unknown hyper-parameter {key!r} for model {kind!r} "
                f"(known: {', '.join(sorted(defaults))})"
            )
        default = defaults[key]
        name = f"hparams.{key}"
        if isinstance(default, bool):
            if not isinstance(value, bool):
                raise TpsimError(f"{src}: header field {name!r} is {value!r}, not true/false")
        elif isinstance(default, int):
            _number(src, name, value, HPARAM_INT, integer=True)
        elif isinstance(default, float):
            _number(src, name, value, HPARAM_FLOAT)


def _number(src: str, name: str, value: Any, rng: Range, integer: bool = False) -> None:
    """``tpsim.config``'s number check, its message in the header's words."""
    try:
        check_number(value, name, rng, integer=integer)
    except TpsimError:
        what = "an integer" if integer else "a number"
        raise TpsimError(
            f"{src}: header field {name!r} is {value!r}, not {what} in {rng.describe()}"
        ) from None


def _json_type(value: Any) -> str:
    return {
        list: "list",
        type(None): "null",
        str: "string",
        bool: "boolean",
        int: "number",
        float: "number",
    }.get(type(value), type(value).__name__)


def check_tensors(src: str, tensors: Any, dtype: str | None) -> dict[str, torch.Tensor]:
    """``tensors`` if it is a table of finite floating-point tensors of the header's ``dtype``."""
    if not isinstance(tensors, dict) or not tensors:
        raise TpsimError(f"{src}: the checkpoint holds no table of tensors")
    allowed = {DTYPES[dtype]} if dtype in DTYPES else set(DTYPES.values())
    for name, t in tensors.items():
        if not isinstance(name, str) or not isinstance(t, torch.Tensor):
            raise TpsimError(
                f"{src}: state_dict entry {name!r} is a {type(t).__name__}, not a tensor"
            )
        if t.dtype not in allowed:
            raise TpsimError(
                f"{src}: tensor {name!r} has dtype {t.dtype} "
                f"(expected {', '.join(map(str, sorted(allowed, key=str)))})"
            )
        if t.layout != torch.strided or t.is_quantized:
            raise TpsimError(f"{src}: tensor {name!r} is not a dense tensor")
        if not bool(torch.isfinite(t).all()):
            raise TpsimError(f"{src}: tensor {name!r} holds NaN or infinite weights")
    return tensors


def check_shapes(
    src: str, kind: str, hparams: dict[str, Any], tensors: dict[str, torch.Tensor]
) -> None:
    """Build ``kind`` on the meta device and compare its parameter shapes with ``tensors``."""
    from tpsim.models.networks.zoo import build_model

    with torch.device("meta"):
        try:
            shapes = {k: tuple(v.shape) for k, v in build_model(kind, hparams).state_dict().items()}
        except (RuntimeError, ValueError, TypeError) as exc:
            raise TpsimError(
                f"{src}: cannot build model {kind!r} from the header: {str(exc).splitlines()[0]}"
            ) from None
    missing = sorted(set(shapes) - set(tensors))
    extra = sorted(set(tensors) - set(shapes))
    if missing or extra:
        what = "; ".join(
            part
            for part in (
                missing and f"missing {', '.join(missing[:3])}",
                extra and f"unexpected {', '.join(extra[:3])}",
            )
            if part
        )
        raise TpsimError(f"{src}: weights do not match model {kind!r}: {what}")
    for k, shape in shapes.items():
        if tuple(tensors[k].shape) != shape:
            raise TpsimError(
                f"{src}: weights do not match model {kind!r}: {k} has shape "
                f"{tuple(tensors[k].shape)}, the header's model {shape}"
            )
