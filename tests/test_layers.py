"""The package's import graph: layers import downward only, and nothing imports in a circle.

Every ``import`` statement counts, module-level or inside a function (a lazy import still
ties the two modules together). Edges to the root package ``tpsim`` (``__version__``) are left
out: every submodule runs it first anyway.
"""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1] / "tpsim"
# lower rank = lower layer; the top layer's packages may import each other
RANK = {
    "errors": 0,
    "config": 0,
    "toml_writer": 0,
    "toml_lines": 0,
    "resources": 0,
    "format": 1,
    "observation": 2,
    "simulators": 3,
    "datasets": 4,
    "models": 5,
    "metrics": 6,
    "viz": 7,
}
TOP = 8


def _modules() -> dict[str, Path]:
    out = {}
    for f in ROOT.rglob("*.py"):
        parts = f.relative_to(ROOT.parent).with_suffix("").parts
        out[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = f
    return out


def _graph() -> dict[str, set[str]]:
    mods = _modules()
    graph: dict[str, set[str]] = {m: set() for m in mods}
    for m, f in mods.items():
        for node in ast.walk(ast.parse(f.read_text(encoding="utf-8"))):
            targets: list[str] = []
            if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("tpsim"):
                subs = [f"{node.module}.{a.name}" for a in node.names]
                targets = [t for t in subs if t in mods] + (
                    [node.module] if any(t not in mods for t in subs) else []
                )
            elif isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            graph[m] |= {t for t in targets if t in mods and t not in (m, "tpsim")}
    return graph


def _rank(module: str) -> int:
    parts = module.split(".")
    return RANK.get(parts[1], TOP) if len(parts) > 1 else TOP


def test_layers_import_downward_only() -> None:
    wrong = sorted(
        f"{m} -> {t}"
        for m, targets in _graph().items()
        for t in targets
        if _rank(t) > _rank(m) and _rank(m) < TOP
    )
    assert wrong == []


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Every circle a depth-first walk meets, as ``[a, b, ..., a]``."""
    state: dict[str, int] = {}  # 1 on the current path, 2 done
    cycles: list[list[str]] = []

    def visit(m: str, path: list[str]) -> None:
        state[m] = 1
        for t in sorted(graph[m]):
            if state.get(t) == 1:
                cycles.append([*path[path.index(t) :], t])
            elif t not in state:
                visit(t, [*path, t])
        state[m] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m, [m])
    return cycles


def test_no_import_cycles() -> None:
    assert _cycles(_graph()) == []


def test_the_cycle_check_can_fail() -> None:
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c", "a"]]
    assert _cycles({"a": {"b"}, "b": set()}) == []
