"""The ``Sweep`` config: models x scenarios x densities x observation models x pedestrian and
bicycle multipliers x seeds, from TOML and/or CLI flags.

Like highway-env's ``default_config()``, the user's dict is merged over the defaults; an
unknown key is an error that names it, every number is range-checked with ``tpsim.config.Range``
(densities, seeds and durations with the scenarios' own ranges), and the resolved config is
written beside the results (``sweep.toml``, ``tpsim.config.to_toml``) so that
``tpsim sweep --config <out>/sweep.toml`` reruns exactly that sweep.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from tpsim.config import Range, load_toml, to_toml
from tpsim.errors import TpsimError
from tpsim.simulators.base import CLASS_DEMAND_RANGE, DENSITY_RANGE, DURATION_RANGE, SEED_RANGE

EXECUTORS = ("local", "ray")
RANGES = {"obs": Range(1, 1000), "pred": Range(1, 1000), "workers": Range(1, 1024), "overlay_windows": Range(0, 1000),
          "seed": SEED_RANGE}


@dataclass(frozen=True)
class Sweep:
    """A resolved sweep; build it with ``resolve_sweep`` (which checks every field)."""

    name: str
    models: tuple[str, ...]  # predictor names or checkpoint paths (``make_predictor`` specs)
    scenarios: tuple[str, ...]  # scenario names or TOML paths (``generate_scenario`` specs)
    # traffic density multipliers (1 = the scenario's own) per scenario, in the order of ``scenarios``
    densities: tuple[tuple[str, tuple[float, ...]], ...]
    observation: tuple[str, ...]  # observation model specs ("none", "apollo", "apollo*2", a TOML path)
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
        d["densities"] = list(shared) if shared is not None else {s: list(v) for s, v in self.densities}
        return {k: list(v) if isinstance(v, tuple) else v for k, v in d.items()}

    def to_toml(self) -> str:
        """The resolved config as TOML (``None`` fields are left out: they mean the default)."""
        header = "Resolved sweep config, written by tpsim sweep; rerun with tpsim sweep --config <this file>"
        return to_toml(self.to_dict(), header=header)


def default_config() -> dict[str, Any]:
    """Every key a sweep TOML may set, with its default."""
    return {
        "name": None,  # default: the name of the out folder
        "models": ["cv"],
        "scenarios": ["crossroad"],
        "densities": [1.0],  # for every scenario, or a table {scenario = [densities]} with one entry per scenario
        "observation": ["none"],  # observation models (tpsim.observation specs); "none" = exact tracks
        "pedestrians": [1.0],  # pedestrian demand multipliers (x density)
        "bicycles": [1.0],  # bicycle demand multipliers (x density)
        "seeds": 1,  # a count n (seeds 0..n-1) or an explicit list
        "duration": None,
        "obs": 4,
        "pred": 6,
        "executor": "local",
        "ray_address": None,
        "workers": 2,
        "out": None,  # default: results/sweeps/<name>
        "real_data": True,
        "real_split": "test",
        "real_dir": None,
        "overlay_windows": 4,
        "seed": 0,
    }


def load_sweep(path: str | Path) -> dict[str, Any]:
    """The user's dict from a sweep TOML file (top-level keys of ``default_config()``)."""
    return load_toml(path)


