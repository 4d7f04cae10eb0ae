"""Tiny hand-made fixtures for the learned-model tests."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from tpsim.format.tracks import Tracks


@pytest.fixture(autouse=True)
def _one_thread():
    torch.set_num_threads(1)


def make_tracks(n_frames: int = 24, seed: int = 0, source: str = "tiny_0_frame.txt") -> Tracks:
    """Six agents of all types moving at constant velocity with a little noise; one enters late and
    one leaves early."""
    rng = np.random.default_rng(seed)
    rows = []
    agents = [  # id, type, start, velocity [m/s], first frame, last frame
        (1, 1, (0.0, 0.0), (8.0, 0.0), 0, n_frames),
        (2, 2, (0.0, 4.0), (6.0, 0.5), 0, n_frames),
        (3, 3, (10.0, -3.0), (0.0, 1.4), 0, n_frames),
        (4, 4, (5.0, 8.0), (3.0, -1.0), 3, n_frames),
        (5, 5, (2.0, 2.0), (0.0, 0.0), 0, 12),
        (6, 3, (12.0, 0.0), (-1.0, 0.5), 0, n_frames),
    ]
    for aid, typ, p0, v, f0, f1 in agents:
        for f in range(f0, f1):
            x = p0[0] + v[0] * 0.5 * f + rng.normal(0, 0.05)
            y = p0[1] + v[1] * 0.5 * f + rng.normal(0, 0.05)
            rows.append((f, aid, typ, x, y))
    a = np.array(rows)
    return Tracks.from_columns(
        frame=a[:, 0],
        object_id=a[:, 1],
        object_type=a[:, 2],
        x=a[:, 3],
        y=a[:, 4],
        length=np.full(len(a), 4.0),
        width=np.full(len(a), 2.0),
        height=np.full(len(a), 1.5),
        heading=np.zeros(len(a)),
        source=source,
    )


TINY = {"edge_hidden": 8, "node_hidden": 8, "embed": 8, "attention": 8}
TINY_BASE = {"hidden": 8, "embed": 8}
# direct forecasters (tpsim.models.networks.direct): small encoders and heads
TINY_DIRECT = {
    "tp-res": {**TINY, "head_hidden": 16},
    "stt": {"d_model": 8, "heads": 2, "ff": 16, "head_hidden": 16},
    "res-mlp": {"head_hidden": 16},
}


def tiny_hparams(kind: str) -> dict:
    """Small hyper-parameters for any model kind of the zoo."""
    from tpsim.models.networks.zoo import KINDS

    return TINY_DIRECT.get(kind) or (TINY if KINDS[kind][0] == "tp" else TINY_BASE)


def output_layers(model) -> list:
    """The layers that start at zero (so that an untrained model is constant velocity)."""
    return [model.mean_out, model.spread_out] if hasattr(model, "mean_out") else [model.out]
