"""The fast per-class layers and TrafficPredict's prepared rollout against a plain reference: one
loop over the classes per layer and call, every state masked every frame, every spatial edge
computed, each frame's spread turned on its own (the computation before the layers were prepared
once per rollout). Inference and training (values and gradients) must agree with it."""

import math

import numpy as np
import pytest
import torch

from tests.models.conftest import TINY
from tpsim.datasets.proximity import N_CLASSES
from tpsim.models.networks.core import (
    LOG_SIGMA_MAX,
    LOG_SIGMA_MIN,
    REL_SCALE,
    RHO_MAX,
    agent_frames,
    gaussian_to_scene,
    node_input,
)
from tpsim.models.networks.graph import make_graph
from tpsim.models.networks.grouped import (
    SIGMOID_TANH_MIN,
    Grouping,
    MultiLinear,
    MultiLSTMCell,
)
from tpsim.models.networks.zoo import build_model

CLOSE = {
    "atol": 1e-5,
    "rtol": 1e-6,
}  # [m]: 1e-5 m, or a few float32 steps far from the scene's centre


def ref_linear(layer: MultiLinear, x, group):
    w, b = layer.weight, layer.bias
    if layer.shared_weight is not None:
        w = w + layer.shared_weight
        b = None if b is None else b + layer.shared_bias
    out = x.new_zeros(x.shape[0], layer.n_out)
    for k in range(layer.groups):
        rows = (group == k).nonzero().squeeze(1)
        y = x[rows] @ w[k]
        out = out.index_copy(0, rows, y if b is None else y + b[k])
    return out


def ref_lstm(cell: MultiLSTMCell, x, h, c, group):
    i, f, g, o = (ref_linear(cell.x2g, x, group) + ref_linear(cell.h2g, h, group)).chunk(4, dim=-1)
    c = torch.sigmoid(f) * c + torch.sigmoid(i) * torch.tanh(g)
    return torch.sigmoid(o) * torch.tanh(c), c


def keep(new, old, mask):
    return torch.where(mask.view(-1, *([1] * (new.dim() - 1))), new, old)


