"""TrafficPredict with a residual head (``tp-res``): the paper's 4D graph as the encoder of a direct
forecaster (``tpsim.models.networks.direct``).

The instance layer (spatial and temporal edge LSTMs, attention, per-class node LSTMs) and the
category layer run over the observed frames exactly as in ``TrafficPredict``; instead of rolling
the node LSTM forward on its own means, the final guided hidden state h2 of each agent, with its
track features and noise estimate, goes to the direct head, which corrects a physics forecast.
An untrained model is constant velocity; the encoder costs ``obs`` steps, not ``obs + pred - 1``.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from tpsim.models.networks.direct import DirectConfig, DirectModel, observed_inputs
from tpsim.models.networks.graph import Graph
from tpsim.models.networks.trafficpredict import TPConfig, TrafficPredict


@dataclass
class ResTPConfig(DirectConfig, TPConfig):
    """TrafficPredict's sizes and variants (``TPConfig``) plus the direct head's options."""


class ResidualTP(DirectModel):
    """``TrafficPredict``'s graph over the observed frames, then the direct head."""

    kind = "tp-res"
    config: ResTPConfig

    def __init__(self, config: ResTPConfig | None = None) -> None:
        super().__init__()
        c = self.config = config or ResTPConfig()
        self.tp = TrafficPredict(c)
        # TP's own step head (self.tp.out) stays, unused and at zero: TP prepares it per rollout
        self.encoder_width = c.node_hidden
        self._build_head()

    def radius(self):
        return self.tp.radius()

    def encode(
        self,
        g: Graph,
        pos: torch.Tensor,
        present: torch.Tensor,
        rot: torch.Tensor | None,
        anchor: torch.Tensor,
    ) -> torch.Tensor:
        state = self.tp.init_state(g)
        h = pos.new_zeros(pos.shape[0], self.config.node_hidden)
        for t, rel, disp, act, edge_act in observed_inputs(g, pos, present, rot):
            state, h = self.tp.step(state, g, t, rel, disp, act, edge_act, None)
        return h
