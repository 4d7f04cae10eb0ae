"""``tpsim calibrate``: fit the observation model per class from real tracks, write its TOML."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import typer

from tpsim.cli.options import SEED_MAX, number
from tpsim.config import Range

ITERS_MAX = 100_000  # Nelder-Mead iterations: a bound far beyond the 150 a fit needs to converge
TRIALS_MAX = (
    100_000  # --behaviour search trials: each is minutes of simulation, so far beyond any budget
)
MINUTES_RANGE = Range(
    0.5, 60.0
)  # simulated minutes per trial: under 0.5 too few agents, over 60 hours per fit

if TYPE_CHECKING:
    from tpsim.observation.calibrate import Calibration


def _g(v: float) -> float | int | bool | str | list:
    """Five significant digits: the file is read by people, and the fit is not more precise."""
    return float(f"{v:.5g}") if isinstance(v, float) else v


def render(calibration: Calibration, command: str) -> str:
    """The TOML text: a header naming the command and the fit's report, then the parameters."""
    from tpsim.format.tracks import CATEGORY_NAMES
    from tpsim.observation import config_to_table
    from tpsim.toml_writer import to_toml

    lines = [
        "# Observation model fitted by `tpsim calibrate` (see tpsim/observation/calibrate.py).",
        f"# command: {command}",
        "# CV one-step error [m] (predict t+1 from t-1, t): median / p90 per class",
        "#   real | smoothed real (stand-in truth) | smoothed + this model (recorder, misses off)",
    ]
    for name in CATEGORY_NAMES:
        r, s, f = (
            calibration.cv_real[name],
            calibration.cv_smoothed[name],
            calibration.cv_refit[name],
        )
        lines.append(
            f"#   {name:10s} {r[0]:.3f} / {r[1]:.3f} | {s[0]:.3f} / {s[1]:.3f} | {f[0]:.3f} / "
            f"{f[1]:.3f}  (n={r[2]})"
        )
    table = config_to_table(calibration.config)
    table = {
        k: ({kk: _g(vv) for kk, vv in v.items()} if isinstance(v, dict) else _g(v))
        for k, v in table.items()
    }
    return "\n".join(lines) + "\n" + to_toml(table)


def calibrate(
    real_dir: Path = typer.Argument(
        None, help="Folder (or file) of real trajectory files, 10 columns (or give --behaviour)."
    ),
    split: str = typer.Option(
        "all", "--split", help="train | test | all (the fixed split of tpsim.datasets)."
    ),
    out: Path = typer.Option(
        Path("observation.toml"), "--out", "-o", help="Where to write the fitted TOML."
    ),
    overwrite: bool = typer.Option(False, "--overwrite", help="Replace --out if it exists."),
    seed: int = typer.Option(
        0,
        "--seed",
        min=0,
        max=SEED_MAX,
        help="Seed of the simulated degradations the fit compares with (--behaviour: of the "
        "search).",
    ),
    iters: int = typer.Option(
        150,
        "--iters",
        min=1,
        max=ITERS_MAX,
        help="Nelder-Mead iterations per start and class (two starts and a restart).",
    ),
    behaviour: Path = typer.Option(
        None,
        "--behaviour",
        help="Fit SCENARIO's behaviour (and its observation model) to these real files instead; "
        "writes a behaviour overlay.",
    ),
    scenario: str = typer.Option(
        None, "--scenario", "-s", help="With --behaviour: the scenario to fit (name or .toml path)."
    ),
    trials: int = typer.Option(
        150,
        "--trials",
        min=0,
        max=TRIALS_MAX,
        help="With --behaviour: search trials after the uncalibrated behaviour (the scenario "
        "without an overlay).",
    ),
    minutes: float = typer.Option(
        3.0,
        "--minutes",
        callback=number(MINUTES_RANGE),
        help="With --behaviour: simulated minutes per trial, in [0.5, 60].",
    ),
    workers: int = typer.Option(
        2, "--workers", min=1, max=64, help="With --behaviour: trials run at a time (processes)."
    ),
    observation: str = typer.Option(
        "apollo",
        "--observation",
        help="With --behaviour: the observation preset fitted jointly (and refined by the "
        "overlay).",
    ),
    progress: bool = typer.Option(
        True, "--progress/--no-progress", help="With --behaviour: show a progress bar."
    ),
) -> None:
    """Fit the observation model per class (noise, heading flips, boxes, misses, fragments, range),
    or with --behaviour a scenario's behaviour jointly with it."""
    from tpsim.cli.common import print_table, require_data
    from tpsim.datasets.splits import load_split
    from tpsim.errors import TpsimError
    from tpsim.format.io import check_output_file, find_track_files, write_atomic
    from tpsim.format.tracks import CATEGORY_NAMES
    from tpsim.observation.calibrate import calibrate as fit

    if behaviour is not None:
        if real_dir is not None:
            raise TpsimError(
                "give the real files either as the argument or as --behaviour REAL, not both"
            )
        if scenario is None:
            raise TpsimError("--behaviour needs --scenario (the scenario to fit)")
        _behaviour(
            behaviour,
            split,
            scenario,
            out,
            overwrite,
            seed,
            trials,
            minutes,
            workers,
            observation,
            progress,
        )
        return
    if real_dir is None:
        raise TpsimError(
            "give the folder of real trajectory files (or --behaviour REAL --scenario S)"
        )
    real_dir = require_data(real_dir)
    target = check_output_file(
        out, overwrite=overwrite, inputs=find_track_files(real_dir)
    )  # before the fit
    files = load_split(real_dir, split)
    try:
        result = fit(files, seed=seed, iters=iters)
    except TpsimError as exc:  # too little data: say which
        raise TpsimError(f"{real_dir}: {exc}") from None
    command = (
        f"tpsim calibrate {real_dir} --split {split} --out {out} --seed {seed} --iters {iters}"
    )
    target.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(target, render(result, command).encode(), overwrite=overwrite)
    rows = []
    for name in CATEGORY_NAMES:
        r, s, f = result.cv_real[name], result.cv_smoothed[name], result.cv_refit[name]
        rows.append(
            [
                name,
                str(r[2]),
                f"{r[0]:.3f}",
                f"{f[0]:.3f}",
                f"{r[1]:.3f}",
                f"{f[1]:.3f}",
                f"{s[0]:.3f}",
            ]
        )
    print_table(
        f"CV one-step error [m], {len(files)} files ({split}): real vs the fitted model on "
        "smoothed real paths",
        [
            "class",
            "samples",
            "real median",
            "model median",
            "real p90",
            "model p90",
            "smoothed median",
        ],
        rows,
    )
    typer.echo(f"wrote {out}")


