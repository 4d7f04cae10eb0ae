"""Reading speed of the trajectory reader against numpy.loadtxt on the real train folder.

Command: python -m benchmarks.io_speed   (writes results/io_speed.md and .json)
"""

from __future__ import annotations

import numpy as np

from benchmarks._result import timed, write_result
from tpsim.datasets.splits import apollo_dir
from tpsim.format.io import find_track_files, read_folder


def main() -> None:
    folder = apollo_dir() / "prediction_train"
    files = find_track_files(folder)
    rows = sum(len(t) for t in read_folder(folder))
    tpsim_s = timed(read_folder, folder, repeats=5).best
    loadtxt_s = timed(lambda: [np.loadtxt(f) for f in files], repeats=5).best
    result = {
        "files": len(files),
        "rows": rows,
        "tpsim_read_folder_s": round(tpsim_s, 4),
        "numpy_loadtxt_s": round(loadtxt_s, 4),
        "ratio_tpsim_over_loadtxt": round(tpsim_s / loadtxt_s, 3),
        "note": "best of 5; tpsim also validates every line (types, duplicates, frame order)",
    }
    md = (
        "# Reading the real train folder\n\n"
        f"| reader | seconds for {len(files)} files, {rows} rows |\n|---|---|\n"
        f"| tpsim.format.read_folder (parse + validate) | {tpsim_s:.3f} |\n"
        f"| numpy.loadtxt (parse only, baseline) | {loadtxt_s:.3f} |\n\n"
        f"Ratio tpsim / loadtxt: {tpsim_s / loadtxt_s:.2f} (best of 5 runs each).\n"
    )
    write_result("io_speed", result, md, threads=1)
    print(md)


if __name__ == "__main__":
    main()
