"""What every simulator shares: the common part of a scenario, the ``Simulator`` interface, the
registry of backends by name, and the one path from recorded ground truth to an output folder.

A scenario file is flat TOML. Its *common* keys (``CommonConfig``: ``simulator``, ``name``,
``seed``, ``duration``, ``density``, ``pedestrians``, ``bicycles``) mean the same for every backend;
every other key belongs to the backend named by ``simulator`` and is checked by it
(``Simulator.build``). A run's resolved ``scenario.toml`` holds both parts, so ``tpsim generate
--scenario <run>/scenario.toml`` replays it byte for byte.

The recorder seam: a backend's ``run`` returns a ``Recording`` (ground-truth ``Tracks`` of every
road user at 2 Hz plus its own metadata) and never writes files. ``write_recording`` is the only
way a recording reaches disk, and ``observed_tracks`` inside it is the one place where recorded
tracks pass before being written: the observation model (``tpsim.observation``: the
``[observation]`` table common to all backends, or ``--observation SPEC``) turns ground truth
into what a perception stack on a recording car would log there, for SUMO and highway-env alike.
"""

from __future__ import annotations

import importlib
import os
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Annotated, Any, Protocol

import numpy as np

from tpsim.config import Range
from tpsim.errors import TpsimError
from tpsim.format.tracks import FRAME_DT, Tracks
from tpsim.observation import (
    NONE,
    Observation,
    ObservationConfig,
    config_to_table,
    observe_with_truth,
)
from tpsim.simulators.recording import write_run
from tpsim.toml_writer import to_toml


@dataclass(frozen=True)
class Backend:
    """What the rest of tpsim needs to know of a backend, declared without importing it.

    ``target`` is the ``"module:attribute"`` of its ``Simulator``; ``libraries`` the
    distributions whose versions its recordings depend on (the sweep's cache key fingerprints
    them, ``tpsim.sweep.cells.generator_fingerprint``); ``roadmap`` the ``"module:function"``
    that gives the ``RoadMap`` of a run from ``(metadata, run folder)`` for figures and clips
    (``tpsim.viz.maps.map_for_run``), or None when its runs store ``road.json`` (or have no map).
    """

    target: str
    libraries: tuple[str, ...] = ()
    roadmap: str | None = None


# The backends, by the name a scenario file's ``simulator`` key gives, each imported on first use
# so that no simulator library loads before it is needed.
SIMULATORS: dict[str, Backend] = {
    "sumo": Backend(
        "tpsim.simulators.sumo.backend:SUMO",
        libraries=("eclipse-sumo", "libsumo", "sumolib"),
        roadmap="tpsim.simulators.sumo.roadmap:run_roadmap",
    ),
    "highway-env": Backend(
        "tpsim.simulators.highway.backend:HIGHWAY", libraries=("highway-env", "gymnasium")
    ),
}


def load_attribute(target: str) -> Any:
    """The object a ``"module:attribute"`` names (the module imported now)."""
    module, attr = target.split(":")
    return getattr(importlib.import_module(module), attr)


_OBSERVATION_STREAM = 0x0B5E  # seeds the observation apart from the simulators' own streams
SEED_RANGE = Range(0, 2**31 - 1)  # SUMO's --seed is a signed 32-bit integer
DURATION_RANGE = Range(0, 86_400, lo_open=True)  # [s] up to a simulated day
DENSITY_RANGE = Range(0, 100, lo_open=True)  # multiplier of the scenario's own demand
CLASS_DEMAND_RANGE = Range(
    0, 100
)  # pedestrian / bicycle demand multiplier on top of density (0: none)
MAX_ARRIVALS_PER_S = 10.0  # [1/s] per demand key after density: beyond it a run only fills memory


