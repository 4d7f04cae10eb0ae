"""Sweep cells: one (scenario, density, seed) each, generated once and cached on disk.

A cell's folder ``<out>/cells/<scenario>_d<density>_s<seed>/`` is the generator's output
(``<scenario>_<k>_frame.txt`` + ``metadata.json``) plus ``cell.json``, the cell's cache key.
It is built in a hidden ``.<name>.*.partial`` sibling and renamed into place only when
complete, so an interrupted sweep leaves at worst a partial folder, which the next run deletes
and regenerates, and never a folder that looks complete but is not.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import shutil
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tpsim import __version__
from tpsim.errors import TpsimError

CELL_FILE = "cell.json"
PARTIAL_SUFFIX = ".partial"

# generate(cell, out) writes the cell's data into the folder ``out`` (which must not exist yet).
Generator = Callable[["Cell", Path], Any]


@dataclass(frozen=True)
class Cell:
    """One point of the sweep grid."""

    scenario: str  # scenario name or TOML path, as given to generate_scenario
    density: float  # traffic density multiplier
    seed: int
    duration: float | None  # [s] simulated; None = the scenario's own

    @property
    def label(self) -> str:
        """The scenario's short name (a path's file stem)."""
        return scenario_label(self.scenario)

    @property
    def name(self) -> str:
        """The cell's folder name, ``<scenario>_d<density>_s<seed>``."""
        return f"{self.label}_d{self.density:g}_s{self.seed}"

    def key(self) -> dict[str, Any]:
        """Everything the cell's data depends on; a cached folder is reused only on an exact match."""
        return {
            "scenario": self.scenario,
            "scenario_sha256": scenario_fingerprint(self.scenario),
            "density": self.density,
            "seed": self.seed,
            "duration": self.duration,
            "tpsim_version": __version__,
            "generator_sha256": generator_fingerprint(),
        }


def scenario_label(spec: str) -> str:
    """``crossroad`` for ``crossroad``, ``scenarios/crossroad.toml`` or ``/x/crossroad.toml``."""
    p = Path(spec)
    return p.stem if p.suffix == ".toml" else p.name


def scenario_fingerprint(spec: str) -> str | None:
    """SHA-256 of the scenario's TOML file (found as ``generate_scenario`` finds it), None if none.

    Editing a scenario file changes the key, so its cached cells are regenerated.
    """
    from tpsim.simulators.scenario import find_scenario

    try:
        return hashlib.sha256(find_scenario(spec).read_bytes()).hexdigest()
    except TpsimError:
        return None  # not a scenario file (a test's own generator): the name alone is the key


@functools.cache
def generator_fingerprint() -> str:
    """SHA-256 over the simulator code (``tpsim/simulators/**/*.py``, ``tpsim/config.py``) and the
    simulators' versions.

    A change to a generator, or a SUMO / highway-env upgrade, invalidates every cached cell:
    cached data must be what the current code would write.
    """
    from importlib.metadata import PackageNotFoundError, version

    package = Path(__file__).resolve().parents[1]
    h = hashlib.sha256()
    for f in [package / "config.py", *sorted((package / "simulators").rglob("*.py"))]:
        h.update(f.relative_to(package).as_posix().encode() + b"\0" + f.read_bytes() + b"\0")
    for dist in ("eclipse-sumo", "highway-env"):
        try:
            h.update(f"{dist}={version(dist)}\0".encode())
        except PackageNotFoundError:
            h.update(f"{dist}=none\0".encode())
    return h.hexdigest()


def generate_with_scenarios(cell: Cell, out: Path) -> Path:
    """The default generator: ``tpsim.simulators.scenario.generate_scenario`` (SUMO or highway-env)."""
    from tpsim.simulators.scenario import generate_scenario

    return generate_scenario(
        cell.scenario, duration=cell.duration, density=cell.density, seed=cell.seed, out=out, progress=False
    )


def cached_cell(folder: Path, cell: Cell) -> bool:
    """Whether ``folder`` holds complete data for exactly ``cell``."""
    try:
        key = json.loads((folder / CELL_FILE).read_text(encoding="utf-8"))
        meta = json.loads((folder / "metadata.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return False
    if key != cell.key():
        return False
    # The generator's own record must agree too (a hand-edited or foreign folder is not trusted).
    for field in ("density", "seed"):
        if field in meta and meta[field] != getattr(cell, field):
            return False
    if cell.duration is not None and meta.get("duration_s") != cell.duration:  # [s] (base.common_metadata)
        return False
    files = meta.get("files")
    return isinstance(files, list) and bool(files) and all((folder / f).is_file() for f in files)


def ensure_cell(cell: Cell, cells_dir: Path, generate: Generator | None = None) -> tuple[Path, bool]:
    """The folder of ``cell`` under ``cells_dir``, generating it unless cached; returns (folder, reused).

    Partial folders this cell left behind (an interrupted run) are deleted first; a stale
    folder (a different key) is replaced only once the new data is complete.
    """
    generate = generate or generate_with_scenarios
    cells_dir.mkdir(parents=True, exist_ok=True)
    final = cells_dir / cell.name
    if cached_cell(final, cell):
        return final, True
    for stale in cells_dir.glob(f".{cell.name}.*{PARTIAL_SUFFIX}"):
        shutil.rmtree(stale)
    work = Path(tempfile.mkdtemp(dir=cells_dir, prefix=f".{cell.name}.", suffix=PARTIAL_SUFFIX))
    try:
        data = work / cell.name
        generate(cell, data)
        if not (data / "metadata.json").is_file():
            raise TpsimError(f"{cell.name}: the generator wrote no metadata.json into {data}")
        (data / CELL_FILE).write_text(json.dumps(cell.key(), indent=2, sort_keys=True) + "\n", encoding="utf-8")
        if not cached_cell(data, cell):
            raise TpsimError(f"{cell.name}: generated data does not match the cell (see {data}/metadata.json)")
        if final.exists():
            old = work / f"{cell.name}.old"
            os.replace(final, old)
        os.replace(data, final)
    except BaseException:
        # An exception is not an interruption: clean up. A kill leaves `work`, removed next run.
        shutil.rmtree(work, ignore_errors=True)
        raise
    shutil.rmtree(work, ignore_errors=True)
    return final, False
