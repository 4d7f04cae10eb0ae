"""Where the shipped data lives: ``scenarios/`` and ``sumo_nets/``, as package data or in a
checkout.

An installed wheel carries both folders under ``tpsim/_data/`` (``setup.py``) and they are found
through ``importlib.resources``; in a source checkout (editable installs, ``PYTHONPATH``) they are
the repository's top-level folders. Nothing is resolved at import time.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from tpsim.errors import TpsimError

SHIPPED = ("scenarios", "sumo_nets")


def data_dir(name: str) -> Path:
    """The folder of shipped data ``name`` (``"scenarios"`` or ``"sumo_nets"``) on the file
    system."""
    if name not in SHIPPED:
        raise ValueError(f"no shipped data folder {name!r} (known: {', '.join(SHIPPED)})")
    packaged = resources.files("tpsim") / "_data" / name
    if packaged.is_dir():
        # SUMO reads networks by path, so the data must be real files (wheels install unzipped)
        if not isinstance(packaged, Path):
            raise TpsimError(
                f"tpsim's {name} are inside an archive ({packaged}); install tpsim unzipped"
            )
        return packaged
    return Path(__file__).resolve().parents[1] / name
