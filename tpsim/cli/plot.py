"""``tpsim plot``: Fig. 5-style trajectory overlays for any data, or a sweep's figures redrawn."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from tpsim.cli.options import HORIZON_MAX, SEED_MAX
from tpsim.errors import TpsimError


def plot(
    model: list[str] = typer.Option(
        None, "--model", "-m", help="Predictor name or checkpoint path (repeat for several)."
    ),
    data: Path = typer.Option(
        None, "--data", "-d", help="Trajectory file or folder to draw windows from."
    ),
    sweep: Path = typer.Option(
        None,
        "--sweep",
        help="Redraw the summary figures of this sweep folder (from its table.json and "
        "details.json).",
    ),
    out: Path = typer.Option(
        None,
        help="Output PNG [default: <data name>_overlay.png here; with --sweep: <sweep>/plots].",
    ),
    windows: int = typer.Option(4, min=1, help="Windows to draw."),
    obs: int = typer.Option(4, min=1, max=HORIZON_MAX, help="Observed frames (2 per second)."),
    pred: int = typer.Option(6, min=1, max=HORIZON_MAX, help="Predicted frames."),
    seed: int = typer.Option(0, min=0, max=SEED_MAX, help="Picks the windows."),
    overwrite: bool = typer.Option(
        False, "--overwrite", help="Replace --out if it exists (with --data)."
    ),
) -> None:
    """Observed path, ground truth and each model's prediction, coloured by class, on a sample of
    windows."""
    from tpsim.sweep import plots

    if (data is None) == (sweep is None):
        raise TpsimError("give either --data DIR (with --model) or --sweep DIR")
    if sweep is not None:
        try:
            rows = json.loads((sweep / "table.json").read_text(encoding="utf-8"))["rows"]
            det = json.loads((sweep / "details.json").read_text(encoding="utf-8"))
        except (OSError, ValueError, KeyError) as exc:
            raise TpsimError(f"{sweep}: not a sweep output folder ({exc})") from None
        from tpsim.format.io import check_output_folder

        pdir = check_output_folder(
            out or sweep / "plots",
            overwrite=True,
            expect="it holds other files than PNGs",
            marker=lambda f: all(p.suffix == ".png" for p in f.iterdir()),
        )
        figs = plots.summary_figures(rows, det, pdir)
        typer.echo("wrote " + ", ".join(str(f) for f in figs))
        return
    from tpsim.format.io import check_output_file, find_track_files, read_folder
    from tpsim.models.predictors.registry import make_predictor

    models = model or ["cv"]
    for m in models:
        make_predictor(m, obs, pred)  # an unknown model fails before reading any data
    name = data.name.removesuffix(".gz").removesuffix(".txt")
    path = check_output_file(
        out or Path(f"{name}_overlay.png"),
        overwrite=overwrite,
        inputs=find_track_files(data) if data.exists() else [],
    )
    tracks = read_folder(data)
    if not tracks:
        raise TpsimError(f"{data}: no trajectory files")
    f = plots.overlay_figure(
        tracks,
        models,
        path,
        f"{name}: observed (solid), ground truth (dashed), predictions",
        obs,
        pred,
        windows,
        seed,
    )
    if f is None:
        raise TpsimError(f"{data}: no window of {obs}+{pred} frames with a scored agent")
    typer.echo(f"wrote {f}")


def register(app: typer.Typer) -> None:
    app.command("plot")(plot)
