import numpy as np
import pytest
import torch

from tests.models.conftest import TINY, make_tracks, output_layers, tiny_hparams
from tpsim.datasets.windows import Scene, cut_windows
from tpsim.models.networks.zoo import KINDS, build_model
from tpsim.models.predictors.learned import LearnedPredictor


def _predictor(kind: str, **extra) -> LearnedPredictor:
    torch.manual_seed(0)
    model = build_model(kind, {**tiny_hparams(kind), **extra})
    for layer in output_layers(
        model
    ):  # the head starts at zero (pure CV prior): make the network matter
        for p in layer.parameters():
            torch.nn.init.normal_(p, std=0.2)
    return LearnedPredictor(model)


def _scene() -> Scene:
    return cut_windows(make_tracks(), 4, 6, stride=1)[
        9
    ].scene()  # agent 5 gone in the last observed frame


@pytest.mark.parametrize("kind", list(KINDS))
def test_shapes_and_absent_agents(kind):
    s = _scene()
    p = _predictor(kind).predict(s, 6)
    assert p.mean.shape == (s.n_agents, 6, 2) and p.gaussian.shape == (s.n_agents, 6, 5)
    cur = s.current
    assert not cur.all()
    assert np.isfinite(p.gaussian[cur]).all() and np.isnan(p.mean[~cur]).all()
    assert (p.gaussian[cur][..., 2:4] > 0).all() and (np.abs(p.gaussian[cur][..., 4]) < 1).all()


@pytest.mark.parametrize("kind", ["trafficpredict", "sl", "tp-nosa"])
def test_permutation_equivariance(kind):
    s = _scene()
    perm = np.random.default_rng(1).permutation(s.n_agents)
    sp = Scene(
        positions=s.positions[perm],
        present=s.present[perm],
        object_type=s.object_type[perm],
        object_id=s.object_id[perm],
        heading=s.heading[perm],
    )
    pr = _predictor(kind)
    a, b = pr.predict(s, 6).mean, pr.predict(sp, 6).mean
    np.testing.assert_allclose(a[perm], b, atol=1e-4)


@pytest.mark.parametrize("kind", ["trafficpredict", "sl"])
def test_translation_invariance(kind):
    s = _scene()
    shift = np.array([12345.0, -678.0])
    st = Scene(
        positions=s.positions + shift,
        present=s.present,
        object_type=s.object_type,
        object_id=s.object_id,
        heading=s.heading,
    )
    pr = _predictor(kind)
    np.testing.assert_allclose(pr.predict(s, 6).mean + shift, pr.predict(st, 6).mean, atol=1e-3)


def test_batch_equals_single_scenes():
    ws = cut_windows(make_tracks(), 4, 6, stride=1)
    scenes = [ws[0].scene(), ws[13].scene()]  # different agent counts: padding
    pr = _predictor("trafficpredict")
    batch = pr.predict_batch(scenes, 6)
    for s, p in zip(scenes, batch, strict=True):
        np.testing.assert_allclose(p.mean, pr.predict(s, 6).mean, atol=1e-5, equal_nan=True)


@pytest.mark.parametrize("sampling", ["path", "autoregressive"])
def test_sample_is_seeded_and_spread(sampling):
    s = _scene()
    pr = _predictor("trafficpredict")
    pr.sampling = sampling
    a = pr.sample(s, 6, 5, np.random.default_rng(3))
    b = pr.sample(s, 6, 5, np.random.default_rng(3))
    assert a.shape == (5, s.n_agents, 6, 2)
    np.testing.assert_array_equal(a, b)
    cur = s.current
    assert np.isnan(a[:, ~cur]).all()
    assert a[:, cur].std(axis=0).mean() > 0


def test_full_graph_option_runs():
    s = _scene()
    p = _predictor("trafficpredict", full_graph=True).predict(s, 4)
    assert np.isfinite(p.mean[s.current]).all()


def test_untrained_model_is_constant_velocity():
    from tpsim.models.predictors.physics import ConstantVelocity

    s = cut_windows(make_tracks(), 4, 6, stride=1)[2].scene()
    torch.manual_seed(0)
    p = LearnedPredictor(build_model("trafficpredict", TINY)).predict(s, 6).mean
    np.testing.assert_allclose(p, ConstantVelocity().predict(s, 6).mean, atol=1e-4)


@pytest.mark.parametrize("kind", ["trafficpredict", "ed", "sl"])
def test_rotation_equivariance_in_agent_frames(kind):
    """With agent frames, turning the scene turns the predictions (means and Gaussians) with it."""
    s = _scene()
    a = 0.7
    rot = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    sr = Scene(
        positions=s.positions @ rot.T,
        present=s.present,
        object_type=s.object_type,
        object_id=s.object_id,
        heading=s.heading,
    )
    pr = _predictor(kind)
    p, q = pr.predict(s, 6), pr.predict(sr, 6)
    cur = s.current
    np.testing.assert_allclose(p.mean[cur] @ rot.T, q.mean[cur], atol=1e-3)

    def cov(g):
        sx, sy, r = g[..., 2], g[..., 3], g[..., 4]
        return np.stack(
            [np.stack([sx * sx, r * sx * sy], -1), np.stack([r * sx * sy, sy * sy], -1)], -2
        )

    np.testing.assert_allclose(
        rot @ cov(p.gaussian[cur]) @ rot.T, cov(q.gaussian[cur]), rtol=1e-3, atol=1e-4
    )
    # the scene-frame variant is not rotation-equivariant: the test above is not vacuous
    pr_scene = _predictor(kind, agent_frame=False)
    assert not np.allclose(
        pr_scene.predict(s, 6).mean[cur] @ rot.T, pr_scene.predict(sr, 6).mean[cur], atol=1e-3
    )


@pytest.mark.parametrize("shared", [True, False])
def test_per_class_weights_with_a_shared_base(shared):
    """With a shared base every class starts from the same map, and a batch with no row of a class
    still moves that class's map (through the base); without it the class's map stays put."""
    from tpsim.models.networks.grouped import MultiLinear

    torch.manual_seed(0)
    layer = MultiLinear(3, 2, groups=3, shared=shared)
    x = torch.randn(5, 3)
    before = [layer(x, torch.full((5,), k)).detach() for k in range(3)]
    assert torch.equal(before[0], before[1]) == shared
    opt = torch.optim.SGD(layer.parameters(), lr=0.1)
    layer(x, torch.zeros(5, dtype=torch.long)).sum().backward()
    opt.step()
    after = layer(x, torch.full((5,), 2)).detach()
    assert torch.equal(after, before[2]) != shared


def test_size_batches_pack_by_size_within_the_budget():
    from tpsim.models.predictors.learned import size_batches

    sizes = [5, 40, 1, 17, 17, 90, 3, 0, 12]
    batches = size_batches(sizes, 64)
    assert sorted(i for b in batches for i in b) == list(range(len(sizes)))
    for b in batches:
        assert len(b) == 1 or len(b) * max(max(sizes[i] for i in b), 1) <= 64
    flat = [sizes[i] for b in batches for i in b]
    assert flat == sorted(sizes)


def test_sampling_reuses_a_given_prediction():
    s = _scene()
    pr = _predictor("trafficpredict")
    p = pr.predict(s, 6)
    a = pr.sample(s, 6, 4, np.random.default_rng(2))
    b = pr.sample_prediction(p, s, 6, 4, np.random.default_rng(2))
    np.testing.assert_array_equal(a, b)
