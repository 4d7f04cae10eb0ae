"""Scenario files (``scenarios/<name>.toml``) and the dispatcher behind ``tpsim generate``.

A scenario file is strict TOML with a top-level ``simulator = "sumo"`` or ``"highway-env"``;
the rest of the file is that simulator's configuration, a dataclass tree loaded with
``config_from_table`` (unknown keys are errors naming the key). ``generate_scenario`` loads a
file and hands its table to ``tpsim.simulators.sumo.generate`` or
``tpsim.simulators.highway.generate``, both imported only when needed, so importing this
module has no side effects and is cheap (process pools import it in every worker).
"""

from __future__ import annotations

import dataclasses
import math
import os
import tomllib
import types
import typing
from pathlib import Path
from typing import Any

from tpsim.errors import TpsimError

SCENARIOS_DIR = Path(__file__).resolve().parents[2] / "scenarios"
SIMULATORS = ("sumo", "highway-env")


# ---------------------------------------------------------------------------- TOML in and out


def load_toml(path: str | os.PathLike[str]) -> dict[str, Any]:
    """Parse a TOML file; a syntax error names the file and line (``FILE: ... (at line L, ...)``)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise TpsimError(f"{path}: no such file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise TpsimError(f"{path}: cannot read: {exc}") from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise TpsimError(f"{path}: invalid TOML: {exc}") from None


def _toml_value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    if isinstance(v, list | tuple):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError(f"cannot write {type(v).__name__} as TOML")


def to_toml(table: dict[str, Any], _prefix: str = "") -> str:
    """Write a table of scalars, lists and nested tables as TOML (keys in the given order)."""
    lines = [f"{k} = {_toml_value(v)}" for k, v in table.items() if not isinstance(v, dict)]
    text = "\n".join(lines) + ("\n" if lines else "")
    for k, v in table.items():
        if isinstance(v, dict):
            name = f"{_prefix}{k}"
            sub = to_toml(v, f"{name}.")
            scalars = any(not isinstance(x, dict) for x in v.values()) or not v
            text += ("\n" if text else "") + (f"[{name}]\n" if scalars else "") + sub
    return text


# ---------------------------------------------------------------------------- dataclass configs


def _check_value(value: Any, hint: Any, source: str, key: str) -> Any:
    where = f"{source}: {key}"
    origin = typing.get_origin(hint)
    if origin in (types.UnionType, typing.Union):
        errors = []
        for option in typing.get_args(hint):
            if option is type(None):
                if value is None:
                    return None
                continue
            try:
                return _check_value(value, option, source, key)
            except TpsimError as exc:
                errors.append(str(exc))
        raise TpsimError(errors[0] if errors else f"{where}: unexpected value {value!r}")
    if dataclasses.is_dataclass(hint):
        if not isinstance(value, dict):
            raise TpsimError(f"{where}: expected a table, found {value!r}")
        return config_from_table(hint, value, source, f"{key}.")
    if origin is dict:
        _, vhint = typing.get_args(hint)
        if not isinstance(value, dict):
            raise TpsimError(f"{where}: expected a table, found {value!r}")
        return {str(k): _check_value(v, vhint, source, f"{key}.{k}") for k, v in value.items()}
    if origin in (list, tuple):
        if not isinstance(value, list | tuple):
            raise TpsimError(f"{where}: expected a list, found {value!r}")
        args = typing.get_args(hint)
        if origin is tuple and args and args[-1] is not Ellipsis:
            if len(value) != len(args):
                raise TpsimError(f"{where}: expected {len(args)} items, found {len(value)}")
            return tuple(
                _check_value(v, a, source, f"{key}[{i}]") for i, (v, a) in enumerate(zip(value, args, strict=True))
            )
        item = args[0] if args else Any
        out = [_check_value(v, item, source, f"{key}[{i}]") for i, v in enumerate(value)]
        return tuple(out) if origin is tuple else out
    expected = {float: "a number", int: "an integer", bool: "true or false", str: "a string"}.get(hint)
    if expected is None:
        return value
    ok = isinstance(value, hint) and not (hint is not bool and isinstance(value, bool))
    if hint is float and isinstance(value, int) and not isinstance(value, bool):
        ok, value = True, float(value)
    if not ok:
        raise TpsimError(f"{where}: expected {expected}, found {value!r}")
    return value


def config_from_table(cls: type, table: dict[str, Any], source: str, prefix: str = "") -> Any:
    """Build dataclass ``cls`` from a TOML table: missing keys take the defaults, unknown keys
    and wrongly typed values raise ``TpsimError("SOURCE: prefix.key: what is wrong")``.

    ``source`` names the file in messages; ``prefix`` is the key path of ``table`` (``"demand."``).
    A ``check(source)`` method on ``cls``, if any, validates the values afterwards.
    """
    hints = typing.get_type_hints(cls)
    names = {f.name for f in dataclasses.fields(cls) if f.init}
    unknown = [k for k in table if k not in names]
    if unknown:
        raise TpsimError(f"{source}: {prefix}{unknown[0]}: unknown key (known: {', '.join(sorted(names))})")
    kwargs = {k: _check_value(v, hints[k], source, f"{prefix}{k}") for k, v in table.items()}
    try:
        obj = cls(**kwargs)
    except TypeError as exc:  # a required key is missing
        raise TpsimError(f"{source}: {prefix.rstrip('.') or 'top level'}: {exc}") from None
    check = getattr(obj, "check", None)
    if callable(check):
        check(source)
    return obj


def config_to_table(obj: Any) -> dict[str, Any]:
    """The TOML table of a dataclass config (``None`` values left out, tuples as lists)."""

    def conv(v: Any) -> Any:
        if dataclasses.is_dataclass(v):
            return config_to_table(v)
        if isinstance(v, dict):
            return {k: conv(x) for k, x in v.items()}
        if isinstance(v, list | tuple):
            return [conv(x) for x in v]
        return v

    return {f.name: conv(getattr(obj, f.name)) for f in dataclasses.fields(obj) if getattr(obj, f.name) is not None}


# ---------------------------------------------------------------------------- registry


def list_scenarios() -> list[str]:
    """Names of the scenario files in ``scenarios/`` (without ``.toml``), sorted."""
    return sorted(p.stem for p in SCENARIOS_DIR.glob("*.toml"))


def find_scenario(name_or_path: str | os.PathLike[str]) -> Path:
    """The file of a scenario given by name (``crossroad``) or by path (``my.toml``)."""
    text = str(name_or_path)
    path = Path(text)
    if text.endswith(".toml") or os.sep in text or "/" in text:
        if not path.is_file():
            raise TpsimError(f"{path}: no such scenario file")
        return path
    path = SCENARIOS_DIR / f"{text}.toml"
    if not path.is_file():
        known = ", ".join(list_scenarios()) or "none"
        raise TpsimError(f"unknown scenario {text!r} (known: {known}; or give a path to a .toml file)")
    return path


def load_scenario(name_or_path: str | os.PathLike[str]) -> tuple[str, str, dict[str, Any], Path]:
    """``(name, simulator, table without 'simulator', file)`` of a scenario."""
    path = find_scenario(name_or_path)
    table = load_toml(path)
    sim = table.pop("simulator", None)
    if sim is None:
        raise TpsimError(f"{path}: missing top-level key 'simulator' (one of: {', '.join(SIMULATORS)})")
    if sim not in SIMULATORS:
        raise TpsimError(f"{path}: simulator: unknown simulator {sim!r} (one of: {', '.join(SIMULATORS)})")
    return path.stem, sim, table, path


def generate_scenario(
    name_or_path: str | os.PathLike[str] | None,
    *,
    duration: float | None = None,
    density: float = 1.0,
    seed: int | None = None,
    out: str | os.PathLike[str],
    overwrite: bool = False,
    progress: bool = True,
    net: str | os.PathLike[str] | None = None,
    pedestrians: float = 1.0,
    bicycles: float = 1.0,
) -> Path:
    """Simulate a scenario and write its output folder; returns ``out``.

    ``duration`` [s] and ``seed`` override the file's values when given; ``density`` scales
    every class's demand, and ``pedestrians`` / ``bicycles`` multiply the pedestrian / bicycle
    demand on top of it (0 leaves the class out). ``net`` runs a user's SUMO network: alone it uses random demand for
    every class the network permits; with a SUMO scenario it replaces the scenario's network.
    Writes ``<scenario>_<k>_frame.txt`` per simulated minute, ``metadata.json`` and the resolved
    ``scenario.toml`` atomically; an existing ``out`` is refused unless ``overwrite``.
    """
    if not (isinstance(density, int | float) and math.isfinite(density) and density > 0):
        raise TpsimError(f"--density must be a positive number, not {density!r}")
    for flag, value in (("pedestrians", pedestrians), ("bicycles", bicycles)):
        if not (isinstance(value, int | float) and math.isfinite(value) and value >= 0):
            raise TpsimError(f"--{flag} must be a non-negative number, not {value!r}")
    if duration is not None and not (math.isfinite(duration) and duration > 0):
        raise TpsimError(f"--duration must be a positive number of seconds, not {duration!r}")
    out = Path(out)
    if out.exists() and not overwrite:
        raise TpsimError(f"{out}: output folder exists (pass --overwrite to replace it)")
    if name_or_path is None:
        if net is None:
            raise TpsimError(f"give --scenario NAME (known: {', '.join(list_scenarios())}) or --net FILE.net.xml")
        net_path = Path(net)
        if not net_path.is_file():
            raise TpsimError(f"{net_path}: no such SUMO network file")
        name = net_path.name.split(".")[0] or "net"
        sim, table, source = "sumo", {"network": str(net_path), "random_demand": True}, net_path
    else:
        name, sim, table, source = load_scenario(name_or_path)
        if net is not None:
            if sim != "sumo":
                raise TpsimError(f"{source}: --net works with SUMO scenarios only (this one is {sim})")
            table["network"] = str(net)
    if sim == "sumo":
        from tpsim.simulators import sumo as backend
    else:
        from tpsim.simulators import highway as backend  # type: ignore[no-redef]
    return backend.generate(
        table, name=name, source=source, duration=duration, density=float(density), seed=seed,
        out=out, overwrite=overwrite, progress=progress, pedestrians=float(pedestrians), bicycles=float(bicycles),
    )
