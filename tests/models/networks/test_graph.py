import numpy as np
import torch

from tests.models.conftest import make_tracks
from tpsim.datasets.proximity import default_radius
from tpsim.datasets.windows import cut_windows
from tpsim.models.networks.graph import graph_of_scenes, graph_of_windows


def test_padding_masks_and_entering_leaving_agents():
    w = cut_windows(make_tracks(), obs=4, pred=6, stride=1)
    g = graph_of_windows([w[0], w[10]], default_radius())
    n = max(len(w[0].object_id), len(w[10].object_id))
    assert g.pos.shape == (2, n, 10, 2) and g.present.shape == (2, n, 10)
    # agent 4 enters at frame 3: absent in the first frames of window 0
    i = list(w[0].object_id).index(4)
    assert not g.present[0, i, :3].any() and g.present[0, i, 3:].all()
    assert (g.pos[0, i, :3] == 0).all()
    # the origin is the mean of the agents current in the last observed frame
    cur = g.current[0].numpy()
    assert np.allclose(g.pos[0, cur, 3].numpy().mean(axis=0), 0, atol=1e-5)
    # edges stay inside their scene and never join an agent to itself
    assert torch.all(g.src // g.n == g.dst // g.n) and torch.all(g.src != g.dst)


def test_full_graph_has_every_pair_and_radius_fewer():
    s = cut_windows(make_tracks(), 4, 6)[0].scene()
    full = graph_of_scenes([s], None)
    near = graph_of_scenes([s], np.full((4, 4), 3.0))
    n = s.n_agents
    assert full.src.numel() == n * (n - 1)
    assert near.src.numel() < full.src.numel()
    assert torch.isinf(full.radius).all()


def test_repeat_offsets_edges():
    s = cut_windows(make_tracks(), 4, 6)[0].scene()
    g = graph_of_scenes([s], None)
    r = g.repeat(3)
    assert r.batch == 3 and r.src.numel() == 3 * g.src.numel()
    assert torch.equal(r.src[g.src.numel() : 2 * g.src.numel()], g.src + g.n)