def ref_step(md, s, g, rel, disp, active, edge_active, extra):
    c, cls = md.config, g.category.reshape(-1)
    grp = cls if md.groups > 1 else torch.zeros_like(cls)
    m, src, dst = disp.shape[0], g.src, g.dst
    x_in = node_input(disp, extra)
    th, tc = ref_lstm(
        md.tem_lstm, torch.relu(ref_linear(md.tem_emb, x_in, grp)), s["th"], s["tc"], grp
    )
    th, tc = keep(th, s["th"], active), keep(tc, s["tc"], active)
    feat = rel / REL_SCALE
    if c.class_pairs:
        pair = torch.nn.functional.one_hot(
            cls[src] * N_CLASSES + cls[dst], N_CLASSES * N_CLASSES
        ).float()
        feat = torch.cat([feat, pair], dim=1)
    zero = torch.zeros_like(src)
    sh, sc = ref_lstm(md.spa_lstm, torch.relu(md.spa_emb(feat)), s["sh"], s["sc"], zero)
    sh, sc = keep(sh, s["sh"], edge_active), keep(sc, s["sc"], edge_active)
    q, k = md.att_q(th)[src], md.att_k(sh)
    n_nb = torch.zeros(m).index_add(0, src, edge_active.float())
    score = torch.where(
        edge_active, (q * k).sum(dim=1) * n_nb[src] / math.sqrt(c.attention), torch.tensor(-1e30)
    )
    mx = torch.full((m,), -1e30).scatter_reduce(0, src, score.detach(), "amax")
    ex = torch.where(edge_active, torch.exp(score - mx[src]), torch.zeros_like(score))
    w = ex / torch.zeros(m).index_add(0, src, ex)[src].clamp_min(1e-12)
    big_h = torch.zeros(m, c.edge_hidden).index_add(0, src, w.unsqueeze(1) * sh)
    moving = torch.cat([x_in, (disp.abs().sum(dim=1, keepdim=True) > 0).float()], dim=1)
    ai = torch.relu(md.att_emb(torch.cat([th, big_h], dim=1)))
    ei = torch.relu(ref_linear(md.node_emb, moving, grp))
    h1, cc = ref_lstm(md.node_lstm, torch.cat([ei, ai], dim=1), s["h"], s["c"], grp)
    new = {"th": th, "tc": tc, "sh": sh, "sc": sc}
    h2 = h1
    if c.category_layer:
        b, n = g.batch, g.n
        d = h1 * torch.softmax(cc, dim=1) if c.self_attention else h1
        onehot = (
            torch.nn.functional.one_hot(g.category, N_CLASSES).float()
            * active.view(b, n, 1).float()
        )
        cnt = onehot.sum(dim=1)
        f = (
            torch.einsum("bnk,bnh->bkh", onehot, d.view(b, n, -1)) / cnt.clamp_min(1).unsqueeze(-1)
        ).reshape(b * N_CLASSES, -1)
        ok = (cnt > 0).reshape(-1)
        u = torch.zeros(b * N_CLASSES, dtype=torch.long)
        fuu = torch.where((ok & s["F_ok"]).unsqueeze(1), f - s["F"], torch.zeros_like(f))
        uh, uc = ref_lstm(md.st_lstm, torch.relu(md.st_emb(fuu)), s["uh"], s["uc"], u)
        uh, uc = keep(uh, s["uh"], ok), keep(uc, s["uc"], ok)
        vh, vc = ref_lstm(
            md.sup_lstm, torch.cat([torch.relu(md.sup_emb(f)), uh], dim=1), s["vh"], s["vc"], u
        )
        vh, vc = keep(vh, s["vh"], ok), keep(vc, s["vc"], ok)
        idx = (torch.arange(b).view(b, 1) * N_CLASSES + g.category).reshape(-1)
        h2 = torch.relu(md.guide(torch.cat([h1, vh[idx]], dim=1)))
        new.update(
            {
                "F": keep(f, s["F"], ok),
                "F_ok": s["F_ok"] | ok,
                "uh": uh,
                "uc": uc,
                "vh": vh,
                "vc": vc,
            }
        )
    new["h"], new["c"] = keep(h2, s["h"], active), keep(cc, s["c"], active)
    return new, h2


def rot(v, r):
    return torch.einsum("mij,mj->mi", r, v)


def ref_rollout(md, g, pred, teacher=None, observed=False, detach_spread=False):
    b, n, t_all = g.present.shape
    m, obs = b * n, g.obs
    pos, present = g.pos.reshape(m, t_all, 2), g.present.reshape(m, t_all)
    cur = present[:, obs - 1]
    tf = None if teacher is None else teacher.view(b, 1).expand(b, n).reshape(m)
    state = {k: v for k, v in md.init_state(g).items() if k != "plan"}
    r = agent_frames(pos[:, :obs], present[:, :obs])
    ex = None if g.extra is None or md.config.inputs == "xy" else g.extra.reshape(m, t_all, -1)
    grp = g.category.reshape(-1) if md.groups > 1 else torch.zeros(m, dtype=torch.long)
    prev, prev_ok, nxt, outs = (
        torch.zeros(m, 2),
        torch.zeros(m, dtype=torch.bool),
        torch.zeros(m, 2),
        [],
    )
    for t in range(obs + pred - 1):
        p, act = (pos[:, t], present[:, t]) if t < obs else (nxt, cur)
        if t >= obs and tf is not None and t < t_all:
            p = torch.where((tf & present[:, t]).unsqueeze(1), pos[:, t], p)
        disp = torch.where((prev_ok & act).unsqueeze(1), p - prev, torch.zeros_like(p))
        rel = p[g.dst] - p[g.src]
        edge_act = act[g.src] & act[g.dst] & (rel.norm(dim=1) < g.radius)
        extra = None
        if ex is not None:
            e_t = ex[:, min(t, obs - 1)]
            extra = torch.cat([rot(e_t[:, :2], r), e_t[:, 2:]], dim=1)
        state, h = ref_step(md, state, g, rot(rel, r[g.src]), rot(disp, r), act, edge_act, extra)
        prev, prev_ok = p, act
        if t >= obs - 1 or observed:
            raw = ref_linear(md.out, h, grp)
            if detach_spread:
                raw = torch.cat([raw[:, :2], ref_linear(md.out, h.detach(), grp)[:, 2:]], dim=1)
            spread = torch.cat(
                [
                    raw[:, 2:4].clamp(LOG_SIGMA_MIN, LOG_SIGMA_MAX).exp(),
                    RHO_MAX * torch.tanh(raw[:, 4:5]),
                ],
                1,
            )
            mu = p + disp + rot(md.config.correction_scale * raw[:, :2], r.transpose(1, 2))
            outs.append(torch.cat([mu, gaussian_to_scene(spread, r)], dim=1))
            nxt = mu
    return torch.stack(outs, dim=1).view(b, n, -1, 5)


