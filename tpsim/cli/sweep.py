"""``tpsim sweep``: every model on every (scenario, density, observation, pedestrians, bicycles,
seed) cell, then a report with plots."""

from __future__ import annotations

import shlex
import sys
from collections.abc import Callable
from pathlib import Path

import typer

from tpsim.cli.options import DURATION_RANGE, HORIZON_MAX, number
from tpsim.errors import TpsimError
from tpsim.sweep.config import SEED_COUNT_RANGE, WORKERS_RANGE, check_axis


def _axis(key: str, flag: str) -> Callable[[str | None], str | None]:
    """A typer callback: a comma-separated axis flag read as the sweep config reads it (exit 2 if
    not)."""

    def check(value: str | None) -> str | None:
        if value is not None:
            try:
                check_axis(key, value, flag)
            except TpsimError as exc:
                raise typer.BadParameter(str(exc)) from None
        return value

    return check


def sweep(
    config: Path = typer.Option(
        None, "--config", "-c", help="Sweep TOML (see sweeps/*.toml); flags given here override it."
    ),
    model: list[str] = typer.Option(
        None, "--model", "-m", help="Predictor name or checkpoint path (repeat for several)."
    ),
    scenario: list[str] = typer.Option(
        None, "--scenario", "-s", help="Scenario name or TOML path (repeat for several)."
    ),
    density: str = typer.Option(
        None,
        callback=_axis("densities", "--density"),
        help="Densities, comma-separated (1 = the scenario's own), e.g. 0.5,1,2,4.",
    ),
    observation: str = typer.Option(
        None,
        callback=_axis("observation", "--observation"),
        help="Observation models, comma-separated, e.g. none,apollo,apollo*2 [default: none].",
    ),
    pedestrians: str = typer.Option(
        None,
        callback=_axis("pedestrians", "--pedestrians"),
        help="Pedestrian demand multipliers (x density), comma-separated, e.g. 0.5,1,2.",
    ),
    bicycles: str = typer.Option(
        None,
        callback=_axis("bicycles", "--bicycles"),
        help="Bicycle demand multipliers (x density), comma-separated, e.g. 0.5,1,2.",
    ),
    seeds: int = typer.Option(
        None, min=1, max=int(SEED_COUNT_RANGE.hi), help="Seeds per (scenario, density): 0 .. N-1."
    ),
    duration: float = typer.Option(
        None,
        callback=number(DURATION_RANGE),
        help="Simulated seconds per cell [default: the scenario's own].",
    ),
    obs: int = typer.Option(
        None, min=1, max=HORIZON_MAX, help="Observed frames (2 per second) [default: 4]."
    ),
    pred: int = typer.Option(None, min=1, max=HORIZON_MAX, help="Predicted frames [default: 6]."),
    executor: str = typer.Option(None, help="local (process pool, the default) or ray."),
    ray_address: str = typer.Option(
        None, help="Address of an existing Ray cluster [default: start a local one]."
    ),
    workers: int = typer.Option(
        None, min=1, max=int(WORKERS_RANGE.hi), help="Worker processes / Ray CPUs [default: 2]."
    ),
    out: Path = typer.Option(None, help="Output folder [default: results/sweeps/<name>]."),
    real: bool = typer.Option(
        None, "--real/--no-real", help="Also score the models on the real test split [default: on]."
    ),
    progress: bool = typer.Option(True, help="Show a progress bar."),
) -> None:
    """Generate each cell (cached), score every model on it, write table.csv/json, report.md and
    plots."""
    from tpsim.sweep.run import run_sweep, sweep_from_args

    flags = {
        "models": model or None,
        "scenarios": scenario or None,
        "densities": density,
        "observation": observation,
        "pedestrians": pedestrians,
        "bicycles": bicycles,
        "seeds": seeds,
        "duration": duration,
        "obs": obs,
        "pred": pred,
        "executor": executor,
        "ray_address": ray_address,
        "workers": workers,
        "out": None if out is None else str(out),
        "real_data": real,
    }
    spec = sweep_from_args(config, flags)
    command = (
        shlex.join(["tpsim", *sys.argv[1:]])
        if sys.argv[1:2] == ["sweep"]
        else _command(config, flags)
    )
    run_sweep(spec, command=command, progress=progress, echo=typer.echo)


def _command(config: Path | None, flags: dict) -> str:
    """The equivalent command line (when called in-process, e.g. from tests)."""
    parts = ["tpsim", "sweep"] + (["--config", str(config)] if config else [])
    names = {
        "models": "--model",
        "scenarios": "--scenario",
        "densities": "--density",
        "real_data": None,
    }
    for key, value in flags.items():
        if value is None:
            continue
        if key == "real_data":
            parts.append("--real" if value else "--no-real")
        elif isinstance(value, list):
            for v in value:
                parts += [names.get(key) or f"--{key.replace('_', '-')}", str(v)]
        else:
            parts += [names.get(key) or f"--{key.replace('_', '-')}", str(value)]
    return shlex.join(parts)


def register(app: typer.Typer) -> None:
    app.command("sweep")(sweep)
