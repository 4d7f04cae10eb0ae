"""Sweep cells: one (scenario, density, observation, pedestrians, bicycles, seed) each, generated
once and cached on disk.

A cell's folder ``<out>/cells/<name>/`` (``Cell.name``) is the generator's output
(``<scenario>_<k>_frame.txt`` + ``metadata.json``) plus ``cell.json``: the cell's cache key and
the SHA-256 of every file, recorded when the cell was completed. A folder is reused only when its
key matches and every file still has its recorded checksum: a file cut short (even at a line
boundary), edited or missing makes the cell regenerate.
It is built in a hidden ``.<name>.*.partial`` sibling and renamed into place only when
complete, so an interrupted sweep leaves at worst a partial folder, which the next run deletes
and regenerates, and never a folder that looks complete but is not.
"""

from __future__ import annotations

import functools
import glob
import hashlib
import json
import os
import re
import shutil
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tpsim import __version__
from tpsim.errors import TpsimError
from tpsim.format.jsonio import write_json
from tpsim.format.outputs import temp_prefix, temp_stem
from tpsim.simulators.base import SIMULATORS

CELL_FILE = "cell.json"
GENERATOR_CODE = (
    "format",
    "simulators",
    "observation",
)  # sub-packages whose code a cell's data depends on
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
    observation: str = "none"  # observation model spec ("none": the simulator's exact tracks)
    pedestrians: float = 1.0  # pedestrian demand multiplier on top of density
    bicycles: float = 1.0  # bicycle demand multiplier on top of density

    @property
    def label(self) -> str:
        """The scenario's short name (a path's file stem)."""
        return scenario_label(self.scenario)

    @property
    def variant(self) -> str:
        """The axes besides scenario and density that differ from their defaults, e.g.
        ``"obs apollo*2, ped x2"`` ("" for a plain cell)."""
        parts = [f"obs {self.observation}"] if self.observation != "none" else []
        parts += [
            f"{k} x{v:g}"
            for k, v in (("ped", self.pedestrians), ("bic", self.bicycles))
            if v != 1.0
        ]
        return ", ".join(parts)

    @property
    def name(self) -> str:
        """The cell's folder name, ``<scenario>_d<density>[_o<obs>][_p<ped>][_b<bic>]_s<seed>``
        (the optional parts only where they differ from the defaults)."""
        parts = [f"{self.label}_d{self.density:g}"]
        if self.observation != "none":
            parts.append(f"o{observation_label(self.observation)}")
        parts += [
            f"{k}{v:g}" for k, v in (("p", self.pedestrians), ("b", self.bicycles)) if v != 1.0
        ]
        return "_".join([*parts, f"s{self.seed}"])

    def key(self) -> dict[str, Any]:
        """Everything the cell's data depends on; a cached folder is reused only on an exact match:
        the axes, the content of every file the scenario reads (``input_fingerprints``), the code
        that writes a cell and the libraries' versions (``generator_fingerprint``)."""
        return {
            "scenario": self.scenario,
            "scenario_sha256": scenario_fingerprint(self.scenario),
            "input_sha256": input_fingerprints(self),
            "density": self.density,
            "seed": self.seed,
            "duration": self.duration,
            "observation": self.observation,
            "observation_sha256": observation_fingerprint(self.observation),
            "pedestrians": self.pedestrians,
            "bicycles": self.bicycles,
            "tpsim_version": __version__,
            "generator_sha256": generator_fingerprint(),
        }


def scenario_label(spec: str) -> str:
    """``crossroad`` for ``crossroad``, ``scenarios/crossroad.toml`` or ``/x/crossroad.toml``."""
    p = Path(spec)
    return p.stem if p.suffix == ".toml" else p.name


def observation_label(spec: str) -> str:
    """A file-name-safe short form of an observation spec: ``apollo*2`` -> ``apollox2``,
    ``cfg/obs.toml`` -> ``obs-<6 hex digits of the path>`` (two files of one name in different
    folders give different cells)."""
    head, star, level = spec.rpartition("*")
    head, level = (head, level) if star else (spec, "")
    if head.endswith(".toml"):
        digest = hashlib.sha256(os.path.normpath(head).encode()).hexdigest()[:6]
        name = f"{Path(head).stem}-{digest}"
    else:
        name = head
    return re.sub(r"[^A-Za-z0-9.+-]", "-", name + (f"x{level}" if level else ""))


def observation_fingerprint(spec: str) -> str | None:
    """SHA-256 of an observation spec's TOML file (a path), None for a preset name (presets are
    part of the code fingerprint)."""
    head = Path(spec.rpartition("*")[0] if "*" in spec else spec)
    return (
        hashlib.sha256(head.read_bytes()).hexdigest()
        if head.suffix == ".toml" and head.is_file()
        else None
    )


def scenario_fingerprint(spec: str) -> str | None:
    """SHA-256 of the scenario's TOML file (found as ``generate_scenario`` finds it), None if none.

    Editing a scenario file changes the key, so its cached cells are regenerated.
    """
    from tpsim.simulators.scenario import find_scenario

    try:
        return hashlib.sha256(find_scenario(spec).read_bytes()).hexdigest()
    except TpsimError:
        return None  # not a scenario file (a test's own generator): the name alone is the key


def input_fingerprints(cell: Cell) -> list[list[str]] | None:
    """``[[file name, SHA-256], ...]`` of every file a run of ``cell``'s scenario reads (its TOML,
    the network, additional and behaviour files its config names: ``scenario_files``), by content;
    None when the scenario is no scenario file (a test's own generator)."""
    from tpsim.simulators.scenario import scenario_files

    try:
        files = scenario_files(
            cell.scenario,
            duration=cell.duration,
            density=cell.density,
            seed=cell.seed,
            pedestrians=cell.pedestrians,
            bicycles=cell.bicycles,
            observation=cell.observation,
        )
    except TpsimError:
        return None
    return [[f.name, _sha256(f)] for f in files]


