"""The one config module: TOML in, merge over defaults, checked types and ranges, TOML out.

Every configuration in tpsim (SUMO and highway-env scenarios, sweeps, gym envs) goes through
here, so they all behave alike:

- ``load_toml(path)``: strict TOML; a syntax error names the file and line.
- ``from_table(cls, table, source)``: a frozen dataclass from a table. Missing keys take the
  defaults, unknown keys are refused naming them, every value is type-checked, and every
  number is range-checked through its ``Range`` (``Annotated[float, Range(0, 1e4)]``): a
  numeric field without a ``Range`` is a programming error, so no number is unbounded.
- ``merge(defaults, user, source, ranges=...)``: the same for a plain dict config (highway-env's
  ``default_config()`` style): unknown keys refused, kinds checked against the default's, every
  number (nested in tables and lists too) finite and inside its ``Range`` (``DEFAULT_RANGE`` for
  keys without one of their own).
- ``to_table(obj)``: the resolved config as a plain table, which ``tpsim.toml_writer.to_toml``
  writes as TOML text (the only writer).

Errors are ``TpsimError("SOURCE: key: what is wrong")``. NaN and infinities never pass: TOML
has ``nan``/``inf`` literals, and a ``Range`` refuses them before any bound is compared.
"""

from __future__ import annotations

import dataclasses
import math
import os
import tomllib
import types
import typing
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tpsim.errors import TpsimError
from tpsim.toml_lines import (  # noqa: F401 (re-exported: where a key's line is)
    at_line,
    key_line,
    key_lines,
    line_of,
    with_line,
)

# ---------------------------------------------------------------------------- numbers


@dataclass(frozen=True)
class Range:
    """Finite bounds of a number: ``lo <= x <= hi`` (``lo < x`` with ``lo_open``, ``x < hi`` with
    ``hi_open``).

    Used as ``Annotated[float, Range(0, 100, lo_open=True)]`` on dataclass fields or as the
    value of ``merge``'s ``ranges``. NaN and infinities are always refused (a knob that can be
    unlimited is ``Annotated[float, Range(...)] | None``, ``None`` meaning unlimited).
    """

    lo: float
    hi: float
    lo_open: bool = False
    hi_open: bool = False

    def describe(self) -> str:
        """``(0, 100]``-style text of the interval."""
        lo = "(" if self.lo_open else "["
        hi = ")" if self.hi_open else "]"
        return f"{lo}{_fmt(self.lo)}, {_fmt(self.hi)}{hi}"

    def check(self, value: int | float, where: str) -> None:
        """Raise ``TpsimError("WHERE: ...")`` unless ``value`` is finite and inside the bounds."""
        if not math.isfinite(value):
            raise TpsimError(
                f"{where}: must be a finite number in {self.describe()}, not {value!r}"
            )
        if (
            value > self.hi
            or value < self.lo
            or (self.lo_open and value == self.lo)
            or (self.hi_open and value == self.hi)
        ):
            raise TpsimError(f"{where}: must be in {self.describe()}, not {value!r}")


def _fmt(x: float) -> str:
    return str(int(x)) if float(x).is_integer() and abs(x) < 1e15 else f"{x:g}"


# any number a config holds, when nothing more specific is known: finite and not absurd
DEFAULT_RANGE = Range(-1e9, 1e9)


