"""``tpsim evaluate``: score a predictor on real or synthetic data."""

from __future__ import annotations

from pathlib import Path

import typer

from tpsim.cli.common import (
    check_results_folder,
    default_data,
    file_name,
    prediction_targets,
    print_table,
    require_data,
    slug,
    write_result,
)
from tpsim.cli.options import HORIZON_MAX, SAMPLES_MAX, SEED_MAX
from tpsim.models.predictors.registry import model_help


def evaluate(
    model: str = typer.Option(
        "cv", "--model", "-m", help=f"Predictor name ({model_help()}) or checkpoint path."
    ),
    data: Path = typer.Option(
        None,
        "--data",
        "-d",
        help="Trajectory file or folder [default: $TPSIM_APOLLO_DIR/prediction_train].",
    ),
    split: str = typer.Option(
        "all", help="Files to use: train, test (sorted index % 5 == 4) or all."
    ),
    obs: int = typer.Option(4, min=1, max=HORIZON_MAX, help="Observed frames (2 per second)."),
    pred: int = typer.Option(6, min=1, max=HORIZON_MAX, help="Predicted frames."),
    samples: int = typer.Option(
        0,
        min=0,
        max=SAMPLES_MAX,
        help="Also report best-of-K ADE/FDE from K samples of the predicted distribution.",
    ),
    seed: int = typer.Option(0, min=0, max=SEED_MAX, help="Seed for --samples."),
    out: Path = typer.Option(Path("results"), help="Folder for <name>.json and <name>.md."),
    name: str = typer.Option(None, help="Result name [default: <model>_<split>_o<obs>p<pred>]."),
    export: Path = typer.Option(
        None,
        help="Also write the predictions in the ApolloScape result layout (a file for "
        "one input file, or a folder: <name>_pred.txt per input file).",
    ),
    overwrite: bool = typer.Option(False, "--overwrite", help="Replace --export files that exist."),
    progress: bool = typer.Option(True, help="Show a progress bar."),
) -> None:
    """Predict every evaluation window and print ADE/FDE per category, WSADE and WSFDE."""
    from tpsim.datasets.splits import split_files
    from tpsim.datasets.windows import cut_windows
    from tpsim.errors import TpsimError
    from tpsim.format.io import check_writable, find_track_files, read_tracks, write_tracks
    from tpsim.metrics.evaluation import evaluate_windows, predictions_to_tracks
    from tpsim.models.predictors.registry import make_predictor

    if name is not None:
        file_name(name)
    data = require_data(data or default_data())
    predictor = make_predictor(model, obs, pred)
    files = split_files(find_track_files(data), split)
    if not files:
        raise TpsimError(f"{data}: no trajectory files in split {split!r}")
    name = name or slug(f"{predictor.name}_{split}_o{obs}p{pred}")
    out = check_results_folder(out, [name])  # every output is checked before the work
    targets = {}
    if export is not None:
        files, paths = prediction_targets(
            data, files, export, overwrite=overwrite, option="--export"
        )
        targets = {str(f): p for f, p in zip(files, paths, strict=True)}
    tracks = [read_tracks(f) for f in files]
    windows = [w for t in tracks for w in cut_windows(t, obs, pred)]
    if not windows:
        raise TpsimError(
            f"{data}: no window of {obs}+{pred} frames with a scored agent in split {split!r}"
        )
    collected: list = []
    report = evaluate_windows(
        predictor, windows, samples=samples, seed=seed, progress=progress, predictions=collected
    )
    report.meta.update({"data": str(data), "split": split})
    print_table(
        f"{report.model} on {data.name} ({split}): {report.windows} windows, obs {obs} / pred "
        f"{pred}",
        report.header(),
        report.rows(),
    )
    typer.echo(f"WSADE {report.wsade:.3f} m  WSFDE {report.wsfde:.3f} m")
    if samples:
        d = report.to_dict()
        typer.echo(
            f"best of {samples}: WSADE {d['best_of_wsade'] or float('nan'):.3f} m  WSFDE "
            f"{d['best_of_wsfde'] or float('nan'):.3f} m"
        )
    exports = (
        [(p, targets[p.source]) for p in predictions_to_tracks(windows, collected)]
        if export is not None
        else []
    )
    for part, path in exports:  # refuse before writing anything: no file that validate would reject
        check_writable(part, path, layout="result")
    j, m = write_result(out, name, report.to_dict(), report.to_markdown())
    typer.echo(f"wrote {j} and {m}")
    for part, path in exports:
        write_tracks(part, path, layout="result", overwrite=overwrite)
    if exports:
        typer.echo(f"wrote predictions to {export}")


def register(app: typer.Typer) -> None:
    app.command("evaluate")(evaluate)
