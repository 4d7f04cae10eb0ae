"""Where in a TOML file a key is set, so that a config error names ``FILE:LINE``.

Plain scanners for the files tpsim reads and writes (``[a.b]`` headers, ``key = value`` and dotted
``a.b = value`` lines, comments), used by ``tpsim.config`` and the overlay reader. ``key_line``
and ``at_line`` look one key up in a file's text; ``key_lines``, ``line_of`` and ``with_line`` map
every key once, for readers that report many.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

from tpsim.errors import TpsimError


def key_line(text: str, key: str) -> int | None:
    """The 1-based line of TOML ``text`` that sets dotted ``key`` (``vehicle.sigma_along``,
    ``speeds[2]``), or of the nearest table or key above it that does (an inline table, a
    ``[section]`` header); None when no line does. Plain ``key = value`` lines and
    ``[table]`` / ``[[array]]`` headers are recognised, which is how config files are written."""
    want = re.sub(r"\[\d+\]", "", key).split(".")
    best, best_len, table = None, 0, []
    for no, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        header = re.fullmatch(r"\[\[?\s*([^\]]+?)\s*\]\]?\s*(#.*)?", line)
        if header:
            table = [p.strip().strip('"') for p in header.group(1).split(".")]
            path = table
        else:
            m = re.match(r"([A-Za-z0-9_\-.\" ]+?)\s*=", line)
            if not m:
                continue
            path = [*table, *(p.strip().strip('"') for p in m.group(1).split("."))]
        if len(path) > best_len and want[: len(path)] == path:
            best, best_len = no, len(path)
    return best


def at_line(exc: TpsimError, path: str | os.PathLike[str]) -> TpsimError:
    """``exc`` (``"PATH: key: what"``) as ``"PATH:LINE: key: what"`` when ``key``'s line in the
    TOML file ``path`` is found (``key_line``), else ``exc`` itself."""
    msg, prefix = str(exc), f"{path}: "
    if not msg.startswith(prefix):
        return exc
    rest = msg[len(prefix) :]
    key = rest.split(":", 1)[0].split(" ", 1)[0]
    try:
        line = key_line(Path(path).read_text(encoding="utf-8"), key)
    except (OSError, UnicodeDecodeError):
        return exc
    return TpsimError(f"{path}:{line}: {rest}") if line is not None else exc


def _header_path(text: str) -> list[str]:
    return [p.strip().strip('"').strip("'") for p in text.split(".")]


def key_lines(text: str) -> dict[str, int]:
    """Dotted key path -> 1-based line of the TOML ``text`` where it is set (or its table opens).

    A plain scanner for the files tpsim reads and writes (``[a.b]`` headers, ``key = value`` and
    dotted ``a.b = value`` lines, comments); keys inside multi-line values or inline tables map
    to the line their outer key starts on. Used to point an error at ``FILE:LINE``.
    """
    lines: dict[str, int] = {}
    table: list[str] = []
    for no, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        if line.startswith("["):
            name = line.strip("[]").split("#")[0].strip().strip("[]")
            table = _header_path(name)
            for i in range(1, len(table) + 1):
                lines.setdefault(".".join(table[:i]), no)
            continue
        key, eq, _ = line.partition("=")
        if not eq or not key.strip() or key.strip()[0] in "\"'[{0123456789-+":
            continue  # a continuation of a multi-line value
        path = [*table, *_header_path(key.strip())]
        for i in range(len(table) + 1, len(path) + 1):
            lines.setdefault(".".join(path[:i]), no)
    return lines


def line_of(lines: dict[str, int], key: str) -> int | None:
    """The line of ``key`` (``vtypes.car.sigma``, ``desired_speed.car[1]``) or of the nearest
    table above it that ``lines`` (``key_lines``) knows; None when neither is there."""
    key = key.split("[")[0]
    while key:
        if key in lines:
            return lines[key]
        key = key.rpartition(".")[0]
    return None


def with_line(exc: TpsimError, source: str, lines: dict[str, int]) -> TpsimError:
    """``exc`` (``"SOURCE: key: what"``) as ``"SOURCE:LINE: key: what"`` when its key is found in
    ``lines``; unchanged otherwise."""
    text = str(exc)
    head = f"{source}: "
    if not text.startswith(head):
        return exc
    rest = text[len(head) :]
    key = rest.split(":", 1)[0].split(" ", 1)[0]
    line = line_of(lines, key)
    return exc if line is None else TpsimError(f"{source}:{line}: {rest}")
