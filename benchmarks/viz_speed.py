"""Speed of clips and failure mining, each against a baseline measured in the same run.

Command: python -m benchmarks.viz_speed   (writes results/viz_speed.md and .json)

1. ``tpsim render`` of 120 frames (60 s) of the SUMO crossroad at density 1 to GIF, against the
   naive way of drawing the same frames: a fresh figure per frame (map, boxes, predictions
   redrawn) saved as PNG. Target: under 30 s on one core.
2. ``tpsim inspect`` of the real test split's worst 20 cases for TrafficPredict and CV
   (predictions, mining, 20 figures, page), against ``tpsim evaluate`` of the same two models
   on the same windows (predictions and scoring only). Target: under 20 s.

The process is pinned to one CPU and torch to one thread. The machine may be shared with other
jobs (the load average is recorded), so the absolute seconds are upper bounds.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np

from benchmarks._result import timed, write_result

RENDER_TARGET_S = 30.0
MINE_TARGET_S = 20.0


CPU: dict[
    str, float
] = {}  # job -> CPU seconds of this process (the wall time's share that was ours)


def _timed(fn, name: str = "") -> float:  # noqa: ANN001
    """Wall seconds of ``fn()``; its CPU seconds go to ``CPU[name]``."""
    t = timed(fn)
    CPU[name] = t.best_cpu
    return t.best


def _naive_frames(run: Path, frames: int, out: Path) -> None:
    """The baseline: one new figure per frame, everything redrawn, saved as a PNG."""
    from tpsim.cli.render import _read_run
    from tpsim.format.tracks import category_of
    from tpsim.models.predictors.registry import make_predictor
    from tpsim.viz.agents import draw_boxes
    from tpsim.viz.animation import frames_from_tracks
    from tpsim.viz.axes import frame_axes
    from tpsim.viz.maps import draw_map, map_for_run
    from tpsim.viz.predictions import draw_paths
    from tpsim.viz.style import CLASS_COLOURS, pyplot, save_png

    clip = frames_from_tracks(_read_run(run), {"cv": make_predictor("cv")}, None, frames)
    road = map_for_run(run)
    pts = np.concatenate([f.xy for f in clip])
    lo, hi = pts.min(axis=0) - 5, pts.max(axis=0) + 5
    plt = pyplot()
    for i, f in enumerate(clip):
        fig, ax = plt.subplots(figsize=(6, 6))
        draw_map(ax, road)
        draw_boxes(
            ax,
            f.xy,
            f.heading,
            f.length,
            f.width,
            [CLASS_COLOURS[int(c)] for c in category_of(f.object_type)],
        )
        draw_paths(ax, f.xy, f.predictions["cv"], "tab:orange", "o", ":")
        frame_axes(ax, lo, hi)
        save_png(fig, out / f"frame_{i:03d}.png")


def main() -> None:
    import torch

    from tpsim.cli.main import main as cli
    from tpsim.datasets.splits import apollo_dir

    os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    torch.set_num_threads(1)
    load = os.getloadavg()[0]
    real = str(apollo_dir() / "prediction_train")
    with tempfile.TemporaryDirectory() as tmp:
        tmp_path = Path(tmp)
        run = tmp_path / "cr"
        gen_s = _timed(
            lambda: cli(
                [
                    "generate",
                    "--scenario",
                    "crossroad",
                    "--duration",
                    "60",
                    "--seed",
                    "1",
                    "--out",
                    str(run),
                    "--no-progress",
                ]
            )
        )
        gif = tmp_path / "cr.gif"
        render_s = _timed(
            lambda: cli(
                ["render", str(run), "--model", "cv", "--frames", "120", "--out", str(gif)]
            ),
            "render",
        )
        gif_mb = gif.stat().st_size / 1e6
        (tmp_path / "png").mkdir()
        naive_s = _timed(lambda: _naive_frames(run, 120, tmp_path / "png"), "naive")
        models = ["--model", "trafficpredict", "--model", "cv"]
        cli(
            [
                "evaluate",
                "--model",
                "cv",
                "--data",
                real,
                "--split",
                "test",
                "--out",
                str(tmp_path / "warm"),
                "--no-progress",
            ]
        )
        eval_s = sum(
            _timed(
                lambda m=m: cli(
                    [
                        "evaluate",
                        "--model",
                        m,
                        "--data",
                        real,
                        "--split",
                        "test",
                        "--out",
                        str(tmp_path / "ev"),
                        "--no-progress",
                    ]
                ),
                f"evaluate {m}",
            )
            for m in ("trafficpredict", "cv")
        )
        CPU["evaluate"] = CPU.pop("evaluate trafficpredict") + CPU.pop("evaluate cv")
        mine_s = _timed(
            lambda: cli(
                [
                    "inspect",
                    *models,
                    "--data",
                    real,
                    "--split",
                    "test",
                    "--worst",
                    "20",
                    "--out",
                    str(tmp_path / "insp"),
                ]
            ),
            "inspect",
        )
        mine_nofig_s = _timed(
            lambda: cli(
                [
                    "inspect",
                    *models,
                    "--data",
                    real,
                    "--split",
                    "test",
                    "--worst",
                    "20",
                    "--max-figures",
                    "0",
                    "--out",
                    str(tmp_path / "insp0"),
                ]
            ),
            "inspect_nofig",
        )
    result = {
        "load_average_1min_at_start": round(load, 2),
        "sumo_generate_60s_s": round(gen_s, 2),
        "render_120_frames_gif_s": round(render_s, 2),
        "gif_mb": round(gif_mb, 2),
        "naive_png_per_frame_s": round(naive_s, 2),
        "ratio_render_over_naive": round(render_s / naive_s, 3),
        "render_target_s": RENDER_TARGET_S,
        "inspect_worst20_two_models_s": round(mine_s, 2),
        "inspect_without_figures_s": round(mine_nofig_s, 2),
        "evaluate_two_models_s": round(eval_s, 2),
        "ratio_inspect_over_evaluate": round(mine_s / eval_s, 3),
        "mine_target_s": MINE_TARGET_S,
        "cpu_s": {k: round(v, 2) for k, v in CPU.items() if k},
    }
    c = CPU
    render_row = " | ".join(
        [
            f"`tpsim render` crossroad d1, 120 frames -> GIF ({gif_mb:.1f} MB)",
            f"{render_s:.1f} ({c['render']:.1f})",
            "a new figure per frame, saved as PNG",
            f"{naive_s:.1f} ({c['naive']:.1f})",
            f"{render_s / naive_s:.2f}",
            f"< {RENDER_TARGET_S:g} s: {'met' if render_s < RENDER_TARGET_S else 'NOT met'}",
        ]
    )
    inspect_row = " | ".join(
        [
            "`tpsim inspect` real test split, TP + CV, worst 20 with figures and page",
            f"{mine_s:.1f} ({c['inspect']:.1f})",
            "`tpsim evaluate` TP, then CV, same split",
            f"{eval_s:.1f} ({c['evaluate']:.1f})",
            f"{mine_s / eval_s:.2f}",
            f"< {MINE_TARGET_S:g} s: {'met' if mine_s < MINE_TARGET_S else 'NOT met'}",
        ]
    )
    md = f"""# Clip and failure-mining speed

One CPU, torch 1 thread; load average {load:.2f} at the start on a shared 2-core machine, so
seconds are upper bounds.

Wall seconds, with this process's CPU seconds in brackets (on a busy machine the wall time
includes waiting for the CPU; the CPU time is what one free core would need).

| job | seconds | baseline (same run) | seconds | ratio (wall) | target |
|---|---|---|---|---|---|
| {render_row} |
| {inspect_row} |
| `tpsim inspect` as above, no figures | {mine_nofig_s:.1f} ({c["inspect_nofig"]:.1f}) | | | | |

Both commands run in-process (imports and model loading after the first call are warm). The
SUMO run itself (`tpsim generate --scenario crossroad --duration 60 --seed 1`) took {gen_s:.1f} s.
"""
    write_result("viz_speed", result, md, threads=1)
    print(md)


if __name__ == "__main__":
    main()
