"""A tiny seeded traffic generator for sweep tests that need no simulator (cache, resume,
report)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from tpsim.format.tracks import Tracks
from tpsim.simulators.recording import write_run

CALLS_FILE = "calls.log"  # each generation appends the cell name here (to count regenerations)


def fake_tracks(
    density: float,
    seed: int,
    duration: float = 40.0,
    pedestrians: float = 1.0,
    bicycles: float = 1.0,
) -> Tracks:
    """Cars, pedestrians and bicycles on gently curving paths; agent count grows with density,
    pedestrians and bicycles also with their multipliers."""
    rng = np.random.default_rng(seed)
    frames = int(duration * 2)
    n = max(2, int(round(2 * density)))
    types = [1] * n + [3] * int(round(n * pedestrians)) + [4] * int(round(n * bicycles))
    cols: dict[str, list] = {
        k: [] for k in ("frame", "object_id", "object_type", "x", "y", "length")
    }
    for a, otype in enumerate(types):
        speed = {1: 8.0, 3: 1.3, 4: 4.0}[otype] * rng.uniform(0.7, 1.3)  # [m/s]
        turn = rng.normal(0, 0.05)  # [rad/s]
        start = int(rng.integers(0, frames // 3))
        life = int(rng.integers(frames // 3, frames))
        x, y, h = rng.uniform(-40, 40), rng.uniform(-40, 40), rng.uniform(-np.pi, np.pi)
        for f in range(start, min(frames, start + life)):
            cols["frame"].append(f)
            cols["object_id"].append(a + 1)
            cols["object_type"].append(otype)
            cols["x"].append(x)
            cols["y"].append(y)
            cols["length"].append(4.5 if otype == 1 else 1.0)
            h += turn * 0.5 + rng.normal(0, 0.02)
            x += speed * 0.5 * np.cos(h)
            y += speed * 0.5 * np.sin(h)
    return Tracks.from_columns(**{k: np.array(v) for k, v in cols.items()})


def fake_generate(cell, out: Path) -> Path:
    """A ``Generator`` for ``ensure_cell`` / ``run_sweep``."""
    out = Path(out)
    # out is <sweep out>/cells/.<name>.*.partial/<name>: count beside cells/
    with open(out.parents[2] / CALLS_FILE, "a", encoding="utf-8") as fh:
        fh.write(cell.name + "\n")
    tracks = fake_tracks(
        cell.density, cell.seed, cell.duration or 40.0, cell.pedestrians, cell.bicycles
    )
    meta = {
        "scenario": cell.scenario,
        "density": cell.density,
        "seed": cell.seed,
        "duration_s": cell.duration,
        **{
            k: v
            for k, v in (("pedestrians", cell.pedestrians), ("bicycles", cell.bicycles))
            if v != 1.0
        },
    }
    return write_run(out, tracks, meta, prefix=cell.label)


def failing_generate(cell, out: Path) -> Path:
    """Writes part of a cell, then fails: an interruption in the middle of generation."""
    out = Path(out)
    out.mkdir(parents=True)
    (out / f"{cell.label}_0_frame.txt").write_text("0 1 1 0.0 0.0\n")
    raise RuntimeError(f"simulated crash while generating {cell.name}")


def fail_dense_generate(cell, out: Path) -> Path:
    """Like ``fake_generate``, but the cells of density >= 2 crash half-way."""
    if cell.density >= 2:
        return failing_generate(cell, out)
    return fake_generate(cell, out)


def observed_generate(cell, out: Path) -> Path:
    """Like ``fake_generate``, but writes jittered tracks with the exact ones under
    ``ground_truth/`` (the layout of an observed run)."""
    from dataclasses import replace

    out = Path(out)
    exact = fake_tracks(
        cell.density, cell.seed, cell.duration or 40.0, cell.pedestrians, cell.bicycles
    )
    rng = np.random.default_rng(cell.seed)
    noisy = replace(
        exact,
        x=exact.x + rng.normal(0, 0.3, len(exact)),
        y=exact.y + rng.normal(0, 0.3, len(exact)),
    )
    meta = {
        "scenario": cell.scenario,
        "density": cell.density,
        "seed": cell.seed,
        "duration_s": cell.duration,
    }
    write_run(out, noisy, meta, prefix=cell.label)
    write_run(out / "ground_truth", exact, meta, prefix=cell.label)
    return out
