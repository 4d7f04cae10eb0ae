"""Every kind of the zoo: one training step moves its weights, and its checkpoint round-trips
(safetensors and a weights-only ``.pt``) to the same predictions."""

import json

import numpy as np
import pytest
import torch

from tests.models.conftest import make_tracks, output_layers, tiny_hparams
from tpsim.datasets.windows import cut_windows
from tpsim.models.networks.zoo import KINDS, build_model
from tpsim.models.predictors.learned import LearnedPredictor
from tpsim.models.training.checkpoint import load_model, make_header, save_checkpoint
from tpsim.models.training.loop import TrainConfig, batch_loss


@pytest.mark.parametrize("kind", list(KINDS))
def test_one_training_step_and_checkpoint_round_trip(tmp_path, kind):
    torch.manual_seed(0)
    model = build_model(kind, tiny_hparams(kind))
    windows = cut_windows(make_tracks(), 4, 6, stride=2)[:4]
    before = {k: v.clone() for k, v in model.state_dict().items()}
    opt = torch.optim.Adam(model.parameters(), 1e-2)
    loss, err, n = batch_loss(model, windows, TrainConfig(model=kind, hparams=tiny_hparams(kind)))
    assert n > 0 and torch.isfinite(loss) and float(err) > 0
    opt.zero_grad()
    loss.backward()
    opt.step()
    moved = [
        k
        for k, v in model.state_dict().items()
        if v.is_floating_point() and not torch.equal(v, before[k])
    ]
    # the output layers start at zero; the first step must move them (and so the forecast)
    assert any(
        k.startswith(name)
        for name, layer in model.named_children()
        if layer in output_layers(model)
        for k in moved
    )
    scene = windows[1].scene()
    expected = LearnedPredictor(model).predict(scene, 6)
    header = make_header(model, 4, 6)
    st = tmp_path / "m.safetensors"
    save_checkpoint(st, model, header)
    pt = tmp_path / "m.pt"  # read back with torch.load(weights_only=True) only
    torch.save({"header": json.dumps(header), "state_dict": model.state_dict()}, pt)
    for path in (st, pt):
        loaded, h = load_model(path)
        assert h["kind"] == kind and loaded.kind == kind and h["hparams"] == model.hparams()
        got = LearnedPredictor(loaded, h).predict(scene, 6)
        np.testing.assert_array_equal(got.mean, expected.mean)
        np.testing.assert_array_equal(got.gaussian, expected.gaussian)