def resolve_sweep(user: dict[str, Any], source: str = "sweep config") -> Sweep:
    """Merge ``user`` over ``default_config()`` and check every field; ``source`` names it in errors."""
    defaults = default_config()
    unknown = sorted(set(user) - set(defaults))
    if unknown:
        raise TpsimError(f"{source}: {unknown[0]}: unknown key (known: {', '.join(defaults)})")
    cfg = {**defaults, **{k: v for k, v in user.items() if v is not None}}

    def bad(key: str, why: str) -> TpsimError:
        return TpsimError(f"{source}: {key} {why} (got {cfg[key]!r})")

    models = _str_list(cfg["models"], "models", bad)
    scenarios = _str_list(cfg["scenarios"], "scenarios", bad)
    if isinstance(cfg["densities"], dict):
        table = cfg["densities"]
        extra = sorted(set(table) - set(scenarios))
        if extra:
            raise TpsimError(f"{source}: densities.{extra[0]}: not one of the scenarios ({', '.join(scenarios)})")
        missing = [s for s in scenarios if s not in table]
        if missing:
            raise TpsimError(f"{source}: densities: no entry for scenario {missing[0]!r}")
        densities = {s: _number_list(table[s], f"densities.{s}", lambda k, why: TpsimError(
            f"{source}: {k} {why} (got {table[k.split('.', 1)[1]]!r})"), DENSITY_RANGE, source) for s in scenarios}
    else:
        shared = _number_list(cfg["densities"], "densities", bad, DENSITY_RANGE, source)
        densities = dict.fromkeys(scenarios, shared)
    pedestrians = _number_list(cfg["pedestrians"], "pedestrians", bad, CLASS_DEMAND_RANGE, source)
    bicycles = _number_list(cfg["bicycles"], "bicycles", bad, CLASS_DEMAND_RANGE, source)
    observation = _str_list(
        [v.strip() for v in cfg["observation"].split(",")] if isinstance(cfg["observation"], str) else cfg["observation"],
        "observation", bad,
    )
    from tpsim.observation import observation_from_spec

    for spec in observation:
        try:
            observation_from_spec(spec)  # an unknown preset or a bad level fails before any cell
        except TpsimError as exc:
            raise TpsimError(f"{source}: observation: {exc}") from None
    seeds = cfg["seeds"]
    if isinstance(seeds, int) and not isinstance(seeds, bool):
        if seeds < 1:
            raise bad("seeds", "must be a count >= 1 or a list of seeds")
        seeds = list(range(seeds))
    if not isinstance(seeds, list) or not seeds or not all(
        isinstance(s, int) and not isinstance(s, bool) and s >= 0 for s in seeds
    ) or len(set(seeds)) != len(seeds):
        raise bad("seeds", "must be a count >= 1 or a list of distinct non-negative integers")
    for i, s in enumerate(seeds):
        SEED_RANGE.check(s, f"{source}: seeds[{i}]")
    duration = cfg["duration"]
    if duration is not None and (
        not isinstance(duration, int | float) or isinstance(duration, bool) or not duration > 0
    ):
        raise bad("duration", "must be a positive number of seconds")
    if duration is not None:
        DURATION_RANGE.check(duration, f"{source}: duration")
    for key in ("obs", "pred", "workers", "overlay_windows"):
        v = cfg[key]
        lo = 0 if key == "overlay_windows" else 1
        if not isinstance(v, int) or isinstance(v, bool) or v < lo:
            raise bad(key, f"must be an integer >= {lo}")
        RANGES[key].check(v, f"{source}: {key}")
    if not isinstance(cfg["seed"], int) or isinstance(cfg["seed"], bool):
        raise bad("seed", "must be an integer")
    RANGES["seed"].check(cfg["seed"], f"{source}: seed")
    if cfg["executor"] not in EXECUTORS:
        raise bad("executor", f"must be one of {', '.join(EXECUTORS)}")
    for key in ("ray_address", "real_dir", "name", "out"):
        if cfg[key] is not None and (not isinstance(cfg[key], str) or not cfg[key]):
            raise bad(key, "must be a non-empty string")
    if not isinstance(cfg["real_data"], bool):
        raise bad("real_data", "must be true or false")
    if cfg["real_split"] not in ("train", "test", "all"):
        raise bad("real_split", "must be train, test or all")
    name = cfg["name"] or (Path(cfg["out"]).name if cfg["out"] else "sweep")
    out = cfg["out"] or f"results/sweeps/{name}"
    return Sweep(
        name=name, models=tuple(models), scenarios=tuple(scenarios),
        densities=tuple((s, tuple(densities[s])) for s in scenarios), observation=tuple(observation),
        pedestrians=tuple(float(v) for v in pedestrians), bicycles=tuple(float(v) for v in bicycles), seeds=tuple(seeds),
        duration=None if duration is None else float(duration), obs=cfg["obs"], pred=cfg["pred"],
        executor=cfg["executor"], ray_address=cfg["ray_address"], workers=cfg["workers"], out=out,
        real_data=cfg["real_data"], real_split=cfg["real_split"], real_dir=cfg["real_dir"],
        overlay_windows=cfg["overlay_windows"], seed=cfg["seed"],
    )


def _number_list(value: Any, key: str, bad: Any, rng: Range, source: str) -> list[float]:
    """A list of distinct numbers within ``rng`` from a list, a number or "a,b,c"."""
    if isinstance(value, str):
        try:
            value = [float(v) for v in value.split(",") if v.strip()]
        except ValueError:
            raise bad(key, "must be numbers separated by commas") from None
    if isinstance(value, int | float) and not isinstance(value, bool):
        value = [value]
    if not isinstance(value, list) or not value or not all(isinstance(d, int | float) and not isinstance(d, bool)
                                                           for d in value):
        raise bad(key, "must be a non-empty list of numbers")
    if len(set(value)) != len(value):
        raise bad(key, "must not repeat a value")
    for i, v in enumerate(value):
        rng.check(v, f"{source}: {key}[{i}]")
    return [float(v) for v in value]


def _str_list(value: Any, key: str, bad: Any) -> list[str]:
    if isinstance(value, str):
        value = [value]
    if not isinstance(value, list) or not value or not all(isinstance(v, str) and v for v in value):
        raise bad(key, "must be a non-empty list of strings")
    if len(set(value)) != len(value):
        raise bad(key, "must not repeat an entry")
    return list(value)

