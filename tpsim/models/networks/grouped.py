"""Per-class layers: ``K`` sets of weights, row ``m`` of a batch going through set ``group[m]``.

A rollout calls the same layers at every frame with the same rows, so the work that depends only
on the weights and the groups is done once per rollout, not once per call: ``Grouping`` sorts
the rows by group, and ``MultiLinear.prepare`` / ``MultiLSTMCell.prepare`` return the effective
weights (the shared base added to each class's offset; an LSTM's input and recurrent maps
stacked into one). Inside a call, each group is one ``addmm`` on a contiguous slice of the
sorted rows, so the per-op overhead of small tensors, which dominates a step at 5-50 agents,
is paid K times instead of once per row or per group-and-operation. The prepared weights are
ordinary tensors of the autograd graph: training goes through the same code.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TypeVar

import torch
from torch import nn

T = TypeVar("T")


@dataclass(frozen=True, eq=False)
class Grouping:
    """Rows ``[M]`` split by group: ``perm`` sorts them by group (stably; ``None`` when they are
    sorted already), ``inv`` undoes it, ``counts`` the rows per group in group order."""

    perm: torch.Tensor | None
    inv: torch.Tensor | None
    counts: tuple[int, ...]

    @classmethod
    def of(cls, group: torch.Tensor, groups: int) -> Grouping:
        """The grouping of ``group`` ``[M]`` long (values in ``0..groups-1``)."""
        if groups == 1 or group.numel() == 0:
            return cls(None, None, (int(group.numel()),))
        counts = tuple(int(n) for n in torch.bincount(group, minlength=groups).tolist())
        if len(counts) > groups or int(group.min()) < 0:
            raise ValueError(f"group labels must lie in 0..{groups - 1}")
        if bool((group[1:] >= group[:-1]).all()):
            return cls(None, None, counts)
        perm = torch.argsort(group, stable=True)
        return cls(perm, torch.argsort(perm), counts)


@dataclass(frozen=True, eq=False)
class GroupedWeights:
    """Effective weights of a per-class linear map: ``weight[k]`` ``[n_in, n_out]``, ``bias[k]``
    ``[n_out]`` (``None``: no bias), one entry per group."""

    weight: tuple[torch.Tensor, ...]
    bias: tuple[torch.Tensor, ...] | None

    def __call__(self, x: torch.Tensor, grouping: Grouping | None = None) -> torch.Tensor:
        """``x`` ``[M, n_in]`` -> ``[M, n_out]``, row ``m`` through the map of its group
        (``grouping`` may be left out for a single group)."""
        if len(self.weight) == 1:
            return (
                x @ self.weight[0]
                if self.bias is None
                else torch.addmm(self.bias[0], x, self.weight[0])
            )
        if grouping is None:
            raise ValueError(f"a map of {len(self.weight)} groups needs the rows' grouping")
        xs = x if grouping.perm is None else x.index_select(0, grouping.perm)
        parts = []
        for k, rows in enumerate(xs.split(grouping.counts)):
            if rows.shape[0]:
                parts.append(
                    rows @ self.weight[k]
                    if self.bias is None
                    else torch.addmm(self.bias[k], rows, self.weight[k])
                )
        if not parts:
            return x.new_zeros(0, self.weight[0].shape[1])
        y = parts[0] if len(parts) == 1 else torch.cat(parts)
        return y if grouping.inv is None else y.index_select(0, grouping.inv)


@dataclass(frozen=True, eq=False)
class RowWeights:
    """A small per-class linear map expanded to one weight per row, ``weight`` ``[M, n_in, n_out]``,
    ``bias`` ``[M, 1, n_out]`` (``None``: no bias): a call is one batched product over the rows
    in their own order, for maps whose weights cost less to copy per row than to split the rows."""

    weight: torch.Tensor
    bias: torch.Tensor | None

    def __call__(self, x: torch.Tensor, grouping: Grouping | None = None) -> torch.Tensor:
        """``x`` ``[M, n_in]`` (the rows the weights were expanded for) -> ``[M, n_out]``."""
        x = x.unsqueeze(1)
        y = (
            torch.bmm(x, self.weight)
            if self.bias is None
            else torch.baddbmm(self.bias, x, self.weight)
        )
        return y.squeeze(1)


ROW_WEIGHTS_MAX = (
    1024  # n_in * n_out up to which ``MultiLinear.prepare(group)`` expands the weights per row
)


class MultiLinear(nn.Module):
    """``K`` linear maps; row ``m`` of the input goes through map ``group[m]``.

    With ``shared`` map ``k`` is a map common to all groups plus an offset of its own
    (``weight[k]``, starting at zero): every group's map is still its own, but a rare group starts
    from, and keeps learning with, what all the rows teach.
    """

    def __init__(
        self, n_in: int, n_out: int, groups: int, bias: bool = True, shared: bool = False
    ) -> None:
        super().__init__()
        self.groups, self.n_out = groups, n_out
        bound = 1.0 / math.sqrt(n_in)
        self.weight = nn.Parameter(torch.empty(groups, n_in, n_out).uniform_(-bound, bound))
        self.bias = (
            nn.Parameter(torch.empty(groups, n_out).uniform_(-bound, bound)) if bias else None
        )
        self.shared_weight: nn.Parameter | None = None
        self.shared_bias: nn.Parameter | None = None
        if shared and groups > 1:
            self.shared_weight = nn.Parameter(self.weight.detach()[0].clone())
            nn.init.zeros_(self.weight)
            if self.bias is not None:
                self.shared_bias = nn.Parameter(self.bias.detach()[0].clone())
                nn.init.zeros_(self.bias)

    def effective(self) -> tuple[torch.Tensor, torch.Tensor | None]:
        """``([K, n_in, n_out], [K, n_out] | None)``: each group's weight and bias, base
        included."""
        return _cached(self, self._effective)

    def _effective(self) -> tuple[torch.Tensor, torch.Tensor | None]:
        weight: torch.Tensor = self.weight
        bias: torch.Tensor | None = self.bias
        if self.shared_weight is not None:
            weight = weight + self.shared_weight
            # a shared map with a bias has a shared bias (__init__)
            bias = None if bias is None or self.shared_bias is None else bias + self.shared_bias
        return weight, bias

    def prepare(self, group: torch.Tensor | None = None) -> GroupedWeights | RowWeights:
        """The weights of one rollout (see the module docstring); given the rows' ``group`` ``[M]``,
        a small map (``ROW_WEIGHTS_MAX``) comes expanded per row."""
        weight, bias = self.effective()
        if group is not None and self.groups > 1 and weight[0].numel() <= ROW_WEIGHTS_MAX:
            return RowWeights(weight[group], None if bias is None else bias[group].unsqueeze(1))
        # unbind once: indexing weight[k] per group and call would make backward fill a zero tensor
        # of the whole weight each time
        return GroupedWeights(weight.unbind(0), None if bias is None else bias.unbind(0))

    def forward(self, x: torch.Tensor, group: torch.Tensor | Grouping) -> torch.Tensor:
        """``x`` ``[M, n_in]``, ``group`` ``[M]`` long (or its ``Grouping``) -> ``[M, n_out]``."""
        return self.prepare()(x, _grouping(group, self.groups))


# elements of a cell state from which its tanh is taken through a sigmoid (four operations instead
# of two: below this the per-operation overhead costs more than tanh's own work)
SIGMOID_TANH_MIN = 4096


@dataclass(frozen=True, eq=False)
class PreparedLSTM:
    """An LSTM cell's weights for one rollout: the gates of ``[x, h]`` through one grouped map, in
    the order i, f, o, 2g (the cell-input gate's weights doubled, exactly): one sigmoid then covers
    all four, as tanh(g) = 2 sigmoid(2g) - 1 (a sigmoid costs a third of a tanh per element here;
    the two differ by about 2e-7), and a cell is seven operations."""

    gates: GroupedWeights
    gates_x: GroupedWeights  # the rows of ``gates`` that multiply ``x`` (for a zero state)

    def __call__(
        self,
        x: torch.Tensor | Sequence[torch.Tensor],
        state: tuple[torch.Tensor, torch.Tensor] | None,
        grouping: Grouping | None = None,
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """``x`` ``[M, n_in]`` (or its parts, to be concatenated along the features), state
        ``(h, c)`` ``[M, H]`` -> the new ``(h, c)`` (``grouping`` as in ``GroupedWeights``).
        ``state`` ``None`` is the zero state (a rollout's first frame): the gates then come from
        ``x`` alone, a third to two thirds of the product saved."""
        parts = [x] if isinstance(x, torch.Tensor) else list(x)
        if state is None:
            gates = self.gates_x(parts[0] if len(parts) == 1 else torch.cat(parts, dim=1), grouping)
        else:
            gates = self.gates(torch.cat([*parts, state[0]], dim=1), grouping)
        # in place: the product's backward needs its inputs, not its output; unsafe_chunk skips the
        # bookkeeping for writes into its views (none are made)
        i, f, o, g = gates.sigmoid_().unsafe_chunk(4, 1)
        # f c + i tanh(g); with c = 0 the first term is exactly -i either way
        c = torch.addcmul(-i if state is None else f * state[1] - i, i, g, value=2.0)
        if c.numel() < SIGMOID_TANH_MIN:
            return o * torch.tanh(c), c
        # o tanh(c) = 2 o sigmoid(2c) - o: half the time of tanh on large states (as for the gates)
        return torch.addcmul(-o, o, (c * 2.0).sigmoid_(), value=2.0), c


class MultiLSTMCell(nn.Module):
    """An LSTM cell with ``K`` sets of weights chosen per row (per class), state ``(h, c)``
    ``[M, H]`` (``shared``: as in ``MultiLinear``)."""

    def __init__(self, n_in: int, hidden: int, groups: int, shared: bool = False) -> None:
        super().__init__()
        self.hidden, self.groups = hidden, groups
        self.x2g = MultiLinear(n_in, 4 * hidden, groups, shared=shared)
        self.h2g = MultiLinear(hidden, 4 * hidden, groups, bias=False, shared=shared)

    def prepare(self) -> PreparedLSTM:
        """The weights of one rollout (see the module docstring)."""
        return _cached(self, self._prepare)

    def _prepare(self) -> PreparedLSTM:
        wx, bias = self.x2g.effective()
        wh, _ = self.h2g.effective()
        assert bias is not None  # x2g is built with a bias, h2g without
        h = self.hidden
        # gate columns reordered from i, f, g, o to i, f, o, 2g (see PreparedLSTM)
        w = torch.cat([wx, wh], dim=1)
        weight = torch.cat([w[..., : 2 * h], w[..., 3 * h :], 2.0 * w[..., 2 * h : 3 * h]], dim=2)
        bias = torch.cat([bias[:, : 2 * h], bias[:, 3 * h :], 2.0 * bias[:, 2 * h : 3 * h]], dim=1)
        per_group, biases = weight.unbind(0), bias.unbind(0)
        n_in = wx.shape[1]
        return PreparedLSTM(
            GroupedWeights(per_group, biases),
            GroupedWeights(tuple(w[:n_in] for w in per_group), biases),
        )

    def forward(
        self,
        x: torch.Tensor,
        state: tuple[torch.Tensor, torch.Tensor],
        group: torch.Tensor | Grouping,
    ) -> tuple[torch.Tensor, torch.Tensor]:
        return self.prepare()(x, state, _grouping(group, self.groups))


def prepare_linear(layer: nn.Linear, scale: float = 1.0) -> GroupedWeights:
    """``layer`` with its weight times ``scale`` as a one-group map for one rollout: its weight
    stored input-major like the prepared per-class maps, with which a small product costs less than
    through ``nn.functional.linear``'s output-major weight."""

    def build() -> GroupedWeights:
        return GroupedWeights(
            ((layer.weight * scale).t().contiguous(),),
            None if layer.bias is None else (layer.bias,),
        )

    return _cached(layer, build, scale)


def _cached(module: nn.Module, build: Callable[[], T], tag: object = None) -> T:
    """``build()``, kept on ``module`` while no gradient is recorded and none of its parameters
    changed (same storage, same version counter; optimiser steps and ``load_state_dict`` bump it):
    inference reuses the prepared weights across rollouts, a rollout under autograd builds its own.
    ``tag`` tells apart builds that differ in something besides the parameters."""
    if torch.is_grad_enabled():
        return build()
    key = (
        torch.is_inference_mode_enabled(),
        tag,
        *((p.data_ptr(), p._version) for p in module.parameters()),
    )
    hit = module.__dict__.get("_prepared")
    if hit is None or hit[0] != key:
        hit = module.__dict__["_prepared"] = (key, build())
    return hit[1]


def _grouping(group: torch.Tensor | Grouping, groups: int) -> Grouping:
    return group if isinstance(group, Grouping) else Grouping.of(group, groups)
