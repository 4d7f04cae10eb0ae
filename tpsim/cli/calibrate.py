"""``tpsim calibrate``: fit the observation model per class from real tracks, write its TOML."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import typer

from tpsim.cli.options import SEED_MAX

ITERS_MAX = 100_000  # Nelder-Mead iterations: a bound far beyond the 150 a fit needs to converge

if TYPE_CHECKING:
    from tpsim.observation.calibrate import Calibration


def _g(v: float) -> float | int | bool | str | list:
    """Five significant digits: the file is read by people, and the fit is not more precise."""
    return float(f"{v:.5g}") if isinstance(v, float) else v


def render(calibration: Calibration, command: str) -> str:
    """The TOML text: a header naming the command and the fit's report, then the parameters."""
    from tpsim.config import to_toml
    from tpsim.format.tracks import CATEGORY_NAMES
    from tpsim.observation import config_to_table

    lines = [
        "# Observation model fitted by `tpsim calibrate` (see tpsim/observation/calibrate.py).",
        f"# command: {command}",
        "# CV one-step error [m] (predict t+1 from t-1, t): median / p90 per class",
        "#   real | smoothed real (stand-in truth) | smoothed + this model (recorder, misses off)",
    ]
    for name in CATEGORY_NAMES:
        r, s, f = calibration.cv_real[name], calibration.cv_smoothed[name], calibration.cv_refit[name]
        lines.append(f"#   {name:10s} {r[0]:.3f} / {r[1]:.3f} | {s[0]:.3f} / {s[1]:.3f} | {f[0]:.3f} / {f[1]:.3f}  (n={r[2]})")
    table = config_to_table(calibration.config)
    table = {k: ({kk: _g(vv) for kk, vv in v.items()} if isinstance(v, dict) else _g(v)) for k, v in table.items()}
    return "\n".join(lines) + "\n" + to_toml(table)


def calibrate(
    real_dir: Path = typer.Argument(..., help="Folder (or file) of real trajectory files, 10 columns."),
    split: str = typer.Option("all", "--split", help="train | test | all (the fixed split of tpsim.datasets)."),
    out: Path = typer.Option(Path("observation.toml"), "--out", "-o", help="Where to write the fitted TOML."),
    overwrite: bool = typer.Option(False, "--overwrite", help="Replace --out if it exists."),
    seed: int = typer.Option(0, "--seed", min=0, max=SEED_MAX, help="Seed of the simulated degradations the fit compares with."),
    iters: int = typer.Option(150, "--iters", min=1, max=ITERS_MAX,
                              help="Nelder-Mead iterations per start and class (two starts and a restart)."),
) -> None:
    """Fit the observation model per class (noise, heading flips, boxes, misses, fragments, range)."""
    from tpsim.cli.common import print_table, require_data
    from tpsim.datasets.splits import load_split
    from tpsim.errors import TpsimError
    from tpsim.format.io import check_output_file, find_track_files, write_atomic
    from tpsim.format.tracks import CATEGORY_NAMES
    from tpsim.observation.calibrate import calibrate as fit

    real_dir = require_data(real_dir)
    target = check_output_file(out, overwrite=overwrite, inputs=find_track_files(real_dir))  # before the fit
    files = load_split(real_dir, split)
    try:
        result = fit(files, seed=seed, iters=iters)
    except TpsimError as exc:  # too little data: say which
        raise TpsimError(f"{real_dir}: {exc}") from None
    command = f"tpsim calibrate {real_dir} --split {split} --out {out} --seed {seed} --iters {iters}"
    target.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(target, render(result, command).encode(), overwrite=overwrite)
    rows = []
    for name in CATEGORY_NAMES:
        r, s, f = result.cv_real[name], result.cv_smoothed[name], result.cv_refit[name]
        rows.append([name, str(r[2]), f"{r[0]:.3f}", f"{f[0]:.3f}", f"{r[1]:.3f}", f"{f[1]:.3f}", f"{s[0]:.3f}"])
    print_table(
        f"CV one-step error [m], {len(files)} files ({split}): real vs the fitted model on smoothed real paths",
        ["class", "samples", "real median", "model median", "real p90", "model p90", "smoothed median"], rows,
    )
    typer.echo(f"wrote {out}")


def register(app: typer.Typer) -> None:
    app.command("calibrate")(calibrate)
