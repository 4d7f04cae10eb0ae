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
    from tpsim.format.io import write_atomic
    from tpsim.format.jsonio import to_json

    path.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(path, to_json(data).encode())


def _is_figures_folder(folder: Path) -> bool:
    """Whether ``folder`` holds nothing but the figures ``--figures`` writes (one PNG per realism
    feature)."""
    from tpsim.datasets.realism import FEATURES

    return all(p.name in {f"{name}.png" for name in FEATURES} for p in folder.iterdir())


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


def _realism(
    paths: list[Path],
    against: Path,
    split: str,
    moving_speed: float,
    figures: Path | None,
    json_out: Path | None,
) -> None:
    from tpsim.datasets.realism import CLASSES, compare, feature_samples, realism_rows

    ref_name = f"{against} ({split})"
    samples = {ref_name: feature_samples(_read(against, split), moving_speed)}
    for p in paths:
        samples[str(p)] = feature_samples(_read(p), moving_speed)
    r = compare(samples, ref_name, moving_speed)
    for cls in CLASSES:
        header, rows = realism_rows(r, cls)
        _print(
            f"tpsim stats --against: {cls} (moving: >= {moving_speed:g} m/s; W1 to {ref_name})",
            header,
            rows,
        )
    if figures is not None:
        from tpsim.datasets.realism_plots import write_figures
        from tpsim.format.outputs import staged_folder

        with staged_folder(figures) as tmp:  # the whole folder, swapped in when complete
            written = write_figures(samples, tmp)
        for f in written:
            print(f"wrote {figures / f.name}")
    if json_out is not None:
        _write_json(json_out, r.to_dict())


def stats(
    paths: list[Path] = typer.Argument(
        ..., help="Trajectory files or folders; one column per path."
    ),
    moving_speed: float = typer.Option(
        0.5,
        "--moving-speed",
        callback=number(Range(0, 100)),
        help="Steps slower than this (m/s) count as standing (left out of speeds and heading "
        "changes).",
    ),
    json_out: Path | None = typer.Option(
        None, "--json", help="Also write the numbers as JSON to this file."
    ),
    against: Path | None = typer.Option(
        None,
        "--against",
        help="Reference data (e.g. the real prediction_train): print the realism features "
        "per class and each path's 1-Wasserstein distance to it.",
    ),
    split: str = typer.Option(
        "all", "--split", help="Files of the --against reference: train, test or all."
    ),
    figures: Path | None = typer.Option(
        None,
        "--figures",
        help="With --against: write one overlaid histogram per feature (PNG) into this folder "
        "(new, or one --figures wrote: it is replaced).",
    ),
    overwrite: bool = typer.Option(
        False, "--overwrite", help="Replace the --json file if it exists."
    ),
) -> None:
    """Print agents per frame, tracks and track length per class, speeds of moving agents, class
    shares; with --against, the realism features (speed, |acceleration|, heading change, CV one-step
    error, nearest neighbour, track duration, gaps) per class and their W1 distance to the
    reference."""
    from tpsim.datasets.splits import SPLITS
    from tpsim.errors import TpsimError

    if split not in SPLITS:
        raise TpsimError(f"--split: unknown split {split!r} (choose from {', '.join(SPLITS)})")
    if against is None and figures is not None:
        raise TpsimError("--figures needs --against REAL")
    from tpsim.format.io import check_output_file, check_output_folder, find_track_files

    inputs = [
        f
        for p in [*paths, *([against] if against is not None else [])]
        if p.exists()
        for f in find_track_files(p)
    ]
    if json_out is not None:  # every output is checked before the work
        json_out = check_output_file(json_out, overwrite=overwrite, option="--json", inputs=inputs)
    if figures is not None:
        figures = check_output_folder(
            figures,
            overwrite=True,
            marker=_is_figures_folder,
            option="--figures",
            expect="it holds other files than the feature PNGs",
        )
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
