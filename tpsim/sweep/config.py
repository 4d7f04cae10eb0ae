"""The ``Sweep`` config: models x scenarios x densities x observation models x pedestrian and
bicycle multipliers x seeds, from TOML and/or CLI flags.

Like highway-env's ``default_config()``, the user's dict is merged over the defaults; an
unknown key is an error that names it, every number is range-checked with ``tpsim.config.Range``
(densities, seeds and durations with the scenarios' own ranges), and the resolved config is
written beside the results (``sweep.toml``, ``tpsim.toml_writer.to_toml``) so that
``tpsim sweep --config <out>/sweep.toml`` reruns exactly that sweep.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Annotated, Any, Literal

from tpsim.config import Range, from_table, load_toml, split_numbers, to_table
from tpsim.datasets.windows import HORIZON_RANGE
from tpsim.errors import TpsimError
from tpsim.simulators.base import CLASS_DEMAND_RANGE, DENSITY_RANGE, DURATION_RANGE, SEED_RANGE
from tpsim.toml_writer import to_toml

Executor = Literal["local", "ray"]
EXECUTORS: tuple[str, ...] = ("local", "ray")
SEED_COUNT_RANGE = Range(
    1, 1000
)  # seeds = N: seeds 0 .. N-1 (each one a cell per scenario and density)
WORKERS_RANGE = Range(1, 1024)
OVERLAY_WINDOWS_RANGE = Range(0, 1000)
Density = Annotated[float, DENSITY_RANGE]
ClassDemand = Annotated[float, CLASS_DEMAND_RANGE]
# the axes a sweep TOML (or a flag) may give as "a,b,c" text, and the range of their numbers
NUMBER_AXES = {
    "densities": DENSITY_RANGE,
    "pedestrians": CLASS_DEMAND_RANGE,
    "bicycles": CLASS_DEMAND_RANGE,
}


@dataclass(frozen=True)
class SweepTable:
    """Every key a sweep TOML may set, with its default, type and range
    (``tpsim.config.from_table``)."""

    name: str | None = None  # default: the name of the out folder
    models: list[str] = field(default_factory=lambda: ["cv"])
    scenarios: list[str] = field(default_factory=lambda: ["crossroad"])
    # for every scenario, or a table {scenario = [densities]} with one entry per scenario
    densities: list[Density] | dict[str, list[Density]] = field(default_factory=lambda: [1.0])
    observation: list[str] = field(
        default_factory=lambda: ["none"]
    )  # tpsim.observation specs; "none" = exact tracks
    pedestrians: list[ClassDemand] = field(
        default_factory=lambda: [1.0]
    )  # pedestrian demand multipliers (x density)
    bicycles: list[ClassDemand] = field(
        default_factory=lambda: [1.0]
    )  # bicycle demand multipliers (x density)
    seeds: Annotated[int, SEED_COUNT_RANGE] | list[Annotated[int, SEED_RANGE]] = (
        1  # a count n (seeds 0..n-1) or a list
    )
    duration: Annotated[float, DURATION_RANGE] | None = (
        None  # [s] per cell; None: the scenario's own
    )
    obs: Annotated[int, HORIZON_RANGE] = 4
    pred: Annotated[int, HORIZON_RANGE] = 6
    executor: Executor = "local"
    ray_address: str | None = None
    workers: Annotated[int, WORKERS_RANGE] = 2
    out: str | None = None  # default: results/sweeps/<name>
    real_data: bool = True
    real_split: Literal["train", "test", "all"] = "test"
    real_dir: str | None = None
    overlay_windows: Annotated[int, OVERLAY_WINDOWS_RANGE] = 4
    seed: Annotated[int, SEED_RANGE] = 0

    def check(self, source: str) -> None:
        """What no single type says: non-empty lists without repeats, names, scenarios of
        ``densities``."""
        for key in ("models", "scenarios", "observation", "pedestrians", "bicycles"):
            _distinct(getattr(self, key), key, source)
        if any(not v for v in (*self.models, *self.scenarios, *self.observation)):
            empty = next(
                k
                for k in ("models", "scenarios", "observation")
                if any(not v for v in getattr(self, k))
            )
            raise TpsimError(f"{source}: {empty}: an empty name")
        if isinstance(self.densities, dict):
            extra = sorted(set(self.densities) - set(self.scenarios))
            if extra:
                raise TpsimError(
                    f"{source}: densities.{extra[0]}: not one of the scenarios "
                    f"({', '.join(self.scenarios)})"
                )
            missing = [s for s in self.scenarios if s not in self.densities]
            if missing:
                raise TpsimError(f"{source}: densities: no entry for scenario {missing[0]!r}")
            for sc in self.scenarios:
                _distinct(self.densities[sc], f"densities.{sc}", source)
        else:
            _distinct(self.densities, "densities", source)
        if isinstance(self.seeds, list):
            _distinct(self.seeds, "seeds", source)
        for key in ("ray_address", "real_dir", "name", "out"):
            if getattr(self, key) == "":
                raise TpsimError(f"{source}: {key}: must be a non-empty string")
        from tpsim.observation import observation_from_spec

        for spec in self.observation:
            try:
                observation_from_spec(
                    spec
                )  # an unknown preset or a bad level fails before any cell
            except TpsimError as exc:
                raise TpsimError(f"{source}: observation: {exc}") from None


def _distinct(values: list, key: str, source: str) -> None:
    if not values:
        raise TpsimError(f"{source}: {key}: must be a non-empty list")
    if len(set(values)) != len(values):
        raise TpsimError(f"{source}: {key}: must not repeat a value ({values!r})")


@dataclass(frozen=True)
class Sweep:
    """A resolved sweep; build it with ``resolve_sweep`` (which checks every field)."""

    name: str
    models: tuple[str, ...]  # predictor names or checkpoint paths (``make_predictor`` specs)
    scenarios: tuple[str, ...]  # scenario names or TOML paths (``generate_scenario`` specs)
    # traffic density multipliers (1 = the scenario's own) per scenario, in the order of
    # ``scenarios``
    densities: tuple[tuple[str, tuple[float, ...]], ...]
    observation: tuple[
        str, ...
    ]  # observation model specs ("none", "apollo", "apollo*2", a TOML path)
    pedestrians: tuple[float, ...]  # pedestrian demand multipliers on top of density
    bicycles: tuple[float, ...]  # bicycle demand multipliers on top of density
    seeds: tuple[int, ...]
    duration: float | None  # [s] simulated per cell; None = the scenario's own duration
    obs: int  # observed frames (2 per second)
    pred: int  # predicted frames
    executor: str  # "local" or "ray"
    ray_address: str | None  # existing Ray cluster; None starts a local instance
    workers: int  # processes (local) or CPUs of the local Ray instance
    out: str  # output folder
    real_data: bool  # also score the models on the real data's test split
    real_split: str
    real_dir: str | None  # None = $TPSIM_APOLLO_DIR/prediction_train
    overlay_windows: int  # windows per trajectory-overlay figure
    seed: int  # picks the overlay windows

    @property
    def out_dir(self) -> Path:
        return Path(self.out)

    def densities_of(self, scenario: str) -> tuple[float, ...]:
        """The densities of ``scenario`` (one of ``scenarios``)."""
        return dict(self.densities)[scenario]

    @property
    def shared_densities(self) -> tuple[float, ...] | None:
        """The densities when every scenario has the same ones, else None."""
        lists = {d for _, d in self.densities}
        return next(iter(lists)) if len(lists) == 1 else None

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        shared = self.shared_densities
        d["densities"] = (
            list(shared) if shared is not None else {s: list(v) for s, v in self.densities}
        )
        return {k: list(v) if isinstance(v, tuple) else v for k, v in d.items()}

    def to_toml(self) -> str:
        """The resolved config as TOML (``None`` fields are left out: they mean the default)."""
        header = (
            "Resolved sweep config, written by tpsim sweep; rerun with tpsim sweep --config "
            "<this file>"
        )
        return to_toml(self.to_dict(), header=header)


def default_config() -> dict[str, Any]:
    """Every key a sweep TOML may set, with its default (``None``: decided from other keys)."""
    return to_table(SweepTable(), keep_none=True)


def load_sweep(path: str | Path) -> dict[str, Any]:
    """The user's dict from a sweep TOML file (top-level keys of ``default_config()``)."""
    return load_toml(path)


