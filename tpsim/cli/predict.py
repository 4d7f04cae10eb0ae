"""``tpsim predict``: forecast beyond every observed sequence of a file, in the challenge's result
layout."""

from __future__ import annotations

from pathlib import Path

import typer

from tpsim.cli.options import HORIZON_MAX, THREADS_MAX
from tpsim.datasets.splits import require_data
from tpsim.models.predictors.registry import model_help


def predict(
    model: str = typer.Option(
        "trafficpredict",
        "--model",
        "-m",
        help=f"Predictor name ({model_help()}) or checkpoint path.",
    ),
    data: Path = typer.Option(
        ...,
        "--data",
        "-d",
        help="Trajectory file or folder (e.g. prediction_test/prediction_test.txt).",
    ),
    obs: int = typer.Option(
        6,
        min=1,
        max=HORIZON_MAX,
        help="Observed frames the model looks at (the last ones of each sequence).",
    ),
    pred: int = typer.Option(
        6, min=1, max=HORIZON_MAX, help="Frames to predict after each sequence."
    ),
    out: Path = typer.Option(
        ...,
        help="Result file (one input file), or a folder for <name>_pred.txt per input file "
        "(a folder --data needs a folder).",
    ),
    overwrite: bool = typer.Option(False, "--overwrite", help="Replace result files that exist."),
    threads: int = typer.Option(
        1,
        min=1,
        max=THREADS_MAX,
        help="CPU threads for torch (TP's operations are small: more threads pay "
        "off only on an idle machine, see results/predict_speed.md).",
    ),
) -> None:
    """Predict the frames after each run of consecutive frames for every agent of its last frame.

    Writes `frame_id object_id object_type x y`, frame ids continuing the sequence's numbering.
    """
    from tpsim.cli.common import prediction_targets
    from tpsim.errors import TpsimError
    from tpsim.format.io import find_track_files, read_tracks, write_tracks
    from tpsim.models.predictors.forecast import forecast_tracks
    from tpsim.models.predictors.registry import make_predictor

    data = require_data(data)
    files = find_track_files(data)
    if not files:
        raise TpsimError(f"{data}: no trajectory files (*.txt, *.txt.gz)")
    files, targets = prediction_targets(data, files, out, overwrite=overwrite)  # before any work
    predictor = make_predictor(model, obs, pred)
    if hasattr(predictor, "model"):
        import torch

        torch.set_num_threads(threads)
    results = [
        forecast_tracks(predictor, read_tracks(f), obs, pred) for f in files
    ]  # all, before writing any
    for r, target in zip(results, targets, strict=True):
        write_tracks(r, target, layout="result", overwrite=overwrite)
    rows = sum(len(r) for r in results)
    frames = sum(len(r.frames) for r in results)
    typer.echo(f"{predictor.name}: {frames} predicted frames, {rows} rows -> {out}")


def register(app: typer.Typer) -> None:
    app.command("predict")(predict)
