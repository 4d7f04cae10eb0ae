"""Building blocks shared by the learned models (the per-class layers are in ``grouped``): masked
updates, the step-by-step rollout and the Gaussian NLL.

A learned model is a ``StepModel``: ``init_state`` and ``step`` advance every agent of a padded
batch by one frame; ``rollout`` drives the steps over the observed frames and then feeds the
model its own predicted positions (or, in training, the true ones where teacher forcing is on).
Each step outputs a bivariate Gaussian over the next position whose mean is the current
position plus the current displacement plus a learned correction (a constant-velocity prior).

With ``agent_frame`` (the default) each agent sees the world in its own frame, fixed for the
window: x along its last observed direction of motion. Its displacements, the relative
positions on its spatial edges, its mean correction and its Gaussian are expressed in that
frame and turned back to the scene's frame on output. The models then learn along-track and
cross-track motion once instead of for every direction (see results/tp_experiments.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import torch
from torch import nn

from tpsim.datasets.proximity import N_CLASSES
from tpsim.models.networks.graph import Graph

MIN_HEADING_STEP = (
    0.05  # [m]: shorter last displacements give the direction of the whole observation
)

DISP_SCALE = 1.0  # [m] per frame: displacements enter the networks in metres per 0.5 s
REL_SCALE = 10.0  # [m]: relative positions on spatial edges are divided by this
LOG_SIGMA_MIN, LOG_SIGMA_MAX = math.log(0.01), math.log(50.0)  # [m]
RHO_MAX = 0.95


def masked(new: torch.Tensor, old: torch.Tensor, mask: torch.Tensor | None) -> torch.Tensor:
    """``new`` where ``mask`` ``[M]`` holds, else ``old`` (absent agents keep their state); ``mask``
    may come already shaped to broadcast (``[M, 1]``), to be shaped once for several states, or be
    ``None`` where it holds everywhere."""
    if mask is None:
        return new
    return torch.where(
        mask if mask.dim() == new.dim() else mask.view(-1, *([1] * (new.dim() - 1))), new, old
    )


@dataclass
class StepConfig:
    """Options every learned model shares (its own config dataclass extends this)."""

    agent_frame: bool = True  # inputs and outputs in each agent's frame (see the module docstring)
    # [m per unit of raw output]. The correction is integrated twice over a rollout (it changes the
    # displacement fed back); in scene frames with the paper's NLL, 0.1 was needed to keep Adam's
    # first steps from throwing the model off the CV prior; in agent frames 1.0 trains faster and
    # stays stable
    correction_scale: float = 1.0
    # what each agent's node sees per frame besides its displacement (INPUTS): "xy" the paper's
    # displacement only; "xy+heading+size" also its box heading (a unit vector, in the agent's
    # frame) and box length and width; in predicted frames the last observed heading and size are
    # held
    inputs: str = "xy"

    def __post_init__(self) -> None:
        if self.inputs not in INPUTS:
            from tpsim.errors import TpsimError

            raise TpsimError(f"unknown inputs {self.inputs!r} (choose from {', '.join(INPUTS)})")

    @property
    def n_inputs(self) -> int:
        """Width of the per-frame node input: 2 (the displacement) plus the extra features."""
        return 2 + INPUTS[self.inputs]


INPUTS = {"xy": 0, "xy+heading+size": 4}  # name -> number of extra features per frame (Graph.extra)


def node_input(disp: torch.Tensor, extra: torch.Tensor | None) -> torch.Tensor:
    """``[M, n_inputs]``: the displacement in units of ``DISP_SCALE``, then ``extra`` when given."""
    x = disp if DISP_SCALE == 1.0 else disp / DISP_SCALE  # (an op per frame saved)
    return x if extra is None else torch.cat([x, extra], dim=1)


def agent_frames(pos: torch.Tensor, present: torch.Tensor) -> torch.Tensor:
    """``[M, 2, 2]`` rotations from the scene's frame into each agent's frame.

    ``pos`` ``[M, obs, 2]``, ``present`` ``[M, obs]``. The agent's x axis is its last observed
    displacement, or, when that is shorter than ``MIN_HEADING_STEP`` or missing, the displacement
    from its first to its last observed position; an agent that has not moved keeps the scene's
    axes.
    """
    m, obs = present.shape
    d = torch.zeros(m, 2)
    if obs >= 2:
        both = present[:, -1] & present[:, -2]
        d = torch.where(both.unsqueeze(1), pos[:, -1] - pos[:, -2], d)
        first = pos[torch.arange(m), present.to(torch.int64).argmax(dim=1)]
        whole = torch.where(present[:, -1:], pos[:, -1] - first, torch.zeros_like(d))
        d = torch.where((d.norm(dim=1) < MIN_HEADING_STEP).unsqueeze(1), whole, d)
    ang = torch.where(d.norm(dim=1) > 1e-6, torch.atan2(d[:, 1], d[:, 0]), torch.zeros(m))
    c, s = torch.cos(ang), torch.sin(ang)
    return torch.stack([torch.stack([c, s], dim=1), torch.stack([-s, c], dim=1)], dim=1)


def rotate(v: torch.Tensor, rot: torch.Tensor | None) -> torch.Tensor:
    """``rot @ v`` row by row (``v`` ``[M, 2]``, ``rot`` ``[M, 2, 2]``); ``v`` itself when ``rot``
    is None."""
    return v if rot is None else torch.bmm(rot, v.unsqueeze(2)).squeeze(2)


def gaussian_to_scene(local: torch.Tensor, rot: torch.Tensor) -> torch.Tensor:
    """``[M, 3]`` (sigma_x, sigma_y, rho) of a Gaussian in the agent frames -> the scene's frame."""
    sx, sy, rho = local[:, 0], local[:, 1], local[:, 2]
    cov = torch.stack(
        [torch.stack([sx * sx, rho * sx * sy], 1), torch.stack([rho * sx * sy, sy * sy], 1)], 1
    )
    world = rot.transpose(1, 2) @ cov @ rot
    wx, wy = world[:, 0, 0].sqrt(), world[:, 1, 1].sqrt()
    # a narrow ellipse turned by 45 degrees has |rho| -> 1, where the NLL is ill-conditioned
    wr = (world[:, 0, 1] / (wx * wy)).clamp(-RHO_MAX, RHO_MAX)
    return torch.stack([wx, wy, wr], dim=1)


