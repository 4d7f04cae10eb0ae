"""Observation configs: TOML tables, presets, spec strings and their errors."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from tpsim.errors import TpsimError
from tpsim.observation import (
    NONE,
    ObservationConfig,
    config_from_table,
    config_to_table,
    list_presets,
    observation_from_spec,
)


def test_presets_and_specs():
    assert {"none", "apollo"} <= set(list_presets())
    apollo = observation_from_spec("apollo")
    assert apollo.level == 1.0 and apollo.name == "apollo" and not apollo.is_identity
    assert apollo.vehicle.sigma_along > 0 and apollo.recorder.mode == "moving"
    twice = observation_from_spec(" apollo*2 ")
    assert twice.level == 2.0 and twice.name == "apollo*2"
    assert twice.noise(0).sigma_along == pytest.approx(2 * apollo.noise(0).sigma_along)
    assert twice.noise(0).rho == apollo.noise(0).rho  # correlation is not scaled
    assert observation_from_spec("none").is_identity and observation_from_spec("none*3").is_identity
    assert observation_from_spec("apollo*0").is_identity


def test_spec_from_path_and_round_trip(tmp_path: Path):
    from tpsim.toml_writer import to_toml

    apollo = observation_from_spec("apollo")
    path = tmp_path / "obs.toml"
    path.write_text(to_toml(config_to_table(apollo)))
    again = observation_from_spec(f"{path}*0.5")
    assert (
        again.level == 0.5 and again.vehicle == apollo.vehicle and again.recorder == apollo.recorder
    )


@pytest.mark.parametrize(
    ("spec", "needle"),
    [
        ("nosuch", "unknown observation preset 'nosuch'"),
        ("apollo*x", "level 'x' is not a number"),
        ("apollo*-1", r"level: must be in [0, 10]"),
        ("*2", "expected PRESET"),
        ("missing.toml", "missing.toml: no such"),
    ],
)
def test_bad_specs(spec: str, needle: str):
    with pytest.raises(
        TpsimError,
        match=re.escape(needle) if needle.startswith("level:") else needle.replace("*", r"\*"),
    ):
        observation_from_spec(spec)


@pytest.mark.parametrize(
    ("table", "needle"),
    [
        ({"vehicle": {"sigma_alng": 0.1}}, "S: vehicle.sigma_alng: unknown key"),
        ({"pedestrain": {}}, "S: pedestrain: unknown key"),
        ({"bicycle": {"sigma_across": -0.1}}, r"S: bicycle.sigma_across: must be in \[0, 100\]"),
        (
            {"vehicle": {"time_jitter": float("nan")}},
            "S: vehicle.time_jitter: must be a finite number",
        ),
        (
            {"other": {"outlier_sigma": float("inf")}},
            "S: other.outlier_sigma: must be a finite number",
        ),
        ({"vehicle": {"rho": 1.0}}, r"S: vehicle.rho: must be in \[0, 1\), not 1.0"),
        ({"vehicle": {"miss_rate": 1.5}}, r"S: vehicle.miss_rate: must be in \[0, 1\]"),
        ({"vehicle": {"sigma_along": "big"}}, "S: vehicle.sigma_along: expected a number"),
        ({"level": -2}, r"S: level: must be in \[0, 10\]"),
        (
            {"recorder": {"mode": "drone"}},
            "S: recorder.mode: must be one of none, fixed, moving, not 'drone'",
        ),
        ({"recorder": {"range": -5}}, r"S: recorder.range: must be in \(0, 100000\]"),
        ({"recorder": {"position": [1.0]}}, "S: recorder.position: expected 2 items"),
        ({"recorder": {"name": "x"}}, "S: recorder.name: unknown key"),
    ],
)
def test_bad_tables_name_the_key(table: dict, needle: str):
    with pytest.raises(TpsimError, match=needle):
        config_from_table(table, "S")


def test_override_merges_into_base():
    apollo = observation_from_spec("apollo")
    cfg = config_from_table(
        {"vehicle": {"sigma_along": 0.5}, "recorder": {"mode": "fixed"}}, "S", apollo
    )
    assert cfg.vehicle.sigma_along == 0.5 and cfg.vehicle.rho == apollo.vehicle.rho
    assert cfg.recorder.mode == "fixed" and cfg.recorder.range == apollo.recorder.range
    assert cfg.pedestrian == apollo.pedestrian
    assert isinstance(NONE, ObservationConfig) and NONE.is_identity


def test_unlimited_values_round_trip_by_omission(tmp_path: Path):
    from tpsim.toml_writer import to_toml

    cfg = config_from_table({"vehicle": {"sigma_along": 0.2}, "recorder": {"mode": "moving"}}, "S")
    assert cfg.recorder.range is None  # unlimited
    table = config_to_table(cfg)
    assert "range" not in table["recorder"] and table["vehicle"]["sigma_along"] == 0.2
    path = tmp_path / "o.toml"
    path.write_text(to_toml(table))
    again = observation_from_spec(str(path))
    assert again.vehicle == cfg.vehicle and again.recorder == cfg.recorder


@pytest.mark.parametrize(
    ("spec", "needle"),
    [
        ("apollo*", "expected PRESET or PRESET*LEVEL"),  # was taken as level 1
        ("apollo* ", "expected PRESET or PRESET*LEVEL"),
        (
            "apollo*1e6",
            "level: must be in [0, 10], not 1000000.0",
        ),  # was "the simulation logged no road user"
        ("apollo*inf", "level: must be a finite number in [0, 10]"),
        ("apollo*nan", "level: must be a finite number in [0, 10]"),
    ],
)
def test_spec_levels_are_strict_and_bounded(spec: str, needle: str):
    with pytest.raises(TpsimError, match=re.escape(needle)):
        observation_from_spec(spec)
    assert observation_from_spec("apollo*10").level == 10.0  # the bound itself is allowed


@pytest.mark.parametrize(
    ("text", "where"),
    [
        (
            "level = 1.0\n\n[vehicle]\nsigma_along = 1e300\n",
            r"o.toml:4: vehicle.sigma_along: must be in \[0, 100\]",
        ),
        ("level = 1e300\n", r"o.toml:1: level: must be in \[0, 10\]"),
        (
            '[recorder]\nmode = "moving"\nrange = inf\n',
            r"o.toml:3: recorder.range: must be a finite number",
        ),
        ("[recorder]\nride = 1e300\n", r"o.toml:2: recorder.ride: must be in \[1, 1000000\]"),
        ("[other]\nheading_sigma = 1e9\n", r"o.toml:2: other.heading_sigma: must be in"),
        ("[bicycle]\nrange_gain = 1e300\n", r"o.toml:2: bicycle.range_gain: must be in \[0, 10\]"),
    ],
)
def test_file_values_are_bounded_when_read_naming_file_line_and_key(
    tmp_path: Path, text: str, where: str
):
    """Values beyond any sensor were accepted when read and failed only when a run was written."""
    path = tmp_path / "o.toml"
    path.write_text(text)
    with pytest.raises(TpsimError, match=re.escape(str(tmp_path)) + "/" + where):
        observation_from_spec(str(path))


def test_a_spec_level_times_the_file_level_is_bounded_too(tmp_path: Path):
    path = tmp_path / "o.toml"
    path.write_text("level = 5.0\n[vehicle]\nsigma_along = 0.1\n")
    assert observation_from_spec(f"{path}*2").level == 10.0
    with pytest.raises(TpsimError, match=r"level 3 x the preset's 5: must be in \[0, 10\]"):
        observation_from_spec(f"{path}*3")
