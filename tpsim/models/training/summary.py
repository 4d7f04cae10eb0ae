"""What a run's checkpoints record of its data, and what a resumed run may not change."""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import asdict
from pathlib import Path
from typing import Any

from tpsim.format.tracks import Tracks
from tpsim.models.training.config import TrainConfig


def data_summary(tracks: Sequence[Tracks]) -> dict[str, Any]:
    """What a model was trained on: file names and row counts (stored in the checkpoint)."""
    return {
        "files": sorted(Path(t.source).name for t in tracks),
        "rows": int(sum(len(t) for t in tracks)),
    }


def source_summary(
    train_tracks: Sequence[Tracks],
    val_tracks: Sequence[Tracks],
    n_train: int,
    n_val: int,
    info: dict[str, Any] | None,
) -> dict[str, Any]:
    """One source of a training run as recorded in the checkpoint header."""
    return {
        **(info or {}),
        "train_files": len(train_tracks),
        "val_files": len(val_tracks),
        "train_windows": n_train,
        "val_windows": n_val,
        "rows": int(sum(len(t) for t in train_tracks) + sum(len(t) for t in val_tracks)),
    }


# what a resumed run may change: how far it goes (epochs are boundaries the schedule already has)
RESUMABLE = ("epochs", "max_minutes")


def resume_differences(
    prev: dict[str, Any], cfg: TrainConfig, sources: Sequence[dict[str, Any]]
) -> list[str]:
    """What differs between the run recorded in a checkpoint header's ``training`` table (``prev``)
    and ``cfg`` with its data (``sources``, as ``source_summary`` describes them), e.g.
    ``"obs 4 -> 6"``."""

    def plain(v: Any) -> Any:  # tuples as JSON has them
        return json.loads(json.dumps(v))

    old, now = prev.get("config", {}), plain(asdict(cfg))
    out = [
        f"{k} {old[k]!r} -> {v!r}"
        for k, v in now.items()
        if k not in RESUMABLE and k in old and old[k] != v
    ]
    before = prev.get("sources") or []
    if len(before) != len(sources):
        out.append(f"{len(before)} --data source(s) -> {len(sources)}")
    for i, (a, b) in enumerate(zip(before, plain(list(sources)), strict=False), start=1):
        for k in sorted(set(a) | set(b)):
            if a.get(k) != b.get(k):
                out.append(f"--data source {i}: {k} {a.get(k)!r} -> {b.get(k)!r}")
                break
    return out
