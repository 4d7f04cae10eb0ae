"""``tpsim validate PATH...``: check trajectory files against the format."""

from __future__ import annotations

from pathlib import Path

import typer

from tpsim.errors import TpsimError


def validate(
    paths: list[Path] = typer.Argument(..., help="Trajectory files or folders to check."),
) -> None:
    """Check trajectory files (.txt or .txt.gz, 10 or 5 columns); report each problem as FILE:LINE:
    what."""
    from tpsim.format.io import validate_paths

    count, errors = validate_paths(paths)
    for err in errors[:-1]:
        typer.echo(f"tpsim: error: {err}", err=True)
    if errors:
        raise TpsimError(
            f"{errors[-1]}"
            + (
                f" ({len(errors)} problems in {count} files)"
                if len(errors) > 1 or count > 1
                else ""
            )
        )
    typer.echo(f"{count} file{'s' if count != 1 else ''} valid")


def register(app: typer.Typer) -> None:
    app.command("validate")(validate)
