"""Pieces several commands share: data location defaults, result writing, tables."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

from tpsim.datasets.splits import default_data, require_data
from tpsim.errors import TpsimError

__all__ = [
    "check_results_folder",
    "default_data",
    "file_name",
    "prediction_targets",
    "print_table",
    "require_data",
    "slug",
    "write_result",
]

# files that mark a folder as another command's output: evaluate's results never go there
OTHER_OUTPUTS = ("metadata.json", "config.json", "cell.json", "sweep.toml", "cases.csv")


def slug(text: str) -> str:
    """A file-name-safe version of ``text``."""
    return re.sub(r"[^A-Za-z0-9_.-]+", "-", text).strip("-") or "run"


def file_name(name: str, option: str = "--name") -> str:
    """``name`` if it is a plain file name (no folder part, not hidden, not ``.``/``..``), else a
    TpsimError."""
    if (
        not name
        or name in (".", "..")
        or name.startswith(".")
        or "/" in name
        or "\\" in name
        or "\0" in name
    ):
        raise TpsimError(
            f"{option} {name!r}: must be a file name, without a folder (use --out for the folder)"
        )
    return name


def is_results_folder(folder: Path) -> bool:
    """Whether ``folder`` is empty or holds results: a ``<name>.json`` beside its ``<name>.md``
    (what ``write_result`` writes), and none of the files that mark another command's output."""
    names = {p.name for p in folder.iterdir()}
    if not names:
        return True
    if names & set(OTHER_OUTPUTS):
        return False
    return any(n.endswith(".json") and n.removesuffix(".json") + ".md" in names for n in names)


def check_results_folder(out_dir: Path, names: list[str], option: str = "--out") -> Path:
    """Refuse, before any work, a results folder ``write_result`` may not write ``names`` into;
    returns it.

    ``out_dir`` is new, empty, or a results folder (``is_results_folder``); a same-named result
    there is replaced (a rerun), anything else of that name is refused. A generate, train, sweep
    or inspect output, or any other folder, is refused as ``--out`` is elsewhere.
    """
    from tpsim.format.io import check_output_file, check_output_folder

    for name in names:
        file_name(name)
    folder = check_output_folder(
        out_dir,
        overwrite=True,
        marker=is_results_folder,
        option=option,
        expect="no <name>.json beside its <name>.md",
    )
    for name in names:
        for suffix in (".json", ".md"):
            check_output_file(folder / f"{name}{suffix}", overwrite=True, option=option)
    return folder


def prediction_targets(
    data: Path, files: list[Path], out: Path, *, overwrite: bool, option: str = "--out"
) -> tuple[list[Path], list[Path]]:
    """``(inputs, targets)``: where each input file's predictions go, checked before any work.

    One input file (``data`` a file) goes to ``out`` itself, unless ``out`` is a folder (or a new
    name without a suffix); a folder ``data`` needs a folder ``out``, with one ``<name>_pred.txt``
    per input file. Refused: two inputs that would write one file (``a.txt`` and ``a.txt.gz``), an
    output that is an input, a target that exists without ``overwrite``. Inputs that are themselves
    the targets of other inputs (an earlier run's results, when ``out`` is the data folder) are left
    out.
    """
    from tpsim.format.io import check_output_file
    from tpsim.format.outputs import same_path, write_through

    folder = write_through(out)
    if data.is_dir():
        if folder.is_file() or (not folder.is_dir() and out.name.endswith((".txt", ".gz"))):
            raise TpsimError(
                f"{out}: {option} must be a folder when --data is a folder (it gets one "
                "<name>_pred.txt "
                "per input file)"
            )
    elif not (folder.is_dir() or (not folder.exists() and out.suffix == "")):
        return files, [check_output_file(out, overwrite=overwrite, option=option, inputs=files)]

    def target(f: Path) -> Path:
        return out / f"{f.name.removesuffix('.gz').removesuffix('.txt')}_pred.txt"

    earlier = {g for g in files for f in files if f != g and same_path(g, target(f))}
    inputs = [f for f in files if f not in earlier]
    seen: dict[Path, Path] = {}
    for f in inputs:
        other = seen.setdefault(target(f), f)
        if other != f:
            raise TpsimError(f"{other} and {f} would both write {target(f)}; rename one of them")
    return inputs, [
        check_output_file(target(f), overwrite=overwrite, option=option, inputs=inputs)
        for f in inputs
    ]


def write_result(
    out_dir: Path, name: str, data: dict[str, Any], markdown: str
) -> tuple[Path, Path]:
    """Write ``<out_dir>/<name>.json`` (strict JSON) and ``.md`` atomically; ``name`` is a file name
    only.

    Callers check ``out_dir`` with ``check_results_folder`` before their work.
    """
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