def _behaviour(
    real: Path,
    split: str,
    scenario: str,
    out: Path,
    overwrite: bool,
    seed: int,
    trials: int,
    minutes: float,
    workers: int,
    observation: str,
    progress: bool,
) -> None:
    """``tpsim calibrate --behaviour``: search, write the overlay atomically, print the
    comparison."""
    from tpsim.calibration.profile import CLASSES
    from tpsim.calibration.report import render as render_overlay
    from tpsim.calibration.search import Budget, calibrate_behaviour
    from tpsim.cli.common import print_table, require_data
    from tpsim.datasets.splits import load_split
    from tpsim.format.io import check_output_file, find_track_files, write_atomic
    from tpsim.simulators.scenario import resolve_scenario, scenario_files

    resolve_scenario(scenario, duration=60.0)  # a bad scenario fails before any real file is read
    real = require_data(real)
    # before the search: never an input (a real file, or a file the scenario reads, its overlay too)
    target = check_output_file(
        out, overwrite=overwrite, inputs=[*find_track_files(real), *scenario_files(scenario)]
    )
    files = load_split(real, split)
    budget = Budget(trials=trials, seed=seed, minutes=minutes, workers=workers)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=trials + 1, desc=f"calibrate {scenario}", unit="trial")

    def report(done: int, best: float) -> None:
        if bar is not None:
            bar.update(done - bar.n)
            bar.set_postfix(best=f"{best:.3f}")

    try:
        result = calibrate_behaviour(
            files, scenario, budget=budget, observation=observation, progress=report
        )
    finally:
        if bar is not None:
            bar.close()
    command = (
        f"tpsim calibrate --behaviour {real} --split {split} --scenario {scenario} --out {out} "
        f"--trials {trials} --seed {seed} --minutes {minutes:g} --workers {workers} --observation "
        f"{observation}"
    )
    target.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(target, render_overlay(result, command).encode(), overwrite=overwrite)
    rows = []
    for cls in CLASSES:
        b, a = result.check_before.parts.get(cls, {}), result.check_after.parts.get(cls, {})
        for f in sorted(b):
            rows.append([cls, f, f"{b[f]:.3f}", f"{a.get(f, float('nan')):.3f}"])
    print_table(
        f"profile distance per feature, check seed {seed + 2} (uncalibrated -> fitted)",
        ["class", "feature", "uncalibrated", "fitted"],
        rows,
    )
    typer.echo(
        f"objective: uncalibrated {result.check_before.loss:.3f} -> fitted "
        f"{result.check_after.loss:.3f} "
        f"(check seed); {result.wall_s:.0f} s"
    )
    typer.echo(f"wrote {out}")


def register(app: typer.Typer) -> None:
    app.command("calibrate")(calibrate)
