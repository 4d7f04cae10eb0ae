"""Real SUMO runs: a short crossroad, determinism, --net on a network built here, bad input."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from tpsim.errors import TpsimError
from tpsim.format.io import read_folder, validate_paths
from tpsim.format.tracks import FRAME_DT, AgentType, Tracks
from tpsim.simulators.scenario import generate_scenario
from tpsim.simulators.sumo.demand import read_net
from tpsim.simulators.sumo.netbuild import netgenerate
from tpsim.simulators.sumo.tools import resolve_network

DURATION = 60.0  # [s] simulated and logged


@pytest.fixture(scope="module")
def crossroad(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("sumo") / "crossroad"
    return generate_scenario("crossroad", duration=DURATION, seed=1, out=out, progress=True)


@pytest.fixture(scope="module")
def tracks(crossroad: Path) -> Tracks:
    (t,) = read_folder(crossroad)
    return t


def _files(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}


def test_all_four_classes_at_2hz(crossroad: Path, tracks: Tracks) -> None:
    assert sorted(p.name for p in crossroad.iterdir()) == [
        "crossroad_0_frame.txt",
        "metadata.json",
        "scenario.toml",
        "signals.json",
    ]
    assert set(np.unique(tracks.object_type)) == {1, 2, 3, 4}
    assert np.array_equal(
        tracks.frames, np.arange(round(DURATION / FRAME_DT))
    )  # 0.5 s apart, none missing
    meta = json.loads((crossroad / "metadata.json").read_text())
    assert meta["frames"] == 120 and meta["seed"] == 1 and meta["density"] == 1.0
    for key in (
        "collisions",
        "teleports",
        "simulator_version",
        "tpsim_version",
        "tracks_per_class",
        "agents_per_frame",
        "duration_s",
        "frame_dt_s",
        "simulator",
    ):
        assert key in meta
    assert meta["agents_per_frame"]["mean"] > 5
    assert (
        str(crossroad.parent) not in (crossroad / "metadata.json").read_text()
    )  # no run-specific paths


def test_positions_inside_the_network(tracks: Tracks) -> None:
    xmin, ymin, xmax, ymax = read_net(resolve_network("crossroad")).getBoundary()
    assert tracks.x.min() >= xmin - 1 and tracks.x.max() <= xmax + 1
    assert tracks.y.min() >= ymin - 1 and tracks.y.max() <= ymax + 1


def test_boxes_come_from_the_vehicle_types(tracks: Tracks) -> None:
    cars = tracks.object_type == AgentType.SMALL_VEHICLE
    np.testing.assert_allclose(tracks.length[cars], 4.6)
    np.testing.assert_allclose(tracks.width[cars], 1.8)
    assert np.all(tracks.length[tracks.object_type == AgentType.BIG_VEHICLE] >= 8.0)
    # (-pi, pi] before the 3-decimal rounding of the file format (pi is written as 3.142)
    assert np.all((tracks.heading >= -3.142) & (tracks.heading <= 3.142))


def test_headings_follow_the_motion_of_moving_vehicles(tracks: Tracks) -> None:
    order = np.lexsort((tracks.frame, tracks.object_id))
    t = tracks.select(order)
    step = (t.object_id[1:] == t.object_id[:-1]) & (np.diff(t.frame) == 1)
    dx, dy = np.diff(t.x), np.diff(t.y)
    motor = np.isin(t.object_type[1:], (1, 2))
    moving = step & motor & (np.hypot(dx, dy) > 2.0 * FRAME_DT)  # faster than 2 m/s
    assert moving.sum() > 200
    motion = np.arctan2(dy, dx)[moving]
    err = np.abs((motion - t.heading[1:][moving] + np.pi) % (2 * np.pi) - np.pi)
    assert np.median(err) < np.radians(3)
    assert np.mean(err < np.radians(20)) > 0.97


def test_output_is_valid_and_byte_identical(crossroad: Path, tmp_path: Path) -> None:
    count, errors = validate_paths([crossroad])
    assert count == 1 and errors == []
    again = generate_scenario(
        "crossroad", duration=DURATION, seed=1, out=tmp_path / "again", progress=False
    )
    assert _files(again) == _files(crossroad)


def test_another_seed_and_density_give_other_traffic(tracks: Tracks, tmp_path: Path) -> None:
    other = generate_scenario(
        "crossroad", duration=DURATION, seed=2, density=2.0, out=tmp_path / "s2", progress=False
    )
    (t2,) = read_folder(other)
    assert not t2.equals(tracks)
    assert len(t2) > 1.3 * len(tracks)  # twice the demand: clearly more agent-frames


def test_saved_scenario_reproduces_the_run(crossroad: Path, tracks: Tracks, tmp_path: Path) -> None:
    out = generate_scenario(crossroad / "scenario.toml", out=tmp_path / "replay", progress=False)
    (t,) = read_folder(out)
    assert t.equals(tracks)


def _grid(tmp_path: Path, *extra: str) -> Path:
    return netgenerate(
        tmp_path / "grid.net.xml",
        [
            "--grid",
            "--grid.number",
            "2",
            "--grid.length",
            "80",
            "--grid.attach-length",
            "40",
            "--default.lanenumber",
            "1",
            "--tls.guess",
            "true",
            *extra,
        ],
    )


def test_net_runs_a_users_network_with_random_demand(tmp_path: Path) -> None:
    net = _grid(tmp_path, "--sidewalks.guess", "--crossings.guess", "--bikelanes.guess")
    out = generate_scenario(
        None, net=net, duration=40.0, seed=3, out=tmp_path / "out", progress=False
    )
    (t,) = read_folder(out)
    assert {1, 3, 4} <= set(np.unique(t.object_type))
    assert validate_paths([out])[1] == []
    assert (out / "grid_0_frame.txt").exists()


def test_net_without_sidewalks_leaves_pedestrians_out(tmp_path: Path) -> None:
    net = _grid(tmp_path)
    out = generate_scenario(None, net=net, duration=20.0, out=tmp_path / "out", progress=False)
    meta = json.loads((out / "metadata.json").read_text())
    assert "pedestrian" in meta["demand"]["skipped"]
    # a scenario that asks for pedestrians there is an error, and leaves no output
    scen = tmp_path / "peds.toml"
    scen.write_text(f'simulator = "sumo"\nnetwork = "{net}"\nduration = 10.0\nwarmup = 0.0\n')
    with pytest.raises(TpsimError, match="has no sidewalks"):
        generate_scenario(scen, out=tmp_path / "peds", progress=False)
    assert not (tmp_path / "peds").exists()


def test_sumo_errors_are_clear_and_leave_no_output(tmp_path: Path) -> None:
    scen = tmp_path / "bad.toml"
    scen.write_text(
        'simulator = "sumo"\nduration = 10.0\nwarmup = 0.0\n[vtypes.car]\ncar_follow_model = '
        '"Bogus"\n'
    )
    with pytest.raises(
        TpsimError, match="SUMO could not load the scenario: Unknown car following model 'Bogus'"
    ):
        generate_scenario(scen, out=tmp_path / "bad", progress=False)
    scen.write_text(
        'simulator = "sumo"\nduration = 10.0\n[demand]\nod = [["N2C", "nowhere", 1.0]]\n'
    )
    with pytest.raises(TpsimError, match="edge 'nowhere' is not in the network"):
        generate_scenario(scen, out=tmp_path / "bad", progress=False)
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "bad.toml"
    ]  # no partial or temporary folder