def random_graph(seed: int, obs: int, frames: int, heading: bool = False):
    """Two scenes (9 and 6 agents, padding) of all classes, some absent in some frames, close enough
    for spatial edges that come and go."""
    rng = np.random.default_rng(seed)
    pos, pres, types, heads = [], [], [], []
    for n in (9, 6):
        p = (
            rng.uniform(-8, 8, (n, 1, 2))
            + rng.normal(0, 1.5, (n, 1, 2)) * np.arange(frames)[None, :, None]
        )
        ok = rng.random((n, frames)) > 0.15
        ok[: n // 2, obs - 1] = True
        pos.append(np.where(ok[..., None], p, np.nan))
        pres.append(ok)
        types.append(rng.integers(1, 6, n))
        heads.append(rng.uniform(-3, 3, (n, frames)))
    radius = np.full((N_CLASSES, N_CLASSES), 9.0)
    return make_graph(
        pos,
        pres,
        types,
        obs,
        radius,
        heading=heads if heading else None,
        size=[np.full((len(h), frames, 2), 3.0) for h in heads] if heading else None,
    )


def tiny(kind: str, **extra):
    torch.manual_seed(3)
    model = build_model(kind, {**TINY, **extra})
    with torch.no_grad():  # no zero head, no zero class offsets: every part of the network matters
        for p in model.parameters():
            p.add_(torch.randn_like(p) * 0.3)
    return model


def test_multilinear_and_lstm_match_a_loop_over_classes():
    torch.manual_seed(0)
    group = torch.tensor([2, 0, 2, 3, 0, 0, 3, 2])  # unsorted, class 1 absent
    for shared in (True, False):
        layer, cell = MultiLinear(6, 5, 4, shared=shared), MultiLSTMCell(6, 3, 4, shared=shared)
        for p in [*layer.parameters(), *cell.parameters()]:
            torch.nn.init.normal_(p)
        x, h, c = torch.randn(8, 6, requires_grad=True), torch.randn(8, 3), torch.randn(8, 3)
        for fast in (
            layer(x, group),
            layer.prepare(group)(x),
            layer.prepare()(x, Grouping.of(group, 4)),
        ):
            ref = ref_linear(layer, x, group)
            torch.testing.assert_close(fast, ref, atol=1e-5, rtol=1e-5)
            g_fast = torch.autograd.grad(fast.square().sum(), [x, *layer.parameters()])
            g_ref = torch.autograd.grad(ref.square().sum(), [x, *layer.parameters()])
            for a, b in zip(g_fast, g_ref, strict=True):
                torch.testing.assert_close(a, b, atol=1e-5, rtol=1e-5)
        for a, b in zip(cell(x, (h, c), group), ref_lstm(cell, x, h, c, group), strict=True):
            torch.testing.assert_close(a, b, atol=1e-6, rtol=1e-5)
        # the zero state (a rollout's first frame) skips the recurrent product: same cell
        zero = torch.zeros(8, 3)
        fast0 = cell.prepare()([x[:, :2], x[:, 2:]], None, Grouping.of(group, 4))
        for a, b in zip(fast0, ref_lstm(cell, x, zero, zero, group), strict=True):
            torch.testing.assert_close(a, b, atol=1e-6, rtol=1e-5)
        (g_x,) = torch.autograd.grad(fast0[0].square().sum(), [x])
        (g_ref,) = torch.autograd.grad(ref_lstm(cell, x, zero, zero, group)[0].square().sum(), [x])
        torch.testing.assert_close(g_x, g_ref, atol=1e-5, rtol=1e-5)


@pytest.mark.parametrize(
    "kind,extra",
    [
        ("trafficpredict", {}),
        ("tp-nosa", {}),
        ("sa", {}),
        ("trafficpredict", {"inputs": "xy+heading+size"}),
    ],
)
def test_rollout_matches_the_reference_in_inference_and_training(kind, extra):
    model = tiny(kind, **extra)
    g = random_graph(1, obs=4, frames=4, heading=bool(extra))
    assert 0 < g.src.numel() and not g.present.all()
    with torch.inference_mode():
        fast, _ = model.rollout(g, 5)
        again, _ = model.rollout(g, 5)  # the prepared weights kept from the first call
    ref = ref_rollout(model, g, 5).detach()
    cur = g.current
    torch.testing.assert_close(fast[cur], ref[cur], **CLOSE)
    assert torch.equal(fast, again)
    # training: a whole window, half the scenes teacher-forced, observed one-step terms, spread
    # detached
    gw = random_graph(2, obs=4, frames=9, heading=bool(extra))
    args = {"teacher": torch.tensor([True, False]), "observed": True, "detach_spread": True}
    out_fast, _ = model.rollout(gw, 5, **args)
    out_ref = ref_rollout(model, gw, 5, **args)
    # an output counts for the agents active in its frame (present while observed, then current):
    # the
    # rollout may leave the others' outputs anything finite (a frame computes only its active
    # agents)
    steps = out_ref.shape[2]
    keep_rows = torch.stack([gw.present[:, :, min(t, gw.obs - 1)] for t in range(steps)], dim=2)
    assert keep_rows.any() and not keep_rows[gw.valid.unsqueeze(-1).expand_as(keep_rows)].all()
    torch.testing.assert_close(out_fast[keep_rows], out_ref[keep_rows], **CLOSE)
    params = list(model.parameters())
    g_fast = torch.autograd.grad(out_fast[keep_rows].sum(), params, allow_unused=True)
    g_ref = torch.autograd.grad(out_ref[keep_rows].sum(), params, allow_unused=True)
    for p, a, b in zip(params, g_fast, g_ref, strict=True):
        a = torch.zeros_like(p) if a is None else a
        b = torch.zeros_like(p) if b is None else b
        torch.testing.assert_close(a, b, atol=1e-4, rtol=1e-4)


def test_kept_weights_follow_an_optimiser_step():
    model = tiny("trafficpredict")
    g = random_graph(3, obs=4, frames=4)
    with torch.inference_mode():
        before, _ = model.rollout(g, 3)
    opt = torch.optim.SGD(model.parameters(), lr=0.1)
    model.rollout(g, 3)[0][g.current].sum().backward()
    opt.step()
    with torch.inference_mode():
        after, _ = model.rollout(g, 3)
    ref = ref_rollout(model, g, 3).detach()
    assert not torch.allclose(after, before)
    torch.testing.assert_close(after[g.current], ref[g.current], **CLOSE)


def test_lstm_cell_on_a_large_state_matches_the_reference():
    # from SIGMOID_TANH_MIN elements on, tanh(c) is taken as 2 sigmoid(2c) - 1
    torch.manual_seed(1)
    cell = MultiLSTMCell(6, 80, 3, shared=True)
    for p in cell.parameters():
        torch.nn.init.normal_(p, std=0.5)
    group = torch.randint(0, 3, (64,))
    x, h, c = torch.randn(64, 6, requires_grad=True), torch.randn(64, 80), torch.randn(64, 80)
    assert c.numel() >= SIGMOID_TANH_MIN
    fast, ref = cell(x, (h, c), group), ref_lstm(cell, x, h, c, group)
    for a, b in zip(fast, ref, strict=True):  # (cell states up to about 4 here)
        torch.testing.assert_close(a, b, atol=1e-5, rtol=1e-5)
    g_fast = torch.autograd.grad(fast[0].square().sum(), [x, *cell.parameters()])
    g_ref = torch.autograd.grad(ref[0].square().sum(), [x, *cell.parameters()])
    for a, b in zip(g_fast, g_ref, strict=True):
        torch.testing.assert_close(a, b, atol=1e-4, rtol=1e-4)
