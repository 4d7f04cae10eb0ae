"""TrafficPredict (Ma et al., AAAI 2019): instance layer with edge LSTMs and soft attention,
category layer with super nodes; ``category_layer=False`` gives TP-NoCL, ``self_attention=False``
TP-NoSA. With ``per_class=False`` and ``class_pairs=False`` (and no category layer) the same code
is the Social Attention model of Vemula et al. 2018 (the S-RNN TrafficPredict builds on).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

import torch
from torch import nn

from tpsim.datasets.proximity import N_CLASSES, default_radius
from tpsim.models.networks.core import REL_SCALE, StepConfig, StepModel, masked, node_input
from tpsim.models.networks.graph import Graph
from tpsim.models.networks.grouped import (
    GroupedWeights,
    Grouping,
    MultiLinear,
    MultiLSTMCell,
    PreparedLSTM,
    RowWeights,
    prepare_linear,
)


@dataclass
class TPConfig(StepConfig):
    """Hyper-parameters (sizes from the paper's implementation details)."""

    edge_hidden: int = 128
    node_hidden: int = 64
    embed: int = 64
    attention: int = 64
    category_layer: bool = True
    self_attention: bool = True
    per_class: bool = (
        True  # node and temporal-edge LSTMs per class (False: shared, as Social Attention)
    )
    class_pairs: bool = True  # spatial-edge feature carries the encoding of the class pair
    full_graph: bool = False  # spatial edges between all pairs instead of the class-pair radius
    # each class's weights = weights common to all classes + the class's own offset (MultiLinear's
    # ``shared``); False: independent weights per class (the per-class LSTMs of rare classes then
    # learn from their own agents only)
    shared_base: bool = True


class TrafficPredict(StepModel):
    """The 4D-graph model over a padded ``Graph``; see the module docstring for the variants."""

    kind = "trafficpredict"
    config: TPConfig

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

    def head(self, h: torch.Tensor, g: Graph, state: dict[str, Any]) -> torch.Tensor:
        plan = state["plan"]
        return plan.out(h, plan.grouping)

    def _plan(self, g: Graph) -> _Plan:
        """What the steps of one rollout over ``g`` share (see ``_Plan``)."""
        c = self.config
        cls = g.category.reshape(-1)
        grouping = Grouping.of(cls if self.groups > 1 else torch.zeros_like(cls), self.groups)
        w = (
            self.spa_emb.weight
        )  # [embed, 2 + pairs]: the relative position, then the class pair's one-hot
        pair_term = self.spa_emb.bias.expand(g.src.numel(), -1)
        if (
            c.class_pairs
        ):  # a one-hot times a matrix picks a column: once per rollout, not per frame
            pair_term = pair_term + w[:, 2:].t()[cls[g.src] * N_CLASSES + cls[g.dst]]
        # small maps expanded per row pay at a few agents; past ROW_WEIGHTS_ROWS rows one product
        # per group is cheaper
        group = cls if self.groups > 1 and cls.numel() <= ROW_WEIGHTS_ROWS else None
        prep: dict[str, Any] = {
            name: getattr(self, name).prepare(group) for name in ("tem_emb", "node_emb", "out")
        }
        prep.update({name: getattr(self, name).prepare() for name in ("tem_lstm", "node_lstm")})
        onehot = super_of = None
        cat: dict[str, Any] = {}
        if c.category_layer:
            onehot = nn.functional.one_hot(g.category, N_CLASSES).to(torch.float32)
            super_of = (torch.arange(g.batch).view(-1, 1) * N_CLASSES + g.category).reshape(-1)
            cat = {
                "st_lstm": self.st_lstm.prepare(),
                "sup_lstm": self.sup_lstm.prepare(),
                **{
                    name: prepare_linear(getattr(self, name))
                    for name in ("st_emb", "sup_emb", "guide")
                },
            }
        present = g.present.reshape(-1, g.present.shape[-1])[:, : g.obs]
        everyone = present.all(dim=0).tolist()
        shared = {
            "grouping": grouping,
            "tem_emb": prep["tem_emb"],
            "node_emb": prep["node_emb"],
            "super_of": super_of,
        }
        rows = tuple(
            _Rows.of(present[:, t], everyone[t], cls, self.groups, onehot, **shared)
            for t in range(g.obs)
        )
        slot, width = _edge_slots(g.src, g.batch * g.n)
        return _Plan(
            rows=rows,
            grouping=grouping,
            spa_rel=w[:, :2].t() / REL_SCALE,
            spa_pair=pair_term,
            spa_lstm=self.spa_lstm.prepare(),
            att_q=prepare_linear(self.att_q, 1 / math.sqrt(c.attention)),
            att_k=prepare_linear(self.att_k),
            att_emb=prepare_linear(self.att_emb),
            slot=slot,
            slot_width=width,
            **prep,
            **cat,
        )

    def init_state(self, g: Graph) -> dict[str, Any]:
        c = self.config
        m, e = g.batch * g.n, g.src.numel()
        z = torch.zeros
        s = {
            "plan": self._plan(g),
            "h": z(m, c.node_hidden),
            "c": z(m, c.node_hidden),
            "th": z(m, c.edge_hidden),
            "tc": z(m, c.edge_hidden),
            "sh": z(e, c.edge_hidden),
            "sc": z(e, c.edge_hidden),
            "zero": True,  # every state is zero (the first frame skips their products)
        }
        if c.category_layer:
            u = g.batch * N_CLASSES
            s.update(
                {
                    "F": z(u, c.node_hidden),
                    "F_ok": z(u, dtype=torch.bool),
                    "uh": z(u, c.edge_hidden),
                    "uc": z(u, c.edge_hidden),
                    "vh": z(u, c.node_hidden),
                    "vc": z(u, c.node_hidden),
                }
            )
        return s

    def step(self, state, g, t, rel, disp, active, edge_active, extra=None):
        c = self.config
        plan: _Plan = state["plan"]
        rows = plan.rows_at(t, g.obs)  # the rows this frame computes (see ``_Rows``)
        grp = rows.grouping
        m = disp.shape[0]
        relu = torch.relu
        # temporal edge (the agent's own motion), weights per class
        x_all = node_input(disp, extra)
        x_in = rows.take(x_all)
        te = relu(rows.tem_emb(x_in, grp))
        zero = state["zero"]
        th, tc = plan.tem_lstm(
            te, None if zero else (rows.take(state["th"]), rows.take(state["tc"])), grp
        )
        # spatial edges, one shared set of weights; messages from dst to src. Only the edges active
        # in this frame are computed: the others keep their state and get no attention weight
        sh, sc = state["sh"], state["sc"]
        big_h = torch.zeros(th.shape[0], c.edge_hidden)
        on = edge_active.nonzero().squeeze(1) if g.src.numel() else g.src
        if on.numel():
            every = on.numel() == g.src.numel()
            edges = (g.src, plan.slot, rel, plan.spa_pair, sh, sc)
            src, slot, rel, pair, sh_on, sc_on = (
                edges if every else tuple(x.index_select(0, on) for x in edges)
            )
            se = relu(torch.addmm(pair, rel, plan.spa_rel))
            sh_on, sc_on = plan.spa_lstm(se, None if zero else (sh_on, sc_on))
            sh, sc = (sh_on, sc_on) if every else (_put(sh, on, sh_on), _put(sc, on, sc_on))
            src_row = rows.local(src)  # an active edge's ends are active agents
            q = plan.att_q(th).index_select(0, src_row)
            k = plan.att_k(sh_on)
            n_nb = torch.bincount(src, minlength=m).to(q.dtype)  # active edges per agent
            score = (q * k).sum(dim=1) * n_nb.index_select(0, src)
            w = _edge_softmax(score, slot, m, plan.slot_width)
            big_h = big_h.index_add(0, src_row, w.unsqueeze(1) * sh_on)
        # instance node
        moving = torch.cat(
            [x_in, rows.take(disp).ne(0).any(dim=1, keepdim=True).to(disp.dtype)], dim=1
        )
        ei = relu(rows.node_emb(moving, grp))
        ai = relu(plan.att_emb(torch.cat([th, big_h], dim=1)))
        h1, cc = plan.node_lstm(
            [ei, ai], None if zero else (rows.take(state["h"]), rows.take(state["c"])), grp
        )
        new = {
            "plan": plan,
            "zero": False,
            "th": rows.put(state["th"], th),
            "tc": rows.put(state["tc"], tc),
            "sh": sh,
            "sc": sc,
        }
        if c.category_layer:
            h2, cat_state = self._category(state, g, h1, cc, rows)
            new.update(cat_state)
        else:
            h2 = h1
        new["h"] = rows.put(state["h"], h2)
        new["c"] = rows.put(state["c"], cc)
        # the head reads every row: a compacted frame's inactive rows give their kept state
        return new, h2 if rows.index is None else new["h"]

    def _category(self, state, g, h1, cc, rows: _Rows):
        """Super node per class per scene: instances -> super node -> guidance h2 per instance
        (``h1``, ``cc`` the rows of ``rows``).

        Where every agent is active, a super node without members has no agent in its scene at all
        (padding agents are never present), so no agent ever reads its state: it is left unmasked
        (its mean ``f`` and ``F`` are 0 anyway), which saves the masks of the usual frame.
        ``F_ok`` marks the super nodes whose ``F`` holds a previous mean; ``None`` once every super
        node with members does (after a frame where every agent is active)."""
        plan: _Plan = state["plan"]
        # a plan prepared with the category layer has its members and layers (see prepare)
        assert rows.members is not None and rows.super_of is not None
        assert plan.st_lstm is not None and plan.sup_lstm is not None and plan.guide is not None
        assert plan.st_emb is not None and plan.sup_emb is not None
        b, n = g.batch, g.n
        d = h1 * torch.softmax(cc, dim=1) if self.config.self_attention else h1
        mean, ok, ok_col = rows.members
        f = torch.bmm(mean, rows.spread(d, b * n).view(b, n, -1)).reshape(
            b * N_CLASSES, -1
        )  # the mean of each class
        had = state["F_ok"]
        fresh = _both(ok, had)  # the super nodes with a previous mean to subtract (None: every one)
        fuu = f - state["F"]
        if fresh is not None:
            fuu = torch.where(fresh.unsqueeze(1), fuu, torch.zeros_like(fuu))
        zero = state["zero"]
        uh, uc = plan.st_lstm(
            torch.relu(plan.st_emb(fuu)), None if zero else (state["uh"], state["uc"])
        )
        uh, uc = masked(uh, state["uh"], ok_col), masked(uc, state["uc"], ok_col)
        vh, vc = plan.sup_lstm(
            [torch.relu(plan.sup_emb(f)), uh], None if zero else (state["vh"], state["vc"])
        )
        vh, vc = masked(vh, state["vh"], ok_col), masked(vc, state["vc"], ok_col)
        h2 = torch.relu(plan.guide(torch.cat([h1, vh.index_select(0, rows.super_of)], dim=1)))
        seen = None if ok is None or had is None else had | ok
        new = {
            "F": masked(f, state["F"], ok_col),
            "F_ok": seen,
            "uh": uh,
            "uc": uc,
            "vh": vh,
            "vc": vc,
        }
        return h2, new


def _edge_slots(src: torch.Tensor, m: int) -> tuple[torch.Tensor, int]:
    """Each edge's cell ``[E]`` in a table ``[m, width]`` that holds every agent's edges in a row of
    its own (``width`` the most edges of an agent), so that the softmax over each agent's edges is
    one dense softmax per frame instead of a scatter per reduction."""
    if src.numel() == 0:
        return src, 1
    count = torch.bincount(src, minlength=m)
    order = torch.argsort(src, stable=True)
    first = torch.cumsum(count, 0) - count  # where each agent's edges begin in ``order``
    rank = torch.empty_like(src)
    rank[order] = torch.arange(src.numel()) - first.index_select(0, src.index_select(0, order))
    width = int(count.max())
    return src * width + rank, width


def _edge_softmax(score: torch.Tensor, slot: torch.Tensor, m: int, width: int) -> torch.Tensor:
    """Softmax of ``score`` ``[E']`` over each agent's edges, given the edges' ``slot`` ``[E']``
    (from ``_edge_slots``); empty cells hold -1e30, whose weight is exactly 0 beside any real
    score."""
    table = score.new_full((m * width,), -1e30).index_copy(0, slot, score)
    return torch.softmax(table.view(m, width), dim=1).view(-1).index_select(0, slot)


def _both(a: torch.Tensor | None, b: torch.Tensor | None) -> torch.Tensor | None:
    """``a & b`` of two masks where ``None`` holds everywhere."""
    return b if a is None else a if b is None else a & b


# a super node's members: ``[B, K, N]`` weights, ``[B * K]`` and ``[B * K, 1]`` masks (or two Nones)
Members = tuple[torch.Tensor, torch.Tensor | None, torch.Tensor | None]


def _members(onehot: torch.Tensor, active: torch.Tensor | None) -> Members:
    """The active instances of each super node (class per scene) given the one-hot ``[B, N, K]`` of
    the agents' classes and ``active`` ``[M]`` (``None``: all): ``[B, K, N]`` each member's weight
    in the mean (1 / their count), and ``[B * K]`` and ``[B * K, 1]`` whether there is any (both
    ``None`` when every agent is active: see ``TrafficPredict._category``)."""
    w = onehot if active is None else onehot * active.view(*onehot.shape[:2], 1).to(onehot.dtype)
    cnt = w.sum(dim=1)  # [B, K]
    mean = w.transpose(1, 2) / cnt.clamp_min(1).unsqueeze(-1)
    if active is None:
        return mean, None, None
    ok = (cnt > 0).reshape(-1)
    return mean, ok, ok.unsqueeze(1)


COMPACT_BELOW = 0.8  # share of active rows under which a frame computes only the active ones
ROW_WEIGHTS_ROWS = (
    256  # rows up to which the small per-class maps come expanded per row (RowWeights)
)


@dataclass(frozen=True, eq=False)
class _Rows:
    """The rows one frame computes, and how its results go back into the ``[M]`` states.

    ``index`` ``None``: every row (``keep`` ``[M, 1]`` masks the states of the inactive ones,
    ``None`` where all are active). Otherwise only the active rows, ``index`` ``[A]`` sorted by
    class so that the per-class maps need no permutation (``grouping``), ``local`` ``[M]`` each
    active row's place among them: padding and absent agents, often most rows of a padded batch,
    then cost nothing in the products. The per-row weights (``tem_emb``, ``node_emb``), each row's
    super node (``super_of``) and the super nodes' members (``_members``) come restricted to these
    rows."""

    index: torch.Tensor | None
    keep: torch.Tensor | None
    grouping: Grouping
    tem_emb: GroupedWeights | RowWeights
    node_emb: GroupedWeights | RowWeights
    members: Members | None
    super_of: torch.Tensor | None
    where: torch.Tensor | None = None

    @classmethod
    def of(
        cls,
        active: torch.Tensor,
        everyone: bool,
        group: torch.Tensor,
        groups: int,
        onehot: torch.Tensor | None,
        grouping: Grouping,
        tem_emb: GroupedWeights | RowWeights,
        node_emb: GroupedWeights | RowWeights,
        super_of: torch.Tensor | None,
    ) -> _Rows:
        """The rows of a frame whose active agents are ``active`` ``[M]`` (``everyone``: all of
        them)."""
        members = None if onehot is None else _members(onehot, None if everyone else active)
        m = active.numel()
        n_active = m if everyone else int(active.sum())
        if everyone or n_active >= COMPACT_BELOW * m:
            return cls(
                None,
                None if everyone else active.unsqueeze(1),
                grouping,
                tem_emb,
                node_emb,
                members,
                super_of,
            )
        index = active.nonzero().squeeze(1)
        if groups > 1:
            index = index.index_select(0, torch.argsort(group.index_select(0, index), stable=True))
            counts = tuple(torch.bincount(group.index_select(0, index), minlength=groups).tolist())
        else:
            counts = (n_active,)
        where = torch.zeros(m, dtype=torch.int64).index_copy(0, index, torch.arange(n_active))
        return cls(
            index,
            None,
            Grouping(None, None, counts),
            _rows_of(tem_emb, index),
            _rows_of(node_emb, index),
            members,
            None if super_of is None else super_of.index_select(0, index),
            where,
        )

    def take(self, x: torch.Tensor) -> torch.Tensor:
        """The computed rows of ``x`` ``[M, ...]``."""
        return x if self.index is None else x.index_select(0, self.index)

    def put(self, old: torch.Tensor, new: torch.Tensor) -> torch.Tensor:
        """The state ``old`` ``[M, ...]`` updated with ``new`` on the computed rows where active (in
        place where no gradient is recorded: a rollout never reads a state it has replaced)."""
        if self.index is None:
            return masked(new, old, self.keep)
        return _put(old, self.index, new)

    def spread(self, x: torch.Tensor, m: int) -> torch.Tensor:
        """``[M, ...]``: the computed rows ``x`` in their places, zeros elsewhere."""
        return (
            x if self.index is None else x.new_zeros(m, *x.shape[1:]).index_copy(0, self.index, x)
        )

    def local(self, row: torch.Tensor) -> torch.Tensor:
        """Where the (active) rows ``row`` lie among the computed ones."""
        return row if self.where is None else self.where.index_select(0, row)


def _put(old: torch.Tensor, index: torch.Tensor, new: torch.Tensor) -> torch.Tensor:
    """``old`` with rows ``index`` replaced by ``new``: in place when no gradient is recorded."""
    return (
        old.index_copy(0, index, new) if torch.is_grad_enabled() else old.index_copy_(0, index, new)
    )


def _rows_of(w: GroupedWeights | RowWeights, index: torch.Tensor) -> GroupedWeights | RowWeights:
    """A prepared map restricted to the rows ``index`` (weights per row are gathered; per group,
    kept)."""
    if isinstance(w, RowWeights):
        return RowWeights(
            w.weight.index_select(0, index),
            None if w.bias is None else w.bias.index_select(0, index),
        )
    return w


@dataclass(frozen=True, eq=False)
class _Plan:
    """What every step of one rollout shares: the rows each observed frame computes (``_Rows``; the
    predicted frames compute those of the last observed one), the agents' grouping by class, the
    per-class layers' prepared weights, the spatial-edge embedding split into its relative-position
    map ``spa_rel`` ``[2, embed]`` (divided by ``REL_SCALE``) and the constant class-pair term plus
    bias ``spa_pair`` ``[E, embed]``, the plain linear layers a frame uses, prepared
    (``prepare_linear``: no ``nn.Module`` call per frame; ``att_q`` divided by sqrt(attention)), and
    each edge's ``slot`` in the table of ``_edge_softmax`` ``[M, slot_width]``."""

    rows: tuple[_Rows, ...]
    grouping: Grouping
    tem_emb: GroupedWeights | RowWeights
    tem_lstm: PreparedLSTM
    node_emb: GroupedWeights | RowWeights
    node_lstm: PreparedLSTM
    out: GroupedWeights | RowWeights
    spa_rel: torch.Tensor
    spa_pair: torch.Tensor
    spa_lstm: PreparedLSTM
    att_q: GroupedWeights
    att_k: GroupedWeights
    att_emb: GroupedWeights
    slot: torch.Tensor
    slot_width: int
    st_lstm: PreparedLSTM | None = None
    sup_lstm: PreparedLSTM | None = None
    st_emb: GroupedWeights | None = None
    sup_emb: GroupedWeights | None = None
    guide: GroupedWeights | None = None

    def rows_at(self, t: int, obs: int) -> _Rows:
        """The rows frame ``t`` computes: the agents present in it up to ``obs - 1``, then the
        current ones."""
        return self.rows[min(t, obs - 1)]
