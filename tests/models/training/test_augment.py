from __future__ import annotations

import numpy as np

from tests.models.conftest import make_tracks
from tpsim.datasets.windows import cut_windows
from tpsim.models.networks.graph import graph_of_windows
from tpsim.models.training.augment import noisy_windows


def _by_key(windows):
    return {(w.start_frame, int(i)): (w, k) for w in windows for k, i in enumerate(w.object_id)}


def test_level_zero_is_the_clean_windows() -> None:
    t = make_tracks()
    clean = cut_windows(t, 4, 6, stride=1)
    noisy = noisy_windows([t], "apollo", 0.0, 4, 6, np.random.default_rng(0))
    assert len(noisy) == len(clean)
    for a, b in zip(clean, noisy, strict=True):
        np.testing.assert_array_equal(a.positions, b.positions)


def test_noisy_inputs_exact_futures() -> None:
    t = make_tracks(n_frames=40)
    clean = _by_key(cut_windows(t, 4, 6, stride=1))
    noisy = noisy_windows([t], "apollo", 2.0, 4, 6, np.random.default_rng(3))
    moved = compared = 0
    for w in noisy:
        for k, i in enumerate(w.object_id):
            if (w.start_frame, int(i)) not in clean:  # a fragment under a new id
                continue
            c, ck = clean[(w.start_frame, int(i))]
            fut = w.present[k, 4:]
            np.testing.assert_allclose(w.positions[k, 4:][fut], c.positions[ck, 4:][fut])
            seen = w.present[k, :4]
            moved += int(
                (np.abs(w.positions[k, :4][seen] - c.positions[ck, :4][seen]) > 1e-9).any()
            )
            compared += 1
    assert compared > 50 and moved > compared // 2
    again = noisy_windows([t], "apollo", 2.0, 4, 6, np.random.default_rng(3))
    assert all(
        np.array_equal(a.positions, b.positions, equal_nan=True)
        for a, b in zip(noisy, again, strict=True)
    )


def test_reflection_mirrors_about_the_origin() -> None:
    w = cut_windows(make_tracks(), 4, 6)[:2]
    plain = graph_of_windows(w, None)
    mirrored = graph_of_windows(w, None, reflect=np.array([True, False]))
    np.testing.assert_allclose(mirrored.pos[0, ..., 1], -plain.pos[0, ..., 1])
    np.testing.assert_allclose(mirrored.pos[1], plain.pos[1])
    np.testing.assert_allclose(mirrored.pos[..., 0], plain.pos[..., 0])


def test_exact_share_leaves_some_files_exact() -> None:
    t = make_tracks(n_frames=20)
    clean = cut_windows(t, 4, 6, stride=1)

    def is_exact(windows) -> bool:
        return len(windows) == len(clean) and all(
            np.array_equal(a.positions, b.positions, equal_nan=True)
            for a, b in zip(clean, windows, strict=True)
        )

    draws = [
        noisy_windows([t], "apollo", 2.0, 4, 6, np.random.default_rng(k), exact_share=0.5)
        for k in range(40)
    ]
    assert 10 <= sum(map(is_exact, draws)) <= 30  # about half of 40 draws
    assert is_exact(
        noisy_windows([t], "apollo", 2.0, 4, 6, np.random.default_rng(0), exact_share=1.0)
    )
    # without the share the random stream is the one runs made before the option existed
    plain = noisy_windows([t], "apollo", 2.0, 4, 6, np.random.default_rng(5))
    zero = noisy_windows([t], "apollo", 2.0, 4, 6, np.random.default_rng(5), exact_share=0.0)
    assert not is_exact(plain)
    assert all(
        np.array_equal(a.positions, b.positions, equal_nan=True)
        for a, b in zip(plain, zero, strict=True)
    )
