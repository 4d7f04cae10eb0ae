"""Run a sweep end to end: check the config, run the tasks, write tables, plots and the report."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from tpsim.config import at_line
from tpsim.errors import TpsimError
from tpsim.format.io import write_atomic
from tpsim.sweep.cells import Cell, Generator
from tpsim.sweep.config import Sweep, load_sweep, resolve_sweep
from tpsim.sweep.evaluation import Task

REPO = Path(__file__).resolve().parents[2]
DEMO_CONFIG = REPO / "sweeps" / "demo.toml"


def cells_of(sweep: Sweep) -> list[Cell]:
    """Every (scenario, density, observation, pedestrians, bicycles, seed) of the sweep, in a fixed
    order."""
    return [
        Cell(
            scenario=s,
            density=d,
            seed=k,
            duration=sweep.duration,
            observation=o,
            pedestrians=p,
            bicycles=b,
        )
        for s in sweep.scenarios
        for d in sweep.densities_of(s)
        for o in sweep.observation
        for p in sweep.pedestrians
        for b in sweep.bicycles
        for k in sweep.seeds
    ]


def check_models(sweep: Sweep) -> None:
    """Build every model once here, so an unknown name fails before any simulation starts."""
    from tpsim.models.predictors.registry import make_predictor

    for m in sweep.models:
        make_predictor(m, sweep.obs, sweep.pred)


def real_data_dir(sweep: Sweep) -> Path:
    """The real data folder of the sweep (``real_dir`` or
    ``$TPSIM_APOLLO_DIR/prediction_train``)."""
    from tpsim.datasets.splits import default_data, require_data

    return require_data(Path(sweep.real_dir) if sweep.real_dir else default_data())


def tasks_of(sweep: Sweep, generate: Generator | None = None) -> list[Task]:
    """The cells' tasks, then the real data's (when ``real_data``)."""
    # Absolute paths: a Ray worker need not start in this process's working folder.
    cells_dir = str((sweep.out_dir / "cells").resolve())
    loads = tuple(str(Path(m).resolve()) if Path(m).exists() else m for m in sweep.models)
    common: dict[str, Any] = {
        "models": sweep.models,
        "model_specs": loads,
        "obs": sweep.obs,
        "pred": sweep.pred,
    }
    tasks = [
        Task(**common, cells_dir=cells_dir, cell=c, generate=generate) for c in cells_of(sweep)
    ]
    if sweep.real_data:
        tasks.append(
            Task(
                **common, real_dir=str(real_data_dir(sweep).resolve()), real_split=sweep.real_split
            )
        )
    return tasks


def _remove_empty_folders(root: Path) -> None:
    """Remove ``root`` and the folders under it that hold no file (deepest first)."""
    for folder in sorted(
        (p for p in root.rglob("*") if p.is_dir()), key=lambda p: len(p.parts), reverse=True
    ):
        if not any(folder.iterdir()):
            folder.rmdir()
    if root.is_dir() and not any(root.iterdir()):
        root.rmdir()


RESULTS = (
    "table.csv",
    "table.json",
    "details.json",
    "sweep.toml",
    "report.md",
    "plots",
)  # rewritten by every run


def is_sweep_folder(folder: Path) -> bool:
    """Whether ``folder`` is empty or was written by a sweep (``sweep.toml`` or ``cells/``)."""
    return (
        (folder / "sweep.toml").is_file()
        or (folder / "cells").is_dir()
        or not any(folder.iterdir())
    )


def check_sweep(sweep: Sweep, generate: Generator | None = None) -> Path:
    """Everything a sweep can be refused for, before any cell runs; returns the output folder.

    Unknown scenarios and models, two scenario files of one name (their rows would mix), and an
    ``out`` that is a file, a folder another command (or no tpsim command) wrote, or unwritable.
    """
    from tpsim.format.io import check_output_folder
    from tpsim.sweep.cells import scenario_label

    if generate is None:
        from tpsim.simulators.scenario import find_scenario

        for sc in sweep.scenarios:
            find_scenario(sc)  # an unknown scenario fails here, before any simulation
    labels: dict[str, str] = {}
    for sc in sweep.scenarios:
        other = labels.setdefault(scenario_label(sc), sc)
        if other != sc:
            raise TpsimError(
                f"scenarios {other!r} and {sc!r} have the same name {scenario_label(sc)!r} "
                "(their cells and table rows would mix); rename one file"
            )
    check_models(sweep)
    return check_output_folder(
        sweep.out_dir, overwrite=True, marker=is_sweep_folder, expect="no sweep.toml or cells/"
    )


def run_sweep(
    sweep: Sweep,
    command: str = "tpsim sweep",
    generate: Generator | None = None,
    progress: bool = True,
    echo: Callable[[str], None] | None = None,
) -> dict[str, Any]:
    """Run ``sweep``; returns the paths written and how many cells were generated or reused.

    ``generate(cell, out)`` replaces the scenario generator (tests); ``command`` is written at
    the top of the report. One sweep at a time writes into a folder (a second one is refused).
    Cells are cached under ``<out>/cells`` as they complete; the results (tables, ``sweep.toml``,
    plots, report) are written as one unit: the whole folder is rebuilt beside ``out`` (cells
    hard-linked) and swapped in at the end, so an interrupted rerun leaves the previous results
    whole, never a mix.
    """
    from tpsim.format.outputs import exclusive

    out = check_sweep(sweep, generate)
    created = not out.exists()
    out.mkdir(parents=True, exist_ok=True)
    with exclusive(out, "sweep"):
        tasks = tasks_of(sweep, generate)
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=len(tasks), desc=f"sweep {sweep.name} ({sweep.executor})", unit="cell")

        def done(result: dict[str, Any]) -> None:
            if bar is not None:
                bar.set_postfix_str(f"{result['cell']}{' (cached)' if result['reused'] else ''}")
                bar.update(1)

        from tpsim.sweep.executors import run_tasks

        try:
            results = run_tasks(tasks, sweep.executor, sweep.workers, sweep.ray_address, done)
        except BaseException:
            if (
                created
            ):  # complete cells stay (a rerun resumes from them); a folder holding none goes
                _remove_empty_folders(out)
            raise
        finally:
            if bar is not None:
                bar.close()
        written, figures = _write_results(sweep, out, results, command)
    cells = [r for r in results if not r["real"]]
    summary = {
        "out": str(out),
        "files": [str(p) for p in written],
        "cells": len(cells),
        "reused": sum(r["reused"] for r in cells),
        "generated": sum(not r["reused"] for r in cells),
    }
    if echo is not None:
        echo(
            f"{len(cells)} cells ({summary['generated']} generated, {summary['reused']} cached); "
            f"wrote {out / 'table.csv'}, {out / 'report.md'} and {len(figures)} figures in "
            f"{out / 'plots'}"
        )
    return summary


def _write_results(
    sweep: Sweep, out: Path, results: list[dict[str, Any]], command: str
) -> tuple[list[Path], list[Path]]:
    """Tables, ``sweep.toml``, figures and report in a copy of ``out`` (cells linked), swapped in
    whole."""
    from tpsim.format.outputs import link_tree, staged_folder
    from tpsim.sweep import report, tables

    def left_out(p: Path) -> bool:  # the previous results, and temporaries (hidden) of any run
        return p.name.startswith(".") or (p.parent == out and p.name in RESULTS)

    rows = tables.tidy_rows(results, sweep.models)
    det = tables.details(results, sweep.models)
    with staged_folder(out) as stage:
        link_tree(out, stage, skip=left_out)
        written = tables.write_tables(stage, rows, det)
        write_atomic(stage / "sweep.toml", sweep.to_toml().encode())
        figures = draw_figures(sweep, rows, det, stage / "plots")
        report_md = report.markdown(
            sweep, rows, det, command, figures, model_weights(sweep), observation_files(sweep)
        )
        write_atomic(stage / "report.md", report_md.encode())
        written += [stage / "sweep.toml", stage / "report.md", *figures]
    return [out / p.relative_to(stage) for p in written], [
        out / p.relative_to(stage) for p in figures
    ]


def model_weights(sweep: Sweep) -> dict[str, str]:
    """``{model: "<file> (sha256 <hex>)"}`` for the learned models (shipped checkpoints or
    paths)."""
    import hashlib

    from tpsim.models.networks.zoo import KINDS
    from tpsim.models.predictors.registry import pretrained_path

    out = {}
    for m in sweep.models:
        path = pretrained_path(m, sweep.obs, sweep.pred) if m in KINDS else Path(m)
        if path.is_file():
            shown = (
                path.resolve().relative_to(REPO) if path.resolve().is_relative_to(REPO) else path
            )
            out[m] = f"`{shown}` (sha256 {hashlib.sha256(path.read_bytes()).hexdigest()[:16]})"
    return out


def observation_files(sweep: Sweep) -> dict[str, str]:
    """``{spec: "<file> (sha256 <hex>)"}`` of the observation presets or files the sweep uses."""
    import hashlib

    from tpsim.observation.config import PRESETS_DIR

    out = {}
    for spec in sweep.observation:
        head = spec.rpartition("*")[0] if "*" in spec else spec
        path = Path(head) if head.endswith(".toml") else PRESETS_DIR / f"{head}.toml"
        if head != "none" and path.is_file():
            shown = (
                path.resolve().relative_to(REPO) if path.resolve().is_relative_to(REPO) else path
            )
            out[spec] = f"`{shown}` (sha256 {hashlib.sha256(path.read_bytes()).hexdigest()[:16]})"
    return out


def draw_figures(
    sweep: Sweep, rows: list[dict[str, Any]], det: list[dict[str, Any]], pdir: Path | None = None
) -> list[Path]:
    """The sweep's figures under ``pdir`` (default ``<out>/plots``; older PNGs there are removed
    first)."""
    from tpsim.sweep import plots
    from tpsim.sweep.evaluation import read_cell

    pdir = pdir or sweep.out_dir / "plots"
    pdir.mkdir(parents=True, exist_ok=True)
    for old in pdir.glob("*.png"):
        old.unlink()
    figs = plots.summary_figures(rows, det, pdir)
    if sweep.overlay_windows:
        for sc in sweep.scenarios:
            cell = Cell(
                scenario=sc,
                density=max(sweep.densities_of(sc)),
                seed=sweep.seeds[0],
                duration=sweep.duration,
                observation=sweep.observation[-1],
                pedestrians=sweep.pedestrians[-1],
                bicycles=sweep.bicycles[-1],
            )
            tracks = read_cell(sweep.out_dir / "cells" / cell.name)
            f = plots.overlay_figure(
                tracks,
                sweep.models,
                pdir / f"overlay_{cell.name}.png",
                f"{cell.name}: observed (solid), ground truth (dashed), predictions",
                sweep.obs,
                sweep.pred,
                sweep.overlay_windows,
                sweep.seed,
            )
            figs += [f] if f else []
        if sweep.real_data:
            from tpsim.datasets.splits import load_split
            from tpsim.sweep.evaluation import real_label

            name = real_label(sweep.real_split)
            f = plots.overlay_figure(
                load_split(real_data_dir(sweep), sweep.real_split),
                sweep.models,
                pdir / f"overlay_{name}.png",
                f"{name} (real): observed (solid), ground truth (dashed), predictions",
                sweep.obs,
                sweep.pred,
                sweep.overlay_windows,
                sweep.seed,
            )
            figs += [f] if f else []
    return figs


def sweep_from_args(config: Path | None, flags: dict[str, Any]) -> Sweep:
    """A sweep TOML (optional) with CLI flags (those not None) merged over it."""
    user = load_sweep(config) if config is not None else {}
    merged = {**user, **{k: v for k, v in flags.items() if v is not None}}
    try:
        return resolve_sweep(merged, str(config) if config else "command line")
    except TpsimError as exc:  # a bad value of the file: its line too
        raise (at_line(exc, config) if config is not None else exc) from None


def run_demo_sweep(
    out: str | Path = "results/sweeps/demo",
    progress: bool = True,
    echo: Callable[[str], None] | None = print,
) -> dict[str, Any]:
    """The demo sweep of ``make demo``: ``sweeps/demo.toml`` (crossroad and hw-intersection, two
    densities, one seed, CV and the shipped TrafficPredict), report in ``results/sweeps/demo``.

    TrafficPredict is left out, with a message, when its shipped checkpoint is missing.
    """
    from tpsim.models.predictors.registry import make_predictor

    user = load_sweep(DEMO_CONFIG)
    models = []
    for m in user.get("models", ["cv"]):
        try:
            make_predictor(m)
            models.append(m)
        except TpsimError as exc:
            if echo is not None:
                echo(f"demo sweep: leaving out model {m!r}: {exc}")
    user["models"] = models or ["cv"]
    user["out"] = str(out)
    user.setdefault("name", Path(out).name)
    sweep = resolve_sweep(user, str(DEMO_CONFIG))
    flags = " ".join(f"--model {m}" for m in sweep.models)
    command = f"tpsim sweep --config sweeps/demo.toml {flags} --out {out}  (run by make demo)"
    return run_sweep(sweep, command=command, progress=progress, echo=echo)
