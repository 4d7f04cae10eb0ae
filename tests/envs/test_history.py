import numpy as np

from tpsim.envs.history import History
from tpsim.envs.road_users import RoadUsers, resample_path, to_ego_frame


def _users(keys, xs):
    n = len(keys)
    return RoadUsers(
        time=0.0,
        keys=tuple(keys),
        object_type=np.full(n, 3),
        xy=np.array([[x, 0.0] for x in xs]).reshape(n, 2),
        heading=np.zeros(n),
        velocity=np.zeros((n, 2)),
        length=np.ones(n),
        width=np.ones(n),
        ego_xy=np.zeros(2),
        ego_heading=0.0,
        ego_speed=0.0,
        ego_length=4.0,
        ego_width=2.0,
    )


def test_history_right_aligns_and_keeps_ids():
    h = History(obs=3)
    assert h.push(_users(["a"], [1.0])).tolist() == [1]
    assert h.push(_users(["b", "a"], [5.0, 2.0])).tolist() == [2, 1]
    s = h.scene()
    assert s.object_id.tolist() == [0, 1, 2]  # ego first
    assert s.present.tolist() == [[False, True, True], [False, True, True], [False, False, True]]
    np.testing.assert_allclose(s.positions[1, 1:, 0], [1.0, 2.0])
    for _ in range(3):
        h.push(_users(["a"], [3.0]))
    assert h.scene().object_id.tolist() == [0, 1]  # "b" left the window


def test_frames_and_paths():
    np.testing.assert_allclose(
        to_ego_frame(np.array([[1.0, 1.0]]), np.zeros(2), np.pi / 2), [[1.0, -1.0]], atol=1e-12
    )
    p = resample_path(np.array([[0.0, 0.0], [2.0, 0.0]]), 1.0, 1.0, 4)
    np.testing.assert_allclose(p, [[1, 0], [2, 0], [3, 0], [4, 0]])
