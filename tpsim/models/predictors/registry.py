"""Predictors by name (``--model cv``) or by checkpoint path (``--model runs/x/model.pt``)."""

from __future__ import annotations

from pathlib import Path

from tpsim.errors import TpsimError
from tpsim.models.predictors.base import Predictor
from tpsim.models.predictors.kinds import PREDICTORS, PredictorSpec, learned_kinds, model_help

__all__ = [
    "PREDICTORS",
    "PredictorSpec",
    "available_predictors",
    "learned_kinds",
    "make_predictor",
    "model_help",
    "pretrained_path",
    "shipped_checkpoints",
]


PRETRAINED_DIR = Path(__file__).resolve().parents[2] / "pretrained"  # tpsim/pretrained


def pretrained_path(kind: str, obs: int, pred: int) -> Path:
    """Where the shipped checkpoint of ``kind`` for ``obs``/``pred`` lies (it may not exist)."""
    return PRETRAINED_DIR / f"{kind}_o{obs}p{pred}.safetensors"


def shipped_checkpoints() -> list[str]:
    """Names of the shipped checkpoints, ``<kind>_o<obs>p<pred>``."""
    return sorted(p.name.removesuffix(".safetensors") for p in PRETRAINED_DIR.glob("*.safetensors"))


def available_predictors() -> list[str]:
    """Names ``make_predictor`` accepts besides checkpoint paths."""
    return sorted(k for k, s in PREDICTORS.items() if not s.learned) + learned_kinds()


def _learned(path: Path, obs: int, pred: int, name: str | None = None) -> Predictor:
    from tpsim.models.predictors.learned import LearnedPredictor
    from tpsim.models.training.checkpoint import load_model

    model, header = load_model(path)
    # an LSTM runs on any length, but a model used at a horizon it was not trained for gives
    # numbers that belong to no experiment: refuse instead of scoring them without a word
    for key, asked in (("obs", obs), ("pred", pred)):
        trained = header.get(key)
        if trained is not None and trained != asked:
            raise TpsimError(
                f"{path}: the checkpoint was trained with {key} {trained}, not {asked}; "
                f"pass --{key} {trained} (or train a model for {key} {asked})"
            )
    return LearnedPredictor(model, header, name=name)


def make_predictor(spec: str, obs: int = 4, pred: int = 6) -> Predictor:
    """A predictor from a registered name or a checkpoint path, for windows of ``obs`` observed and
    ``pred`` predicted frames (a checkpoint trained for other ones is refused)."""
    entry = PREDICTORS.get(spec)
    if entry is not None and entry.make is not None:
        return entry.make(obs, pred)
    if entry is not None:
        path = pretrained_path(spec, obs, pred)
        if not path.exists():
            shipped = ", ".join(shipped_checkpoints()) or "none"
            raise TpsimError(
                f"no shipped {spec!r} checkpoint for obs {obs} / pred {pred} (shipped: {shipped}); "
                f"train one with `tpsim train --model {spec} --obs {obs} --pred {pred}` and pass "
                "its path"
            )
        return _learned(path, obs, pred, name=spec)
    if Path(spec).suffix in (".pt", ".safetensors") or Path(spec).exists():
        return _learned(Path(spec), obs, pred)
    raise TpsimError(
        f"unknown model {spec!r} (known: {', '.join(available_predictors())}, or a checkpoint path)"
    )
