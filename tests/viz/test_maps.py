from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from tpsim.format.roadmap import RoadMap
from tpsim.simulators.base import SIMULATORS, Backend
from tpsim.viz.maps import map_for_run, minute_of, signal_colours, signal_states


def fake_sumo_run(tmp_path: Path) -> Path:
    """A run folder naming the shipped crossroad network, with two logged signal states."""
    run = tmp_path / "run"
    run.mkdir()
    (run / "metadata.json").write_text(
        json.dumps({"simulator": "sumo", "network": "crossroad.net.xml"})
    )
    # links 0-13 (two arms) green, 14-27 red, then the reverse; 28-31 are the crossings'
    states = ["G" * 14 + "r" * 14 + "rrrr", "r" * 14 + "y" * 14 + "oooo"]
    (run / "signals.json").write_text(json.dumps({"traffic_lights": {"C": states}}))
    return run


def test_signal_states_colour_the_stop_lines(tmp_path: Path) -> None:
    run = fake_sumo_run(tmp_path)
    road = map_for_run(run / "crossroad_0_frame.txt")
    assert road is not None and len(road.signals) == 12
    states = signal_states(run)
    first, second = signal_colours(road, states, 0), signal_colours(road, states, 1)
    low = [max(links) <= 13 for _, links in road.signal_links]  # lanes whose links are 0-13
    assert sum(low) == 6
    assert [c for c, lo in zip(first, low, strict=True) if lo] == ["limegreen"] * 6
    assert [c for c, lo in zip(first, low, strict=True) if not lo] == ["red"] * 6
    assert set(second) == {"red", "gold"}
    assert signal_colours(road, states, 99) == ["gold"] * 12  # beyond the log: unknown
    assert signal_colours(road, None, 0) is None


def test_no_map_without_metadata(tmp_path: Path) -> None:
    assert map_for_run(tmp_path) is None
    (tmp_path / "metadata.json").write_text(
        json.dumps({"simulator": "sumo", "network": "nowhere.net.xml"})
    )
    assert map_for_run(tmp_path) is None
    assert (
        minute_of("runs/cr/crossroad_12_frame.txt") == 12
        and minute_of("result_9048_1_frame.txt") == 1
    )


def _toy_roadmap(meta: dict, folder: Path) -> RoadMap:
    """A toy backend's map: one square road area (what its metadata names is ignored)."""
    return RoadMap(
        areas=(("road", np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]])),)
    )


def test_a_backend_declares_its_map_drawer(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / "metadata.json").write_text(json.dumps({"simulator": "toy"}))
    assert map_for_run(tmp_path) is None  # not registered yet
    monkeypatch.setitem(
        SIMULATORS,
        "toy",
        Backend("tpsim.simulators.sumo.backend:SUMO", roadmap=f"{__name__}:_toy_roadmap"),
    )
    road = map_for_run(tmp_path / "toy_0_frame.txt")
    assert road is not None and road.to_json() == _toy_roadmap({}, tmp_path).to_json()
