"""Direct forecasters: the whole future at once, as a correction to a physics forecast.

A ``DirectModel`` encodes the observed frames of every agent (its subclass's ``encode``: TP's
graph LSTMs, a transformer, or nothing) and maps that encoding, together with features of the
agent's own observed track, to every future step in one go. The forecast is a physics forecast
plus a learnt offset per step, both in the agent's frame
(``tpsim.models.networks.core.agent_frames``):

    mean_t = p_last + a_p (p_fit - p_last) + t (v_cv + a_v (v_fit - v_cv)) + offset_t

``v_cv`` is constant velocity's (the last two observed points, as
``tpsim.models.predictors.physics``), ``p_fit`` / ``v_fit`` the least-squares line through the
observed points at the last frame, and ``a_p``, ``a_v`` and the offsets come from one output layer
that starts at zero: an untrained model is constant velocity exactly, and what it learns is how far
to trust the track's last step against its smoothed line, and where to leave it. Nothing is fed
back, so a correction is not integrated into a speed (the rollout models' failure on tracks with one
kink).

The track features include a per-agent noise estimate over the observed frames (the RMS of the
second differences and of the line fit's residuals, ``noise_input``): the same kink is a glitch on
a jittery track and a manoeuvre on a clean one.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import torch
from torch import nn

from tpsim.datasets.proximity import N_CLASSES
from tpsim.errors import TpsimError
from tpsim.models.networks.core import (
    StepConfig,
    StepModel,
    agent_frames,
    rotate,
    scene_spread,
)
from tpsim.models.networks.graph import Graph

PHYSICS = (
    "cv",
    "cv+fit",
)  # the physics forecast: constant velocity, or a learnt blend with the line fit
POS_SCALE = 10.0  # [m]: observed positions relative to the last one enter divided by this
DISP_SCALE = 2.0  # [m per frame]: displacements and velocities enter divided by this


@dataclass
class DirectConfig(StepConfig):
    """Options of every direct model (a model's own config extends this)."""

    head_hidden: int = 128  # width of the two hidden layers of the output head
    noise_input: bool = True  # the per-agent noise estimate is a head input
    physics: str = "cv+fit"  # see PHYSICS
    # future steps the head outputs; later ones continue the last two at constant velocity. Steps
    # between the trained horizon and this keep their zero initialisation: the physics forecast
    horizon: int = 12

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.physics not in PHYSICS:
            raise TpsimError(
                f"unknown physics forecast {self.physics!r} (choose from {', '.join(PHYSICS)})"
            )
        if self.inputs != "xy":
            raise TpsimError(f"direct models take inputs 'xy' only, not {self.inputs!r}")


@dataclass(frozen=True, eq=False)
class Track:
    """An agent's observed track in its own frame, as the head reads it: ``feats`` ``[M, F]``, and
    the physics forecast's parts (agent frame, relative to the last observed position, metres per
    frame): ``v_cv``, ``v_fit`` and ``p_fit`` ``[M, 2]``."""

    feats: torch.Tensor
    v_cv: torch.Tensor
    v_fit: torch.Tensor
    p_fit: torch.Tensor


def n_track_features(obs: int, noise: bool) -> int:
    """Width of ``Track.feats`` for ``obs`` observed frames."""
    return 2 * (obs - 1) + 2 * (obs - 1) + obs + 6 + (3 if noise else 0) + N_CLASSES


def last_seen_frames(pos: torch.Tensor, present: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """``([M, 2, 2], [M, 2])``: each agent's frame (``agent_frames``) and position at its last
    present observed frame. For the current agents that is ``agent_frames`` itself; an agent that
    left earlier gets the frame of its track up to then (``agent_frames`` would give it the scene's
    axes, and its features, which its neighbours read, would then turn with the scene)."""
    m, obs = present.shape
    steps = torch.arange(obs)
    last = torch.where(present, steps, -1).max(dim=1).values.clamp_min(0)
    idx = steps.view(1, -1) - (obs - 1) + last.view(-1, 1)  # frame obs - 1 is the last present one
    idx_c = idx.clamp_min(0)
    p = pos.gather(1, idx_c.unsqueeze(2).expand(m, obs, 2))
    return agent_frames(p, present.gather(1, idx_c) & (idx >= 0)), p[:, -1]


def track_features(
    pos: torch.Tensor,
    present: torch.Tensor,
    rot: torch.Tensor | None,
    category: torch.Tensor,
    noise: bool,
    anchor: torch.Tensor | None = None,
) -> Track:
    """``Track`` of the observed ``pos`` ``[M, obs, 2]`` (scene frame), ``present`` ``[M, obs]``,
    relative to ``anchor`` ``[M, 2]`` (default: the last observed frame's positions) and turned by
    ``rot`` ``[M, 2, 2]`` (``None``: the scene's axes), ``category`` ``[M]``."""
    m, obs = present.shape
    pf = present.to(pos.dtype)
    last = pos[:, -1:] if anchor is None else anchor.unsqueeze(1)
    loc = (pos - last) * pf.unsqueeze(2)
    if rot is not None:
        loc = torch.einsum("mij,mtj->mti", rot, loc)
    steps = torch.arange(obs, device=pos.device)
    # constant velocity as tpsim.models.predictors.physics.velocity(window=False): the latest
    # present frame before the last one, the gap counted
    before = torch.where(present & (steps < obs - 1), steps, -1).max(dim=1).values
    ok = present[:, -1] & (before >= 0)
    rows = torch.arange(m, device=pos.device)
    gap = (obs - 1 - before).clamp_min(1).to(pos.dtype).unsqueeze(1)
    v_cv = torch.where(ok.unsqueeze(1), -loc[rows, before.clamp_min(0)] / gap, torch.zeros(m, 2))
    # least-squares line through the present points, time measured from the last frame
    t = (steps - (obs - 1)).to(pos.dtype).unsqueeze(0)
    n = pf.sum(1, keepdim=True)
    tm = (pf * t).sum(1, keepdim=True) / n.clamp_min(1)
    xm = (pf.unsqueeze(2) * loc).sum(1) / n.clamp_min(1)
    tc = (t - tm) * pf
    var = (tc * tc).sum(1, keepdim=True)
    fit_ok = (n >= 2) & (var > 1e-9) & present[:, -1:]
    slope = (tc.unsqueeze(2) * loc).sum(1) / var.clamp_min(1e-9)
    v_fit = torch.where(fit_ok, slope, v_cv)
    p_fit = torch.where(fit_ok, xm - tm * slope, torch.zeros(m, 2))  # the line at t = 0
    both = present[:, 1:] & present[:, :-1]
    disp = (loc[:, 1:] - loc[:, :-1]) * both.unsqueeze(2).to(pos.dtype)
    parts = [
        loc[:, :-1].reshape(m, -1) / POS_SCALE,
        disp.reshape(m, -1) / DISP_SCALE,
        pf,
        v_cv / DISP_SCALE,
        v_fit / DISP_SCALE,
        p_fit,
    ]
    if noise:
        parts.append(noise_features(loc, present, p_fit, v_fit))
    parts.append(nn.functional.one_hot(category, N_CLASSES).to(pos.dtype))
    return Track(feats=torch.cat(parts, dim=1), v_cv=v_cv, v_fit=v_fit, p_fit=p_fit)


def noise_features(
    loc: torch.Tensor, present: torch.Tensor, p_fit: torch.Tensor, v_fit: torch.Tensor
) -> torch.Tensor:
    """``[M, 3]``: log(1 + x) of the RMS second difference [m per frame^2] over runs of three
    present frames, of the RMS residual of the line fit [m], and of the first over the fitted speed
    (0 where there are too few frames)."""
    m, obs = present.shape
    pf = present.to(loc.dtype)
    if obs >= 3:
        ok3 = (present[:, 2:] & present[:, 1:-1] & present[:, :-2]).to(loc.dtype)
        acc = (loc[:, 2:] - 2 * loc[:, 1:-1] + loc[:, :-2]).pow(2).sum(2)
        acc_rms = ((acc * ok3).sum(1) / ok3.sum(1).clamp_min(1)).sqrt()
    else:
        acc_rms = torch.zeros(m)
    t = torch.arange(obs, dtype=loc.dtype) - (obs - 1)
    line = p_fit.unsqueeze(1) + t.view(1, -1, 1) * v_fit.unsqueeze(1)
    res = ((loc - line).pow(2).sum(2) * pf).sum(1) / pf.sum(1).clamp_min(1)
    speed = v_fit.norm(dim=1)
    return torch.log1p(torch.stack([acc_rms, res.sqrt(), acc_rms / (speed + 0.1)], dim=1))


class DirectModel(StepModel):
    """Base of the direct forecasters: subclasses set ``encoder_width`` and give ``encode``."""

    config: DirectConfig
    encoder_width = 0

    def _build_head(self) -> None:
        c = self.config
        # one head for every obs: the observation is padded in front to OBS_SLOTS frames (absent)
        self.obs_slots = OBS_SLOTS
        width = self.encoder_width + n_track_features(self.obs_slots, c.noise_input)
        h = c.head_hidden
        self.head_mlp = nn.Sequential(nn.Linear(width, h), nn.ReLU(), nn.Linear(h, h), nn.ReLU())
        self.mean_out = nn.Linear(h, 2 * c.horizon + 2)  # offsets per step, then a_p, a_v
        self.spread_out = nn.Linear(h, 3 * c.horizon)
        self.zero_output(self.mean_out)
        self.zero_output(self.spread_out)

    def hparams(self) -> dict:
        return asdict(self.config)

    def encode(
        self,
        g: Graph,
        pos: torch.Tensor,
        present: torch.Tensor,
        rot: torch.Tensor | None,
        anchor: torch.Tensor,
    ) -> torch.Tensor:
        """``[M, encoder_width]`` per agent from the observed frames (``pos`` ``[M, obs, 2]``, scene
        frame; ``rot`` and ``anchor`` each agent's frame and last observed position,
        ``last_seen_frames``)."""
        return pos.new_zeros(pos.shape[0], 0)

    def rollout(
        self,
        g: Graph,
        pred: int,
        teacher: torch.Tensor | None = None,
        generator: torch.Generator | None = None,
        observed: bool = False,
        detach_spread: bool = False,
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """As ``StepModel.rollout``; ``teacher`` is ignored (nothing is fed back) and ``observed``
        is refused (a direct model makes no one-step predictions inside the observed frames). With
        ``generator`` each agent's path is one standard-normal pair through every step's
        Gaussian."""
        if observed:
            raise TpsimError(
                "direct models make no one-step predictions inside the observed frames "
                "(observed_weight must be 0)"
            )
        c = self.config
        b, n, t_all = g.present.shape
        m, obs = b * n, g.obs
        if obs > self.obs_slots:
            raise TpsimError(
                f"direct models take at most {self.obs_slots} observed frames, not {obs}"
            )
        pos = g.pos.reshape(m, t_all, 2)[:, :obs]
        present = g.present.reshape(m, t_all)[:, :obs]
        frame_rot, anchor = last_seen_frames(pos, present)
        rot = frame_rot if c.agent_frame else None
        # pad the observation to obs_slots frames in front (absent), so one head serves every obs
        pad = self.obs_slots - obs
        pos_p = torch.cat([pos.new_zeros(m, pad, 2), pos], dim=1) if pad else pos
        pres_p = torch.cat([present.new_zeros(m, pad), present], dim=1) if pad else present
        track = track_features(pos_p, pres_p, rot, g.category.reshape(m), c.noise_input, anchor)
        z = torch.cat([self.encode(g, pos, present, rot, anchor), track.feats], dim=1)
        hid = self.head_mlp(z)
        raw = self.mean_out(hid)
        spread_raw = self.spread_out(hid.detach() if detach_spread else hid).view(m, c.horizon, 3)
        offsets = _extend(raw[:, : 2 * c.horizon].view(m, c.horizon, 2), pred)
        t = torch.arange(1, pred + 1, dtype=pos.dtype).view(1, -1, 1)
        v, p0 = track.v_cv, torch.zeros_like(track.v_cv)
        if c.physics == "cv+fit":
            a_p, a_v = raw[:, -2:-1], raw[:, -1:]
            p0 = a_p * track.p_fit
            v = v + a_v * (track.v_fit - track.v_cv)
        local = p0.unsqueeze(1) + t * v.unsqueeze(1) + offsets  # [M, pred, 2]
        if rot is not None:
            local = torch.einsum("mji,mtj->mti", rot, local)
        mean = pos[:, -1:] + local
        spread = scene_spread(_extend(spread_raw, pred, grow=False), rot)
        gauss = torch.cat([mean, spread], dim=2)
        path = mean
        if generator is not None:
            zs = torch.randn(m, 1, 2, generator=generator).expand(m, pred, 2)
            sx, sy, rho = spread[..., 0], spread[..., 1], spread[..., 2]
            path = mean + torch.stack(
                [sx * zs[..., 0], sy * (rho * zs[..., 0] + torch.sqrt(1 - rho**2) * zs[..., 1])], -1
            )
        return gauss.view(b, n, pred, 5), path.reshape(b, n, pred, 2)


OBS_SLOTS = 8  # the most observed frames a direct model takes (fewer are padded as absent)


def _extend(x: torch.Tensor, pred: int, grow: bool = True) -> torch.Tensor:
    """``x`` ``[M, H, k]`` cut or continued to ``pred`` steps: beyond ``H`` at the last two steps'
    constant rate (``grow``) or held at the last step."""
    h = x.shape[1]
    if pred <= h:
        return x[:, :pred]
    extra = torch.arange(1, pred - h + 1, dtype=x.dtype).view(1, -1, 1)
    rate = (x[:, -1:] - x[:, -2:-1]) if grow and h >= 2 else torch.zeros_like(x[:, -1:])
    return torch.cat([x, x[:, -1:] + extra * rate], dim=1)


def observed_inputs(g: Graph, pos: torch.Tensor, present: torch.Tensor, rot: torch.Tensor | None):
    """Per observed frame ``t``: ``(t, rel, disp, active, edge_active)`` as ``StepModel.rollout``
    feeds a step model (``rel`` and ``disp`` turned into the agent frames), for encoders built of
    step models."""
    m, obs = present.shape
    rot_src = None if rot is None else rot.index_select(0, g.src)
    prev = torch.zeros(m, 2)
    prev_ok = torch.zeros(m, dtype=torch.bool)
    for t in range(obs):
        p, act = pos[:, t], present[:, t]
        disp = torch.where((prev_ok & act).unsqueeze(1), p - prev, torch.zeros(m, 2))
        rel = p.index_select(0, g.dst) - p.index_select(0, g.src)
        both = act.index_select(0, g.src) & act.index_select(0, g.dst)
        edge_act = both & (torch.linalg.vector_norm(rel, dim=1) < g.radius)
        yield t, rotate(rel, rot_src), rotate(disp, rot), act, edge_act
        prev, prev_ok = p, act


class ResidualHead(DirectModel):
    """The direct head alone, no encoder: each agent from its own track (an ablation of the
    encoders, and the cheapest learned forecaster of the zoo)."""

    kind = "res-mlp"

    def __init__(self, config: DirectConfig | None = None) -> None:
        super().__init__()
        self.config = config or DirectConfig()
        self._build_head()
