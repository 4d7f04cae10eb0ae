"""``generate`` with an observation model: SUMO and highway-env, the [observation] table, ground
truth."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from tpsim.cli.main import main
from tpsim.errors import TpsimError
from tpsim.format.io import find_track_files, read_folder
from tpsim.resources import data_dir
from tpsim.simulators.scenario import generate_scenario

DURATION = 30.0  # [s]


def _files(folder: Path) -> dict[str, bytes]:
    return {
        str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()
    }


@pytest.fixture(scope="module")
def runs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    base = tmp_path_factory.mktemp("observed")
    kw = {"duration": DURATION, "seed": 2, "progress": False}
    return {
        "exact": generate_scenario("crossroad", out=base / "exact", **kw),
        "none": generate_scenario("crossroad", out=base / "none", observation="none", **kw),
        "apollo": generate_scenario(
            "crossroad", out=base / "apollo", observation="apollo", ground_truth=True, **kw
        ),
        "again": generate_scenario(
            "crossroad", out=base / "again", observation="apollo", ground_truth=True, **kw
        ),
    }


def test_none_is_todays_bytes_and_apollo_is_repeatable(runs: dict[str, Path]) -> None:
    assert _files(runs["none"]) == _files(runs["exact"])
    assert _files(runs["apollo"]) == _files(runs["again"])
    assert (
        _files(runs["apollo"])["crossroad_0_frame.txt"]
        != _files(runs["exact"])["crossroad_0_frame.txt"]
    )


def test_ground_truth_is_the_exact_run_and_maps_ids(runs: dict[str, Path]) -> None:
    gt = runs["apollo"] / "ground_truth"
    assert (gt / "crossroad_0_frame.txt").read_bytes() == (
        runs["exact"] / "crossroad_0_frame.txt"
    ).read_bytes()
    (obs,) = read_folder(runs["apollo"])  # ground_truth/ is not part of the run's data
    (exact,) = read_folder(gt)
    assert [p.name for p in find_track_files(runs["apollo"])] == ["crossroad_0_frame.txt"]
    id_map = {int(k): v for k, v in json.loads((gt / "id_map.json").read_text()).items()}
    assert set(id_map) == set(obs.object_ids.tolist())
    assert set(id_map.values()) <= set(exact.object_ids.tolist())
    assert len(obs) < len(exact)  # recorder range, its own car, misses
    # an observed row lies near its true row (noise, not a different agent)
    true_xy = {
        (int(f), int(i)): (x, y)
        for f, i, x, y in zip(exact.frame, exact.object_id, exact.x, exact.y, strict=True)
    }
    err = np.array(
        [
            np.hypot(
                x - true_xy[(int(f), id_map[int(i)])][0], y - true_xy[(int(f), id_map[int(i)])][1]
            )
            for f, i, x, y in zip(obs.frame, obs.object_id, obs.x, obs.y, strict=True)
        ]
    )
    assert 0.01 < np.median(err) < 1.0


def test_resolved_scenario_records_and_replays_the_observation(
    runs: dict[str, Path], tmp_path: Path
) -> None:
    text = (runs["apollo"] / "scenario.toml").read_text()
    assert '[observation]\npreset = "apollo"' in text and "[observation.vehicle]" in text
    meta = json.loads((runs["apollo"] / "metadata.json").read_text())
    assert meta["observation"]["preset"] == "apollo"
    assert "[observation" not in (runs["none"] / "scenario.toml").read_text()
    replay = generate_scenario(
        runs["apollo"] / "scenario.toml", out=tmp_path / "replay", progress=False
    )

    def tracks_only(files: dict[str, bytes]) -> dict[str, bytes]:
        return {
            k: v
            for k, v in files.items()
            if k.endswith("_frame.txt") and not k.startswith("ground_truth")
        }

    assert tracks_only(_files(replay)) == tracks_only(_files(runs["apollo"])) != {}
    assert (replay / "scenario.toml").read_text().split("[observation]")[1] == text.split(
        "[observation]"
    )[1]


def _scenario(tmp_path: Path, observation: str) -> Path:
    text = (
        (data_dir("scenarios") / "crossroad.toml").read_text()
        + "\n[observation]\n"
        + observation
        + "\n"
    )
    path = tmp_path / "obs.toml"
    path.write_text(
        text.replace(
            'network = "crossroad"', f'network = "{data_dir("sumo_nets") / "crossroad.net.xml"}"'
        )
    )
    return path


@pytest.mark.parametrize(
    ("table", "needle"),
    [
        (
            'preset = "apollo"\n[observation.vehicle]\nsigma_alng = 0.1',
            "observation.vehicle.sigma_alng: unknown key",
        ),
        ('preset = "apollo"\nnoise = 2', "observation.noise: unknown key"),
        (
            'preset = "apollo"\n[observation.pedestrian]\nsigma_across = -0.2',
            r"observation.pedestrian.sigma_across: must be in \[0, 100\]",
        ),
        (
            'preset = "apollo"\n[observation.bicycle]\ntime_jitter = nan',
            "observation.bicycle.time_jitter: must be a finite number",
        ),
        ('preset = "apollo"\nlevel = inf', "observation.level: must be a finite number"),
        (
            'preset = "apollo"\nlevel = 1e300',
            r"observation.level: must be in \[0, 10\]",
        ),  # caught only when writing before
        (
            'preset = "apollo"\n[observation.vehicle]\nsigma_along = 1e300',
            r"observation.vehicle.sigma_along: must be in \[0, 100\]",
        ),
        ('preset = "venus"', "observation.preset: unknown observation preset 'venus'"),
    ],
)
def test_bad_observation_tables_name_the_key(tmp_path: Path, table: str, needle: str) -> None:
    path = _scenario(tmp_path, table)
    with pytest.raises(TpsimError, match=needle):
        generate_scenario(path, duration=5, out=tmp_path / "x", progress=False)
    assert not (tmp_path / "x").exists()


def test_table_overrides_and_cli_spec(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    path = _scenario(
        tmp_path, 'preset = "apollo*2"\n[observation.recorder]\nmode = "fixed"\nrange = 30.0'
    )
    out = tmp_path / "fixed"
    assert (
        main(
            [
                "generate",
                "--scenario",
                str(path),
                "--duration",
                "10",
                "--seed",
                "3",
                "--out",
                str(out),
                "--no-progress",
            ]
        )
        == 0
    )
    (t,) = read_folder(out)
    assert (
        np.hypot(t.x, t.y).max() < 30.0 + 5.0
    )  # within range of the fixed recorder at (0, 0), plus noise
    text = (out / "scenario.toml").read_text()
    assert 'preset = "apollo*2"' in text and "level = 2.0" in text and 'mode = "fixed"' in text
    assert (
        main(
            [
                "generate",
                "--scenario",
                str(path),
                "--duration",
                "10",
                "--seed",
                "3",
                "--out",
                str(tmp_path / "n"),
                "--observation",
                "none",
                "--no-progress",
            ]
        )
        == 0
    )
    assert "[observation" not in (tmp_path / "n" / "scenario.toml").read_text()
    assert (
        main(
            [
                "generate",
                "--scenario",
                "crossroad",
                "--out",
                str(tmp_path / "bad"),
                "--observation",
                "apollo*x",
            ]
        )
        == 1
    )
    assert "level 'x' is not a number" in capsys.readouterr().err


def test_highway_env_observed_run_is_repeatable(tmp_path: Path) -> None:
    kw = {
        "duration": 6.0,
        "seed": 5,
        "progress": False,
        "observation": "apollo*2",
        "ground_truth": True,
    }
    a = generate_scenario("hw-intersection", out=tmp_path / "a", **kw)
    b = generate_scenario("hw-intersection", out=tmp_path / "b", **kw)
    assert _files(a) == _files(b)
    assert (a / "ground_truth" / "id_map.json").exists() and "[observation]" in (
        a / "scenario.toml"
    ).read_text()