def fingerprinted_libraries() -> tuple[str, ...]:
    """The distributions whose versions a cell depends on: those every backend declares
    (``tpsim.simulators.base.Backend.libraries``), then numpy."""
    return (*dict.fromkeys(lib for b in SIMULATORS.values() for lib in b.libraries), "numpy")


@functools.cache
def generator_fingerprint() -> str:
    """SHA-256 over the code that writes a cell (``tpsim/config.py``, ``tpsim/format/**``,
    ``tpsim/simulators/**``, ``tpsim/observation/**``: Python files and the TOML presets) and the
    versions of the libraries it runs (``fingerprinted_libraries()``: those each backend declares,
    and numpy).

    A change to a generator or to the observation model, or an upgrade of one of those libraries,
    invalidates every cached cell: cached data must be what the current code would write.
    """
    from importlib.metadata import PackageNotFoundError, version

    package = Path(__file__).resolve().parents[1]
    h = hashlib.sha256()
    files = [package / "config.py"]
    for sub in GENERATOR_CODE:
        files += sorted(
            p for p in (package / sub).rglob("*") if p.suffix in (".py", ".toml") and p.is_file()
        )
    for f in files:
        h.update(f.relative_to(package).as_posix().encode() + b"\0" + f.read_bytes() + b"\0")
    for dist in fingerprinted_libraries():
        try:
            h.update(f"{dist}={version(dist)}\0".encode())
        except PackageNotFoundError:
            h.update(f"{dist}=none\0".encode())
    return h.hexdigest()


def generate_with_scenarios(cell: Cell, out: Path) -> Path:
    """The default generator: ``tpsim.simulators.scenario.generate_scenario`` (SUMO or
    highway-env)."""
    from tpsim.simulators.scenario import generate_scenario

    # An observed cell also keeps its ground truth (ground_truth/), on which its regime is measured.
    observed: dict[str, Any] = (
        {"observation": cell.observation, "ground_truth": True}
        if cell.observation != "none"
        else {}
    )
    return generate_scenario(
        cell.scenario,
        duration=cell.duration,
        density=cell.density,
        seed=cell.seed,
        out=out,
        progress=False,
        pedestrians=cell.pedestrians,
        bicycles=cell.bicycles,
        **observed,
    )


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def file_checksums(folder: Path) -> dict[str, str]:
    """SHA-256 of every file under ``folder`` (by relative path, so an observed cell's
    ``ground_truth/`` files too) except ``cell.json``."""
    return {
        p.relative_to(folder).as_posix(): _sha256(p)
        for p in sorted(folder.rglob("*"))
        if p.is_file() and p.relative_to(folder).as_posix() != CELL_FILE
    }


def cached_cell(folder: Path, cell: Cell) -> bool:
    """Whether ``folder`` holds complete, unaltered data for exactly ``cell`` (see the module
    docstring)."""
    try:
        record = json.loads((folder / CELL_FILE).read_text(encoding="utf-8"))
        meta = json.loads((folder / "metadata.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return False
    if (
        not isinstance(record, dict)
        or not isinstance(meta, dict)
        or record.get("key") != cell.key()
    ):
        return False
    sums = record.get("sha256")
    if not isinstance(sums, dict) or "metadata.json" not in sums:
        return False
    try:
        if any(_sha256(folder / name) != digest for name, digest in sums.items()):
            return False
    except OSError:  # a recorded file is gone
        return False
    # The generator's own record must agree too (a hand-edited or foreign folder is not trusted).
    for field in ("density", "seed"):
        if field in meta and meta[field] != getattr(cell, field):
            return False
    for field in (
        "pedestrians",
        "bicycles",
    ):  # (base.common_metadata; a test's generator may leave them out)
        if meta.get(field, 1.0) != getattr(cell, field):
            return False
    if (
        cell.duration is not None and meta.get("duration_s") != cell.duration
    ):  # [s] (base.common_metadata)
        return False
    files = meta.get("files")
    return (
        isinstance(files, list)
        and bool(files)
        and all(isinstance(f, str) and f in sums for f in files)
    )


def ensure_cell(
    cell: Cell, cells_dir: Path, generate: Generator | None = None
) -> tuple[Path, bool]:
    """The folder of ``cell`` under ``cells_dir``, generating it unless cached; returns (folder,
    reused).

    Partial folders this cell left behind (an interrupted run) are deleted first; a stale
    folder (a different key) is replaced only once the new data is complete.
    """
    generate = generate or generate_with_scenarios
    cells_dir.mkdir(parents=True, exist_ok=True)
    final = cells_dir / cell.name
    if cached_cell(final, cell):
        return final, True
    for stale in cells_dir.glob(f".{glob.escape(temp_stem(cell.name))}.*{PARTIAL_SUFFIX}"):
        shutil.rmtree(stale)
    work = Path(
        tempfile.mkdtemp(dir=cells_dir, prefix=temp_prefix(cell.name), suffix=PARTIAL_SUFFIX)
    )
    try:
        data = work / cell.name
        generate(cell, data)
        if not (data / "metadata.json").is_file():
            raise TpsimError(f"{cell.name}: the generator wrote no metadata.json into {data}")
        write_json(data / CELL_FILE, {"key": cell.key(), "sha256": file_checksums(data)})
        if not cached_cell(data, cell):
            raise TpsimError(
                f"{cell.name}: generated data does not match the cell (see {data}/metadata.json)"
            )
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