@dataclass(frozen=True)
class CommonConfig:
    """The part of a scenario every backend shares (top-level keys of the scenario file)."""

    simulator: str  # a key of SIMULATORS
    name: str | None = None  # output files are <name>_<k>_frame.txt; default: the file's stem
    seed: Annotated[int, SEED_RANGE] | None = None  # None: the backend's default, else drawn once
    duration: Annotated[float, DURATION_RANGE] | None = (
        None  # [s] logged; None: the backend's default
    )
    density: Annotated[float, DENSITY_RANGE] = 1.0  # multiplies every demand rate
    pedestrians: Annotated[float, CLASS_DEMAND_RANGE] = (
        1.0  # multiplies the pedestrian demand on top of density
    )
    bicycles: Annotated[float, CLASS_DEMAND_RANGE] = (
        1.0  # multiplies the bicycle demand on top of density
    )

    def check(self, source: str) -> None:
        if self.simulator not in SIMULATORS:
            raise TpsimError(
                f"{source}: simulator: unknown simulator {self.simulator!r} (one of: "
                f"{', '.join(SIMULATORS)})"
            )
        if self.name is not None and (
            not self.name or "/" in self.name or self.name.startswith(".")
        ):
            raise TpsimError(f"{source}: name: must be a plain file-name prefix, not {self.name!r}")


# The scenario file's top-level keys: CommonConfig's fields, then ``observation`` (a table parsed
# by tpsim.observation, a preset plus overrides, kept in ``Scenario.observation``) and
# ``behaviour`` (the name of an overlay, tpsim.simulators.overlay)
COMMON_KEYS = (*(f.name for f in fields(CommonConfig)), "observation", "behaviour")
# metadata.json's names for the common keys that differ from the file's
_METADATA_KEYS = {"name": "scenario", "duration": "duration_s"}


@dataclass(frozen=True)
class Scenario:
    """A resolved scenario: the common part with every value decided (``common``: name, seed and
    duration set), the backend's config, and what the run is observed through."""

    common: CommonConfig
    config: Any  # the backend's resolved config (``Simulator.build``)
    source: str = ""  # the file (or network) it came from, for messages and metadata
    observation: ObservationConfig = (
        NONE  # what a sensor sees of the ground truth (none: all of it)
    )
    behaviour: str = (
        ""  # the behaviour overlay laid over the file (tpsim.simulators.overlay), "" for none
    )
    behaviour_sha256: str = ""  # of that overlay's bytes

    def __post_init__(self) -> None:
        c = self.common
        if c.name is None or c.seed is None or c.duration is None:
            raise ValueError(f"Scenario needs name, seed and duration decided, not {c}")

    @property
    def name(self) -> str:
        """Prefix of the trajectory files."""
        return str(self.common.name)

    @property
    def simulator(self) -> str:
        return self.common.simulator

    @property
    def seed(self) -> int:
        return int(self.common.seed or 0)

    @property
    def duration(self) -> float:
        """[s] logged."""
        return float(self.common.duration or 0.0)

    @property
    def density(self) -> float:
        return self.common.density

    @property
    def pedestrians(self) -> float:
        """Pedestrian demand multiplier on top of density."""
        return self.common.pedestrians

    @property
    def bicycles(self) -> float:
        """Bicycle demand multiplier on top of density."""
        return self.common.bicycles

    @property
    def frames(self) -> int:
        """Logged frames, ``FRAME_DT`` [s] apart."""
        return max(1, round(self.duration / FRAME_DT))


@dataclass(frozen=True)
class Recording:
    """What a backend's run returns: ground truth and the backend's own metadata."""

    tracks: Tracks  # every road user at 2 Hz, box centres, right-handed frame
    metadata: dict[str, Any] = field(
        default_factory=dict
    )  # backend-specific keys (versions, counts)
    collisions: int = 0  # distinct collisions the simulator reported
    # name -> text written beside the trajectories for drawing (road.json, signals.json)
    extra_files: dict[str, str] = field(default_factory=dict)


class Simulator(Protocol):
    """A backend: builds its config from a scenario table and runs it into a ``Recording``."""

    name: str  # the key in SIMULATORS
    default_seed: int | None  # seed when neither --seed nor the file gives one (None: draw one)
    default_duration: float  # [s] when neither --duration nor the file gives one
    behaviour_keys: tuple[
        str, ...
    ]  # the keys a behaviour overlay may set (tpsim.simulators.overlay)

    def build(self, table: dict[str, Any], common: CommonConfig, source: str) -> Any:
        """The backend's resolved config from the file's non-common keys; ``common`` has seed and
        duration decided. Raises ``TpsimError`` naming the file and key of anything wrong."""
        ...

    def table(self, config: Any) -> dict[str, Any]:
        """The backend part of the resolved ``scenario.toml`` (no common keys)."""
        ...

    def run(self, scenario: Scenario, *, progress: bool) -> Recording:
        """Simulate ``scenario`` (its ``config`` is what ``build`` returned)."""
        ...

    def record(self, scenario: Scenario) -> Recording:
        """Simulate ``scenario`` in this process, without a progress bar: for a caller that is a
        worker process of its own (``run`` may spawn one)."""
        ...


