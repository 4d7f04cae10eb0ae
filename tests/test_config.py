"""tpsim.config: ranges (NaN, infinities, absurd values), unknown keys, the one TOML writer."""

from __future__ import annotations

import dataclasses
import math
import tomllib
import typing
from pathlib import Path
from typing import Annotated

import pytest

from tpsim.config import DEFAULT_RANGE, Range, from_table, merge, to_table, to_toml
from tpsim.errors import TpsimError
from tpsim.simulators.base import CommonConfig
from tpsim.simulators.scenario import resolve_scenario
from tpsim.simulators.sumo.config import DemandConfig, SumoScenario, VTypeConfig
from tpsim.sweep.config import resolve_sweep


@dataclasses.dataclass(frozen=True)
class _Cfg:
    rate: Annotated[float, Range(0, 10, lo_open=True)] = 1.0
    count: Annotated[int, Range(0, 5)] = 1
    speeds: list[Annotated[float, Range(0, 50)]] = dataclasses.field(default_factory=list)


@pytest.mark.parametrize(("key", "value", "message"), [
    ("rate", math.nan, r"f: rate: must be a finite number in \(0, 10\], not nan"),
    ("rate", math.inf, r"f: rate: must be a finite number"),
    ("rate", 0.0, r"f: rate: must be in \(0, 10\], not 0.0"),
    ("rate", 1e9, r"f: rate: must be in"),
    ("rate", True, r"f: rate: expected a number"),
    ("count", 2.5, r"f: count: expected an integer"),
    ("count", -1, r"f: count: must be in \[0, 5\]"),
    ("speeds", [1.0, -math.inf], r"f: speeds\[1\]: must be a finite number"),
    ("colour", "red", r"f: colour: unknown key \(known: count, rate, speeds\)"),
])
def test_bad_values_are_named(key: str, value: object, message: str) -> None:
    with pytest.raises(TpsimError, match=message):
        from_table(_Cfg, {key: value}, "f")


def test_ints_are_taken_as_floats_and_defaults_fill_in() -> None:
    assert from_table(_Cfg, {"rate": 2}, "f") == _Cfg(rate=2.0)


def test_a_numeric_field_without_a_range_is_a_programming_error() -> None:
    @dataclasses.dataclass(frozen=True)
    class Unbounded:
        x: float = 1.0

    with pytest.raises(TypeError, match="without a Range"):
        from_table(Unbounded, {"x": 2.0}, "f")


@pytest.mark.parametrize("cls", [CommonConfig, SumoScenario, DemandConfig, VTypeConfig])
def test_every_number_of_the_scenario_configs_is_bounded(cls: type) -> None:
    def numbers(hint: object) -> list[object]:
        args = typing.get_args(hint)
        if typing.get_origin(hint) is Annotated:
            return [] if any(isinstance(a, Range) for a in args[1:]) else [hint]
        if hint in (int, float):
            return [hint]
        return [n for a in args for n in numbers(a)]

    hints = typing.get_type_hints(cls, include_extras=True)
    unbounded = {f.name for f in dataclasses.fields(cls) if numbers(hints[f.name])}
    assert unbounded == set()


def test_merge_refuses_unknown_keys_kinds_and_non_finite_nested_numbers() -> None:
    defaults = {"a": 1.0, "mix": {"car": 0.5}, "sub": {"x": [1, 2]}, "free": None}
    merged = merge(defaults, {"a": 2, "mix": {"car": 0.7}}, "f", closed=("mix",))
    assert merged == {"a": 2.0, "mix": {"car": 0.7}, "sub": {"x": [1, 2]}, "free": None}
    assert defaults["mix"] == {"car": 0.5}  # not modified
    with pytest.raises(TpsimError, match=r"f: mix.bus: unknown key"):
        merge(defaults, {"mix": {"bus": 0.1}}, "f", closed=("mix",))
    with pytest.raises(TpsimError, match=r"f: a: expected float, found str"):
        merge(defaults, {"a": "x"}, "f")
    with pytest.raises(TpsimError, match=r"f: sub.x\[1\]: must be a finite number"):
        merge(defaults, {"sub": {"x": [1, math.nan]}}, "f")
    with pytest.raises(TpsimError, match=r"f: a: must be in \[0, 1\]"):
        merge(defaults, {"a": 3.0}, "f", ranges={"a": Range(0, 1)})
    with pytest.raises(TpsimError, match=r"f: free: must be a finite number"):
        merge(defaults, {"free": math.inf}, "f")
    assert DEFAULT_RANGE.hi < math.inf


