"""Strict JSON: what tpsim writes parses with every JSON reader.

Python's ``json`` writes ``NaN`` and ``Infinity`` by default, which JSON does not have. Every tpsim
JSON writer goes through ``to_json``: a non-finite float becomes ``null`` (a metric that has no
value, e.g. a class absent from the data), numpy scalars and arrays become plain numbers and
lists, and ``allow_nan=False`` guarantees the rule holds.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path
from typing import Any

import numpy as np


def finite_or_none(obj: Any) -> Any:
    """``obj`` with every non-finite float replaced by None, numpy values made plain
    (recursively)."""
    if isinstance(obj, dict):
        return {k: finite_or_none(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [finite_or_none(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return finite_or_none(obj.tolist())
    if isinstance(obj, np.generic):
        obj = obj.item()
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def to_json(data: Any, indent: int | None = 2) -> str:
    """Strict JSON text of ``data`` (sorted keys, trailing newline); see the module docstring."""
    return json.dumps(finite_or_none(data), indent=indent, sort_keys=True, allow_nan=False) + "\n"


def write_json(path: str | os.PathLike[str], data: Any, indent: int | None = 2) -> Path:
    """Write ``to_json(data)`` to ``path`` atomically."""
    from tpsim.format.io import write_atomic

    path = Path(path)
    write_atomic(path, to_json(data, indent).encode())
    return path
