"""The documentation: the README stays a front door, the site's pages exist, and the generated
command pages cover exactly the commands the CLI has (`make docs` builds the site with --strict)."""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _hooks():
    spec = importlib.util.spec_from_file_location("tpsim_docs_hooks", ROOT / "docs" / "_hooks.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_the_readme_is_a_front_door() -> None:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    assert len(text.splitlines()) <= 200
    assert "make demo" in text and "make test" in text


def test_every_page_in_the_nav_exists() -> None:
    nav = (ROOT / "mkdocs.yml").read_text(encoding="utf-8").split("\nnav:\n", 1)[1]
    pages = re.findall(r":\s+(\S+\.md)\s*$", nav, flags=re.M)
    assert pages and [p for p in pages if not (ROOT / "docs" / p).is_file()] == []


def test_the_command_pages_are_the_commands_of_the_cli() -> None:
    import typer.main

    from tpsim.cli.main import app

    hooks = _hooks()
    listed = [name for name, _ in hooks.commands(hooks._help())]
    assert sorted(listed) == sorted(typer.main.get_command(app).commands)
    page = hooks.command_page("validate")
    assert page.startswith("# tpsim validate") and "Usage: tpsim validate" in page


def test_the_command_list_is_read_from_help_text() -> None:
    text = (
        "Usage: tpsim [OPTIONS]\n\nCommands:\n  generate   Simulate a scenario and\n           "
        "  write files.\n  sweep      Run cells.\n\n"
    )
    assert _hooks().commands(text) == [
        ("generate", "Simulate a scenario and write files."),
        ("sweep", "Run cells."),
    ]


def test_a_command_page_carries_the_full_summary() -> None:
    text = (
        "Usage: tpsim generate [OPTIONS]\n\n  Simulate a scenario and write one\n  file per "
        "minute.\n\nOptions:\n  --seed <int>\n"
    )
    assert _hooks().description(text) == "Simulate a scenario and write one file per minute."
