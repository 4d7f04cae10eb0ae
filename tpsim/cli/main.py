"""``tpsim``: the entry point; user errors become one line on stderr and exit status 1."""

from __future__ import annotations

import sys

import click
import typer

from tpsim import __version__
from tpsim.cli import (
    calibrate,
    evaluate,
    generate,
    inspect,
    plan_eval,
    plot,
    render,
    stats,
    sweep,
    train,
    validate,
)
from tpsim.errors import TpsimError

app = typer.Typer(
    name="tpsim",
    help="Trajectory prediction of heterogeneous traffic: real data, SUMO and highway-env, TrafficPredict.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

for _module in (validate, stats, calibrate, generate, evaluate, train, sweep, plot, inspect, render,
                plan_eval):
    _module.register(app)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"tpsim {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(False, "--version", callback=_version, is_eager=True, help="Print the version."),
) -> None:
    """tpsim: predict the trajectories of cars, trucks, bicycles and pedestrians."""


def main(argv: list[str] | None = None) -> int:
    """Run the CLI; returns the exit status (0 ok, 1 user error, 2 usage error)."""
    try:
        app(args=argv, prog_name="tpsim", standalone_mode=False)
    except TpsimError as exc:
        print(f"tpsim: error: {exc}", file=sys.stderr)
        return 1
    except click.exceptions.Exit as exc:
        return exc.exit_code
    except click.ClickException as exc:
        exc.show()
        return exc.exit_code
    except click.exceptions.Abort:
        print("tpsim: aborted", file=sys.stderr)
        return 130
    except KeyboardInterrupt:
        print("tpsim: interrupted", file=sys.stderr)
        return 130
    return 0


def run() -> None:
    """Console-script entry point."""
    sys.exit(main())


if __name__ == "__main__":
    run()
