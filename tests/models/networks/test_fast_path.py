"""The optimised TrafficPredict forward against the frozen reference (``frozen_tp.npz``, written by
the code before the speed work; see test_frozen_outputs.py) in each of its paths.

The forward has three ways of computing a frame (``trafficpredict._Rows``): every row (all agents
active), every row with the inactive ones masked, or only the active rows (padding and absent
agents skipped, below ``COMPACT_BELOW`` active); per-class maps as weights per row or one product
per class (``ROW_WEIGHTS_ROWS``); states replaced in place when no gradient is recorded. Each
combination, in inference (``inference_mode``), under ``no_grad`` and in training mode with the
gradient recorded, must give the frozen Gaussians of the padded batch (agents of 3 to 60 per
scene, entering late, leaving early) within test_frozen_outputs' tolerance, and one training
step its loss and gradient. The in-place and the recorded forward must agree exactly: an in-place
update overwriting a state that a later frame still reads would show here first.
"""

from __future__ import annotations

import numpy as np
import pytest
import torch

from tests.models.networks.test_frozen_outputs import (
    ATOL,
    FROZEN,
    RTOL,
    SIZES,
    _model,
    scenes,
    windows,
)
from tpsim.models.networks import trafficpredict as tp
from tpsim.models.networks.graph import graph_of_scenes
from tpsim.models.training.loop import TrainConfig, batch_loss

# (COMPACT_BELOW, ROW_WEIGHTS_ROWS): the shipped thresholds, then each path forced
PATHS = {
    "shipped": (tp.COMPACT_BELOW, tp.ROW_WEIGHTS_ROWS),
    "masked rows, per-row weights": (0.0, 10**9),
    "active rows only, per-row weights": (1.01, 10**9),
    "active rows only, per-class products": (1.01, 0),
    "masked rows, per-class products": (0.0, 0),
}
KINDS = (
    "trafficpredict",
    "tp-nocl",
)  # the models built on tp.TrafficPredict (with and without category layer)
MODES = ("inference", "no_grad", "grad")


@pytest.fixture(scope="module")
def frozen() -> dict[str, np.ndarray]:
    with np.load(FROZEN) as f:
        return dict(f)


@pytest.fixture(params=list(PATHS))
def path(request, monkeypatch) -> str:
    compact, row_weights = PATHS[request.param]
    monkeypatch.setattr(tp, "COMPACT_BELOW", compact)
    monkeypatch.setattr(tp, "ROW_WEIGHTS_ROWS", row_weights)
    torch.set_num_threads(1)
    return request.param


def _forward(kind: str, mode: str) -> tuple[np.ndarray, tp._Plan]:
    """The batch's Gaussians ``[B, N, 6, 5]`` in scene coordinates (NaN where not current) and the
    rollout's plan, run in ``mode``: ``inference`` (eval, inference_mode), ``no_grad`` (eval) or
    ``grad`` (training mode, the gradient recorded)."""
    model = _model(kind)
    g = graph_of_scenes(scenes(), model.radius())
    if mode == "grad":
        model.train()
        gauss, _ = model.rollout(g, 6)
        assert gauss.requires_grad
    else:
        model.eval()
        with torch.inference_mode() if mode == "inference" else torch.no_grad():
            gauss, _ = model.rollout(g, 6)
    out = gauss.detach().double().numpy()
    out[..., :2] += g.origin[:, None, None, :]
    out[~g.current.numpy()] = np.nan
    return out, model._plan(g)


def test_the_batch_has_padding_and_absent_agents():
    ss = scenes()
    assert [s.n_agents for s in ss] == list(SIZES)
    g = graph_of_scenes(ss, _model("trafficpredict").radius())
    present = g.present.reshape(-1, g.present.shape[-1])[:, : g.obs]
    real = torch.zeros(g.batch, g.n, dtype=torch.bool)
    for b, n in enumerate(SIZES):
        real[b, :n] = True
    real = real.reshape(-1)
    assert (~real).sum() > 0.4 * real.numel()  # padding rows
    absent = real.unsqueeze(1) & ~present
    assert absent.any(dim=1).sum() >= 3  # real agents absent in some observed frame
    assert not g.current.reshape(-1)[real].all()  # and some not current


@pytest.mark.parametrize("kind", KINDS)
def test_every_path_matches_the_frozen_forward(kind, path, frozen):
    want = frozen[f"{kind}/gaussian"]
    n = want.shape[1]
    outs = {}
    for mode in MODES:
        got, plan = _forward(kind, mode)
        assert got.shape[1] == n
        np.testing.assert_allclose(
            got, want, rtol=RTOL, atol=ATOL, equal_nan=True, err_msg=f"{path}, {mode}"
        )
        outs[mode] = got
    compact = [r.index is not None for r in plan.rows]
    forced = PATHS[path][0]
    if forced > 1:
        assert all(compact), "every frame of the padded batch should compute its active rows only"
    elif forced == 0:
        assert not any(compact) and all(r.keep is not None for r in plan.rows)
    # in place (inference_mode, no_grad) and recorded: the same operations, the same bits
    np.testing.assert_array_equal(outs["inference"], outs["no_grad"])
    np.testing.assert_array_equal(outs["inference"], outs["grad"])


@pytest.mark.parametrize("kind", KINDS)
def test_every_path_matches_the_frozen_training_step(kind, path, frozen):
    model = _model(kind).train()
    rot = np.linspace(0.3, 5.0, len(SIZES))
    loss, _, cnt = batch_loss(model, windows(), TrainConfig(model=kind), rot)
    loss.backward()
    params = dict(model.named_parameters())
    grad = np.array(
        [[float(params[k].grad.sum()), float(params[k].grad.norm())] for k in sorted(params)]
    )
    assert np.abs(frozen[f"{kind}/grad"][:, 1]).max() > 0  # the pin holds a real gradient
    np.testing.assert_allclose(
        [float(loss.detach()), cnt], frozen[f"{kind}/loss"], rtol=RTOL, atol=0
    )
    np.testing.assert_allclose(grad, frozen[f"{kind}/grad"], rtol=1e-3, atol=1e-4, err_msg=path)


def test_the_shipped_thresholds_take_both_paths_on_mixed_batches():
    """At the shipped thresholds a frame with few active rows is compacted, a full one is not."""
    ss = scenes()
    model = _model("trafficpredict")
    plan = model._plan(graph_of_scenes(ss, model.radius()))  # 300 rows, about a third of them real
    assert all(r.index is not None for r in plan.rows)
    full = max(ss, key=lambda s: s.present.all(axis=1).sum())
    plan = model._plan(graph_of_scenes([full], model.radius()))
    assert any(r.index is None for r in plan.rows)
