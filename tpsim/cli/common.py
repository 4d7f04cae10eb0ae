"""Pieces several commands share: data location defaults, result writing, tables."""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

from tpsim.datasets.splits import default_data, require_data

__all__ = ["default_data", "print_table", "require_data", "slug", "write_result"]


def slug(text: str) -> str:
    """A file-name-safe version of ``text``."""
    return re.sub(r"[^A-Za-z0-9_.-]+", "-", text).strip("-") or "run"


def write_result(out_dir: Path, name: str, data: dict[str, Any], markdown: str) -> tuple[Path, Path]:
    """Write ``<out_dir>/<name>.json`` and ``.md`` atomically."""
    from tpsim.format.io import write_atomic

    out_dir.mkdir(parents=True, exist_ok=True)
    j, m = out_dir / f"{name}.json", out_dir / f"{name}.md"
    write_atomic(j, (json.dumps(data, indent=2, sort_keys=True) + "\n").encode())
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