def get_simulator(name: str) -> Simulator:
    """The backend registered as ``name`` (``"sumo"``, ``"highway-env"``)."""
    entry = SIMULATORS.get(name)
    if entry is None:
        raise TpsimError(f"unknown simulator {name!r} (one of: {', '.join(SIMULATORS)})")
    simulator: Simulator = load_attribute(entry.target)
    return simulator


def check_arrivals(per_second: float, key: str, density: float, source: str) -> None:
    """Refuse a demand of more than ``MAX_ARRIVALS_PER_S`` arrivals per second after density."""
    if per_second > MAX_ARRIVALS_PER_S:
        raise TpsimError(
            f"{source}: {key}: at density {density:g} this inserts {per_second:.3g} road users "
            "per second "
            f"(at most {MAX_ARRIVALS_PER_S:g} per key)"
        )


def resolved_table(scenario: Scenario) -> dict[str, Any]:
    """The resolved ``scenario.toml`` as a table: the common keys, then the backend's."""
    table = {**asdict(scenario.common), **get_simulator(scenario.simulator).table(scenario.config)}
    if not scenario.observation.is_identity:  # none leaves today's file as it was
        table["observation"] = {
            "preset": scenario.observation.name,
            **config_to_table(scenario.observation),
        }
    return table


def observed_tracks(tracks: Tracks, scenario: Scenario) -> Observation:
    """What a sensor sees of the recorded ground truth: ``scenario.observation`` applied with a
    generator seeded from ``scenario.seed`` (an identity observation returns ``tracks`` itself).

    Every backend's output passes through this call; the result keeps the truth row-aligned.
    """
    rng = np.random.default_rng([int(scenario.seed), _OBSERVATION_STREAM])
    return observe_with_truth(tracks, scenario.observation, rng)


def common_metadata(scenario: Scenario) -> dict[str, Any]:
    """The metadata keys every run has, spelled the same for every backend: the common keys
    (``_METADATA_KEYS`` renames two) and the frame interval."""
    common = {_METADATA_KEYS.get(k, k): v for k, v in asdict(scenario.common).items()}
    return {**common, "frame_dt_s": FRAME_DT}


def write_recording(
    out: str | os.PathLike[str],
    scenario: Scenario,
    recording: Recording,
    *,
    overwrite: bool = False,
    ground_truth: bool = False,
) -> Path:
    """Write a run's folder atomically: trajectory files, ``metadata.json``, ``scenario.toml``, the
    recording's ``extra_files``; with ``ground_truth`` also the exact tracks under ``ground_truth/``
    (see ``write_run``)."""
    observed = observed_tracks(recording.tracks, scenario)
    tracks = observed.tracks
    metadata = {
        **common_metadata(scenario),
        "collisions": recording.collisions,
        **recording.metadata,
    }
    if not scenario.observation.is_identity:
        metadata["observation"] = {
            "preset": scenario.observation.name,
            "level": scenario.observation.level,
            "rows_exact": len(recording.tracks),
            "rows_observed": len(tracks),
        }
    if scenario.source:
        metadata["scenario_file"] = Path(scenario.source).name
    header = (
        f"resolved scenario {scenario.name!r} as simulated; replay: tpsim generate "
        "--scenario <this file>"
    )
    if scenario.behaviour:
        metadata["behaviour"] = {
            "file": Path(scenario.behaviour).name,
            "sha256": scenario.behaviour_sha256,
        }
        header += (
            f"\nwith the behaviour overlay {Path(scenario.behaviour).name} (sha256 "
            f"{scenario.behaviour_sha256})"
            " merged in: its values are below"
        )
    text = to_toml(resolved_table(scenario), header=header)
    return write_run(
        out,
        tracks,
        metadata,
        prefix=scenario.name,
        overwrite=overwrite,
        extra_files={**recording.extra_files, "scenario.toml": text},
        ground_truth=(recording.tracks, observed.id_map) if ground_truth else None,
    )