def parse_axis(key: str, value: Any, where: str) -> Any:
    """A sweep axis given as text (``"0.5,1,2"``, ``"none,apollo"``) or as one value as a list;
    other values as they are.

    Numbers are checked against the axis' range and an empty item (``"0.5,,1"``) is refused, so a
    flag and a TOML value read alike.
    """
    if key in NUMBER_AXES and isinstance(value, int | float) and not isinstance(value, bool):
        return [value]  # one value: an axis of one
    if not isinstance(value, str):
        return value
    if key in NUMBER_AXES:
        return split_numbers(value, where, NUMBER_AXES[key])
    if key == "observation":
        items = [v.strip() for v in value.split(",")]
        if any(not v for v in items):
            raise TpsimError(
                f"{where}: {value!r} is not a comma-separated list of specs (an empty item)"
            )
        return items
    if key in ("models", "scenarios"):
        return [value]
    return value


def check_axis(key: str, value: Any, where: str) -> list:
    """``parse_axis`` plus what ``SweepTable.check`` asks of that axis alone: not empty, no
    repeats."""
    values = parse_axis(key, value, where)
    if not isinstance(values, list) or not values or len(set(values)) != len(values):
        raise TpsimError(f"{where}: {value!r}: must be a non-empty list without repeats")
    return values


def resolve_sweep(user: dict[str, Any], source: str = "sweep config") -> Sweep:
    """Merge ``user`` over the defaults (``SweepTable``) and check every field; ``source`` names it
    in errors."""
    table = {k: v for k, v in user.items() if v is not None}
    for k, v in list(table.items()):
        if isinstance(v, dict) and k == "densities":
            table[k] = {s: parse_axis(k, d, f"{source}: densities.{s}") for s, d in v.items()}
        else:
            table[k] = parse_axis(k, v, f"{source}: {k}")
    cfg = from_table(SweepTable, table, source)
    scenarios = cfg.scenarios
    densities = (
        cfg.densities
        if isinstance(cfg.densities, dict)
        else dict.fromkeys(scenarios, cfg.densities)
    )
    seeds = list(range(cfg.seeds)) if isinstance(cfg.seeds, int) else cfg.seeds
    name = cfg.name or (Path(cfg.out).name if cfg.out else "sweep")
    return Sweep(
        name=name,
        models=tuple(cfg.models),
        scenarios=tuple(scenarios),
        densities=tuple((s, tuple(float(d) for d in densities[s])) for s in scenarios),
        observation=tuple(cfg.observation),
        pedestrians=tuple(cfg.pedestrians),
        bicycles=tuple(cfg.bicycles),
        seeds=tuple(seeds),
        duration=cfg.duration,
        obs=cfg.obs,
        pred=cfg.pred,
        executor=cfg.executor,
        ray_address=cfg.ray_address,
        workers=cfg.workers,
        out=cfg.out or f"results/sweeps/{name}",
        real_data=cfg.real_data,
        real_split=cfg.real_split,
        real_dir=cfg.real_dir,
        overlay_windows=cfg.overlay_windows,
        seed=cfg.seed,
    )
