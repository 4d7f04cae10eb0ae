"""tpsim.config: ranges (NaN, infinities, absurd values), unknown keys, the one TOML writer."""

from __future__ import annotations

import dataclasses
import math
import tomllib
import typing
from pathlib import Path
from typing import Annotated

import pytest

from tpsim.config import (
    DEFAULT_RANGE,
    Range,
    check_in_place,
    from_table,
    key_line,
    merge,
    split_numbers,
    to_table,
)
from tpsim.envs.sumo_ego import CrossroadConfig
from tpsim.errors import TpsimError
from tpsim.models.training.loop import TrainConfig
from tpsim.observation import ClassNoise, ObservationConfig, RecorderConfig
from tpsim.simulators.base import CommonConfig
from tpsim.simulators.scenario import resolve_scenario
from tpsim.simulators.sumo.config import DemandConfig, SumoScenario, VTypeConfig
from tpsim.sweep.config import SweepTable, resolve_sweep
from tpsim.toml_writer import to_toml


@dataclasses.dataclass(frozen=True)
class _Cfg:
    rate: Annotated[float, Range(0, 10, lo_open=True)] = 1.0
    count: Annotated[int, Range(0, 5)] = 1
    speeds: list[Annotated[float, Range(0, 50)]] = dataclasses.field(default_factory=list)


@pytest.mark.parametrize(
    ("key", "value", "message"),
    [
        ("rate", math.nan, r"f: rate: must be a finite number in \(0, 10\], not nan"),
        ("rate", math.inf, r"f: rate: must be a finite number"),
        ("rate", 0.0, r"f: rate: must be in \(0, 10\], not 0.0"),
        ("rate", 1e9, r"f: rate: must be in"),
        ("rate", True, r"f: rate: expected a number"),
        ("count", 2.5, r"f: count: expected an integer"),
        ("count", -1, r"f: count: must be in \[0, 5\]"),
        ("speeds", [1.0, -math.inf], r"f: speeds\[1\]: must be a finite number"),
        ("colour", "red", r"f: colour: unknown key \(known: count, rate, speeds\)"),
    ],
)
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


@pytest.mark.parametrize(
    "cls",
    [
        CommonConfig,
        SumoScenario,
        DemandConfig,
        VTypeConfig,
        ClassNoise,
        RecorderConfig,
        ObservationConfig,
        SweepTable,
        TrainConfig,
        CrossroadConfig,
    ],
)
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
    table = {
        "a": 1,
        "b": 0.1,
        "s": 'say "hi"\\',
        "l": [1.5, 2],
        "n": None,
        "t": {"x": True, "u": {"deep": [0.25]}},
    }
    back = tomllib.loads(to_toml(table, header="two\nlines"))
    assert back == {k: v for k, v in table.items() if v is not None}
    assert to_toml(table).count("[t.u]") == 1
    with pytest.raises(TpsimError, match="non-finite"):
        to_toml({"x": math.nan})
    assert (
        from_table(SumoScenario, tomllib.loads(to_toml(to_table(SumoScenario()))), "f")
        == SumoScenario()
    )


