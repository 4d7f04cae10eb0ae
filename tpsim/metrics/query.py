"""``--where`` filters: a tiny comparison grammar, parsed without eval.

    query   := clause ("and" clause)*
    clause  := FIELD OP NUMBER
    OP      := "<" | "<=" | ">" | ">=" | "==" | "!="

FIELD is a column name of the case table (letters, digits, ``_ . -``); NUMBER a decimal or
scientific literal. A row with a missing value (None / NaN) in a compared field never matches.
"""

from __future__ import annotations

import math
import operator
import re
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from tpsim.errors import TpsimError

_OPS: dict[str, Callable[[float, float], bool]] = {
    "<=": operator.le,
    ">=": operator.ge,
    "==": operator.eq,
    "!=": operator.ne,
    "<": operator.lt,
    ">": operator.gt,
}
_TOKEN = re.compile(
    r"\s*(?:(?P<op><=|>=|==|!=|<|>)|(?P<num>[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?(?![\w.-]))"
    r"|(?P<word>[A-Za-z_][\w.-]*))"
)


@dataclass(frozen=True)
class Clause:
    """``field op value``."""

    field: str
    op: str
    value: float

    def holds(self, row: Mapping[str, Any]) -> bool:
        """Whether ``row[field] op value`` (False where the value is missing)."""
        v = row.get(self.field)
        if v is None or (isinstance(v, float) and math.isnan(v)):
            return False
        return _OPS[self.op](float(v), self.value)


def _tokens(text: str) -> list[tuple[str, str, int]]:
    out, pos = [], 0
    while pos < len(text):
        if text[pos:].strip() == "":
            break
        m = _TOKEN.match(text, pos)
        if m is None or m.end() == pos:
            col = pos + len(text[pos:]) - len(text[pos:].lstrip()) + 1
            raise TpsimError(
                f"--where: unexpected {text[col - 1 : col + 9]!r} at column {col} of {text!r}"
            )
        kind = m.lastgroup or ""
        out.append((kind, m.group(kind), m.start(kind) + 1))
        pos = m.end()
    return out


def parse_where(text: str, fields: Iterable[str]) -> tuple[Clause, ...]:
    """The clauses of ``text``; errors name the column and, for an unknown field, the known ones."""
    known = list(fields)
    toks = _tokens(text)
    if not toks:
        raise TpsimError('--where: empty query (example: "ade > 3 and speed < 1")')
    clauses, i = [], 0
    while True:
        if i + 3 > len(toks):
            raise TpsimError(
                f"--where: incomplete comparison at the end of {text!r} (expected FIELD OP NUMBER)"
            )
        (k1, field, c1), (k2, op, c2), (k3, num, c3) = toks[i : i + 3]
        if k1 != "word" or field == "and":
            raise TpsimError(f"--where: expected a field name at column {c1} of {text!r}")
        if field not in known:
            raise TpsimError(f"--where: unknown field {field!r} (known: {', '.join(known)})")
        if k2 != "op":
            raise TpsimError(f"--where: expected one of < <= > >= == != at column {c2} of {text!r}")
        if k3 != "num":
            raise TpsimError(f"--where: expected a number at column {c3} of {text!r}")
        clauses.append(Clause(field, op, float(num)))
        i += 3
        if i == len(toks):
            return tuple(clauses)
        kind, word, col = toks[i]
        if kind != "word" or word != "and":
            raise TpsimError(f"--where: expected 'and' at column {col} of {text!r}")
        i += 1


def matches(clauses: Iterable[Clause], row: Mapping[str, Any]) -> bool:
    """Whether every clause holds for ``row``."""
    return all(c.holds(row) for c in clauses)
