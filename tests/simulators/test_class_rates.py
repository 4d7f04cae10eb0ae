"""Pedestrian / bicycle rate multipliers on top of density, in both simulators (real runs)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tpsim.errors import TpsimError
from tpsim.format.io import read_folder
from tpsim.format.tracks import AgentType
from tpsim.simulators.highway.config import scaled
from tpsim.simulators.highway.scenario_envs import resolve_config
from tpsim.simulators.scenario import generate_scenario

PED, BIC = int(AgentType.PEDESTRIAN), int(AgentType.BICYCLE)


def _tracks_per_type(folder: Path) -> dict[int, int]:
    ids: dict[int, set] = {}
    for t in read_folder(folder):
        for otype, oid in zip(t.object_type, t.object_id, strict=True):
            ids.setdefault(int(otype), set()).add(int(oid))
    return {k: len(v) for k, v in ids.items()}


def test_sumo_multipliers_scale_pedestrians_and_bicycles(tmp_path: Path) -> None:
    common = {"duration": 60.0, "seed": 1, "progress": False}
    base = generate_scenario("crossroad", out=tmp_path / "base", **common)
    more = generate_scenario(
        "crossroad", out=tmp_path / "more", pedestrians=0.0, bicycles=3.0, **common
    )
    a, b = _tracks_per_type(base), _tracks_per_type(more)
    assert a.get(PED, 0) > 0 and b.get(PED, 0) == 0
    assert b[BIC] > 1.5 * a[BIC]
    meta = json.loads((more / "metadata.json").read_text())
    assert meta["pedestrians"] == 0.0 and meta["bicycles"] == 3.0
    assert json.loads((base / "metadata.json").read_text())["pedestrians"] == 1.0
    # the resolved scenario records them as common keys: a replay gives the same files
    again = generate_scenario(more / "scenario.toml", out=tmp_path / "again", progress=False)
    names = sorted(p.name for p in more.glob("*_frame.txt"))
    assert names and all((more / n).read_bytes() == (again / n).read_bytes() for n in names)


def test_highway_scaled_rates() -> None:
    config = resolve_config({}, "hw-intersection")
    s = scaled(config, 2.0, pedestrians=0.5, bicycles=3.0)
    assert s["pedestrians_per_minute"] == pytest.approx(config["pedestrians_per_minute"] * 1.0)
    assert s["bicycles_per_minute"] == pytest.approx(config["bicycles_per_minute"] * 6.0)
    assert s["spawn_probability"] == pytest.approx(config["spawn_probability"] * 2.0)
    assert scaled(config, 2.0) == scaled(config, 2.0, pedestrians=1.0, bicycles=1.0)
    with pytest.raises(TpsimError, match="bicycles"):
        scaled(config, 1.0, bicycles=-1.0)


def test_highway_run_without_pedestrians(tmp_path: Path) -> None:
    out = generate_scenario(
        "hw-intersection",
        duration=20.0,
        seed=1,
        out=tmp_path / "hw",
        progress=False,
        pedestrians=0.0,
    )
    assert _tracks_per_type(out).get(PED, 0) == 0
    assert json.loads((out / "metadata.json").read_text())["pedestrians"] == 0.0


@pytest.mark.parametrize("bad", [{"pedestrians": -1.0}, {"bicycles": float("nan")}])
def test_bad_multipliers_are_errors(tmp_path: Path, bad: dict) -> None:
    with pytest.raises(TpsimError, match=next(iter(bad))):
        generate_scenario("crossroad", out=tmp_path / "o", progress=False, **bad)
    assert not (tmp_path / "o").exists()