def _scenario(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "s.toml"
    p.write_text(text)
    return p


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            'simulator = "sumo"\n[demand]\nvehicles_per_hour = inf\n',
            r"demand.vehicles_per_hour: must be a finite",
        ),
        (
            'simulator = "sumo"\n[demand]\nvehicles_per_hour = nan\n',
            r"demand.vehicles_per_hour: must be a finite",
        ),
        (
            'simulator = "sumo"\n[demand]\nvehicles_per_hour = 1e9\n',
            r"demand.vehicles_per_hour: must be in",
        ),
        ('simulator = "sumo"\nduration = inf\n', r"s.toml: duration: must be a finite"),
        ('simulator = "sumo"\nwarmup = nan\n', r"s.toml: warmup: must be a finite"),
        ('simulator = "sumo"\nstep_length = inf\n', r"s.toml: step_length: must be a finite"),
        ('simulator = "sumo"\nlog_radius = nan\n', r"s.toml: log_radius: must be a finite"),
        (
            'simulator = "sumo"\nlateral_resolution = -1.0\n',
            r"s.toml: lateral_resolution: must be in \[0, 10\]",
        ),
        ('simulator = "sumo"\ndensity = 1e6\n', r"s.toml: density: must be in \(0, 100\]"),
        (
            'simulator = "sumo"\ndensity = 100\n[demand]\nvehicles_per_hour = 36000.0\n',
            r"s.toml: demand.vehicles_per_hour: at density 100 this inserts 1e\+03 road users per "
            r"second",
        ),
        (
            'simulator = "highway-env"\nenv = "merge"\nspawn_probability = nan\n',
            r"s.toml: spawn_probability: must be a finite",
        ),
        (
            'simulator = "highway-env"\nenv = "merge"\ndensity = 90\npedestrians_per_minute = '
            "6000.0\n",
            r"s.toml: pedestrians_per_minute: at density 90 this inserts",
        ),
        (
            'simulator = "highway-env"\nenv = "merge"\nobservation = { type = "Kinematics" }\n',
            r"s.toml: observation.type: unknown key",
        ),
        (
            'simulator = "highway-env"\nenv = "merge"\nseed = -3\n',
            r"s.toml: seed: must be in \[0, 2147483647\]",
        ),
    ],
)
def test_hostile_scenario_numbers_are_refused_naming_the_key(
    tmp_path: Path, text: str, message: str
) -> None:
    with pytest.raises(TpsimError, match=message):
        resolve_scenario(_scenario(tmp_path, text))


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"density": 1e6}, r"--density: must be in \(0, 100\]"),
        ({"density": math.nan}, r"--density: must be a finite"),
        ({"duration": math.inf}, r"--duration: must be a finite"),
        ({"seed": -1}, r"--seed: must be in"),
    ],
)
def test_hostile_flags_are_refused(kwargs: dict, message: str) -> None:
    with pytest.raises(TpsimError, match=message):
        resolve_scenario("crossroad", **kwargs)


def test_sweep_densities_use_the_scenario_range() -> None:
    with pytest.raises(TpsimError, match=r"densities\[1\]: must be in \(0, 100\]"):
        resolve_sweep({"densities": [1.0, 1e6]})
    with pytest.raises(TpsimError, match=r"duration: must be a finite"):
        resolve_sweep({"duration": math.inf})


def test_one_config_path_no_module_parses_toml_or_checks_numbers_by_hand() -> None:
    """Issue 23, 16: observation, sweep, training and header tables had parsers of their own beside
    tpsim.config (so "no number is unbounded" held only half); only tpsim.config reads TOML now."""
    root = Path(__file__).resolve().parents[1] / "tpsim"
    readers = sorted(
        str(p.relative_to(root))
        for p in root.rglob("*.py")
        if p.name != "config.py" or p.parent != root
        if "tomllib" in p.read_text(encoding="utf-8")
    )
    assert readers == []
    private = [
        ("observation/config.py", "def _check_number"),
        ("observation/config.py", "def _from_dataclass_table"),
        ("sweep/config.py", "def _number_list"),
        ("models/training/header.py", "def _int("),
    ]
    assert [
        (f, text) for f, text in private if text in (root / f).read_text(encoding="utf-8")
    ] == []


def test_range_open_upper_bound_literal_and_in_place_checks() -> None:
    rng = Range(0, 1, hi_open=True)
    assert rng.describe() == "[0, 1)"
    rng.check(0.999, "x")
    with pytest.raises(TpsimError, match=r"x: must be in \[0, 1\), not 1"):
        rng.check(1, "x")

    @dataclasses.dataclass
    class Mode:
        mode: typing.Literal["a", "b"] = "a"
        rate: Annotated[float, Range(0, 2)] | None = None

    with pytest.raises(TpsimError, match="f: mode: must be one of a, b, not 'c'"):
        from_table(Mode, {"mode": "c"}, "f")
    m = Mode(rate=1)
    check_in_place(m, "f")
    assert isinstance(m.rate, float)
    m.rate = 3.0
    with pytest.raises(TpsimError, match=r"f: rate: must be in \[0, 2\]"):
        check_in_place(m, "f")


def test_split_numbers_is_strict() -> None:
    assert split_numbers(" 0.5, 1,2", "d", Range(0, 10)) == [0.5, 1.0, 2.0]
    for text, msg in (
        ("0.5,,1", "empty item"),
        ("", "empty item"),
        ("1,x", "'x'"),
        ("1,1e9", r"d\[1\]: must be in"),
    ):
        with pytest.raises(TpsimError, match=msg):
            split_numbers(text, "d", Range(0, 10))


def test_key_line_finds_the_line_of_a_key() -> None:
    text = 'a = 1\n[t]\nx = 2\n[t.u]\n"y" = [1, 2]\ninline = { z = 3 }\n'
    assert [key_line(text, k) for k in ("a", "t.x", "t.u.y[1]", "t.u.inline.z", "t.nope", "b")] == [
        1,
        3,
        5,
        6,
        2,
        None,
    ]
