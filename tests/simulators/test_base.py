"""The simulator interface: registry by name, lazy backends, and the one recorder path."""

from __future__ import annotations

import json
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

from tpsim.errors import TpsimError
from tpsim.format.io import read_tracks
from tpsim.format.tracks import Tracks
from tpsim.observation import Observation
from tpsim.simulators import base
from tpsim.simulators.base import (
    SIMULATORS,
    CommonConfig,
    Recording,
    Scenario,
    get_simulator,
    write_recording,
)


def test_every_registered_backend_is_found_by_its_name() -> None:
    for name in SIMULATORS:
        sim = get_simulator(name)
        assert sim.name == name
        assert all(callable(getattr(sim, m)) for m in ("build", "table", "run"))
    with pytest.raises(TpsimError, match="unknown simulator 'carla'"):
        get_simulator("carla")


def test_resolving_a_scenario_loads_no_simulator_library() -> None:
    code = (
        "import sys\n"
        "from tpsim.simulators.scenario import resolve_scenario\n"
        "resolve_scenario('crossroad', duration=5.0)\n"
        "print(sorted(m for m in ('libsumo', 'highway_env', 'ray') if m in sys.modules))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


class _Fake:
    """A backend that simulates nothing: one agent standing still."""

    name = "sumo"  # writes the SUMO keys of its table (none here)

    def table(self, config: object) -> dict:
        return {"network": "none"}


def _recording() -> Recording:
    t = Tracks.from_columns(
        frame=np.arange(4),
        object_id=np.ones(4, dtype=int),
        object_type=np.ones(4, dtype=int),
        x=np.zeros(4),
        y=np.zeros(4),
    )
    return Recording(tracks=t, metadata={"own": 1}, collisions=2)


def test_write_recording_passes_every_track_through_the_observation_seam(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    common = CommonConfig("sumo", name="fake", seed=5, duration=2.0, density=0.5)
    scen = Scenario(common=common, config=None)
    monkeypatch.setattr(base, "get_simulator", lambda name: _Fake())
    monkeypatch.setattr(
        base,
        "observed_tracks",
        lambda t, s: Observation(Tracks.from_columns(**{**t.columns(), "x": t.x + s.seed}), t, {}),
    )
    out = write_recording(tmp_path / "o", scen, _recording())
    assert np.allclose(read_tracks(out / "fake_0_frame.txt").x, 5.0)
    meta = json.loads((out / "metadata.json").read_text())
    assert {
        k: meta[k]
        for k in ("simulator", "scenario", "seed", "density", "duration_s", "collisions", "own")
    } == {
        "simulator": "sumo",
        "scenario": "fake",
        "seed": 5,
        "density": 0.5,
        "duration_s": 2.0,
        "collisions": 2,
        "own": 1,
    }
    resolved = tomllib.loads((out / "scenario.toml").read_text())
    assert resolved == {
        "simulator": "sumo",
        "name": "fake",
        "seed": 5,
        "duration": 2.0,
        "density": 0.5,
        "pedestrians": 1.0,
        "bicycles": 1.0,
        "network": "none",
    }


def test_the_common_keys_and_written_common_part_are_commonconfigs_fields(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """``COMMON_KEYS``, the resolved table and the metadata follow ``CommonConfig``'s fields (a
    field added there is a common key everywhere), and a ``Scenario`` refuses an undecided one."""
    from dataclasses import fields

    from tpsim.simulators.base import COMMON_KEYS, common_metadata, resolved_table

    names = [f.name for f in fields(CommonConfig)]
    assert list(COMMON_KEYS) == [*names, "observation", "behaviour"]
    common = CommonConfig("highway-env", name="n", seed=3, duration=4.0, pedestrians=0.5)
    scen = Scenario(common=common, config=None)
    assert (scen.name, scen.seed, scen.duration, scen.pedestrians, scen.frames) == (
        "n",
        3,
        4.0,
        0.5,
        8,
    )
    monkeypatch.setattr(base, "get_simulator", lambda name: _Fake())
    assert list(resolved_table(scen)) == [*names, "network"]
    meta = common_metadata(scen)
    assert meta == {
        "simulator": "highway-env",
        "scenario": "n",
        "seed": 3,
        "duration_s": 4.0,
        "density": 1.0,
        "pedestrians": 0.5,
        "bicycles": 1.0,
        "frame_dt_s": 0.5,
    }
    with pytest.raises(ValueError, match="seed"):
        Scenario(common=CommonConfig("sumo", name="n", duration=1.0), config=None)
