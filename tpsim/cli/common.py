"""Pieces several commands share: data location defaults, result writing, tables."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

from tpsim.datasets.splits import default_data, require_data
from tpsim.errors import TpsimError

__all__ = ["default_data", "file_name", "print_table", "require_data", "slug", "write_result"]


def slug(text: str) -> str:
    """A file-name-safe version of ``text``."""
    return re.sub(r"[^A-Za-z0-9_.-]+", "-", text).strip("-") or "run"


def file_name(name: str, option: str = "--name") -> str:
    """``name`` if it is a plain file name (no folder part, not hidden, not ``.``/``..``), else a TpsimError."""
    if not name or name in (".", "..") or name.startswith(".") or "/" in name or "\\" in name or "\0" in name:
        raise TpsimError(f"{option} {name!r}: must be a file name, without a folder (use --out for the folder)")
    return name


def write_result(out_dir: Path, name: str, data: dict[str, Any], markdown: str) -> tuple[Path, Path]:
    """Write ``<out_dir>/<name>.json`` (strict JSON) and ``.md`` atomically; ``name`` is a file name only."""
    file_name(name)
    if out_dir.exists() and not out_dir.is_dir():
        raise TpsimError(f"{out_dir}: is a file, not a folder")
    from tpsim.format.io import write_atomic
    from tpsim.format.jsonio import to_json

    out_dir.mkdir(parents=True, exist_ok=True)
    j, m = out_dir / f"{name}.json", out_dir / f"{name}.md"
    write_atomic(j, to_json(data).encode())
    write_atomic(m, markdown.encode())
    return j, m


def print_table(title: str, header: list[str], rows: list[list[str]]) -> None:
    """A rich table on stdout."""
    from rich.console import Console
    from rich.markup import escape
    from rich.table import Table

    table = Table()
    for i, h in enumerate(header):
        table.add_column(escape(h), justify="left" if i == 0 else "right", no_wrap=True)
    for r in rows:
        table.add_row(*(escape(c) for c in r))
    console = Console(width=max(120, Console().width))
    console.print(escape(title), highlight=False)
    console.print(table)
