"""Self-describing checkpoints that load without executing code.

The format is safetensors: the tensors of the model's ``state_dict`` plus one metadata entry
``tpsim`` holding a JSON header (format, model kind, hyper-parameters, obs / pred, class map,
tpsim version, training summary). A ``.pt`` file is read only with
``torch.load(weights_only=True)`` and must hold ``{"header": str, "state_dict": {name: tensor}}``;
anything carrying a pickled object is refused.
"""

from __future__ import annotations

import json
import os
import pickle
from pathlib import Path
from typing import Any

import torch

from tpsim.errors import TpsimError
from tpsim.format.io import write_atomic
from tpsim.format.jsonio import finite_or_none
from tpsim.format.tracks import CLASS_MAP
from tpsim.models.networks.core import StepModel
from tpsim.models.training.header import FORMAT, check_header, check_shapes, check_tensors


def make_header(
    model: StepModel,
    obs: int,
    pred: int,
    training: dict[str, Any] | None = None,
    sources: list[dict[str, Any]] | None = None,
    weights: list[float] | None = None,
) -> dict[str, Any]:
    """The JSON header describing ``model`` (everything needed to rebuild it, and its provenance).

    ``inputs`` names the node inputs (``StepConfig.inputs``); ``sources`` (one dict per training
    source: path, split, files and windows) and ``weights`` (each source's share of an epoch) are
    recorded when given.
    """
    from tpsim import __version__

    header = {
        "format": FORMAT,
        "kind": model.kind,
        "hparams": model.hparams(),
        "obs": obs,
        "pred": pred,
        "class_map": CLASS_MAP,
        "tpsim_version": __version__,
        "training": training or {},
        "inputs": getattr(model.config, "inputs", "xy"),
    }
    if sources is not None:
        header["sources"] = sources
    if weights is not None:
        header["weights"] = weights
    return header


def save_checkpoint(
    path: str | os.PathLike[str], model: StepModel, header: dict[str, Any], half: bool = False
) -> None:
    """Write ``model`` with ``header`` as safetensors, atomically; ``half`` stores float16
    weights."""
    from safetensors.torch import save

    tensors = {}
    for k, v in model.state_dict().items():
        v = v.detach().contiguous()
        tensors[k] = v.half() if half and v.is_floating_point() else v
    header = {**header, "dtype": "float16" if half else "float32"}
    write_atomic(
        Path(path),
        save(
            tensors,
            metadata={"tpsim": json.dumps(finite_or_none(header), sort_keys=True, allow_nan=False)},
        ),
    )


def save_tensors(
    path: str | os.PathLike[str], tensors: dict[str, torch.Tensor], meta: dict[str, Any]
) -> None:
    """Write a dict of tensors plus a JSON header (optimizer state for ``--resume``)."""
    from safetensors.torch import save

    tensors = {k: v.detach().contiguous() for k, v in tensors.items()}
    write_atomic(
        Path(path),
        save(
            tensors,
            metadata={"tpsim": json.dumps(finite_or_none(meta), sort_keys=True, allow_nan=False)},
        ),
    )


def read_tensors(path: str | os.PathLike[str]) -> tuple[dict[str, Any], dict[str, torch.Tensor]]:
    """``(header, tensors)`` of a checkpoint file (``.safetensors``, or ``.pt`` with weights
    only)."""
    path = Path(path)
    if not path.is_file():
        raise TpsimError(f"{path}: no such checkpoint file")
    if path.suffix == ".pt":
        return _read_pt(path)
    from safetensors import SafetensorError, safe_open

    try:
        with safe_open(str(path), framework="pt") as f:
            meta = f.metadata() or {}
            tensors = {k: f.get_tensor(k) for k in f.keys()}  # noqa: SIM118 (safe_open has no iterator)
    except (SafetensorError, OSError, ValueError) as exc:
        raise TpsimError(f"{path}: not a safetensors checkpoint ({exc})") from None
    if "tpsim" not in meta:
        raise TpsimError(f"{path}: safetensors file without a tpsim header (not written by tpsim)")
    try:
        header = json.loads(meta["tpsim"])
    except json.JSONDecodeError as exc:
        raise TpsimError(f"{path}: corrupt tpsim header ({exc})") from None
    return header, tensors