class StepModel(nn.Module):
    """A model advanced one frame at a time over a ``Graph``; subclasses give
    ``init_state``/``step``."""

    kind = "step"
    config: StepConfig
    out: nn.Module  # the output head ([.., hidden] -> [.., 5]) each model builds

    def hparams(self) -> dict[str, Any]:
        """The hyper-parameters that rebuild this model (saved in its checkpoint)."""
        raise NotImplementedError

    def zero_output(self, head: nn.Module) -> None:
        """Start at the constant-velocity prior with unit sigmas: the output head begins at zero
        (a random correction would be integrated twice over the rollout)."""
        for p in head.parameters():
            nn.init.zeros_(p)

    def radius(self):  # -> np.ndarray [4, 4] | None
        """Spatial-edge radius [m] per class pair, or ``None`` for the full graph."""
        return None

    def init_state(self, g: Graph) -> dict[str, Any]:
        raise NotImplementedError

    def step(
        self,
        state: dict[str, Any],
        g: Graph,
        t: int,
        rel: torch.Tensor,
        disp: torch.Tensor,
        active: torch.Tensor,
        edge_active: torch.Tensor,
        extra: torch.Tensor | None = None,
    ) -> tuple[dict[str, Any], torch.Tensor]:
        """One frame: ``disp`` ``[M, 2]`` each agent's displacement [m], ``rel`` ``[E, 2]`` the
        position of ``dst`` relative to ``src`` [m] (both in the agent frames when ``agent_frame``),
        ``active`` ``[M]``, ``edge_active`` ``[E]``, ``extra`` ``[M, n_inputs - 2]`` the further
        node inputs (``None`` for ``inputs = "xy"``); returns the new state and ``[M, H]`` the final
        hidden state, which ``head`` maps to the outputs."""
        raise NotImplementedError

    def head(self, h: torch.Tensor, g: Graph, state: dict[str, Any]) -> torch.Tensor:
        """``[M, 5]`` raw outputs of hidden ``h``: mean correction, log sigmas, rho (in the agent
        frames); ``state`` is the one ``step`` returned."""
        return self.out(h)

    def rollout(
        self,
        g: Graph,
        pred: int,
        teacher: torch.Tensor | None = None,
        generator: torch.Generator | None = None,
        observed: bool = False,
        detach_spread: bool = False,
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """``([B, N, pred, 5], [B, N, pred, 2])``: the Gaussian (mu_x, mu_y, sigma_x, sigma_y, rho)
        of each future position given the previous ones, and the path taken (the means, or the
        draws), metres relative to ``g.origin``. With ``observed`` the Gaussians of the one-step
        predictions made inside the observed frames come first: ``[B, N, obs - 1 + pred, 5]``. With
        ``detach_spread`` the sigmas and rho come from the hidden state detached: a loss on them
        trains the output head only, not the network.

        After the observed frames the model is fed its own means; with ``teacher`` ``[B]`` bool the
        true positions (where present in ``g.pos``) of those scenes instead; with ``generator`` a
        draw from each step's Gaussian (autoregressive sampling).
        """
        b, n, t_all = g.present.shape
        m, obs = b * n, g.obs
        pos = g.pos.reshape(m, t_all, 2)
        present = g.present.reshape(m, t_all)
        cur = present[:, obs - 1]
        tf = None if teacher is None else teacher.view(b, 1).expand(b, n).reshape(m)
        state = self.init_state(g)
        rot = agent_frames(pos[:, :obs], present[:, :obs]) if self.config.agent_frame else None
        rot_src = None if rot is None else rot.index_select(0, g.src)
        scale = self.config.correction_scale
        ex = None if self.config.inputs == "xy" else _extra_of(g, m, t_all)
        rot_back = None if rot is None else rot.transpose(1, 2)
        prev = zero = torch.zeros(m, 2)
        cur_col = cur.unsqueeze(1)
        prev_ok = torch.zeros(m, dtype=torch.bool)
        nxt = torch.zeros(m, 2)
        mus, raw_spreads, path = [], [], []
        for t in range(obs + pred - 1):
            if t < obs:
                p, act = pos[:, t], present[:, t]
            else:
                p, act = nxt, cur
                if tf is not None and t < t_all:
                    p = torch.where((tf & present[:, t]).unsqueeze(1), pos[:, t], p)
            # from frame obs on both ends of the displacement are the current agents'
            moved = cur_col if t >= obs else (prev_ok & act).unsqueeze(1)
            disp = torch.where(moved, p - prev, zero)
            rel = p.index_select(0, g.dst) - p.index_select(
                0, g.src
            )  # index_select: cheaper than p[g.dst]
            if t <= obs:  # from frame obs on the present agents stay the current ones
                both = act.index_select(0, g.src) & act.index_select(0, g.dst)
            edge_act = both & (torch.linalg.vector_norm(rel, dim=1) < g.radius)
            extra = None
            if ex is not None:  # predicted frames hold the last observed heading and size
                e_t = ex[:, min(t, obs - 1)]
                extra = torch.cat([rotate(e_t[:, :2], rot), e_t[:, 2:]], dim=1)
            state, h = self.step(
                state, g, t, rotate(rel, rot_src), rotate(disp, rot), act, edge_act, extra
            )
            prev, prev_ok = p, act
            if t >= obs - 1 or observed:
                raw = self.head(h, g, state)
                raw_spread = self.head(h.detach(), g, state)[:, 2:] if detach_spread else raw[:, 2:]
                mu = p + disp + rotate(raw[:, :2] if scale == 1.0 else scale * raw[:, :2], rot_back)
                mus.append(mu)
                raw_spreads.append(raw_spread)
            if t >= obs - 1:
                # only sampling needs a step's spread inside the loop; otherwise all are turned at
                # the end
                nxt = (
                    mu
                    if generator is None
                    else _draw(
                        torch.cat([mu, scene_spread(raw_spread.unsqueeze(1), rot)[:, 0]], 1),
                        generator,
                    )
                )
                path.append(nxt)
        out = torch.cat(
            [torch.stack(mus, dim=1), scene_spread(torch.stack(raw_spreads, dim=1), rot)], dim=2
        )
        return out.view(b, n, -1, 5), torch.stack(path, dim=1).view(b, n, pred, 2)


def scene_spread(raw: torch.Tensor, rot: torch.Tensor | None) -> torch.Tensor:
    """``[M, T, 3]`` (sigma_x, sigma_y, rho) in the scene's frame of the raw outputs ``raw``
    ``[M, T, 3]`` (log sigmas and rho before their limits, in the agent frames ``rot``
    ``[M, 2, 2]``)."""
    local = torch.cat(
        [
            raw[..., :2].clamp(LOG_SIGMA_MIN, LOG_SIGMA_MAX).exp(),
            RHO_MAX * torch.tanh(raw[..., 2:3]),
        ],
        2,
    )
    if rot is None:
        return local
    m, t, _ = local.shape
    return gaussian_to_scene(local.reshape(m * t, 3), rot.repeat_interleave(t, dim=0)).view(m, t, 3)


def _extra_of(g: Graph, m: int, t_all: int) -> torch.Tensor:
    if g.extra is None:
        raise ValueError("the model takes heading and size inputs but the graph carries none")
    return g.extra.reshape(m, t_all, -1)


def _draw(g5: torch.Tensor, generator: torch.Generator) -> torch.Tensor:
    z = torch.randn(g5.shape[0], 2, generator=generator)
    sx, sy, rho = g5[:, 2], g5[:, 3], g5[:, 4]
    x = sx * z[:, 0]
    y = sy * (rho * z[:, 0] + torch.sqrt(1 - rho**2) * z[:, 1])
    return g5[:, :2] + torch.stack([x, y], dim=1)


def gaussian_nll(g5: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Negative log-likelihood ``[...]`` of ``target`` ``[..., 2]`` under ``g5`` ``[..., 5]``."""
    sx, sy, rho = g5[..., 2], g5[..., 3], g5[..., 4]
    dx = (target[..., 0] - g5[..., 0]) / sx
    dy = (target[..., 1] - g5[..., 1]) / sy
    one = 1 - rho**2
    z = dx**2 + dy**2 - 2 * rho * dx * dy
    return z / (2 * one) + torch.log(2 * math.pi * sx * sy * torch.sqrt(one))


def observed_mask(g: Graph) -> torch.Tensor:
    """``[B, N, obs - 1]`` one-step targets inside the observed frames: frame t + 1 of a
    scored-class agent present at t - 1, t and t + 1 (so its input displacement is real)."""
    pr = g.present[:, :, : g.obs]
    ok = pr[:, :, 1:].clone()
    ok[:, :, 1:] &= pr[:, :, 1:-1] & pr[:, :, :-2]
    ok[:, :, 0] = False
    return ok & (g.valid & (g.category < N_CLASSES - 1)).unsqueeze(-1)


def loss_mask(g: Graph, pred: int) -> torch.Tensor:
    """``[B, N, pred]`` future positions that count in the loss: scored classes (not ``other``),
    current in the last observed frame and present at that future frame."""
    obs = g.obs
    fut = g.present[:, :, obs : obs + pred]
    keep = g.valid & g.current & (g.category < N_CLASSES - 1)
    return fut & keep.unsqueeze(-1)
