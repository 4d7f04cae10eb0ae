"""The learned models' outputs pinned to a frozen copy made by the code before the speed work.

``frozen_tp.npz`` was written by this module (``python -m
tests.models.networks.test_frozen_outputs``) with the code of commit 6848237 on the import path: the
Gaussians of a padded batch of scenes of 3 to 60 agents (agents entering late, leaving early, of
every class), and the loss and the gradient of one training batch. A faster forward or backward must
give the same numbers within ``RTOL`` / ``ATOL`` (float32 products of other shapes round differently
in the last bits; nine recurrent steps grow that to about 1e-6 relative here).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from tpsim.datasets.windows import Scene, Window, cut_windows
from tpsim.format.tracks import Tracks
from tpsim.models.networks.zoo import build_model
from tpsim.models.predictors.learned import LearnedPredictor
from tpsim.models.training.loop import TrainConfig, batch_loss

FROZEN = Path(__file__).with_name("frozen_tp.npz")
KINDS = ("trafficpredict", "tp-nocl", "sa")
RTOL, ATOL = 1e-4, 1e-4  # [1], [m and units of the outputs]
SIZES = (3, 60, 17, 1, 33)  # agents per track set (a padded batch of these)


def _model(kind: str) -> torch.nn.Module:
    """A model of ``kind`` at its default size with seeded random weights (the output head too)."""
    torch.manual_seed(0)
    model = build_model(kind)
    gen = torch.Generator().manual_seed(1)
    with torch.no_grad():
        for _, p in sorted(model.named_parameters()):
            p.copy_(torch.randn(p.shape, generator=gen) * 0.1)
    return model


def _tracks(n: int, seed: int) -> Tracks:
    """``n`` agents of every class on a 60 m patch, some entering late and leaving early."""
    rng = np.random.default_rng(seed)
    frames = 14
    rows = []
    for aid in range(1, n + 1):
        typ = int(rng.choice([1, 2, 3, 4, 5], p=[0.45, 0.1, 0.25, 0.15, 0.05]))
        speed = {1: 8.0, 2: 6.0, 3: 1.4, 4: 4.0, 5: 1.0}[typ]
        p0, ang = rng.uniform(0, 60, 2), rng.uniform(0, 2 * np.pi)
        turn = rng.normal(0, 0.1)
        f0 = int(rng.integers(0, 4)) if rng.uniform() < 0.3 else 0
        f1 = int(rng.integers(3, frames)) if rng.uniform() < 0.2 else frames
        pos = p0.copy()
        for f in range(frames):
            ang += turn
            pos = pos + 0.5 * speed * np.array([np.cos(ang), np.sin(ang)]) + rng.normal(0, 0.05, 2)
            if f0 <= f < f1:
                rows.append((f, aid, typ, pos[0], pos[1], ang))
    a = np.array(rows)
    m = len(a)
    return Tracks.from_columns(
        frame=a[:, 0],
        object_id=a[:, 1],
        object_type=a[:, 2],
        x=a[:, 3],
        y=a[:, 4],
        length=np.full(m, 4.0),
        width=np.full(m, 2.0),
        height=np.full(m, 1.5),
        heading=a[:, 5],
        source=f"frozen_{seed}_frame.txt",
    )


def windows() -> list[Window]:
    """One window of obs 4 / pred 6 per entry of ``SIZES``."""
    return [cut_windows(_tracks(n, seed), 4, 6, stride=1)[1] for seed, n in enumerate(SIZES)]


def scenes() -> list[Scene]:
    return [w.scene() for w in windows()]


def outputs() -> dict[str, np.ndarray]:
    """What is pinned: per kind the batch's Gaussians ``[B, N, 6, 5]`` (NaN for agents not current),
    and the default loss of the batch of windows with its gradient (sum and norm per parameter)."""
    torch.set_num_threads(1)
    out: dict[str, np.ndarray] = {}
    ss = scenes()
    for kind in KINDS:
        pr = LearnedPredictor(_model(kind))
        preds = pr.predict_batch(ss, 6)
        n = max(s.n_agents for s in ss)
        g = np.full((len(ss), n, 6, 5), np.nan)
        for b, p in enumerate(preds):
            g[b, : len(p.gaussian)] = p.gaussian
        out[f"{kind}/gaussian"] = g
        model = _model(kind).train()
        rot = np.linspace(0.3, 5.0, len(SIZES))
        loss, _, cnt = batch_loss(model, windows(), TrainConfig(model=kind), rot)
        loss.backward()
        names = [k for k, _ in sorted(model.named_parameters())]
        params = dict(model.named_parameters())
        out[f"{kind}/loss"] = np.array([float(loss.detach()), cnt])
        out[f"{kind}/grad"] = np.array(
            [[float(params[k].grad.sum()), float(params[k].grad.norm())] for k in names]
        )
    return out


@pytest.fixture(scope="module")
def frozen() -> dict[str, np.ndarray]:
    with np.load(FROZEN) as f:
        return dict(f)


@pytest.fixture(scope="module")
def now() -> dict[str, np.ndarray]:
    return outputs()


@pytest.mark.parametrize("kind", KINDS)
def test_forward_matches_frozen(kind, frozen, now):
    a, b = now[f"{kind}/gaussian"], frozen[f"{kind}/gaussian"]
    assert np.isfinite(b).sum() > 1000  # the pin holds real numbers
    np.testing.assert_allclose(a, b, rtol=RTOL, atol=ATOL, equal_nan=True)


@pytest.mark.parametrize("kind", KINDS)
def test_training_step_matches_frozen(kind, frozen, now):
    np.testing.assert_allclose(now[f"{kind}/loss"], frozen[f"{kind}/loss"], rtol=RTOL, atol=0)
    np.testing.assert_allclose(now[f"{kind}/grad"], frozen[f"{kind}/grad"], rtol=1e-3, atol=1e-4)


def test_each_scene_alone_matches_the_batch(now):
    pr = LearnedPredictor(_model("trafficpredict"))
    for b, s in enumerate(scenes()):
        g = pr.predict(s, 6).gaussian
        np.testing.assert_allclose(
            g, now["trafficpredict/gaussian"][b, : s.n_agents], rtol=RTOL, atol=ATOL, equal_nan=True
        )


if __name__ == "__main__":  # (re)write the pin: run with the reference code first on the path
    np.savez_compressed(sys.argv[1] if len(sys.argv) > 1 else FROZEN, **outputs())
