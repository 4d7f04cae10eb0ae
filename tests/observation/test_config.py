"""Observation configs: TOML tables, presets, spec strings and their errors."""

from __future__ import annotations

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
    from tpsim.config import to_toml

    apollo = observation_from_spec("apollo")
    path = tmp_path / "obs.toml"
    path.write_text(to_toml(config_to_table(apollo)))
    again = observation_from_spec(f"{path}*0.5")
    assert again.level == 0.5 and again.vehicle == apollo.vehicle and again.recorder == apollo.recorder


@pytest.mark.parametrize(
    ("spec", "needle"),
    [("nosuch", "unknown observation preset 'nosuch'"), ("apollo*x", "level 'x' is not a number"),
     ("apollo*-1", "must not be negative"), ("*2", "expected PRESET"), ("missing.toml", "missing.toml: no such")],
)
def test_bad_specs(spec: str, needle: str):
    with pytest.raises(TpsimError, match=needle.replace("*", r"\*")):
        observation_from_spec(spec)


@pytest.mark.parametrize(
    ("table", "needle"),
    [
        ({"vehicle": {"sigma_alng": 0.1}}, "S: vehicle.sigma_alng: unknown key"),
        ({"pedestrain": {}}, "S: pedestrain: unknown key"),
        ({"bicycle": {"sigma_across": -0.1}}, "S: bicycle.sigma_across: must not be negative"),
        ({"vehicle": {"time_jitter": float("nan")}}, "S: vehicle.time_jitter: must be finite"),
        ({"other": {"outlier_sigma": float("inf")}}, "S: other.outlier_sigma: must be finite"),
        ({"vehicle": {"rho": 1.0}}, "S: vehicle.rho: must be below 1"),
        ({"vehicle": {"miss_rate": 1.5}}, "S: vehicle.miss_rate: a probability"),
        ({"vehicle": {"sigma_along": "big"}}, "S: vehicle.sigma_along: expected a number"),
        ({"level": -2}, "S: level: must not be negative"),
        ({"recorder": {"mode": "drone"}}, "S: recorder.mode: unknown recorder mode"),
        ({"recorder": {"range": -5}}, "S: recorder.range: must be a positive"),
        ({"recorder": {"position": [1.0]}}, "S: recorder.position: expected two numbers"),
        ({"recorder": {"name": "x"}}, "S: recorder.name: unknown key"),
    ],
)
def test_bad_tables_name_the_key(table: dict, needle: str):
    with pytest.raises(TpsimError, match=needle):
        config_from_table(table, "S")


def test_override_merges_into_base():
    apollo = observation_from_spec("apollo")
    cfg = config_from_table({"vehicle": {"sigma_along": 0.5}, "recorder": {"mode": "fixed"}}, "S", apollo)
    assert cfg.vehicle.sigma_along == 0.5 and cfg.vehicle.rho == apollo.vehicle.rho
    assert cfg.recorder.mode == "fixed" and cfg.recorder.range == apollo.recorder.range
    assert cfg.pedestrian == apollo.pedestrian
    assert isinstance(NONE, ObservationConfig) and NONE.is_identity


def test_unlimited_values_round_trip_by_omission(tmp_path: Path):
    from tpsim.config import to_toml

    cfg = config_from_table({"vehicle": {"sigma_along": 0.2}, "recorder": {"mode": "moving"}}, "S")
    assert cfg.recorder.range == float("inf")
    table = config_to_table(cfg)
    assert "range" not in table["recorder"] and table["vehicle"]["sigma_along"] == 0.2
    path = tmp_path / "o.toml"
    path.write_text(to_toml(table))
    again = observation_from_spec(str(path))
    assert again.vehicle == cfg.vehicle and again.recorder == cfg.recorder
