"""Where SUMO and the shipped networks live: the ``eclipse-sumo`` wheel and ``sumo_nets/``
(package data, ``tpsim.resources``)."""

from __future__ import annotations

import contextlib
import os
import subprocess
import sys
from collections.abc import Callable, Iterator
from pathlib import Path

from tpsim.errors import TpsimError
from tpsim.resources import data_dir


def nets_dir() -> Path:
    """The shipped networks' folder (``sumo_nets/``)."""
    return data_dir("sumo_nets")


def sumo_home() -> Path:
    """``$SUMO_HOME`` of the ``eclipse-sumo`` wheel (binaries under ``bin/``, scripts under
    ``tools/``)."""
    try:
        import sumo
    except ImportError:
        raise TpsimError(
            "SUMO is not installed: pip install eclipse-sumo libsumo sumolib"
        ) from None
    return Path(sumo.SUMO_HOME)


def sumo_binary(name: str) -> Path:
    """Path of a SUMO executable (``sumo``, ``netconvert``, ``netgenerate``, ...)."""
    path = sumo_home() / "bin" / name
    if not path.exists():
        raise TpsimError(f"{path}: SUMO executable {name!r} not found in the eclipse-sumo wheel")
    return path


def sumo_env() -> dict[str, str]:
    """The environment for SUMO subprocesses (``SUMO_HOME`` set, so XML validation works)."""
    return {**os.environ, "SUMO_HOME": str(sumo_home())}


def run_tool(name: str, args: list[str], cwd: Path | None = None) -> str:
    """Run a SUMO executable; raises ``TpsimError`` with its error output when it fails."""
    cmd = [str(sumo_binary(name)), *args]
    proc = subprocess.run(cmd, cwd=cwd, env=sumo_env(), capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        lines = [ln for ln in (proc.stderr + proc.stdout).splitlines() if ln.strip()]
        errors = [ln for ln in lines if ln.startswith("Error")] or lines[-3:]
        raise TpsimError(f"{name} failed (exit {proc.returncode}): {' / '.join(errors)}")
    return proc.stdout


@contextlib.contextmanager
def sumo_messages(log: Path) -> Iterator[Callable[[BaseException], str]]:
    """While the block runs, what libsumo writes to this process's stderr (its ``Error: ...`` lines,
    several per failure) goes to ``log`` instead of the user's terminal.

    Yields ``explain(exc)``: SUMO's own error lines, joined on one line, else ``str(exc)``
    (libsumo's exception often says only "Process Error"). The file descriptor is redirected, not
    ``sys.stderr``: SUMO is C++ and writes to descriptor 2 directly.
    """
    sys.stderr.flush()
    saved = os.dup(2)
    fd = os.open(log, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o600)
    try:
        os.dup2(fd, 2)
    finally:
        os.close(fd)

    def explain(exc: BaseException) -> str:
        try:
            text = log.read_text(encoding="utf-8", errors="replace")
        except OSError:
            text = ""
        errors = [
            ln.removeprefix("Error:").strip() for ln in text.splitlines() if ln.startswith("Error:")
        ]
        return "; ".join(dict.fromkeys(e for e in errors if e)) or str(exc)

    try:
        yield explain
    finally:
        sys.stderr.flush()
        os.dup2(saved, 2)
        os.close(saved)


def known_networks() -> list[str]:
    """Names of the networks built under ``sumo_nets/``."""
    return sorted(p.name[: -len(".net.xml")] for p in nets_dir().glob("*.net.xml"))


def resolve_network(network: str, base: Path | None = None) -> Path:
    """A network given by name (``sumo_nets/<name>.net.xml``) or by path (relative to ``base``)."""
    if not network.endswith(".xml") and not network.endswith(".xml.gz") and "/" not in network:
        path = nets_dir() / f"{network}.net.xml"
        if not path.exists():
            raise TpsimError(
                f"unknown network {network!r} (known: {', '.join(known_networks()) or 'none'}; "
                "or give a path to a .net.xml file)"
            )
        return path
    path = Path(network)
    if not path.is_absolute() and base is not None and not path.exists():
        path = base / path
    if not path.is_file():
        raise TpsimError(f"{network}: no such SUMO network file")
    return path
