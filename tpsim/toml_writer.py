"""TOML out: a table of scalars, lists and nested tables as TOML text (tpsim's only TOML writer).

Python reads TOML but does not write it; ``tpsim.config`` reads and checks, this module
writes resolved configs, sweep settings and behaviour overlays back.
"""

from __future__ import annotations

import math
from typing import Any

from tpsim.errors import TpsimError


def _toml_value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if hasattr(v, "item") and not isinstance(v, list | tuple | dict | str):  # numpy scalars
        v = v.item()
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not math.isfinite(v):
            raise TpsimError(f"cannot write the non-finite number {v!r} to TOML")
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    if isinstance(v, list | tuple):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TpsimError(f"cannot write {type(v).__name__} {v!r} to TOML")


def to_toml(
    table: dict[str, Any], *, header: str = "", sort: bool = False, _prefix: str = ""
) -> str:
    """A table of scalars, lists and nested tables as TOML text; ``None`` values are left out.

    Keys keep their order (sorted with ``sort``); nested tables become ``[a.b]`` sections.
    ``header`` lines are written first as ``# ...`` comments. Reading the text back
    (``tpsim.config.load_toml``) gives ``table`` (minus the ``None`` values).
    """
    items = [(k, v) for k, v in (sorted(table.items()) if sort else table.items()) if v is not None]
    lines = [f"{k} = {_toml_value(v)}" for k, v in items if not isinstance(v, dict)]
    text = "\n".join(lines) + ("\n" if lines else "")
    for k, v in items:
        if isinstance(v, dict):
            name = f"{_prefix}{k}"
            sub = to_toml(v, sort=sort, _prefix=f"{name}.")
            scalars = any(x is not None and not isinstance(x, dict) for x in v.values()) or not v
            text += ("\n" if text else "") + (f"[{name}]\n" if scalars else "") + sub
    if header:
        text = "".join(f"# {line}\n" for line in header.splitlines()) + text
    return text