def check_number(
    value: Any, where: str, rng: Range = DEFAULT_RANGE, *, integer: bool = False
) -> int | float:
    """``value`` as a number inside ``rng`` (an int when ``integer``; ints are accepted as
    floats)."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise TpsimError(
            f"{where}: expected {'an integer' if integer else 'a number'}, found {value!r}"
        )
    if integer and not isinstance(value, int):
        raise TpsimError(f"{where}: expected an integer, found {value!r}")
    rng.check(value, where)
    return value if integer else float(value)


def split_numbers(
    text: str, where: str, rng: Range = DEFAULT_RANGE, *, integer: bool = False
) -> list[int | float]:
    """``"0.5,1,2"`` as numbers, each inside ``rng``; an empty item (``"0.5,,1"``), a word or a
    number out of range raises ``TpsimError("WHERE ...")`` (``WHERE[i]`` for the item)."""
    items = [v.strip() for v in text.split(",")]
    if not text.strip() or any(not v for v in items):
        raise TpsimError(
            f"{where}: {text!r} is not a comma-separated list of numbers (an empty item)"
        )
    out: list[int | float] = []
    for i, v in enumerate(items):
        try:
            x: int | float = int(v) if integer else float(v)
        except ValueError:
            raise TpsimError(
                f"{where}: {text!r} is not a comma-separated list of numbers ({v!r})"
            ) from None
        out.append(check_number(x, f"{where}[{i}]", rng, integer=integer))
    return out


# ---------------------------------------------------------------------------- TOML in


def load_toml(path: str | os.PathLike[str]) -> dict[str, Any]:
    """Parse a TOML file; a syntax error names the file and line (``FILE: ... (at line L,
    ...)``)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise TpsimError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise TpsimError(f"{path}: is a folder, not a TOML file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise TpsimError(f"{path}: cannot read: {exc}") from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise TpsimError(f"{path}: invalid TOML: {exc}") from None


# ---------------------------------------------------------------------------- dataclass configs

_NUMERIC = (int, float)


def _check_value(value: Any, hint: Any, source: str, key: str, rng: Range | None = None) -> Any:
    where = f"{source}: {key}"
    origin = typing.get_origin(hint)
    if origin is typing.Annotated:
        base, *extra = typing.get_args(hint)
        ranges = [e for e in extra if isinstance(e, Range)]
        return _check_value(value, base, source, key, ranges[0] if ranges else rng)
    if origin in (types.UnionType, typing.Union):
        options = [o for o in typing.get_args(hint) if o is not type(None)]
        if value is None:
            if len(options) < len(typing.get_args(hint)):
                return None
            raise TpsimError(f"{where}: a value is required, found nothing")
        # the options of the value's own kind first: their error is the one that explains
        options.sort(key=lambda o: not _kind_matches(value, o))
        errors = []
        for option in options:
            try:
                return _check_value(value, option, source, key, rng)
            except TpsimError as exc:
                errors.append(str(exc))
        raise TpsimError(errors[0] if errors else f"{where}: unexpected value {value!r}")
    if origin is typing.Literal:
        allowed = typing.get_args(hint)
        if value not in allowed or isinstance(value, bool) != isinstance(allowed[0], bool):
            raise TpsimError(
                f"{where}: must be one of {', '.join(map(str, allowed))}, not {value!r}"
            )
        return value
    if isinstance(hint, type) and dataclasses.is_dataclass(hint):
        if isinstance(value, hint):  # built in code: check its fields where it is
            check_in_place(value, source, f"{key}.")
            return value
        return from_table(hint, value, source, f"{key}.")
    if origin is dict:
        _, vhint = typing.get_args(hint)
        if not isinstance(value, dict):
            raise TpsimError(f"{where}: expected a table, found {value!r}")
        return {str(k): _check_value(v, vhint, source, f"{key}.{k}", rng) for k, v in value.items()}
    if origin in (list, tuple):
        if not isinstance(value, list | tuple):
            raise TpsimError(f"{where}: expected a list, found {value!r}")
        args = typing.get_args(hint)
        if origin is tuple and args and args[-1] is not Ellipsis:
            if len(value) != len(args):
                raise TpsimError(f"{where}: expected {len(args)} items, found {len(value)}")
            return tuple(
                _check_value(v, a, source, f"{key}[{i}]", rng)
                for i, (v, a) in enumerate(zip(value, args, strict=True))
            )
        item = args[0] if args else Any
        out = [_check_value(v, item, source, f"{key}[{i}]", rng) for i, v in enumerate(value)]
        return tuple(out) if origin is tuple else out
    if hint in _NUMERIC:
        if rng is None:  # a programming error: every number in a config must be bounded
            raise TypeError(f"{where}: numeric config field without a Range")
        return check_number(value, where, rng, integer=hint is int)
    expected = {bool: "true or false", str: "a string"}.get(hint)
    if expected is None:
        return value
    if not isinstance(value, hint):
        raise TpsimError(f"{where}: expected {expected}, found {value!r}")
    return value


def _kind_matches(value: Any, hint: Any) -> bool:
    """Whether ``value`` is of the kind ``hint`` describes (a table, a list, a number, a string)."""
    while typing.get_origin(hint) is typing.Annotated:
        hint = typing.get_args(hint)[0]
    origin = typing.get_origin(hint)
    if origin is typing.Literal:
        return value in typing.get_args(hint)
    if dataclasses.is_dataclass(hint) or origin is dict:
        return isinstance(value, dict)
    if origin in (list, tuple):
        return isinstance(value, list | tuple)
    if hint in _NUMERIC:
        return isinstance(value, int | float) and not isinstance(value, bool)
    return isinstance(hint, type) and isinstance(value, hint)


def from_table(cls: type, table: dict[str, Any], source: str, prefix: str = "") -> Any:
    """Build dataclass ``cls`` from a TOML table: missing keys take the defaults, unknown keys
    and wrongly typed or out-of-range values raise ``TpsimError("SOURCE: prefix.key: ...")``.

    ``source`` names the file in messages; ``prefix`` is the key path of ``table`` (``"demand."``).
    A ``check(source)`` method on ``cls``, if any, validates the values together afterwards.
    """
    if not isinstance(table, dict):
        raise TpsimError(
            f"{source}: {prefix.rstrip('.') or 'top level'}: expected a table, found {table!r}"
        )
    hints = typing.get_type_hints(cls, include_extras=True)
    names = [f.name for f in dataclasses.fields(cls) if f.init]
    unknown = [k for k in table if k not in names]
    if unknown:
        raise TpsimError(
            f"{source}: {prefix}{unknown[0]}: unknown key (known: {', '.join(sorted(names))})"
        )
    kwargs = {k: _check_value(v, hints[k], source, f"{prefix}{k}") for k, v in table.items()}
    try:
        obj = cls(**kwargs)
    except TypeError as exc:  # a required key is missing
        raise TpsimError(f"{source}: {prefix.rstrip('.') or 'top level'}: {exc}") from None
    check = getattr(obj, "check", None)
    if callable(check):
        check(source)
    return obj


def check_fields(obj: Any, source: str, prefix: str = "") -> Any:
    """Re-check every field of a dataclass built in code (``replace(cfg, duration=x)``); returns
    it."""
    return from_table(type(obj), to_table(obj, keep_none=True), source, prefix)


def check_in_place(obj: Any, source: str, prefix: str = "") -> None:
    """Check every field of dataclass ``obj`` against its annotation and ``Range`` and store the
    checked value (ints of float fields become floats, lists of tuple fields tuples).

    For a config built in code from keyword arguments (``TrainConfig(lr=...)``): call it from
    ``__post_init__``; ``from_table`` would construct the class again.
    """
    hints = typing.get_type_hints(type(obj), include_extras=True)
    for f in dataclasses.fields(obj):
        if f.init:
            object.__setattr__(
                obj,
                f.name,
                _check_value(getattr(obj, f.name), hints[f.name], source, f"{prefix}{f.name}"),
            )


def to_table(obj: Any, *, keep_none: bool = False) -> dict[str, Any]:
    """The TOML table of a dataclass config (``None`` values left out unless ``keep_none``; tuples
    as lists)."""

    def conv(v: Any) -> Any:
        if dataclasses.is_dataclass(v):
            return to_table(v, keep_none=keep_none)
        if isinstance(v, dict):
            return {k: conv(x) for k, x in v.items()}
        if isinstance(v, list | tuple):
            return [conv(x) for x in v]
        return v

    return {
        f.name: conv(getattr(obj, f.name))
        for f in dataclasses.fields(obj)
        if keep_none or getattr(obj, f.name) is not None
    }


# ---------------------------------------------------------------------------- dict configs


def _same_kind(default: Any, value: Any) -> bool:
    if isinstance(default, bool) or isinstance(value, bool):
        return isinstance(default, bool) and isinstance(value, bool)
    if isinstance(default, int | float):
        return isinstance(value, int | float) and (
            isinstance(default, float) or isinstance(value, int)
        )
    return isinstance(value, type(default))


def _check_numbers(value: Any, where: str, rng: Range) -> None:
    """Every number in ``value`` (a scalar, list or table, nested) inside ``rng``."""
    if isinstance(value, bool):
        return
    if isinstance(value, int | float):
        rng.check(value, where)
    elif isinstance(value, list | tuple):
        for i, v in enumerate(value):
            _check_numbers(v, f"{where}[{i}]", rng)
    elif isinstance(value, dict):
        for k, v in value.items():
            _check_numbers(v, f"{where}.{k}", rng)


def merge(
    defaults: dict[str, Any],
    user: dict[str, Any],
    source: str,
    *,
    ranges: dict[str, Range] | None = None,
    closed: tuple[str, ...] = (),
    prefix: str = "",
) -> dict[str, Any]:
    """``user`` merged over a deep copy of ``defaults``; returns the merged dict.

    A key not in ``defaults`` is refused naming it; a value must be of its default's kind (an
    int where the default is a float is taken as a float; a ``None`` default takes anything).
    Sub-tables listed in ``closed`` (dotted paths) are merged key by key with the same checks;
    other sub-tables are updated with the user's keys unchecked (highway-env's own sub-configs).
    Every number must lie in the ``Range`` of its dotted key or of the nearest table above it
    in ``ranges`` (for a list, each of its numbers), else in ``DEFAULT_RANGE``.
    """
    ranges = ranges or {}
    out = deep_copy(defaults)
    if not isinstance(user, dict):
        raise TpsimError(
            f"{source}: {prefix.rstrip('.') or 'top level'}: expected a table, found {user!r}"
        )
    for key, value in user.items():
        full = f"{prefix}{key}"
        if key not in out:
            raise TpsimError(f"{source}: {full}: unknown key (known: {', '.join(sorted(out))})")
        default = out[key]
        if isinstance(default, dict):
            if not isinstance(value, dict):
                raise TpsimError(f"{source}: {full}: expected a table, found {value!r}")
            if full in closed:
                out[key] = merge(
                    default, value, source, ranges=ranges, closed=closed, prefix=f"{full}."
                )
                continue
            _check_numbers(value, f"{source}: {full}", _range_of(full, ranges))
            out[key] = {**default, **deep_copy(value)}
            continue
        if default is not None and not _same_kind(default, value):
            raise TpsimError(
                f"{source}: {full}: expected {type(default).__name__}, found "
                f"{type(value).__name__} ({value!r})"
            )
        _check_numbers(value, f"{source}: {full}", _range_of(full, ranges))
        out[key] = (
            float(value)
            if isinstance(default, float) and not isinstance(value, bool)
            else deep_copy(value)
        )
    return out


def _range_of(key: str, ranges: dict[str, Range]) -> Range:
    while True:
        if key in ranges:
            return ranges[key]
        if "." not in key:
            return DEFAULT_RANGE
        key = key.rsplit(".", 1)[0]


def deep_copy(value: Any) -> Any:
    """A copy of nested dicts and lists (scalars shared)."""
    if isinstance(value, dict):
        return {k: deep_copy(v) for k, v in value.items()}
    if isinstance(value, list):
        return [deep_copy(v) for v in value]
    return value


def merge_tables(base: dict[str, Any], over: dict[str, Any]) -> dict[str, Any]:
    """``over`` merged into a deep copy of ``base`` key by key, tables recursively (an overlay:
    ``{"vtypes": {"car": {"sigma": 0.3}}}`` changes that one value and keeps the rest)."""
    out = deep_copy(base)
    for key, value in over.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merge_tables(out[key], value)
        else:
            out[key] = deep_copy(value)
    return out


# ---------------------------------------------------------------------------- lines of keys
