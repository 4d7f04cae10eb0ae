"""Scenario files: the registry, strict TOML loading and the resolved-config round trip."""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest

from tpsim.errors import TpsimError
from tpsim.simulators.scenario import (
    find_scenario,
    generate_scenario,
    list_scenarios,
    load_scenario,
    resolve_scenario,
)
from tpsim.simulators.sumo.config import default_config, scenario_from_table
from tpsim.toml_writer import to_toml


def test_shipped_sumo_scenarios_are_listed_and_load() -> None:
    names = list_scenarios()
    for name in ("crossroad", "tjunction", "roundabout", "arterial"):
        assert name in names
        _, sim, table, path = load_scenario(name)
        assert sim == "sumo"
        overlay = table.pop("behaviour", None)  # the scenario's own key, not the backend's
        scenario_from_table(table, str(path))  # strict: raises on any unknown key
        if overlay is not None:  # and the overlay it names loads over it (its keys checked)
            assert resolve_scenario(name, duration=10.0).behaviour.endswith(f"{overlay}.toml")


def test_unknown_scenario_lists_the_known_ones() -> None:
    with pytest.raises(TpsimError, match=r"unknown scenario 'nope' \(known: .*crossroad"):
        find_scenario("nope")


def _write(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "s.toml"
    p.write_text(text)
    return p


def test_malformed_toml_names_file_and_line(tmp_path: Path) -> None:
    p = _write(tmp_path, 'simulator = "sumo"\nduration = 60.0\nwarmup = = 3\n')
    with pytest.raises(TpsimError, match=rf"{p}.*line 3"):
        load_scenario(p)


@pytest.mark.parametrize(
    ("text", "key"),
    [
        ("durration = 5.0\n", "durration"),
        ("[demand]\ncars_per_minute = 3.0\n", "demand.cars_per_minute"),
        ("[vtypes.car]\nlenght = 4.0\n", "vtypes.car.lenght"),
        ("[vtypes.tram]\nlength = 30.0\n", "vtypes.tram"),
    ],
)
def test_unknown_key_is_named(tmp_path: Path, text: str, key: str) -> None:
    p = _write(tmp_path, 'simulator = "sumo"\n' + text)
    _, _, table, _ = load_scenario(p)
    with pytest.raises(TpsimError, match=rf"{p}: {key}: unknown key"):
        scenario_from_table(table, str(p))


def test_wrong_type_and_bad_values_are_named(tmp_path: Path) -> None:
    with pytest.raises(TpsimError, match=r"demand.vehicles_per_hour: expected a number"):
        scenario_from_table({"demand": {"vehicles_per_hour": "many"}}, "f.toml")
    with pytest.raises(TpsimError, match=r"step_length must divide"):
        scenario_from_table({"step_length": 0.3}, "f.toml")
    with pytest.raises(TpsimError, match=r"missing top-level key 'simulator'"):
        load_scenario(_write(tmp_path, "duration = 3.0\n"))
    with pytest.raises(TpsimError, match=r"unknown simulator 'carla'"):
        load_scenario(_write(tmp_path, 'simulator = "carla"\n'))


def test_resolved_config_round_trips_through_toml() -> None:
    table = default_config()
    back = tomllib.loads(to_toml(table))
    assert scenario_from_table(back, "x") == scenario_from_table(table, "x")


def test_bad_arguments_and_existing_output_are_refused(tmp_path: Path) -> None:
    with pytest.raises(TpsimError, match=r"--density: must be in \(0, 100\]"):
        generate_scenario("crossroad", density=0.0, out=tmp_path / "o")
    with pytest.raises(TpsimError, match=r"--duration: must be in \(0, 86400\]"):
        generate_scenario("crossroad", duration=-1.0, out=tmp_path / "o")
    (tmp_path / "exists").mkdir()
    with pytest.raises(TpsimError, match="output folder exists"):
        generate_scenario("crossroad", out=tmp_path / "exists")
    with pytest.raises(TpsimError, match="--net FILE"):
        generate_scenario(None, out=tmp_path / "o")
