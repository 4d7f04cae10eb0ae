"""The paper's learned baselines: RNN encoder-decoder (ED) and Social LSTM (SL, Alahi et al.
2016). Social Attention (SA, Vemula et al. 2018) is ``TrafficPredict`` with shared weights and
no category layer (see ``tpsim.models.networks.zoo``)."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np
import torch
from torch import nn

from tpsim.datasets.proximity import N_CLASSES
from tpsim.models.networks.core import StepConfig, StepModel, masked, node_input
from tpsim.models.networks.graph import Graph
from tpsim.models.networks.grouped import MultiLSTMCell


@dataclass
class EDConfig(StepConfig):
    hidden: int = 64
    embed: int = 64


class EncoderDecoder(StepModel):
    """Per-agent LSTM encoder over the observed displacements, LSTM decoder over its own output;
    no interaction and no class information."""

    config: EDConfig

    kind = "ed"

    def __init__(self, config: EDConfig | None = None) -> None:
        super().__init__()
        c = self.config = config or EDConfig()
        self.emb = nn.Linear(c.n_inputs, c.embed)
        self.enc = MultiLSTMCell(c.embed, c.hidden, 1)
        self.dec = MultiLSTMCell(c.embed, c.hidden, 1)
        self.out = nn.Linear(c.hidden, 5)
        self.zero_output(self.out)

    def hparams(self) -> dict:
        return asdict(self.config)

    def init_state(self, g: Graph) -> dict[str, torch.Tensor]:
        m = g.batch * g.n
        return {"h": torch.zeros(m, self.config.hidden), "c": torch.zeros(m, self.config.hidden)}

    def step(self, state, g, t, rel, disp, active, edge_active, extra=None):
        x = torch.relu(self.emb(node_input(disp, extra)))
        cell = self.enc if t < g.obs else self.dec
        h, c = cell(x, (state["h"], state["c"]), torch.zeros(x.shape[0], dtype=torch.long))
        h, c = masked(h, state["h"], active), masked(c, state["c"], active)
        return {"h": h, "c": c}, h


@dataclass
class SLConfig(StepConfig):
    hidden: int = 64
    embed: int = 64
    grid: int = 4  # cells per side of the occupancy grid
    cell: float = 5.0  # [m] side of one cell


class SocialLSTM(StepModel):
    """One LSTM per agent (shared weights); its input is the embedded displacement and the
    embedded social tensor: neighbours' previous hidden states summed per occupancy-grid cell."""

    kind = "sl"
    config: SLConfig

    def __init__(self, config: SLConfig | None = None) -> None:
        super().__init__()
        c = self.config = config or SLConfig()
        self.emb = nn.Linear(c.n_inputs, c.embed)
        self.pool_emb = nn.Linear(c.grid * c.grid * c.hidden, c.embed)
        self.lstm = MultiLSTMCell(2 * c.embed, c.hidden, 1)
        self.out = nn.Linear(c.hidden, 5)
        self.zero_output(self.out)

    def hparams(self) -> dict:
        return asdict(self.config)

    def radius(self):
        # edges must reach every cell of the grid: its half diagonal
        return np.full(
            (N_CLASSES, N_CLASSES), self.config.grid * self.config.cell / 2 * math.sqrt(2) + 1e-3
        )

    def init_state(self, g: Graph) -> dict[str, torch.Tensor]:
        m = g.batch * g.n
        return {"h": torch.zeros(m, self.config.hidden), "c": torch.zeros(m, self.config.hidden)}

    def step(self, state, g, t, rel, disp, active, edge_active, extra=None):
        c = self.config
        m = disp.shape[0]
        hprev = state["h"]
        social = torch.zeros(m * c.grid * c.grid, c.hidden)
        if g.src.numel():
            half = c.grid * c.cell / 2
            ij = torch.floor((rel + half) / c.cell).long()
            inside = edge_active & (ij >= 0).all(dim=1) & (ij < c.grid).all(dim=1)
            cell = ij[:, 0].clamp(0, c.grid - 1) * c.grid + ij[:, 1].clamp(0, c.grid - 1)
            slot = g.src * c.grid * c.grid + cell
            social = social.index_add(0, slot, hprev[g.dst] * inside.unsqueeze(1).to(hprev.dtype))
        social = social.view(m, -1)
        x = torch.cat(
            [torch.relu(self.emb(node_input(disp, extra))), torch.relu(self.pool_emb(social))],
            dim=1,
        )
        h, cc = self.lstm(x, (hprev, state["c"]), torch.zeros(m, dtype=torch.long))
        h, cc = masked(h, hprev, active), masked(cc, state["c"], active)
        return {"h": h, "c": cc}, h
