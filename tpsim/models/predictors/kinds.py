"""Every predictor by name, one entry each: the table that ``--model``, ``tpsim train``'s kinds,
the CLI help and the docs read (``tpsim.models.predictors.registry.make_predictor`` resolves names
through it)."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from tpsim.models.predictors.base import Predictor
from tpsim.models.predictors.physics import ConstantVelocity, KalmanCV, StandStill


@dataclass(frozen=True)
class PredictorSpec:
    """One predictor name and everything the package knows of it.

    A physics predictor has ``make(obs, pred)``. A learned one has ``network``
    (``"module:ConfigClass:ModelClass"``, imported only when a model is built, so torch stays out
    of ``import tpsim.models``), its builder ``family`` (``tpsim train``'s family options: ``tp``
    takes ``--full-graph``), the ``fixed`` hyper-parameters that define the variant and a short
    ``label`` for tables; ``--model NAME`` loads its shipped checkpoint
    (``pretrained/<name>_o<obs>p<pred>.safetensors``).
    """

    help: str  # one line: the CLI help and the docs' predictor table
    make: Callable[[int, int], Predictor] | None = None
    network: str = ""
    family: str = ""
    fixed: Mapping[str, Any] = field(default_factory=dict)
    label: str = ""

    @property
    def learned(self) -> bool:
        return self.make is None


_TP = "tpsim.models.networks.trafficpredict:TPConfig:TrafficPredict"

# Every predictor by name, one entry each, in the order the help and the docs list them.
PREDICTORS: dict[str, PredictorSpec] = {
    "still": PredictorSpec(
        "every agent stays where it was last seen", make=lambda obs, pred: StandStill()
    ),
    "cv": PredictorSpec(
        "constant velocity from the last two observed points",
        make=lambda obs, pred: ConstantVelocity(window=False),
    ),
    "cv-window": PredictorSpec(
        "constant velocity = mean velocity over the whole observed window",
        make=lambda obs, pred: ConstantVelocity(window=True),
    ),
    "kalman": PredictorSpec(
        "constant-velocity Kalman filter with class-specific process noise; gives a Gaussian per "
        "step",
        make=lambda obs, pred: KalmanCV(),
    ),
    "trafficpredict": PredictorSpec(
        "TrafficPredict (Ma et al. 2019): instance layer and category layer of the 4D graph",
        network=_TP,
        family="tp",
        label="TP",
    ),
    "tp-nocl": PredictorSpec(
        "TrafficPredict without the category layer",
        network=_TP,
        family="tp",
        fixed={"category_layer": False},
        label="TP-NoCL",
    ),
    "tp-nosa": PredictorSpec(
        "TrafficPredict with the category layer but without its self-attention",
        network=_TP,
        family="tp",
        fixed={"self_attention": False},
        label="TP-NoSA",
    ),
    "ed": PredictorSpec(
        "RNN encoder-decoder, one agent at a time",
        network="tpsim.models.networks.baselines:EDConfig:EncoderDecoder",
        family="ed",
        label="ED",
    ),
    "sl": PredictorSpec(
        "Social LSTM (Alahi et al. 2016): neighbours' hidden states summed on an occupancy grid",
        network="tpsim.models.networks.baselines:SLConfig:SocialLSTM",
        family="sl",
        label="SL",
    ),
    "sa": PredictorSpec(
        "Social Attention (Vemula et al. 2018): the same graph code with shared weights, no class "
        "pairs, no category layer",
        network=_TP,
        family="tp",
        fixed={"category_layer": False, "per_class": False, "class_pairs": False},
        label="SA",
    ),
    # direct forecasters: every future step at once as a residual on a physics forecast
    # (tpsim.models.networks.direct)
    "tp-res": PredictorSpec(
        "TrafficPredict's graph as the encoder of a direct residual head on a physics forecast",
        network="tpsim.models.networks.residual_tp:ResTPConfig:ResidualTP",
        family="tp-res",
        label="TP-Res",
    ),
    "stt": PredictorSpec(
        "spatio-temporal transformer after S2TNet (Chen et al. 2021) with the same residual head",
        network="tpsim.models.networks.transformer:STTConfig:SpatioTemporalTransformer",
        family="stt",
        label="STT",
    ),
    "res-mlp": PredictorSpec(
        "the residual head alone, each agent from its own track",
        network="tpsim.models.networks.direct:DirectConfig:ResidualHead",
        family="res-mlp",
        label="Res-MLP",
    ),
}


def learned_kinds() -> list[str]:
    """The names of the learned predictors (``tpsim train --model``), in table order."""
    return [k for k, s in PREDICTORS.items() if s.learned]


def model_help(learned_only: bool = False) -> str:
    """``a, b or c``: the predictor names for a ``--model`` help text, read from the table."""
    names = learned_kinds() if learned_only else list(PREDICTORS)
    return ", ".join(names[:-1]) + " or " + names[-1]
