"""Where the real data lies and the fixed train/test split of its files."""

from __future__ import annotations

import os
from pathlib import Path

from tpsim.errors import TpsimError
from tpsim.format.io import find_track_files, read_tracks
from tpsim.format.tracks import Tracks

SPLITS = ("train", "test", "all")
DOWNLOAD_HINT = (
    "download the ApolloScape trajectory data (prediction_train.zip) from "
    "https://apolloscape.auto/trajectory.html, unzip it and set TPSIM_APOLLO_DIR to the folder "
    "holding prediction_train/"
)


def apollo_dir() -> Path:
    """``$TPSIM_APOLLO_DIR``, else ``../shared/data/apolloscape`` (from the working folder, then the
    repo)."""
    env = os.environ.get("TPSIM_APOLLO_DIR")
    if env:
        return Path(env)
    here = Path("../shared/data/apolloscape")
    if here.exists():
        return here
    return Path(__file__).resolve().parents[2].parent / "shared" / "data" / "apolloscape"


def default_data() -> Path:
    """The real training files: ``$TPSIM_APOLLO_DIR/prediction_train``."""
    return apollo_dir() / "prediction_train"


def require_data(path: Path) -> Path:
    """``path`` if it exists, else a clear error that says how to get the real data."""
    if not path.exists():
        raise TpsimError(f"{path}: no such file or folder; {DOWNLOAD_HINT}")
    return path


def split_files(files: list[Path], split: str) -> list[Path]:
    """The files of ``split``: sorted by name, the file with 0-based index i is test when i % 5 ==
    4."""
    if split not in SPLITS:
        raise TpsimError(f"unknown split {split!r} (choose from {', '.join(SPLITS)})")
    files = sorted(files, key=lambda p: p.name)
    if split == "all":
        return files
    return [f for i, f in enumerate(files) if (i % 5 == 4) == (split == "test")]


def load_split(data: str | os.PathLike[str], split: str = "all") -> list[Tracks]:
    """Read the files of ``split`` under ``data`` (a file or a folder)."""
    files = split_files(find_track_files(data), split)
    if not files:
        raise TpsimError(f"{data}: no trajectory files in split {split!r}")
    return [read_tracks(f) for f in files]
