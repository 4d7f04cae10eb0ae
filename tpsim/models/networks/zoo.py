"""How to build each learned model kind (``tpsim.models.predictors.kinds.PREDICTORS``) from its
hyper-parameters."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from tpsim.errors import TpsimError
from tpsim.models.predictors.kinds import PREDICTORS, learned_kinds

if TYPE_CHECKING:  # torch stays out of `import tpsim.models`
    from tpsim.models.networks.core import StepModel

# kind -> (builder family, fixed hyper-parameters that define the variant), display names: views of
# the learned entries of tpsim.models.predictors.kinds.PREDICTORS (where a kind is added)
KINDS: dict[str, tuple[str, dict[str, Any]]] = {
    k: (s.family, dict(s.fixed)) for k, s in PREDICTORS.items() if s.learned
}
LABELS = {k: s.label for k, s in PREDICTORS.items() if s.learned}


def _family(kind: str) -> tuple[type[Any], type[Any], dict[str, Any]]:
    """(config class, model class, fixed hyper-parameters) of ``kind``."""
    import importlib

    spec = PREDICTORS.get(kind)
    if spec is None or not spec.learned:
        raise TpsimError(f"unknown model kind {kind!r} (choose from {', '.join(learned_kinds())})")
    module, config_name, model_name = spec.network.split(":")
    mod = importlib.import_module(module)
    return getattr(mod, config_name), getattr(mod, model_name), dict(spec.fixed)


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
        raise TpsimError(
            f"model {kind!r}: unknown hyper-parameter(s) {', '.join(unknown)} "
            f"(known: {', '.join(sorted(known))})"
        )
    model = model_cls(config_cls(**params))
    model.kind = kind
    return model
