"""The trajectory format shared by real data, simulators and models."""

from tpsim.errors import FormatError
from tpsim.format.io import find_track_files, read_folder, read_tracks, write_tracks
from tpsim.format.tracks import (
    CATEGORY_NAMES,
    FPS,
    FRAME_DT,
    AgentType,
    Category,
    Tracks,
    category_of,
)

__all__ = [
    "CATEGORY_NAMES",
    "FPS",
    "FRAME_DT",
    "AgentType",
    "Category",
    "FormatError",
    "Tracks",
    "category_of",
    "find_track_files",
    "read_folder",
    "read_tracks",
    "write_tracks",
]
