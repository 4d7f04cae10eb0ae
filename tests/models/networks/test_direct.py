"""The direct forecasters (tp-res, stt, res-mlp): CV when untrained, equivariance, checkpoints,
training."""

import numpy as np
import pytest
import torch

from tests.models.conftest import TINY_DIRECT as SMALL
from tests.models.conftest import make_tracks
from tpsim.datasets.windows import Scene, cut_windows
from tpsim.errors import TpsimError
from tpsim.models.networks.direct import noise_features, track_features
from tpsim.models.networks.zoo import build_model
from tpsim.models.predictors.learned import LearnedPredictor
from tpsim.models.predictors.physics import ConstantVelocity
from tpsim.models.training.checkpoint import load_model, make_header, save_checkpoint
from tpsim.models.training.loop import TrainConfig, train

DIRECT = ["tp-res", "stt", "res-mlp"]


def _model(kind: str, trained_look: bool = True, **extra):
    torch.manual_seed(0)
    model = build_model(kind, {**SMALL[kind], **extra})
    if (
        trained_look
    ):  # the output layers start at zero (pure physics forecast): make the network matter
        for layer in (model.mean_out, model.spread_out):
            for p in layer.parameters():
                torch.nn.init.normal_(p, std=0.2)
    return model


def _scene(i: int = 9) -> Scene:
    return cut_windows(make_tracks(), 4, 6, stride=1)[
        i
    ].scene()  # window 9: agent 5 gone in the last observed frame


def _turned(s: Scene, a: float, shift=(0.0, 0.0)) -> Scene:
    rot = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    return Scene(
        positions=s.positions @ rot.T + np.asarray(shift),
        present=s.present,
        object_type=s.object_type,
        object_id=s.object_id,
        heading=s.heading,
    )


@pytest.mark.parametrize("kind", DIRECT)
@pytest.mark.parametrize("window", [2, 9])
def test_untrained_model_is_constant_velocity(kind, window):
    s = _scene(window)
    p = LearnedPredictor(_model(kind, trained_look=False)).predict(s, 6)
    cv = ConstantVelocity().predict(s, 6).mean
    cur = s.current
    np.testing.assert_allclose(p.mean[cur], cv[cur], atol=2e-5)
    assert np.isnan(p.mean[~cur]).all()
    assert np.allclose(p.gaussian[cur][..., 2:4], 1.0) and np.allclose(
        p.gaussian[cur][..., 4], 0.0, atol=1e-6
    )


@pytest.mark.parametrize("kind", DIRECT)
def test_untrained_model_scores_as_constant_velocity(kind):
    """Over every window of the fixture (agents entering, leaving, all classes): the same errors as
    cv."""
    from tpsim.metrics.evaluation import evaluate_windows

    windows = cut_windows(make_tracks(seed=3), 4, 6, stride=1)
    a = evaluate_windows(LearnedPredictor(_model(kind, trained_look=False)), windows).to_dict()
    b = evaluate_windows(ConstantVelocity(), windows).to_dict()
    assert a["windows"] == b["windows"] and a["wsade"] == pytest.approx(b["wsade"], abs=1e-5)
    for g in ("vehicle", "pedestrian", "bicycle"):
        assert a["groups"][g]["ade"] == pytest.approx(b["groups"][g]["ade"], abs=1e-5)
        assert a["groups"][g]["fde"] == pytest.approx(b["groups"][g]["fde"], abs=1e-5)


def test_untrained_model_is_constant_velocity_across_a_gap():
    """CV's velocity spans a missing frame before the last one; so does the physics forecast."""
    s = _scene(2)
    present = s.present.copy()
    present[0, -2] = False
    pos = s.positions.copy()
    pos[0, -2] = np.nan
    g = Scene(
        positions=pos,
        present=present,
        object_type=s.object_type,
        object_id=s.object_id,
        heading=s.heading,
    )
    p = LearnedPredictor(_model("res-mlp", trained_look=False)).predict(g, 6).mean
    np.testing.assert_allclose(p[0], ConstantVelocity().predict(g, 6).mean[0], atol=2e-5)