def test_writer_round_trips_and_refuses_non_finite() -> None:
    table = {"a": 1, "b": 0.1, "s": 'say "hi"\\', "l": [1.5, 2], "n": None,
             "t": {"x": True, "u": {"deep": [0.25]}}}
    back = tomllib.loads(to_toml(table, header="two\nlines"))
    assert back == {k: v for k, v in table.items() if v is not None}
    assert to_toml(table).count("[t.u]") == 1
    with pytest.raises(TpsimError, match="non-finite"):
        to_toml({"x": math.nan})
    assert from_table(SumoScenario, tomllib.loads(to_toml(to_table(SumoScenario()))), "f") == SumoScenario()


def _scenario(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "s.toml"
    p.write_text(text)
    return p


@pytest.mark.parametrize(("text", "message"), [
    ('simulator = "sumo"\n[demand]\nvehicles_per_hour = inf\n', r"demand.vehicles_per_hour: must be a finite"),
    ('simulator = "sumo"\n[demand]\nvehicles_per_hour = nan\n', r"demand.vehicles_per_hour: must be a finite"),
    ('simulator = "sumo"\n[demand]\nvehicles_per_hour = 1e9\n', r"demand.vehicles_per_hour: must be in"),
    ('simulator = "sumo"\nduration = inf\n', r"s.toml: duration: must be a finite"),
    ('simulator = "sumo"\nwarmup = nan\n', r"s.toml: warmup: must be a finite"),
    ('simulator = "sumo"\nstep_length = inf\n', r"s.toml: step_length: must be a finite"),
    ('simulator = "sumo"\nlog_radius = nan\n', r"s.toml: log_radius: must be a finite"),
    ('simulator = "sumo"\nlateral_resolution = -1.0\n', r"s.toml: lateral_resolution: must be in \[0, 10\]"),
    ('simulator = "sumo"\ndensity = 1e6\n', r"s.toml: density: must be in \(0, 100\]"),
    ('simulator = "sumo"\ndensity = 100\n[demand]\nvehicles_per_hour = 36000.0\n',
     r"s.toml: demand.vehicles_per_hour: at density 100 this inserts 1e\+03 road users per second"),
    ('simulator = "highway-env"\nenv = "merge"\nspawn_probability = nan\n', r"s.toml: spawn_probability: must be a finite"),
    ('simulator = "highway-env"\nenv = "merge"\ndensity = 90\npedestrians_per_minute = 6000.0\n',
     r"s.toml: pedestrians_per_minute: at density 90 this inserts"),
    ('simulator = "highway-env"\nenv = "merge"\nobservation = { type = "Kinematics" }\n', r"s.toml: observation.type: unknown key"),
    ('simulator = "highway-env"\nenv = "merge"\nseed = -3\n', r"s.toml: seed: must be in \[0, 2147483647\]"),
])
def test_hostile_scenario_numbers_are_refused_naming_the_key(tmp_path: Path, text: str, message: str) -> None:
    with pytest.raises(TpsimError, match=message):
        resolve_scenario(_scenario(tmp_path, text))


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"density": 1e6}, r"--density: must be in \(0, 100\]"),
    ({"density": math.nan}, r"--density: must be a finite"),
    ({"duration": math.inf}, r"--duration: must be a finite"),
    ({"seed": -1}, r"--seed: must be in"),
])
def test_hostile_flags_are_refused(kwargs: dict, message: str) -> None:
    with pytest.raises(TpsimError, match=message):
        resolve_scenario("crossroad", **kwargs)


def test_sweep_densities_use_the_scenario_range() -> None:
    with pytest.raises(TpsimError, match=r"densities\[1\]: must be in \(0, 100\]"):
        resolve_sweep({"densities": [1.0, 1e6]})
    with pytest.raises(TpsimError, match=r"duration: must be a finite"):
        resolve_sweep({"duration": math.inf})
