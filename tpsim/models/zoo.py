"""The learned model kinds by name and how to build each from its hyper-parameters."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from tpsim.errors import TpsimError

if TYPE_CHECKING:  # torch stays out of `import tpsim.models`
    from tpsim.models.core import StepModel

# kind -> (builder name, fixed hyper-parameters that define the variant)
KINDS: dict[str, tuple[str, dict[str, Any]]] = {
    "trafficpredict": ("tp", {}),
    "tp-nocl": ("tp", {"category_layer": False}),
    "tp-nosa": ("tp", {"self_attention": False}),
    "ed": ("ed", {}),
    "sl": ("sl", {}),
    "sa": ("tp", {"category_layer": False, "per_class": False, "class_pairs": False}),
    # direct forecasters with a residual head on a physics forecast (tpsim.models.direct)
    "tp-res": ("tp-res", {}),
    "stt": ("stt", {}),
    "res-mlp": ("res-mlp", {}),
}
LABELS = {"trafficpredict": "TP", "tp-nocl": "TP-NoCL", "tp-nosa": "TP-NoSA", "ed": "ED", "sl": "SL", "sa": "SA",
          "tp-res": "TP-Res", "stt": "STT", "res-mlp": "Res-MLP"}


def _family(kind: str) -> tuple[type, type, dict[str, Any]]:
    """(config class, model class, fixed hyper-parameters) of ``kind``."""
    from tpsim.models.baselines import EDConfig, EncoderDecoder, SLConfig, SocialLSTM
    from tpsim.models.direct import DirectConfig, ResidualHead
    from tpsim.models.residual_tp import ResidualTP, ResTPConfig
    from tpsim.models.trafficpredict import TPConfig, TrafficPredict
    from tpsim.models.transformer import SpatioTemporalTransformer, STTConfig

    if kind not in KINDS:
        raise TpsimError(f"unknown model kind {kind!r} (choose from {', '.join(KINDS)})")
    family, fixed = KINDS[kind]
    config_cls, model_cls = {"tp": (TPConfig, TrafficPredict), "ed": (EDConfig, EncoderDecoder), "sl": (SLConfig, SocialLSTM),
                             "tp-res": (ResTPConfig, ResidualTP), "stt": (STTConfig, SpatioTemporalTransformer),
                             "res-mlp": (DirectConfig, ResidualHead)}[family]
    return config_cls, model_cls, fixed


def hparam_names(kind: str) -> set[str]:
    """The hyper-parameters a model of ``kind`` takes."""
    return set(_family(kind)[0].__dataclass_fields__)


def hparam_defaults(kind: str) -> dict[str, Any]:
    """The hyper-parameters of ``kind`` with their default values (their types are the schema)."""
    from dataclasses import MISSING, fields

    return {f.name: f.default for f in fields(_family(kind)[0]) if f.default is not MISSING}


def build_model(kind: str, hparams: dict[str, Any] | None = None) -> StepModel:
    """A fresh model of ``kind`` (one of ``KINDS``); ``hparams`` override the defaults."""
    config_cls, model_cls, fixed = _family(kind)
    params = {**(hparams or {}), **fixed}
    known = hparam_names(kind)
    unknown = sorted(set(params) - known)
    if unknown:
        raise TpsimError(f"model {kind!r}: unknown hyper-parameter(s) {', '.join(unknown)} (known: {', '.join(sorted(known))})")
    model = model_cls(config_cls(**params))
    model.kind = kind
    return model