@pytest.mark.parametrize("kind", DIRECT)
def test_rotation_and_translation_equivariance(kind):
    s = _scene()
    a, shift = 0.9, (4321.0, -87.0)
    rot = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    pr = LearnedPredictor(_model(kind))
    p, q = pr.predict(s, 6), pr.predict(_turned(s, a, shift), 6)
    cur = s.current
    np.testing.assert_allclose(p.mean[cur] @ rot.T + shift, q.mean[cur], atol=2e-3)

    def cov(g):
        sx, sy, r = g[..., 2], g[..., 3], g[..., 4]
        return np.stack(
            [np.stack([sx * sx, r * sx * sy], -1), np.stack([r * sx * sy, sy * sy], -1)], -2
        )

    np.testing.assert_allclose(
        rot @ cov(p.gaussian[cur]) @ rot.T, cov(q.gaussian[cur]), rtol=1e-3, atol=1e-4
    )
    # the same model in the scene's frame is not equivariant: the check above is not vacuous
    ps = LearnedPredictor(_model(kind, agent_frame=False))
    assert not np.allclose(
        ps.predict(s, 6).mean[cur] @ rot.T + shift,
        ps.predict(_turned(s, a, shift), 6).mean[cur],
        atol=2e-3,
    )


@pytest.mark.parametrize("kind", DIRECT)
def test_permutation_equivariance_and_neighbours_matter(kind):
    s = _scene()
    perm = np.random.default_rng(1).permutation(s.n_agents)
    sp = Scene(
        positions=s.positions[perm],
        present=s.present[perm],
        object_type=s.object_type[perm],
        object_id=s.object_id[perm],
        heading=s.heading[perm],
    )
    pr = LearnedPredictor(_model(kind))
    a, b = pr.predict(s, 6).mean, pr.predict(sp, 6).mean
    np.testing.assert_allclose(a[perm], b, atol=1e-4)
    if kind == "res-mlp":  # no encoder: each agent from its own track
        return
    # moving one neighbour changes an agent's encoding: the encoder sees interactions
    moved = s.positions.copy()
    moved[1] += np.array([0.0, 1.5])
    sm = Scene(
        positions=moved,
        present=s.present,
        object_type=s.object_type,
        object_id=s.object_id,
        heading=s.heading,
    )
    h, hm = _encoding(pr.model, s), _encoding(pr.model, sm)
    assert (h[0] - hm[0]).abs().max() > 1e-5  # float32 rounding is ~1e-7 here


def _encoding(model, s: Scene) -> torch.Tensor:
    from tpsim.models.networks.direct import last_seen_frames
    from tpsim.models.networks.graph import graph_of_scenes

    g = graph_of_scenes([s], model.radius())
    m = g.batch * g.n
    pos, present = g.pos.reshape(m, -1, 2)[:, : g.obs], g.present.reshape(m, -1)[:, : g.obs]
    rot, anchor = last_seen_frames(pos, present)
    with torch.no_grad():
        return model.encode(g, pos, present, rot, anchor)


def test_batch_equals_single_scenes():
    ws = cut_windows(make_tracks(), 4, 6, stride=1)
    scenes = [ws[0].scene(), ws[13].scene()]
    for kind in ("tp-res", "stt"):
        pr = LearnedPredictor(_model(kind))
        for s, p in zip(scenes, pr.predict_batch(scenes, 6), strict=True):
            np.testing.assert_allclose(p.mean, pr.predict(s, 6).mean, atol=1e-4, equal_nan=True)


def test_horizon_beyond_the_head_continues_at_constant_rate():
    s = _scene(2)
    pr = LearnedPredictor(_model("res-mlp", horizon=4))
    p6, p4 = pr.predict(s, 6).mean, pr.predict(s, 4).mean
    np.testing.assert_allclose(p6[:, :4], p4, atol=1e-5)
    cur = s.current
    np.testing.assert_allclose((p6[cur, 5] - p6[cur, 4]), (p6[cur, 4] - p6[cur, 3]), atol=1e-4)


