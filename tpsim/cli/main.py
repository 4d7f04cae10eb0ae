"""``tpsim``: the entry point and the CLI's one exception boundary.

Every way a command can end is decided here, and nowhere else:

- success: exit 0;
- a usage error (unknown command or option, missing or malformed value, a value out of range,
  bare ``tpsim``): the usage line and the reason on stderr, exit 2 (click's convention);
- a ``TpsimError`` (bad input, a refused output path, a simulator crash): ``tpsim: error: ...``,
  exit 1;
- Ctrl-C / SIGINT: ``tpsim: interrupted``, exit 130 (commands write through temporary paths, so
  nothing partial is left);
- SIGTERM: the same, exit 143;
- an unanticipated ``OSError``: ``tpsim: error: FILE: reason``, exit 1;
- any other exception is a bug: ``tpsim: internal error: ...`` on one line, exit 70
  (``TPSIM_DEBUG=1`` re-raises it with its traceback).

typer >= 0.29 vendors click (``typer._click``) and its exceptions are not click's, so both families
are caught. The command is invoked with click's ``make_context``/``invoke`` rather than through
typer's ``__call__``, which would swallow a KeyboardInterrupt into a silent exit status.
"""

from __future__ import annotations

import os
import signal
import sys
from collections.abc import Sequence
from types import FrameType

import typer
import typer.main

from tpsim import __version__
from tpsim.cli import (
    calibrate,
    evaluate,
    generate,
    inspect,
    plan_eval,
    plot,
    predict,
    realism,
    render,
    stats,
    sweep,
    train,
    validate,
)
from tpsim.errors import TpsimError

app = typer.Typer(
    name="tpsim",
    help="Trajectory prediction of heterogeneous traffic: real data, SUMO and highway-env, "
    "TrafficPredict.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

for _module in (
    validate,
    stats,
    realism,
    calibrate,
    generate,
    evaluate,
    predict,
    train,
    sweep,
    plot,
    inspect,
    render,
    plan_eval,
):
    _module.register(app)

EXIT_USAGE = 2
EXIT_INTERNAL = 70  # sysexits.h EX_SOFTWARE
EXIT_INTERRUPTED = 128 + signal.SIGINT
EXIT_TERMINATED = 128 + signal.SIGTERM


def _version(value: bool) -> None:
    if value:
        typer.echo(f"tpsim {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(
        False, "--version", callback=_version, is_eager=True, help="Print the version."
    ),
) -> None:
    """tpsim: predict the trajectories of cars, trucks, bicycles and pedestrians."""


class Terminated(BaseException):
    """SIGTERM arrived; raised in the main thread so that every ``finally`` runs (temp paths go)."""


def _exception_families() -> tuple[
    tuple[type[BaseException], ...],
    tuple[type[BaseException], ...],
    tuple[type[BaseException], ...],
]:
    """(click-style exceptions with ``show()``, Exit-like, Abort-like) of typer and of click."""
    shown: list[type[BaseException]] = []
    exits: list[type[BaseException]] = [typer.Exit]
    aborts: list[type[BaseException]] = [typer.Abort]
    try:
        from typer.exceptions import TyperException

        shown.append(TyperException)
    except ImportError:  # typer < 0.29 re-exports click's classes
        pass
    try:
        import click

        shown.append(click.ClickException)
        exits.append(click.exceptions.Exit)
        aborts.append(click.exceptions.Abort)
    except ImportError:  # typer >= 0.29 does not need click installed
        pass
    return tuple(shown), tuple(exits), tuple(aborts)


def _on_sigterm(signum: int, frame: FrameType | None) -> None:
    raise Terminated()


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI on ``argv`` (default ``sys.argv[1:]``); returns the exit status (see the module
    docstring)."""
    args = list(sys.argv[1:] if argv is None else argv)
    shown, exits, aborts = _exception_families()
    command = typer.main.get_command(app)
    previous = signal.getsignal(signal.SIGTERM)
    in_main_thread = _is_main_thread()
    if in_main_thread:
        signal.signal(signal.SIGTERM, _on_sigterm)
    try:
        with command.make_context("tpsim", args) as ctx:
            command.invoke(ctx)
    except TpsimError as exc:
        print(f"tpsim: error: {_one_line(str(exc))}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("tpsim: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except Terminated:
        print("tpsim: terminated", file=sys.stderr)
        return EXIT_TERMINATED
    except exits as exc:
        return int(getattr(exc, "exit_code", 0) or 0)
    except aborts:
        print("tpsim: aborted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except shown as exc:
        if type(exc).__name__ == "NoArgsIsHelpError":  # bare `tpsim`: the help is the usage
            # a click.UsageError: rich help prints itself and its message is ""
            text = str(getattr(exc, "format_message", str)())
            if text.strip():
                print(text, file=sys.stderr)
            return EXIT_USAGE
        if getattr(exc, "exit_code", 1) == EXIT_USAGE and getattr(exc, "ctx", None) is None:
            # raised by the parser before a context existed: still give the usage line
            print(
                f"Usage: tpsim {_command_name(args)}[OPTIONS]\nTry 'tpsim --help' for help.\n",
                file=sys.stderr,
            )
        exc.show()  # type: ignore[attr-defined]
        return int(getattr(exc, "exit_code", 1))
    except BrokenPipeError:  # `tpsim ... | head`: the reader left, nothing to report
        return 1
    except OSError as exc:  # a file system refusal no command anticipated (disk full, permissions)
        where = f"{exc.filename}: " if getattr(exc, "filename", None) else ""
        print(f"tpsim: error: {where}{exc.strerror or exc}", file=sys.stderr)
        return 1
    except Exception as exc:  # a bug: one line by default, the traceback on request
        if os.environ.get("TPSIM_DEBUG"):
            raise
        print(
            f"tpsim: internal error: {type(exc).__name__}: {_one_line(str(exc))} "
            "(a bug in tpsim; TPSIM_DEBUG=1 shows the traceback)",
            file=sys.stderr,
        )
        return EXIT_INTERNAL
    finally:
        if in_main_thread:
            signal.signal(signal.SIGTERM, previous)
    return 0


def _command_name(args: list[str]) -> str:
    """``"COMMAND "`` when ``args`` start with a known command, else ``""``."""
    known = {c.name for c in app.registered_commands}
    return f"{args[0]} " if args and args[0] in known else ""


def _is_main_thread() -> bool:
    import threading

    return threading.current_thread() is threading.main_thread()


def _one_line(text: str) -> str:
    """A message on one line: later lines are joined (a message must never look like a
    traceback)."""
    return " ".join(part.strip() for part in text.strip().splitlines() if part.strip())


def run() -> None:
    """Console-script entry point."""
    sys.exit(main())


if __name__ == "__main__":
    run()
