import numpy as np
import pytest

from tpsim.datasets.windows import Scene
from tpsim.envs.oracle import make_env_predictor
from tpsim.errors import TpsimError
from tpsim.models.predictors.noisy import NoisyPredictor, parse_noisy


def _scene(n=50):
    t = np.arange(4)
    pos = np.stack([np.stack([t * 1.0 + i, np.full(4, float(i))], 1) for i in range(n)])
    return Scene(
        positions=pos,
        present=np.ones((n, 4), bool),
        object_type=np.ones(n, np.int64),
        object_id=np.arange(n),
        heading=np.zeros((n, 4)),
        frame_dt=0.5,
    )


def test_noise_has_the_asked_spread_and_is_reseedable():
    p = make_env_predictor("cv+noise0.5")
    assert isinstance(p, NoisyPredictor) and p.sigma == 0.5
    base = make_env_predictor("cv").predict(_scene(), 6).mean
    p.reseed(3)
    a = p.predict(_scene(), 6).mean
    p.reseed(3)
    assert np.array_equal(a, p.predict(_scene(), 6).mean)
    err = (a - base).reshape(-1)
    assert abs(err.std() - 0.5) < 0.05 and abs(err.mean()) < 0.05


def test_parse_and_bad_sigma():
    assert parse_noisy("cv+noise1") == ("cv", 1.0)
    assert parse_noisy("cv") is None
    with pytest.raises(TpsimError):
        NoisyPredictor(make_env_predictor("cv"), float("nan"))