def test_noise_estimate_on_a_known_jittered_line():
    """x = 2 m per frame, y alternating +-0.3 m: second differences are +-1.2 m, the line-fit
    residual and the speed are numpy's least-squares fit's; a clean line reads zero."""
    t = np.arange(6.0)
    y = 0.3 * (-1.0) ** t
    clean = torch.tensor(np.stack([2.0 * t, 0 * t], 1), dtype=torch.float32).unsqueeze(0)
    jitter = torch.tensor(np.stack([2.0 * t, y], 1), dtype=torch.float32).unsqueeze(0)
    present = torch.ones(1, 6, dtype=torch.bool)
    cat = torch.zeros(1, dtype=torch.long)

    def noise(track):
        f = track_features(track, present, None, cat, True)
        return noise_features(track - track[:, -1:], present, f.p_fit, f.v_fit)[0].numpy(), f

    n_clean, f_clean = noise(clean)
    n_noisy, f_noisy = noise(jitter)
    np.testing.assert_allclose(n_clean, 0.0, atol=1e-5)
    np.testing.assert_allclose(f_clean.v_fit.numpy(), [[2.0, 0.0]], atol=1e-5)  # metres per frame
    slope, icpt = np.polyfit(t, y, 1)
    res_rms = np.sqrt(np.mean((y - (slope * t + icpt)) ** 2))
    acc_rms = np.sqrt(np.mean(np.diff(y, 2) ** 2))
    assert acc_rms == pytest.approx(1.2)
    np.testing.assert_allclose(f_noisy.v_fit.numpy(), [[2.0, slope]], atol=1e-5)
    np.testing.assert_allclose(
        n_noisy, np.log1p([acc_rms, res_rms, acc_rms / (np.hypot(2.0, slope) + 0.1)]), rtol=1e-5
    )
    # a missing middle frame: runs of three present frames only, the line through the other five
    gappy = present.clone()
    gappy[0, 2] = False
    f = track_features(jitter, gappy, None, cat, True)
    got = noise_features((jitter - jitter[:, -1:]) * gappy.unsqueeze(2), gappy, f.p_fit, f.v_fit)[
        0
    ].numpy()
    keep = np.array([0, 1, 3, 4, 5])
    slope, icpt = np.polyfit(t[keep], y[keep], 1)
    res_rms = np.sqrt(np.mean((y[keep] - (slope * t[keep] + icpt)) ** 2))
    np.testing.assert_allclose(
        got[:2], np.log1p([np.sqrt(np.mean(np.diff(y[3:], 2) ** 2)), res_rms]), rtol=1e-5
    )


def test_options_are_checked():
    with pytest.raises(TpsimError, match="physics"):
        build_model("res-mlp", {"physics": "kalman"})
    with pytest.raises(TpsimError, match="inputs 'xy' only"):
        build_model("stt", {"inputs": "xy+heading+size"})
    with pytest.raises(TpsimError, match="one-step"):
        _model("res-mlp").rollout(_graph(), 6, observed=True)


def _graph():
    from tpsim.models.networks.graph import graph_of_windows

    return graph_of_windows(cut_windows(make_tracks(), 4, 6)[:2], None)


@pytest.mark.parametrize("kind", DIRECT)
def test_checkpoint_round_trip(tmp_path, kind):
    model = _model(kind, physics="cv")
    path = tmp_path / "m.safetensors"
    save_checkpoint(path, model, make_header(model, 4, 6), half=True)
    loaded, header = load_model(path)
    assert (
        header["kind"] == kind
        and header["hparams"] == model.hparams()
        and header["hparams"]["physics"] == "cv"
    )
    assert loaded.config == model.config
    s = _scene()
    a, b = LearnedPredictor(model).predict(s, 6).mean, LearnedPredictor(loaded).predict(s, 6).mean
    np.testing.assert_allclose(a, b, atol=0.05, equal_nan=True)  # float16 weights


@pytest.mark.parametrize("kind", DIRECT)
def test_tiny_training_lowers_the_loss(tmp_path, kind):
    tracks = [make_tracks(seed=i, source=f"tiny_{i}_frame.txt") for i in range(3)]
    cfg = TrainConfig(
        model=kind,
        epochs=3,
        batch_size=4,
        lr=3e-3,
        hparams=SMALL[kind],
        val_every=3,
        lr_schedule="cosine",
        warmup_batches=2,
    )
    s = train(cfg, tracks, tmp_path / "run", progress=False, log=lambda m: None)
    h = s["history"]
    assert h[-1]["train_loss"] < h[0]["train_loss"]
    assert h[-1]["lr"] < h[0]["lr"] or h[0]["lr"] < 3e-3  # the schedule moved the rate
    assert load_model(tmp_path / "run" / "best.safetensors")[0].kind == kind
