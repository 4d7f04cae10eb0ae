"""A compact spatio-temporal transformer (``stt``), the zoo's modern baseline, after S2TNet (Chen,
Wang and Sun, ACML 2021): blocks of spatial self-attention among the agents of each observed frame
and a temporal convolution along each agent's frames, then a forecast of every future step at once.

Written here from the paper's description, sized for a CPU: ``layers`` blocks of multi-head
spatial attention (each agent attends to its neighbours within the class-pair radius, the keys
and values carrying the neighbour's position and displacement relative to the agent, in the
agent's frame, so the model is rotation- and translation-equivariant), a causal temporal
convolution (S2TNet's TCN) and a feed-forward layer, each with a residual connection and layer
norm. The encoding of the last observed frame, pooled with the mean over the observed frames,
goes to tpsim's direct head (``tpsim.models.networks.direct``), so it shares the residual output
with ``tp-res`` and the comparison is between the encoders: S2TNet's transformer decoder is replaced
by that head.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import nn

from tpsim.datasets.proximity import N_CLASSES
from tpsim.models.networks.direct import DISP_SCALE, POS_SCALE, DirectConfig, DirectModel
from tpsim.models.networks.graph import Graph


@dataclass
class STTConfig(DirectConfig):
    d_model: int = 64
    heads: int = 4
    layers: int = 2
    ff: int = 128
    kernel: int = 3  # frames the temporal convolution spans


class SpatioTemporalTransformer(DirectModel):
    """See the module docstring."""

    kind = "stt"

    def __init__(self, config: STTConfig | None = None) -> None:
        super().__init__()
        c = self.config = config or STTConfig()
        if c.d_model % c.heads:
            raise ValueError(f"d_model {c.d_model} is not a multiple of heads {c.heads}")
        d = c.d_model
        self.embed = nn.Linear(5, d)  # position relative to the last one, displacement, present
        self.cls = nn.Embedding(N_CLASSES, d)
        self.time = nn.Parameter(
            torch.zeros(16, d)
        )  # frames counted back from the last observed one
        nn.init.normal_(self.time, std=0.02)
        self.blocks = nn.ModuleList(_Block(c) for _ in range(c.layers))
        self.encoder_width = 2 * d
        self._build_head()

    def radius(self):
        from tpsim.datasets.proximity import default_radius

        return default_radius()

    def encode(
        self,
        g: Graph,
        pos: torch.Tensor,
        present: torch.Tensor,
        rot: torch.Tensor | None,
        anchor: torch.Tensor,
    ) -> torch.Tensor:
        m, obs = present.shape
        pf = present.to(pos.dtype).unsqueeze(2)
        loc = (pos - anchor.unsqueeze(1)) * pf
        prev_ok = torch.cat(
            [torch.zeros(m, 1, dtype=torch.bool), present[:, :-1] & present[:, 1:]], dim=1
        )
        disp = torch.cat(
            [torch.zeros(m, 1, 2), pos[:, 1:] - pos[:, :-1]], dim=1
        ) * prev_ok.unsqueeze(2).to(pos.dtype)
        loc_a, disp_a = (
            (loc, disp)
            if rot is None
            else (torch.einsum("mij,mtj->mti", rot, loc), torch.einsum("mij,mtj->mti", rot, disp))
        )
        x = self.embed(torch.cat([loc_a / POS_SCALE, disp_a / DISP_SCALE, pf], dim=2))
        x = x + self.cls(g.category.reshape(m)).unsqueeze(1) + self.time[:obs].flip(0).unsqueeze(0)
        x = x * pf
        # per edge and frame: the neighbour's position and displacement relative to the agent, in
        # its frame
        src, dst = g.src, g.dst
        rel = pos.index_select(0, dst) - pos.index_select(0, src)  # [E, obs, 2]
        rdisp = disp.index_select(0, dst) - disp.index_select(0, src)
        if rot is not None:
            r = rot.index_select(0, src)
            rel, rdisp = (
                torch.einsum("eij,etj->eti", r, rel),
                torch.einsum("eij,etj->eti", r, rdisp),
            )
        on = present.index_select(0, src) & present.index_select(0, dst)
        on = on & (torch.linalg.vector_norm(rel, dim=2) < g.radius.unsqueeze(1))
        geo = torch.cat(
            [rel / POS_SCALE, rel.norm(dim=2, keepdim=True) / POS_SCALE, rdisp / DISP_SCALE], dim=2
        )
        for block in self.blocks:
            x = block(x, pf, src, dst, geo, on)
        last = x[:, -1]
        mean = (x * pf).sum(1) / pf.sum(1).clamp_min(1)
        return torch.cat([last, mean], dim=1)


class _Block(nn.Module):
    """Spatial multi-head attention over each agent's neighbours per frame, causal temporal
    convolution, feed-forward; residual connections and layer norms (post-norm, as S2TNet)."""

    def __init__(self, c: STTConfig) -> None:
        super().__init__()
        d, self.heads = c.d_model, c.heads
        self.q = nn.Linear(d, d)
        self.kv = nn.Linear(d, 2 * d)
        self.geo = nn.Linear(5, 2 * d)
        self.proj = nn.Linear(d, d)
        self.norm1 = nn.LayerNorm(d)
        self.kernel = c.kernel
        self.conv = nn.Conv1d(d, d, c.kernel)
        self.norm2 = nn.LayerNorm(d)
        self.ff = nn.Sequential(nn.Linear(d, c.ff), nn.ReLU(), nn.Linear(c.ff, d))
        self.norm3 = nn.LayerNorm(d)

    def forward(
        self,
        x: torch.Tensor,
        pf: torch.Tensor,
        src: torch.Tensor,
        dst: torch.Tensor,
        geo: torch.Tensor,
        on: torch.Tensor,
    ) -> torch.Tensor:
        m, obs, d = x.shape
        x = self.norm1(x + self._spatial(x, src, dst, geo, on)) * pf
        h = nn.functional.pad(
            x.transpose(1, 2), (self.kernel - 1, 0)
        )  # causal: frame t sees t - k + 1 .. t
        x = self.norm2(x + torch.relu(self.conv(h)).transpose(1, 2)) * pf
        return self.norm3(x + self.ff(x)) * pf

    def _spatial(
        self,
        x: torch.Tensor,
        src: torch.Tensor,
        dst: torch.Tensor,
        geo: torch.Tensor,
        on: torch.Tensor,
    ) -> torch.Tensor:
        m, obs, d = x.shape
        hd = d // self.heads
        e, t = on.nonzero(as_tuple=True)
        out = x.new_zeros(m * obs, self.heads, hd)
        if e.numel() == 0:
            return out.view(m, obs, d)
        i, j = src.index_select(0, e), dst.index_select(0, e)
        q = self.q(x[i, t]).view(-1, self.heads, hd)
        kv = self.kv(x[j, t]) + self.geo(geo[e, t])
        k, v = kv[:, :d].reshape(-1, self.heads, hd), kv[:, d:].reshape(-1, self.heads, hd)
        score = (q * k).sum(2) / hd**0.5  # [E', heads]
        gid = i * obs + t
        top = score.new_full((m * obs, self.heads), -1e30).scatter_reduce(
            0, gid.unsqueeze(1).expand_as(score), score, reduce="amax", include_self=True
        )
        w = torch.exp(score - top.index_select(0, gid))
        den = score.new_zeros(m * obs, self.heads).index_add(0, gid, w)
        w = w / den.index_select(0, gid)
        out = out.index_add(0, gid, w.unsqueeze(2) * v)
        return self.proj(out.view(m, obs, d))
