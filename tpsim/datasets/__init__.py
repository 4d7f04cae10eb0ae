"""Prediction samples cut from tracks: ``Window`` (observed + future) and ``Scene`` (observed
only)."""

from tpsim.datasets.splits import apollo_dir, load_split, split_files
from tpsim.datasets.windows import Scene, Window, cut_windows, scene_extent

__all__ = [
    "Scene",
    "Window",
    "apollo_dir",
    "cut_windows",
    "load_split",
    "scene_extent",
    "split_files",
]
