from __future__ import annotations

import math

import pytest

from tpsim.errors import TpsimError
from tpsim.metrics.query import Clause, matches, parse_where

FIELDS = ["ade", "fde", "ade_cv-window", "speed"]


def test_parse_and_match() -> None:
    q = parse_where("ade > 3 and speed<=1e-1", FIELDS)
    assert q == (Clause("ade", ">", 3.0), Clause("speed", "<=", 0.1))
    assert matches(q, {"ade": 3.5, "speed": 0.05})
    assert not matches(q, {"ade": 3.0, "speed": 0.05})
    assert not matches(q, {"ade": 9.0, "speed": math.nan})  # missing never matches
    assert parse_where("ade_cv-window != -2.5", FIELDS) == (Clause("ade_cv-window", "!=", -2.5),)


@pytest.mark.parametrize(
    ("query", "message"),
    [
        ("ade >", "incomplete comparison"),
        ("ade > x", "expected a number at column 7"),
        ("foo > 1", "unknown field 'foo' (known: ade, fde"),
        ("ade > 1 or fde < 2", "expected 'and' at column 9"),
        ("ade ! 3", "unexpected '! 3' at column 5"),
        ("", "empty query"),
        ("__import__('os').system('true') > 1", "unexpected"),
        ("ade > 1 and", "incomplete comparison"),
        ("3 < ade", "expected a field name at column 1"),
    ],
)
def test_bad_queries_say_where(query: str, message: str) -> None:
    with pytest.raises(TpsimError, match=message.replace("(", r"\(").replace(")", r"\)")):
        parse_where(query, FIELDS)