def _read_pt(path: Path) -> tuple[dict[str, Any], dict[str, torch.Tensor]]:
    import zipfile

    if not zipfile.is_zipfile(path):
        raise TpsimError(
            f"{path}: not a PyTorch checkpoint (torch.save writes a zip archive; this file is "
            "not one)"
        )
    try:
        obj = torch.load(path, map_location="cpu", weights_only=True)
    except pickle.UnpicklingError as exc:
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else "unsupported object"
        raise TpsimError(
            f"{path}: refused: the checkpoint carries a pickle payload that weights_only loading "
            f"does not allow ({first}); only tensors and plain containers are accepted"
        ) from None
    except (
        RuntimeError,
        EOFError,
        OSError,
        ValueError,
        AttributeError,
        TypeError,
        IndexError,
    ) as exc:
        # plain text, a truncated archive, a foreign format: torch's message, on one line
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise TpsimError(f"{path}: cannot read checkpoint ({first})") from None
    if (
        not isinstance(obj, dict)
        or not isinstance(obj.get("header"), str)
        or not isinstance(obj.get("state_dict"), dict)
    ):
        raise TpsimError(
            f"{path}: a .pt checkpoint must hold {{'header': json string, 'state_dict': tensors}}"
        )
    try:
        header = json.loads(obj["header"])
    except json.JSONDecodeError as exc:
        raise TpsimError(f"{path}: corrupt tpsim header ({exc})") from None
    return header, obj["state_dict"]


# what a checkpoint that does not record an option was trained with: options added later default to
# something else, which would silently change an older model
LEGACY_OPTIONS = {"agent_frame": False, "correction_scale": 0.1, "shared_base": False}


def load_model(path: str | os.PathLike[str]) -> tuple[StepModel, dict[str, Any]]:
    """Rebuild the model of a checkpoint (float32, eval mode) and return it with its header.

    The header and tensors are checked against ``tpsim.models.training.header``'s schema first, and
    the model's shapes against the tensors on the meta device, so nothing is allocated for a bad
    file.
    """
    from tpsim.models.networks.zoo import build_model, hparam_names

    header, tensors = read_tensors(path)
    header = check_header(str(path), header)
    tensors = check_tensors(str(path), tensors, header.get("dtype"))
    kind = header["kind"]
    known = hparam_names(kind)
    legacy = {k: v for k, v in LEGACY_OPTIONS.items() if k in known}
    hparams = {**legacy, **(header.get("hparams") or {})}
    check_shapes(str(path), kind, hparams, tensors)
    model = build_model(kind, hparams)
    state = {k: v.float() for k, v in tensors.items()}
    try:
        model.load_state_dict(state, strict=True)
    except RuntimeError as exc:
        raise TpsimError(
            f"{path}: weights do not match model {kind!r}: {str(exc).splitlines()[0]}"
        ) from None
    model.eval()
    return model, header


def optimiser_tensors(
    opt: torch.optim.Optimizer,
) -> tuple[dict[str, torch.Tensor], dict[str, Any]]:
    """An optimiser's state as tensors and the rest (for ``save_tensors``)."""
    sd = opt.state_dict()
    tensors = {
        f"{i}.{k}": v for i, st in sd["state"].items() for k, v in st.items() if torch.is_tensor(v)
    }
    return tensors, {"param_groups": sd["param_groups"]}


def load_optimiser(
    opt: torch.optim.Optimizer, meta: dict[str, Any], tensors: dict[str, torch.Tensor]
) -> None:
    """Load into ``opt`` the state ``optimiser_tensors`` gave (as ``read_tensors`` reads it)."""
    state: dict[int, dict[str, torch.Tensor]] = {}
    for key, v in tensors.items():
        i, name = key.split(".", 1)
        state.setdefault(int(i), {})[name] = v
    opt.load_state_dict({"state": state, "param_groups": meta["param_groups"]})
