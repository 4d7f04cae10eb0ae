"""The forked lookahead's snapshots survive the pipe unchanged."""

import numpy as np
import pytest

from tpsim.envs.forked import can_fork, decode, encode, run_forked
from tpsim.envs.road_users import RoadUsers


def _users(n: int, path: bool) -> RoadUsers:
    rng = np.random.default_rng(n)
    return RoadUsers(
        time=1.5 * n,
        keys=tuple(f"veh_{i}" for i in range(n)),
        object_type=np.arange(n) % 4 + 1,
        xy=rng.normal(size=(n, 2)),
        heading=rng.normal(size=n),
        velocity=rng.normal(size=(n, 2)),
        length=np.full(n, 4.6),
        width=np.full(n, 1.8),
        ego_xy=np.array([1.0, 2.0]),
        ego_heading=0.3,
        ego_speed=7.5,
        ego_length=4.6,
        ego_width=1.8,
        ego_path=rng.normal(size=(5, 2)) if path else None,
        stop_distance=float("inf") if path else 12.0,
    )


def test_encode_decode_round_trip():
    snaps = [_users(3, True), _users(0, False)]
    back = decode(encode(snaps))
    assert len(back) == 2
    for a, b in zip(snaps, back, strict=True):
        assert a.keys == b.keys and a.time == b.time and a.stop_distance == b.stop_distance
        for name in ("object_type", "xy", "heading", "velocity", "length", "width", "ego_xy"):
            np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
        assert (a.ego_path is None) == (b.ego_path is None)
    np.testing.assert_array_equal(back[0].ego_path, snaps[0].ego_path)


@pytest.mark.skipif(not can_fork(), reason="no os.fork on this platform")
def test_run_forked_leaves_the_parent_untouched_and_reports_failure():
    state = {"n": 0}

    def child():
        state["n"] += 1  # changes only the child's copy
        return [_users(2, True)]

    out = run_forked(child, "test")
    assert state["n"] == 0 and out[0].keys == ("veh_0", "veh_1")

    def broken():
        raise RuntimeError("boom")

    from tpsim.errors import TpsimError

    with pytest.raises(TpsimError, match="test: the lookahead process failed"):
        run_forked(broken, "test")
