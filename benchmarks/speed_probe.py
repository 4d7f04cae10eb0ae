"""Timing probes that run against whichever tpsim is first on the import path (run as a script).

The speed benchmarks (``model_speed``, ``hw_speed``, ``sumo_overhead``) run each probe once with
this checkout and once with a ``git worktree`` of the commit before the speed work
(``baseline.py``), in fresh processes, so that today's code and the new one are timed side by side
in one run. A probe uses only the API both have, prints one JSON line and writes nothing else
(except where ``--save`` names a file for the predictions).

Usage: python benchmarks/speed_probe.py PROBE [options]   (PYTHONPATH chooses the tpsim)
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import sys
import time

# modules that moved since baseline.BASELINE (tpsim.models split into networks/, predictors/ and
# training/): a probe imports whichever of the two paths the tree it runs against has
MOVED = {
    "tpsim.models.networks.zoo": "tpsim.models.zoo",
    "tpsim.models.predictors.learned": "tpsim.models.learned",
    "tpsim.models.predictors.physics": "tpsim.models.physics",
    "tpsim.models.predictors.registry": "tpsim.models.registry",
    "tpsim.models.training.loop": "tpsim.models.training",
}


def _module(name: str):
    """``name`` imported, or its path before the move (``MOVED``) in an older tree."""
    import importlib

    try:
        return importlib.import_module(name)
    except ModuleNotFoundError:
        return importlib.import_module(MOVED[name])


def _scene(n: int, obs: int = 4, seed: int = 0):
    """``n`` agents of mixed classes on a 100 m x 100 m patch at class-typical speeds (as
    ``benchmarks.model_speed`` has always timed)."""
    import numpy as np

    from tpsim.datasets.windows import Scene

    rng = np.random.default_rng(seed)
    types = rng.choice([1, 2, 3, 4, 5], size=n, p=[0.5, 0.1, 0.2, 0.15, 0.05])
    speed = np.select([types <= 2, types == 3, types == 4], [8.0, 1.4, 4.0], 2.0)
    start = rng.uniform(0, 100, (n, 2))
    ang = rng.uniform(0, 2 * math.pi, n)
    v = speed[:, None] * np.stack([np.cos(ang), np.sin(ang)], axis=1)
    pos = start[:, None] + v[:, None] * (0.5 * np.arange(obs))[None, :, None]
    return Scene(
        positions=pos,
        present=np.ones((n, obs), dtype=bool),
        object_type=types,
        object_id=np.arange(n),
        heading=np.tile(ang[:, None], (1, obs)),
    )


def latency(args) -> dict:
    """Median wall and thread-CPU time [ms] of one ``predict`` on an ``--agents`` scene."""
    import torch

    build_model = _module("tpsim.models.networks.zoo").build_model
    LearnedPredictor = _module("tpsim.models.predictors.learned").LearnedPredictor
    ConstantVelocity = _module("tpsim.models.predictors.physics").ConstantVelocity
    make_predictor = _module("tpsim.models.predictors.registry").make_predictor

    torch.set_num_threads(args.threads)
    if args.model == "cv":
        pr = ConstantVelocity()
    elif args.full_graph:
        torch.manual_seed(0)
        pr = LearnedPredictor(build_model("trafficpredict", {"full_graph": True}))
    else:
        pr = make_predictor("trafficpredict", 4, 6)
    scene = _scene(args.agents)
    for _ in range(3):
        pr.predict(scene, 6)
    wall, cpu = [], []
    for _ in range(args.repeats):
        t0, c0 = time.perf_counter(), time.thread_time()
        pr.predict(scene, 6)
        wall.append(time.perf_counter() - t0)
        cpu.append(time.thread_time() - c0)
    return {
        "wall_ms": 1e3 * statistics.median(wall),
        "cpu_ms": 1e3 * statistics.median(cpu),
        "best_wall_ms": 1e3 * min(wall),
        "best_cpu_ms": 1e3 * min(cpu),
    }


def _train_windows():
    from tpsim.datasets.splits import apollo_dir, load_split

    TrainConfig, split_train_val, windows_of = (
        _module("tpsim.models.training.loop").TrainConfig,
        _module("tpsim.models.training.loop").split_train_val,
        _module("tpsim.models.training.loop").windows_of,
    )

    cfg = TrainConfig()
    tracks, _ = split_train_val(
        load_split(apollo_dir() / "prediction_train", "train"), cfg.val_every
    )
    return cfg, windows_of(tracks, cfg.obs, cfg.pred, stride=1)


def epoch(args) -> dict:
    """Seconds per training batch (the default loss, Adam, batches of 8 windows in a seeded order,
    random rotations) over ``--batches`` batches after 2 untimed ones, extrapolated to an epoch."""
    import numpy as np
    import torch

    build_model = _module("tpsim.models.networks.zoo").build_model
    batch_loss = _module("tpsim.models.training.loop").batch_loss

    torch.set_num_threads(args.threads)
    cfg, wins = _train_windows()
    torch.manual_seed(0)
    model = build_model("trafficpredict")
    opt = torch.optim.Adam(model.parameters(), lr=cfg.lr)
    rng = np.random.default_rng(0)
    order = rng.permutation(len(wins))
    losses = []

    def batch(b: int) -> None:
        idx = order[b * cfg.batch_size : (b + 1) * cfg.batch_size]
        loss, _, _ = batch_loss(
            model, [wins[i] for i in idx], cfg, rng.uniform(0, 2 * np.pi, len(idx))
        )
        opt.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_value_(model.parameters(), cfg.clip)
        opt.step()
        losses.append(float(loss.detach()))

    for b in range(2):
        batch(b)
    t0, c0 = time.perf_counter(), time.process_time()
    for b in range(2, 2 + args.batches):
        batch(b)
    wall, cpu = (time.perf_counter() - t0) / args.batches, (time.process_time() - c0) / args.batches
    total = math.ceil(len(wins) / cfg.batch_size)
    return {
        "windows": len(wins),
        "batches": total,
        "measured": args.batches,
        "threads": args.threads,
        "s_per_batch": wall,
        "cpu_s_per_batch": cpu,
        "epoch_s": wall * total,
        "losses": losses,
    }


def evaluate(args) -> dict:
    """``evaluate_windows`` of the shipped TP on the real train folder: windows per second of the
    scoring alone (net of start-up, reading and model loading, timed apart), and the scores."""
    t_start = time.perf_counter()
    import numpy as np
    import torch

    from tpsim.datasets.splits import apollo_dir, load_split
    from tpsim.datasets.windows import cut_windows
    from tpsim.metrics.evaluation import evaluate_windows

    make_predictor = _module("tpsim.models.predictors.registry").make_predictor

    torch.set_num_threads(args.threads)
    predictor = make_predictor("trafficpredict", 4, 6)
    windows = [
        w
        for t in load_split(apollo_dir() / "prediction_train", "all")
        for w in cut_windows(t, 4, 6)
    ]
    loaded = time.perf_counter() - t_start
    best, best_cpu, report, preds = math.inf, math.inf, None, None
    for _ in range(args.repeats):
        preds = []
        t0, c0 = time.perf_counter(), time.process_time()
        report = evaluate_windows(predictor, windows, predictions=preds)
        best, best_cpu = (
            min(best, time.perf_counter() - t0),
            min(best_cpu, time.process_time() - c0),
        )
    if args.save:
        np.savez_compressed(args.save, **{f"w{i}": p.mean for i, p in enumerate(preds)})
    return {
        "windows": len(windows),
        "threads": args.threads,
        "seconds": best,
        "cpu_seconds": best_cpu,
        "windows_per_s": len(windows) / best,
        "startup_and_loading_s": loaded,
        "wsade": report.wsade,
        "wsfde": report.wsfde,
    }


def predict(args) -> dict:
    """The shipped TP's forecasts of the real train folder's evaluation scenes (the windows of the
    ``evaluate`` probe), in one ``predict_batch`` call and one ``predict`` call per scene: windows
    per second of each (best of ``--repeats``) and the largest difference of a predicted position
    [m]."""
    import numpy as np
    import torch

    from tpsim.datasets.splits import apollo_dir, load_split
    from tpsim.datasets.windows import cut_windows

    make_predictor = _module("tpsim.models.predictors.registry").make_predictor

    torch.set_num_threads(args.threads)
    pr = make_predictor("trafficpredict", 4, 6)
    scenes = [
        w.scene()
        for t in load_split(apollo_dir() / "prediction_train", "all")
        for w in cut_windows(t, 4, 6)
    ]
    batched, single = math.inf, math.inf
    for _ in range(args.repeats):
        t0 = time.perf_counter()
        a = pr.predict_batch(scenes, 6)
        batched = min(batched, time.perf_counter() - t0)
        t0 = time.perf_counter()
        b = [pr.predict(s, 6) for s in scenes]
        single = min(single, time.perf_counter() - t0)
    diff = max(
        float(np.nanmax(np.abs(x.mean - y.mean), initial=0.0)) for x, y in zip(a, b, strict=True)
    )
    return {
        "windows": len(scenes),
        "threads": args.threads,
        "batched_s": batched,
        "per_scene_s": single,
        "batched_windows_per_s": len(scenes) / batched,
        "per_scene_windows_per_s": len(scenes) / single,
        "max_abs_diff_m": diff,
    }


def flops(args) -> dict:
    """Floating-point operations of the products (``torch.utils.flop_counter``: matrix products,
    two per multiply-add; the element-wise work is not counted) that this code executes: one
    ``predict`` per scene size, ``evaluate_windows`` on the real train folder (per window), and one
    training batch forward and backward (mean of ``--batches``, the ``epoch`` probe's batches)."""
    import numpy as np
    import torch
    from torch.utils.flop_counter import FlopCounterMode

    from tpsim.datasets.splits import apollo_dir, load_split
    from tpsim.datasets.windows import cut_windows
    from tpsim.metrics.evaluation import evaluate_windows

    build_model = _module("tpsim.models.networks.zoo").build_model
    make_predictor = _module("tpsim.models.predictors.registry").make_predictor
    batch_loss = _module("tpsim.models.training.loop").batch_loss

    torch.set_num_threads(1)
    pr = make_predictor("trafficpredict", 4, 6)
    out: dict = {"predict": {}}
    for n in (10, 25, 50, 100):
        with FlopCounterMode(display=False) as fc:
            pr.predict(_scene(n), 6)
        out["predict"][str(n)] = fc.get_total_flops()
    windows = [
        w
        for t in load_split(apollo_dir() / "prediction_train", "all")
        for w in cut_windows(t, 4, 6)
    ]
    with FlopCounterMode(display=False) as fc:
        evaluate_windows(pr, windows)
    out["evaluate_per_window"] = fc.get_total_flops() / len(windows)
    cfg, wins = _train_windows()
    torch.manual_seed(0)
    model = build_model("trafficpredict")
    rng = np.random.default_rng(0)
    order = rng.permutation(len(wins))
    total = 0
    for b in range(2, 2 + args.batches):
        idx = order[b * cfg.batch_size : (b + 1) * cfg.batch_size]
        with FlopCounterMode(display=False) as fc:
            loss, _, _ = batch_loss(
                model, [wins[i] for i in idx], cfg, rng.uniform(0, 2 * np.pi, len(idx))
            )
            model.zero_grad()
            loss.backward()
        total += fc.get_total_flops()
    out["train_batch"] = total / args.batches
    return out


# Where a highway-env run's time goes: a sample counts for the innermost of these calls on its stack
# (path fragment, function names or None for any, part); what no call claims is start-up and other.
HW_PARTS = (
    (
        "/road.py",
        ("neighbour_vehicles",),
        "neighbour search: leader and follower per lane (tpsim's override)",
    ),
    (
        "/road.py",
        ("enforce_road_rules", "conflicting_pairs"),
        "junction regulation: conflicts, who yields",
    ),
    ("highway_env/road/regulation.py", None, "junction regulation: conflicts, who yields"),
    ("/road.py", ("get_closest_lane_index",), "lane lookup after every move (highway-env)"),
    (
        "/lanes.py",
        ("get_closest_lane_index", "closest"),
        "lane lookup after every move (highway-env)",
    ),
    (
        "highway_env/vehicle/kinematics.py",
        ("step",),
        "vehicle kinematics and collisions (highway-env)",
    ),
    (
        "highway_env/vehicle/objects.py",
        ("handle_collisions",),
        "vehicle kinematics and collisions (highway-env)",
    ),
    ("highway_env/vehicle/behavior.py", ("act",), "vehicle decisions: IDM, MOBIL, steering"),
    ("tpsim/simulators/highway/vehicles.py", ("act",), "vehicle decisions: IDM, MOBIL, steering"),
    (
        "tpsim/simulators/highway/road.py",
        ("crosswalk_acceleration", "crosswalk_clear", "path_distance", "_count_collisions"),
        "yielding to walkers, collision counts (tpsim)",
    ),
    ("tpsim/simulators/highway/pedestrian.py", None, "pedestrians (tpsim)"),
    (
        "tpsim/simulators/highway/mixin.py",
        ("_after_frame", "_populate"),
        "spawning and clearing (tpsim)",
    ),
    ("tpsim/simulators/highway/records.py", None, "recording: road users, tracks, files"),
    ("tpsim/simulators/recording.py", None, "recording: road users, tracks, files"),
    ("tpsim/simulators/base.py", ("write_recording",), "recording: road users, tracks, files"),
    ("tpsim/observation/", None, "observation model"),
)


def _hw_part(path: str, function: str) -> str | None:
    path = path.replace("\\", "/")
    return next(
        (
            label
            for key, names, label in HW_PARTS
            if key in path and (names is None or function in names)
        ),
        None,
    )


def _hw_breakdown(root) -> dict:
    """Seconds per ``HW_PARTS`` part of a pyinstrument frame tree."""
    out: dict = {}
    stack = [(root, "start-up and other")]
    while stack:
        frame, owner = stack.pop()
        own = _hw_part(frame.file_path or "", frame.function or "") or owner
        out[own] = out.get(own, 0.0) + max(frame.time - sum(c.time for c in frame.children), 0.0)
        stack.extend((c, own) for c in frame.children)
    return out


def hw(args) -> dict:
    """``generate_scenario`` of hw-intersection for ``--duration`` s: wall and CPU time, file
    hashes; with ``--profile`` under pyinstrument, and where the time went (``HW_PARTS``)."""
    import hashlib
    import tempfile
    from pathlib import Path

    from tpsim.simulators.scenario import generate_scenario

    profiler = None
    if args.profile:
        from pyinstrument import Profiler

        profiler = Profiler(interval=0.005)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "run"
        t0, c0 = time.perf_counter(), time.process_time()
        if profiler is not None:
            profiler.start()
        generate_scenario(
            "hw-intersection",
            duration=args.duration,
            seed=args.seed,
            out=out,
            progress=False,
            observation=args.observation,
        )
        if profiler is not None:
            profiler.stop()
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        files = {
            p.name: hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(out.rglob("*_frame.txt"))
        }
    res = {"wall_s": wall, "cpu_s": cpu, "files": files}
    if profiler is not None:
        res["breakdown_s"] = _hw_breakdown(profiler.last_session.root_frame(trim_stem=False))
    return res


def sumo(args) -> dict:
    """One crossroad run: ``bare`` (a worker that only steps SUMO) or ``generate`` (end to end,
    files written), wall time from the caller; the files' hashes for ``generate``."""
    import hashlib
    import resource
    import tempfile
    from pathlib import Path

    from tpsim.simulators.process import run_in_process
    from tpsim.simulators.scenario import generate_scenario, resolve_scenario
    from tpsim.simulators.sumo.runner import simulate

    def cpu() -> float:  # this process and its finished workers (SUMO runs in one), user + system
        own, kids = (
            resource.getrusage(resource.RUSAGE_SELF),
            resource.getrusage(resource.RUSAGE_CHILDREN),
        )
        return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime

    if args.mode == "bare":
        scen, net = resolve_scenario(
            "crossroad", duration=args.duration, density=args.density
        ).config
        t0, c0 = time.perf_counter(), cpu()
        res = run_in_process(simulate, scen, str(net), density=args.density, record=False)
        return {"wall_s": time.perf_counter() - t0, "cpu_s": cpu() - c0, "loop_s": res["wall_s"]}
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "run"
        t0, c0 = time.perf_counter(), cpu()
        generate_scenario(
            "crossroad",
            duration=args.duration,
            density=args.density,
            out=out,
            progress=False,
            observation=args.observation,
        )
        wall, used = time.perf_counter() - t0, cpu() - c0
        files = {
            p.name: hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(out.rglob("*"))
            if p.is_file()
        }
    return {"wall_s": wall, "cpu_s": used, "files": files}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="probe", required=True)
    p = sub.add_parser("latency")
    p.add_argument("--agents", type=int, default=50)
    p.add_argument("--model", default="trafficpredict")
    p.add_argument("--full-graph", action="store_true")
    p.add_argument("--repeats", type=int, default=30)
    p.add_argument("--threads", type=int, default=1)
    p = sub.add_parser("epoch")
    p.add_argument("--batches", type=int, default=60)
    p.add_argument("--threads", type=int, default=1)
    p = sub.add_parser("evaluate")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--repeats", type=int, default=2)
    p.add_argument("--save", default=None)
    p = sub.add_parser("predict")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--repeats", type=int, default=2)
    p = sub.add_parser("flops")
    p.add_argument("--batches", type=int, default=20)
    p = sub.add_parser("hw")
    p.add_argument("--duration", type=float, default=600.0)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--observation", default="apollo")
    p.add_argument("--profile", action="store_true")
    p = sub.add_parser("sumo")
    p.add_argument("mode", choices=("bare", "generate"))
    p.add_argument("--duration", type=float, default=600.0)
    p.add_argument("--density", type=float, default=1.0)
    p.add_argument("--observation", default=None)
    args = ap.parse_args()
    out = {
        "latency": latency,
        "epoch": epoch,
        "evaluate": evaluate,
        "predict": predict,
        "flops": flops,
        "hw": hw,
        "sumo": sumo,
    }[args.probe](args)
    out["tpsim"] = os.path.dirname(os.path.dirname(sys.modules["tpsim"].__file__))
    print(json.dumps(out))


if __name__ == "__main__":
    main()
