"""``tpsim stats PATH...``: density, track lengths, speeds and class mix of trajectory data;
with ``--against REAL`` the realism features per class and their W1 distance to REAL."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import typer

from tpsim.cli.options import number
from tpsim.config import Range


def _print(title: str, header: list[str], rows: list[list[str]]) -> None:
    from rich.console import Console
    from rich.markup import escape
    from rich.table import Table

    table = Table(title=escape(title))
    for i, h in enumerate(header):
        table.add_column(escape(h), justify="left" if i == 0 else "right", no_wrap=True)
    for r in rows:
        table.add_row(*(escape(c) for c in r))  # '[m/s]' is text, not rich markup
    # wide enough that labels and long paths are never cut, also when stdout is not a terminal
    width = sum(max(len(h), *(len(r[i]) for r in rows)) + 3 for i, h in enumerate(header)) + 1
    Console(width=max(width, 80)).print(table)


def _write_json(path: Path, data: dict[str, Any]) -> None:
    from tpsim.format.jsonio import write_json

    path.parent.mkdir(parents=True, exist_ok=True)
    write_json(path, data)


def _read(path: Path, split: str | None = None) -> list:
    from tpsim.datasets.splits import load_split
    from tpsim.errors import TpsimError
    from tpsim.format.io import read_folder

    if split is not None:
        if not path.exists():
            raise TpsimError(f"{path}: no such file or folder")
        return load_split(path, split)
    tracks = read_folder(path)
    if not tracks:
        raise TpsimError(f"{path}: no trajectory files (*.txt, *.txt.gz)")
    return tracks


def _realism(paths: list[Path], against: Path, split: str, moving_speed: float,
             figures: Path | None, json_out: Path | None) -> None:
    from tpsim.datasets.realism import CLASSES, compare, feature_samples, realism_rows

    ref_name = f"{against} ({split})"
    samples = {ref_name: feature_samples(_read(against, split), moving_speed)}
    for p in paths:
        samples[str(p)] = feature_samples(_read(p), moving_speed)
    r = compare(samples, ref_name, moving_speed)
    for cls in CLASSES:
        header, rows = realism_rows(r, cls)
        _print(f"tpsim stats --against: {cls} (moving: >= {moving_speed:g} m/s; W1 to {ref_name})", header, rows)
    if figures is not None:
        from tpsim.datasets.realism_plots import write_figures

        for f in write_figures(samples, figures):
            print(f"wrote {f}")
    if json_out is not None:
        _write_json(json_out, r.to_dict())


def stats(
    paths: list[Path] = typer.Argument(..., help="Trajectory files or folders; one column per path."),
    moving_speed: float = typer.Option(0.5, "--moving-speed", callback=number(Range(0, 100)), help="Steps slower than this (m/s) count as standing (left out of speeds and heading changes)."),
    json_out: Path | None = typer.Option(None, "--json", help="Also write the numbers as JSON to this file."),
    against: Path | None = typer.Option(
        None, "--against", help="Reference data (e.g. the real prediction_train): print the realism features "
        "per class and each path's 1-Wasserstein distance to it."),
    split: str = typer.Option("all", "--split", help="Files of the --against reference: train, test or all."),
    figures: Path | None = typer.Option(
        None, "--figures", help="With --against: write one overlaid histogram per feature (PNG) into this folder."),
) -> None:
    """Print agents per frame, tracks and track length per class, speeds of moving agents, class shares;
    with --against, the realism features (speed, |acceleration|, heading change, CV one-step error,
    nearest neighbour, track duration, gaps) per class and their W1 distance to the reference."""
    from tpsim.datasets.splits import SPLITS
    from tpsim.errors import TpsimError

    if split not in SPLITS:
        raise TpsimError(f"--split: unknown split {split!r} (choose from {', '.join(SPLITS)})")
    if against is None and figures is not None:
        raise TpsimError("--figures needs --against REAL")
    if against is not None:
        _realism(paths, against, split, moving_speed, figures, json_out)
        return

    from tpsim.datasets.stats import compute_stats, stats_rows

    results = {str(p): compute_stats(_read(p), moving_speed) for p in paths}
    _, rows = stats_rows(list(results.values()))
    _print(f"tpsim stats (moving: >= {moving_speed:g} m/s)", ["statistic", *results], rows)
    if json_out is not None:
        _write_json(json_out, {k: v.to_dict() for k, v in results.items()})


def register(app: typer.Typer) -> None:
    app.command("stats")(stats)
