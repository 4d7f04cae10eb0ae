"""Reading speed of the trajectory reader against numpy.loadtxt on the real train folder.

Command: .venv/bin/python -m benchmarks.io_speed   (writes results/io_speed.md and .json)
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from tpsim.datasets.splits import apollo_dir
from tpsim.format.io import find_track_files, read_folder, write_atomic
from tpsim.format.jsonio import to_json


def _best_of(fn, repeats: int = 5) -> float:
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    folder = apollo_dir() / "prediction_train"
    files = find_track_files(folder)
    rows = sum(len(t) for t in read_folder(folder))
    tpsim_s = _best_of(lambda: read_folder(folder))
    loadtxt_s = _best_of(lambda: [np.loadtxt(f) for f in files])
    result = {
        "files": len(files), "rows": rows,
        "tpsim_read_folder_s": round(tpsim_s, 4), "numpy_loadtxt_s": round(loadtxt_s, 4),
        "ratio_tpsim_over_loadtxt": round(tpsim_s / loadtxt_s, 3),
        "note": "best of 5; tpsim also validates every line (types, duplicates, frame order)",
    }
    md = (
        "# Reading the real train folder\n\n"
        "Command: `.venv/bin/python -m benchmarks.io_speed`\n\n"
        f"| reader | seconds for {len(files)} files, {rows} rows |\n|---|---|\n"
        f"| tpsim.format.read_folder (parse + validate) | {tpsim_s:.3f} |\n"
        f"| numpy.loadtxt (parse only, baseline) | {loadtxt_s:.3f} |\n\n"
        f"Ratio tpsim / loadtxt: {tpsim_s / loadtxt_s:.2f} (best of 5 runs each).\n"
    )
    out = Path("results")
    out.mkdir(exist_ok=True)
    write_atomic(out / "io_speed.json", to_json(result).encode())
    write_atomic(out / "io_speed.md", md.encode())
    print(md)


if __name__ == "__main__":
    main()
