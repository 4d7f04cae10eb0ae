"""TrafficPredict (Ma et al., AAAI 2019): instance layer with edge LSTMs and soft attention,
category layer with super nodes; ``category_layer=False`` gives TP-NoCL, ``self_attention=False``
TP-NoSA. With ``per_class=False`` and ``class_pairs=False`` (and no category layer) the same code
is the Social Attention model of Vemula et al. 2018 (the S-RNN TrafficPredict builds on).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import torch
from torch import nn

from tpsim.datasets.proximity import N_CLASSES, default_radius
from tpsim.models.core import (
    REL_SCALE,
    MultiLinear,
    MultiLSTMCell,
    StepConfig,
    StepModel,
    masked,
    node_input,
    segment_softmax,
)
from tpsim.models.graph import Graph


@dataclass
class TPConfig(StepConfig):
    """Hyper-parameters (sizes from the paper's implementation details)."""

    edge_hidden: int = 128
    node_hidden: int = 64
    embed: int = 64
    attention: int = 64
    category_layer: bool = True
    self_attention: bool = True
    per_class: bool = True  # node and temporal-edge LSTMs per class (False: shared, as Social Attention)
    class_pairs: bool = True  # spatial-edge feature carries the encoding of the class pair
    full_graph: bool = False  # spatial edges between all pairs instead of the class-pair radius
    # each class's weights = weights common to all classes + the class's own offset (MultiLinear's
    # ``shared``); False: independent weights per class (the per-class LSTMs of rare classes then
    # learn from their own agents only)
    shared_base: bool = True


class TrafficPredict(StepModel):
    """The 4D-graph model over a padded ``Graph``; see the module docstring for the variants."""

    kind = "trafficpredict"

    def __init__(self, config: TPConfig | None = None) -> None:
        super().__init__()
        c = self.config = config or TPConfig()
        k = N_CLASSES if c.per_class else 1
        e, eh, nh = c.embed, c.edge_hidden, c.node_hidden
        self.groups = k
        pair_dim = N_CLASSES * N_CLASSES if c.class_pairs else 0
        self.spa_emb = nn.Linear(2 + pair_dim, e)
        self.spa_lstm = MultiLSTMCell(e, eh, 1)
        sb = c.shared_base
        self.tem_emb = MultiLinear(c.n_inputs, e, k, shared=sb)
        self.tem_lstm = MultiLSTMCell(e, eh, k, shared=sb)
        self.att_q = nn.Linear(eh, c.attention, bias=False)
        self.att_k = nn.Linear(eh, c.attention, bias=False)
        self.node_emb = MultiLinear(c.n_inputs + 1, e, k, shared=sb)
        self.att_emb = nn.Linear(2 * eh, e)
        self.node_lstm = MultiLSTMCell(2 * e, nh, k, shared=sb)
        if c.category_layer:
            self.st_emb = nn.Linear(nh, e)
            self.st_lstm = MultiLSTMCell(e, eh, 1)  # W_st, W_sup: one set for all super nodes
            self.sup_emb = nn.Linear(nh, e)
            self.sup_lstm = MultiLSTMCell(e + eh, nh, 1)
            self.guide = nn.Linear(2 * nh, nh)
        self.out = MultiLinear(nh, 5, k, shared=sb)
        self.zero_output(self.out)

    def hparams(self) -> dict:
        return asdict(self.config)

    def radius(self):
        return None if self.config.full_graph else default_radius()

    def _group(self, g: Graph) -> torch.Tensor:
        cls = g.category.reshape(-1)
        return cls if self.groups > 1 else torch.zeros_like(cls)

    def head(self, h: torch.Tensor, g: Graph) -> torch.Tensor:
        return self.out(h, self._group(g))

    def init_state(self, g: Graph) -> dict[str, torch.Tensor]:
        c = self.config
        m, e = g.batch * g.n, g.src.numel()
        z = torch.zeros
        s = {
            "h": z(m, c.node_hidden), "c": z(m, c.node_hidden),
            "th": z(m, c.edge_hidden), "tc": z(m, c.edge_hidden),
            "sh": z(e, c.edge_hidden), "sc": z(e, c.edge_hidden),
        }
        if c.category_layer:
            u = g.batch * N_CLASSES
            s.update({
                "F": z(u, c.node_hidden), "F_ok": z(u, dtype=torch.bool),
                "uh": z(u, c.edge_hidden), "uc": z(u, c.edge_hidden), "vh": z(u, c.node_hidden), "vc": z(u, c.node_hidden),
            })
        return s

    def step(self, state, g, t, rel, disp, active, edge_active, extra=None):
        c = self.config
        grp = self._group(g)
        cls = g.category.reshape(-1)
        m = disp.shape[0]
        relu = torch.relu
        # temporal edge (the agent's own motion), weights per class
        x_in = node_input(disp, extra)
        te = relu(self.tem_emb(x_in, grp))
        th, tc = self.tem_lstm(te, (state["th"], state["tc"]), grp)
        th, tc = masked(th, state["th"], active), masked(tc, state["tc"], active)
        # spatial edges, one shared set of weights; messages from dst to src
        src, dst = g.src, g.dst
        if src.numel():
            rel = rel / REL_SCALE
            feat = rel
            if c.class_pairs:
                pair = nn.functional.one_hot(cls[src] * N_CLASSES + cls[dst], N_CLASSES * N_CLASSES).to(rel.dtype)
                feat = torch.cat([rel, pair], dim=1)
            se = relu(self.spa_emb(feat))
            zero = torch.zeros_like(src)
            sh, sc = self.spa_lstm(se, (state["sh"], state["sc"]), zero)
            sh, sc = masked(sh, state["sh"], edge_active), masked(sc, state["sc"], edge_active)
            q = self.att_q(th)[src]
            k = self.att_k(sh)
            n_nb = torch.zeros(m).index_add(0, src, edge_active.to(q.dtype))
            score = (q * k).sum(dim=1) * n_nb[src] / math.sqrt(c.attention)
            w = segment_softmax(score, src, edge_active, m)
            big_h = torch.zeros(m, c.edge_hidden).index_add(0, src, w.unsqueeze(1) * sh)
        else:
            sh, sc = state["sh"], state["sc"]
            big_h = torch.zeros(m, c.edge_hidden)
        # instance node
        moving = torch.cat([x_in, (disp.abs().sum(dim=1, keepdim=True) > 0).to(disp.dtype)], dim=1)
        ei = relu(self.node_emb(moving, grp))
        ai = relu(self.att_emb(torch.cat([th, big_h], dim=1)))
        h1, cc = self.node_lstm(torch.cat([ei, ai], dim=1), (state["h"], state["c"]), grp)
        new = {"th": th, "tc": tc, "sh": sh, "sc": sc}
        if c.category_layer:
            h2, cat_state = self._category(state, g, h1, cc, active)
            new.update(cat_state)
        else:
            h2 = h1
        new["h"] = masked(h2, state["h"], active)
        new["c"] = masked(cc, state["c"], active)
        return new, h2

    def _category(self, state, g, h1, cc, active):
        """Super node per class per scene: instances -> super node -> guidance h2 per instance."""
        b, n = g.batch, g.n
        d = h1 * torch.softmax(cc, dim=1) if self.config.self_attention else h1
        onehot = nn.functional.one_hot(g.category, N_CLASSES).to(h1.dtype) * active.view(b, n, 1).to(h1.dtype)
        cnt = onehot.sum(dim=1)  # [B, K]
        f = torch.einsum("bnk,bnh->bkh", onehot, d.view(b, n, -1)) / cnt.clamp_min(1).unsqueeze(-1)
        f = f.reshape(b * N_CLASSES, -1)
        ok = (cnt > 0).reshape(-1)
        u = torch.zeros(b * N_CLASSES, dtype=torch.long)
        fuu = torch.where((ok & state["F_ok"]).unsqueeze(1), f - state["F"], torch.zeros_like(f))
        uh, uc = self.st_lstm(torch.relu(self.st_emb(fuu)), (state["uh"], state["uc"]), u)
        uh, uc = masked(uh, state["uh"], ok), masked(uc, state["uc"], ok)
        vh, vc = self.sup_lstm(torch.cat([torch.relu(self.sup_emb(f)), uh], dim=1), (state["vh"], state["vc"]), u)
        vh, vc = masked(vh, state["vh"], ok), masked(vc, state["vc"], ok)
        idx = (torch.arange(b).view(b, 1) * N_CLASSES + g.category).reshape(-1)
        h2 = torch.relu(self.guide(torch.cat([h1, vh[idx]], dim=1)))
        return h2, {"F": masked(f, state["F"], ok), "F_ok": state["F_ok"] | ok, "uh": uh, "uc": uc, "vh": vh, "vc": vc}
