"""Packaging and tooling: what the wheel ships, what the code imports, what make runs."""

from __future__ import annotations

import ast
import re
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
# import name -> distribution name, where they differ
DIST = {
    "yaml": "pyyaml",
    "sumo": "eclipse-sumo",
    "highway_env": "highway-env",
    "stable_baselines3": "stable-baselines3",
    "PIL": "pillow",
    "mpl_toolkits": "matplotlib",
    "sklearn": "scikit-learn",
}


def _imported_top_level() -> set[str]:
    names = set()
    for f in (ROOT / "tpsim").rglob("*.py"):
        for node in ast.walk(ast.parse(f.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                names |= {a.name.split(".")[0] for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                names.add(node.module.split(".")[0])
    return names - set(sys.stdlib_module_names) - {"tpsim"}


def test_every_import_of_the_package_is_declared() -> None:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    declared = {re.split(r"[<>=\[ ;]", d)[0].lower() for d in project["dependencies"]}
    optional = {
        re.split(r"[<>=\[ ;]", d)[0].lower()
        for ds in project["optional-dependencies"].values()
        for d in ds
    }
    missing = sorted(
        n
        for n in _imported_top_level()
        if DIST.get(n, n).replace("_", "-") not in declared | optional
    )
    assert missing == []
    assert "click" in declared  # tpsim.cli.main imports it: `pip install .` must bring it


def test_make_bench_runs_benchmarks_that_exist() -> None:
    text = (ROOT / "Makefile").read_text()
    names = re.search(r"^BENCHMARKS := (.+)$", text, re.M).group(1).split()
    assert names and all((ROOT / "benchmarks" / f"{n}.py").is_file() for n in names)
    assert not re.findall(r"-m benchmarks\.(?!\$)", text.replace("benchmarks.$$b", ""))


def test_the_shipped_data_is_found() -> None:
    from tpsim.resources import data_dir
    from tpsim.simulators.scenario import list_scenarios
    from tpsim.simulators.sumo.tools import known_networks

    assert {"crossroad", "hw-intersection"} <= set(list_scenarios())
    assert "crossroad" in known_networks()
    assert (data_dir("sumo_nets") / "crossroad.net.xml").is_file()
