"""``tpsim stats PATH...``: density, track lengths, speeds and class mix of trajectory data."""

from __future__ import annotations

from pathlib import Path

import typer

from tpsim.cli.options import number
from tpsim.config import Range


def stats(
    paths: list[Path] = typer.Argument(..., help="Trajectory files or folders; one column per path."),
    moving_speed: float = typer.Option(0.5, "--moving-speed", callback=number(Range(0, 100)), help="[m/s] slower steps are left out of the speed percentiles."),
    json_out: Path | None = typer.Option(None, "--json", help="Also write the numbers as JSON to this file."),
) -> None:
    """Print agents per frame, tracks and track length per class, speeds of moving agents, class shares."""
    from rich.console import Console
    from rich.markup import escape
    from rich.table import Table

    from tpsim.datasets.stats import compute_stats, stats_rows
    from tpsim.errors import TpsimError
    from tpsim.format.io import read_folder
    from tpsim.format.jsonio import write_json

    results = {}
    for p in paths:
        tracks = read_folder(p)
        if not tracks:
            raise TpsimError(f"{p}: no trajectory files (*.txt, *.txt.gz)")
        results[str(p)] = compute_stats(tracks, moving_speed)
    _, rows = stats_rows(list(results.values()))
    table = Table(title=f"tpsim stats (moving: >= {moving_speed:g} m/s)")
    header = ["statistic", *results]
    for i, h in enumerate(header):
        table.add_column(escape(h), justify="left" if i == 0 else "right", no_wrap=True)
    for r in rows:
        table.add_row(*(escape(c) for c in r))  # '[m/s]' is text, not rich markup
    # wide enough that labels and long paths are never cut, also when stdout is not a terminal
    width = sum(max(len(h), *(len(r[i]) for r in rows)) + 3 for i, h in enumerate(header)) + 1
    Console(width=max(width, 80)).print(table)
    if json_out is not None:
        data = {k: v.to_dict() for k, v in results.items()}
        json_out.parent.mkdir(parents=True, exist_ok=True)
        write_json(json_out, data)


def register(app: typer.Typer) -> None:
    app.command("stats")(stats)
