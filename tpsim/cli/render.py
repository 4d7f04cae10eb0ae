"""``tpsim render``: animate a run (boxes, predictions refreshed every frame) on its map into a GIF
or MP4."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import typer

from tpsim.cli.options import HORIZON_MAX, THREADS_MAX, number
from tpsim.errors import TpsimError
from tpsim.viz.animation import FPS_RANGE


def render(
    path: Path = typer.Argument(
        ..., help="A run folder (with metadata.json) or one trajectory file."
    ),
    model: list[str] = typer.Option(
        None, "--model", "-m", help="Predictor name or checkpoint path (repeat for several)."
    ),
    start: int = typer.Option(None, "--from", help="First frame id (default: the first frame)."),
    frames: int = typer.Option(None, min=1, help="Frames to draw (default: all from --from)."),
    out: Path = typer.Option(..., help="Output clip: .gif (Pillow) or .mp4 (imageio-ffmpeg)."),
    overwrite: bool = typer.Option(False, "--overwrite", help="Replace --out if it exists."),
    ids: bool = typer.Option(False, "--ids", help="Label every agent with its object id."),
    fps: float = typer.Option(
        2.0, callback=number(FPS_RANGE), help="Frames per second of the clip (2 = real time)."
    ),
    obs: int = typer.Option(
        4, min=1, max=HORIZON_MAX, help="Observed frames each prediction uses."
    ),
    pred: int = typer.Option(6, min=1, max=HORIZON_MAX, help="Predicted frames."),
    threads: int = typer.Option(
        1, min=1, max=THREADS_MAX, help="CPU threads for torch (learned models)."
    ),
) -> None:
    """Draw every frame of a run (or a slice of it) with each model's prediction, on the road map
    where there is one."""
    import sys

    from tpsim.models.predictors.registry import make_predictor
    from tpsim.viz.animation import FORMATS, frames_from_tracks, write_clip
    from tpsim.viz.maps import map_for_run, minute_of, signal_colours, signal_states

    if out.suffix not in FORMATS:
        raise TpsimError(f"{out}: unknown clip format {out.suffix!r} (use {' or '.join(FORMATS)})")
    from tpsim.format.io import check_output_file

    target = check_output_file(
        out, overwrite=overwrite, inputs=[path] if path.is_file() else []
    )  # before the work
    predictors = {m: make_predictor(m, obs, pred) for m in dict.fromkeys(model or [])}
    if "torch" in sys.modules:
        sys.modules["torch"].set_num_threads(threads)
    from tpsim.simulators.recording import FRAMES_PER_FILE

    tracks = _read_run(path)
    road = map_for_run(path)
    states = signal_states(path)
    # a run folder's frames are run frames already; one file's restart at its minute
    offset = minute_of(path) * FRAMES_PER_FILE if path.is_file() else 0
    lights = (
        (lambda f: signal_colours(road, states, offset + f))
        if road is not None and states
        else None
    )
    clip = frames_from_tracks(tracks, predictors, start, frames, obs, pred, signals=lights)
    title = f"{path.name}" + (f": {', '.join(predictors)} predictions" if predictors else "")
    write_clip(clip, target, road=road, fps=fps, ids=ids, title=title, overwrite=overwrite)
    typer.echo(
        f"wrote {out} ({len(clip)} frames{', on the road map' if road is not None else ', no map'})"
    )


def _read_run(path: Path):  # noqa: ANN202  (Tracks)
    """One file, or a run folder's per-minute files joined in order (frame ids continued:
    minute k's frame f becomes ``k * FRAMES_PER_FILE + f``, the frame of the whole run)."""
    from tpsim.format.io import find_track_files, read_tracks
    from tpsim.format.tracks import Tracks
    from tpsim.simulators.recording import FRAMES_PER_FILE
    from tpsim.viz.maps import minute_of

    if not path.exists():
        raise TpsimError(f"{path}: no such file or folder")
    if path.is_file():
        return read_tracks(path)
    if not (path / "metadata.json").is_file():
        raise TpsimError(
            f"{path}: not a run folder (no metadata.json); pass one of its trajectory files"
        )
    files = sorted(find_track_files(path), key=lambda p: (minute_of(p), p.name))
    if not files:
        raise TpsimError(f"{path}: no trajectory files")
    parts = []
    for f in files:
        t = read_tracks(f)
        if len(t):
            frame = t.frame + minute_of(f) * FRAMES_PER_FILE
            cols: dict[str, Any] = {**t.columns(), "frame": frame}
            parts.append(Tracks.from_columns(**cols, source=str(f)))
    return Tracks.concat(parts, source=str(files[0]))


def register(app: typer.Typer) -> None:
    app.command("render")(render)
