"""Speed of TrafficPredict: single-scene latency (one CPU thread) with the class-pair
neighbourhood and with the full graph, against constant velocity, and the time of one training
epoch on the real train split (2 threads).

Command: nice -n 10 python -m benchmarks.model_speed   (writes results/model_speed.md and .json)
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np
import torch

from benchmarks._result import timed, write_result
from tpsim.datasets.splits import apollo_dir, load_split
from tpsim.datasets.windows import Scene
from tpsim.models.learned import LearnedPredictor
from tpsim.models.physics import ConstantVelocity
from tpsim.models.training import TrainConfig, batch_loss, split_train_val, windows_of
from tpsim.models.zoo import build_model


def synthetic_scene(n: int = 50, obs: int = 4, seed: int = 0) -> Scene:
    """``n`` agents of mixed classes on a 100 m x 100 m patch moving at class-typical speeds."""
    rng = np.random.default_rng(seed)
    types = rng.choice([1, 2, 3, 4, 5], size=n, p=[0.5, 0.1, 0.2, 0.15, 0.05])
    speed = np.select([types <= 2, types == 3, types == 4], [8.0, 1.4, 4.0], 2.0)  # [m/s]
    start = rng.uniform(0, 100, (n, 2))
    ang = rng.uniform(0, 2 * math.pi, n)
    v = speed[:, None] * np.stack([np.cos(ang), np.sin(ang)], axis=1)
    t = 0.5 * np.arange(obs)
    pos = start[:, None] + v[:, None] * t[None, :, None]
    present = np.ones((n, obs), dtype=bool)
    return Scene(positions=pos, present=present, object_type=types, object_id=np.arange(n),
                 heading=np.tile(ang[:, None], (1, obs)))


def latency_ms(predictor, scene: Scene, pred: int, repeats: int = 30, thread_cpu: bool = False) -> float:
    """Median time [ms] of ``predictor.predict`` on ``scene`` (after 3 warm-up calls): wall time,
    or with ``thread_cpu`` the CPU time of this thread alone (less sensitive to other jobs on a
    shared machine)."""
    t = timed(predictor.predict, scene, pred, repeats=repeats, warmup=3)
    return 1000 * (t.median_thread_cpu if thread_cpu else t.median)


def epoch_seconds(data: Path, kind: str = "trafficpredict", batches: int = 60, threads: int = 2) -> dict:
    """Time of ``batches`` training batches (the loss of ``TrainConfig``'s defaults), extrapolated to
    one epoch of the real train split."""
    torch.set_num_threads(threads)
    cfg = TrainConfig(model=kind)
    train_tracks, _ = split_train_val(load_split(data, "train"), cfg.val_every)
    wins = windows_of(train_tracks, cfg.obs, cfg.pred, stride=1)
    total = math.ceil(len(wins) / cfg.batch_size)
    torch.manual_seed(0)
    model = build_model(kind)
    opt = torch.optim.Adam(model.parameters(), lr=cfg.lr)
    rng = np.random.default_rng(0)
    order = rng.permutation(len(wins))

    def train_batches() -> None:
        for b in range(batches):
            idx = order[b * 8:(b + 1) * 8]
            loss, _, _ = batch_loss(model, [wins[i] for i in idx], cfg, rng.uniform(0, 6.28, len(idx)))
            opt.zero_grad()
            loss.backward()
            opt.step()

    per = timed(train_batches).best / batches
    return {"batches": total, "windows": len(wins), "seconds_per_batch": per, "seconds": per * total,
            "measured_batches": batches, "threads": threads}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", type=Path, default=None)
    ap.add_argument("--out", type=Path, default=Path("results"))
    ap.add_argument("--threads", default="1,2", help="thread counts to time the training epoch with (comma-separated)")
    args = ap.parse_args()
    data = args.data or apollo_dir() / "prediction_train"
    torch.set_num_threads(1)
    scene = synthetic_scene()
    torch.manual_seed(0)
    lat = {}
    for label, full in (("neighbourhood", False), ("full", True)):
        model = build_model("trafficpredict", {"full_graph": full})
        lat[label] = latency_ms(LearnedPredictor(model), scene, 6)
    lat["cv"] = latency_ms(ConstantVelocity(), scene, 6)
    # torch's intra-op threads pay off only for large operations; TP's are small, so both are timed
    by_threads = {str(n): epoch_seconds(data, threads=n) for n in map(int, args.threads.split(","))}
    epoch = min(by_threads.values(), key=lambda e: e["seconds"])
    result = {"scene_agents": scene.n_agents, "obs": 4, "pred": 6, "latency_ms": lat, "epoch": epoch, "epoch_by_threads": by_threads,
              "ratio_tp_over_cv": lat["neighbourhood"] / lat["cv"]}
    md = "\n".join([
        "# TrafficPredict speed",
        "",
        "The machine may be shared with other jobs: compare within this file.",
        "",
        f"Single scene of {scene.n_agents} agents (mixed classes, 100 m x 100 m), obs 4 / pred 6, one CPU thread, median of 30 calls:",
        "",
        "| predictor | ms per scene |",
        "|---|---|",
        f"| TrafficPredict, class-pair neighbourhood (default) | {lat['neighbourhood']:.1f} |",
        f"| TrafficPredict, full graph | {lat['full']:.1f} |",
        f"| constant velocity (baseline) | {lat['cv']:.3f} |",
        "",
        f"Ratio TP (neighbourhood) / CV: {result['ratio_tp_over_cv']:.0f}. Target: at most 50 ms.",
        "",
        f"One training epoch of the real train split (without the validation files): {epoch['windows']} windows, "
        f"{epoch['batches']} batches of 8 scenes, the default loss, mean of {epoch['measured_batches']} batches: "
        + ", ".join(f"{n} thread{'s' if n != '1' else ''} {e['seconds_per_batch'] * 1000:.0f} ms per batch -> {e['seconds']:.0f} s"
                    for n, e in by_threads.items())
        + f" per epoch; best {epoch['seconds']:.0f} s ({epoch['threads']} thread{'s' if epoch['threads'] != 1 else ''}; "
        "target 120 s). The machine may be shared with other jobs, so these are upper bounds.",
        "",
    ])
    write_result("model_speed", result, md, out=args.out, threads=[1, *map(int, args.threads.split(","))])
    print(md)


if __name__ == "__main__":
    main()
