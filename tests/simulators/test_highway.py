"""hw- scenarios: real highway-env runs, short, checked through the written files."""

from __future__ import annotations

import json
import tomllib
from pathlib import Path

import numpy as np
import pytest

from tpsim.errors import TpsimError
from tpsim.format.io import find_track_files, read_tracks
from tpsim.format.tracks import AgentType, Tracks
from tpsim.simulators.highway import SCENARIOS, make_env, road_users
from tpsim.simulators.highway.scenario_envs import resolve_config
from tpsim.simulators.scenario import generate_scenario, resolve_scenario

DURATION = 20.0  # [s] simulated per run
SEED = 1
ALL = {
    int(t)
    for t in (
        AgentType.SMALL_VEHICLE,
        AgentType.BIG_VEHICLE,
        AgentType.PEDESTRIAN,
        AgentType.BICYCLE,
    )
}
VEHICLES = (int(AgentType.SMALL_VEHICLE), int(AgentType.BIG_VEHICLE), int(AgentType.BICYCLE))


def _run(name: str, seed: int, out: Path) -> Path:
    return generate_scenario(name, duration=DURATION, seed=seed, out=out, progress=False)


@pytest.fixture(scope="module", params=SCENARIOS)
def runs(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> dict:
    """Each scenario run twice with one seed and once with another."""
    name = request.param
    base = tmp_path_factory.mktemp(name)
    return {
        "name": name,
        "a": _run(name, SEED, base / "a"),
        "b": _run(name, SEED, base / "b"),
        "other": _run(name, SEED + 1, base / "other"),
    }


def _tracks(out: Path) -> Tracks:
    files = [p for p in find_track_files(out) if p.name.endswith("_frame.txt")]
    assert files, f"no track files in {out}"
    return Tracks.concat([read_tracks(p) for p in files])


def test_valid_format_classes_and_frames(runs: dict) -> None:
    out = runs["a"]
    t = _tracks(out)
    meta = json.loads((out / "metadata.json").read_text())
    assert set(np.unique(t.object_type).tolist()) == ALL, runs["name"]
    # frames exactly 0.5 s apart: consecutive frame ids from 0, one per 0.5 s of DURATION
    assert np.array_equal(t.frames, np.arange(int(DURATION / 0.5)))
    assert meta["frame_dt_s"] == 0.5 and meta["seed"] == SEED and meta["scenario"] == runs["name"]
    assert (
        meta["duration_s"] == DURATION
        and meta["density"] == 1.0
        and meta["simulator"] == "highway-env"
    )
    assert set(meta["collision_pairs"]) >= {"vehicle_vehicle", "vehicle_pedestrian"}
    assert meta["collisions"] == sum(meta["collision_pairs"].values())
    assert meta["simulator_version"]
    # an id keeps its class and is never reused after it disappears
    for oid in t.object_ids:
        m = t.object_id == oid
        assert len(np.unique(t.object_type[m])) == 1
        f = t.frame[m]
        assert np.all(np.diff(f) == 1), f"id {oid} comes back after leaving"
    # boxes come from the objects
    lengths = {typ: np.unique(t.length[t.object_type == typ]) for typ in ALL}
    assert np.allclose(lengths[int(AgentType.BICYCLE)], 1.8)
    assert np.allclose(lengths[int(AgentType.PEDESTRIAN)], 0.5)
    assert lengths[int(AgentType.BIG_VEHICLE)].min() >= 10.0


def test_resolved_scenario_saved_and_reloadable(runs: dict) -> None:
    path = runs["a"] / "scenario.toml"
    table = tomllib.loads(path.read_text())
    assert (table["simulator"], table["seed"], table["density"], table["name"]) == (
        "highway-env",
        SEED,
        1.0,
        runs["name"],
    )
    replay = resolve_scenario(path)
    assert replay.config["duration"] == DURATION and replay.config["env"] == runs["name"][3:]
    assert replay.config == resolve_scenario(runs["name"], duration=DURATION, seed=SEED).config


def test_same_seed_byte_identical_other_seed_differs(runs: dict) -> None:
    a, b, other = runs["a"], runs["b"], runs["other"]
    names = sorted(p.name for p in a.iterdir())
    assert names == sorted(p.name for p in b.iterdir())
    for n in names:
        assert (a / n).read_bytes() == (b / n).read_bytes(), n
    txt = [n for n in names if n.endswith(".txt")]
    assert any((a / n).read_bytes() != (other / n).read_bytes() for n in txt)


def _corners(t: Tracks, m: np.ndarray) -> np.ndarray:
    """[K, 4, 2] box corners of the rows ``m``."""
    c, s = np.cos(t.heading[m]), np.sin(t.heading[m])
    hl, hw = t.length[m] / 2, t.width[m] / 2
    local = np.array([[1, 1], [1, -1], [-1, -1], [-1, 1]], dtype=float)
    dx = local[None, :, 0] * hl[:, None]
    dy = local[None, :, 1] * hw[:, None]
    x = t.x[m][:, None] + dx * c[:, None] - dy * s[:, None]
    y = t.y[m][:, None] + dx * s[:, None] + dy * c[:, None]
    return np.stack([x, y], axis=-1)


def _boxes_overlap(p: np.ndarray, q: np.ndarray) -> bool:
    """Separating-axis test for two convex quadrilaterals [4, 2]."""
    for poly in (p, q):
        for i in range(4):
            edge = poly[(i + 1) % 4] - poly[i]
            axis = np.array([-edge[1], edge[0]])
            a, b = p @ axis, q @ axis
            if a.max() < b.min() or b.max() < a.min():
                return False
    return True


def test_no_vehicle_drawn_over_a_pedestrian(runs: dict) -> None:
    t = _tracks(runs["a"])
    meta = json.loads((runs["a"] / "metadata.json").read_text())
    hits = 0
    for f in t.frames:
        ped = (t.frame == f) & (t.object_type == int(AgentType.PEDESTRIAN))
        veh = (t.frame == f) & np.isin(t.object_type, VEHICLES)
        if not ped.any() or not veh.any():
            continue
        pc, vc = _corners(t, ped), _corners(t, veh)
        pxy, vxy = t.positions[ped], t.positions[veh]
        near = np.linalg.norm(pxy[:, None] - vxy[None], axis=-1) < 8.0
        for i, j in zip(*np.nonzero(near), strict=True):
            hits += _boxes_overlap(pc[i], vc[j])
    assert hits == 0
    assert meta["collision_pairs"]["vehicle_pedestrian"] == 0


def test_headings_follow_the_motion(runs: dict) -> None:
    """In the right-handed frame the box heading points where the agent goes (a missed y flip
    would turn north-south movers around)."""
    t = _tracks(runs["a"])
    errors = []
    for oid in t.object_ids:
        m = t.object_id == oid
        dx, dy = np.diff(t.x[m]), np.diff(t.y[m])
        h = t.heading[m]
        mean_h = np.arctan2(np.sin(h[1:]) + np.sin(h[:-1]), np.cos(h[1:]) + np.cos(h[:-1]))
        moving = np.hypot(dx, dy) > 0.5  # [m] per 0.5 s frame
        err = np.abs((np.arctan2(dy, dx) - mean_h + np.pi) % (2 * np.pi) - np.pi)
        errors.extend(np.degrees(err[moving]).tolist())
    errors = np.array(errors)
    assert len(errors) > 100
    assert np.median(errors) < 3.0
    assert np.percentile(errors, 95) < 15.0
    assert errors.max() < 90.0


def test_unknown_key_and_bad_values_are_errors(tmp_path: Path) -> None:
    bad = tmp_path / "x.toml"
    bad.write_text('simulator = "highway-env"\nenv = "highway"\nvehicles_cont = 3\n')
    with pytest.raises(TpsimError, match=r"x\.toml: vehicles_cont: unknown key"):
        generate_scenario(bad, duration=1.0, seed=0, out=tmp_path / "x", progress=False)
    with pytest.raises(TpsimError, match="vehicle_mix.lorry"):
        resolve_config({"vehicle_mix": {"lorry": 1.0}}, "hw-merge")
    with pytest.raises(TpsimError, match="policy_frequency"):
        resolve_config({"policy_frequency": 1}, "hw-merge")
    with pytest.raises(TpsimError, match="env: must be one of"):
        resolve_config({}, "my-own")
    assert not (tmp_path / "x").exists()


def test_make_env_agent_ego_and_road_users() -> None:
    """The gym wrapper's entry: an agent-driven ego, everyone listed with stable ids."""
    env = make_env("hw-intersection", {"ego_policy": "agent"}, seed=4)
    ego = env.unwrapped.vehicle
    first = {u.obj: u.tpsim_id for u in road_users(env)}
    assert ego in first
    for _ in range(6):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        assert env.observation_space.contains(obs)
    users = road_users(env)
    for u in users:
        if u.obj in first:
            assert u.tpsim_id == first[u.obj]
        assert u.y == -u.obj.position[1] and u.heading == -u.obj.heading
    assert len({u.tpsim_id for u in users}) == len(users)
    assert {u.kind for u in users} >= {"car", "pedestrian"}


def test_cli_generate_hw_intersection(tmp_path: Path) -> None:
    from tpsim.cli.main import main

    out = tmp_path / "cli"
    args = [
        "generate",
        "--scenario",
        "hw-intersection",
        "--duration",
        "10",
        "--seed",
        "3",
        "--out",
        str(out),
        "--no-progress",
    ]
    assert main(args) == 0
    t = _tracks(out)
    assert np.array_equal(t.frames, np.arange(20))
    assert {int(AgentType.PEDESTRIAN), int(AgentType.SMALL_VEHICLE)} <= set(t.object_type.tolist())
    assert main(args) == 1  # exists: refused, nothing changed
    assert main([*args, "--overwrite"]) == 0
