"""Speed of TrafficPredict against the machine's own limits, today's code (``baseline.BASELINE``)
beside the new one in the same run: single-scene latency (one thread), batched ``evaluate`` on the
real data (windows per second), one training epoch of the real train split, each at 1 and 2 threads;
the floating-point operations of each (``speed_probe.py flops``) against the peak that torch
reaches on the same shapes here (matrix products and LSTM cells of the model's sizes), and how far
the new code's outputs are from today's (the predictions of every evaluation window, the losses of
the timed training batches).

Command: python -m benchmarks.model_speed   (timed: give it the whole CPU, e.g. ``/work/bin/heavy
--both``; writes results/model_speed.md and .json)
"""

from __future__ import annotations

import argparse
import math
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

from benchmarks._result import timed, write_result
from benchmarks.baseline import BASELINE, command, load_note, probe, trees
from tpsim.datasets.windows import Scene

# rows of the model's products: a 50-agent scene per class (12), its agents (50) and edges (156), a
# training batch's edges (512) and a batched call's rows (2048); inputs 192 = 64 embedded + 128
# hidden
PEAK_ROWS = (12, 50, 156, 512, 2048)
PEAK_MAPS = ((192, 512), (192, 256))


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
    return Scene(
        positions=pos,
        present=present,
        object_type=types,
        object_id=np.arange(n),
        heading=np.tile(ang[:, None], (1, obs)),
    )


def latency_ms(
    predictor, scene: Scene, pred: int, repeats: int = 30, thread_cpu: bool = False
) -> float:
    """Median time [ms] of ``predictor.predict`` on ``scene`` (after 3 warm-up calls): wall time,
    or with ``thread_cpu`` the CPU time of this thread alone (less sensitive to other jobs on a
    shared machine)."""
    t = timed(predictor.predict, scene, pred, repeats=repeats, warmup=3)
    return 1000 * (t.median_thread_cpu if thread_cpu else t.median)


def _gflops(fn, flop: float, seconds: float = 0.3) -> float:
    """Best GFLOP/s of ``fn`` (``flop`` operations a call) over 5 rounds of about ``seconds``
    each."""
    for _ in range(3):
        fn()
    t0 = time.perf_counter()
    fn()
    reps = max(3, int(seconds / max(time.perf_counter() - t0, 1e-6)))
    best = 0.0
    for _ in range(5):
        t0 = time.perf_counter()
        for _ in range(reps):
            fn()
        best = max(best, flop * reps / (time.perf_counter() - t0) / 1e9)
    return best


def peak(threads: int) -> dict:
    """GFLOP/s of ``addmm`` and of ``nn.LSTMCell`` (its products counted) at the model's shapes."""
    torch.set_num_threads(threads)
    out = {"addmm": {}, "lstm_cell": {}}
    with torch.inference_mode():
        for k, n in PEAK_MAPS:
            w, b = torch.randn(k, n), torch.randn(n)
            for m in PEAK_ROWS:
                x = torch.randn(m, k)
                out["addmm"][f"{m}x{k}x{n}"] = _gflops(
                    lambda x=x, w=w, b=b: torch.addmm(b, x, w), 2 * m * k * n
                )
        cell = torch.nn.LSTMCell(64, 128)
        for m in PEAK_ROWS:
            x, h, c = torch.randn(m, 64), torch.randn(m, 128), torch.randn(m, 128)
            out["lstm_cell"][str(m)] = _gflops(
                lambda x=x, h=h, c=c: cell(x, (h, c)), 2 * m * 192 * 512
            )
    out["best"] = max(max(out["addmm"].values()), max(out["lstm_cell"].values()))
    return out


def _best(runs: list[dict], key: str) -> dict:
    return min(runs, key=lambda r: r[key])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("results"))
    ap.add_argument(
        "--threads", default="1,2", help="thread counts for evaluate and the training epoch"
    )
    ap.add_argument("--batches", type=int, default=60, help="training batches timed per run")
    ap.add_argument(
        "--rounds", type=int, default=2, help="interleaved rounds of each timing (the best is kept)"
    )
    args = ap.parse_args()
    threads = [int(t) for t in args.threads.split(",")]
    where = trees()
    load_before = load_note()
    res: dict = {
        "baseline": BASELINE,
        "command": command("model_speed"),
        "threads": threads,
        "load_before": load_before,
        "peak": {},
        "flops": {},
        "latency": {},
        "evaluate": {},
        "predict_batched": {},
        "epoch_by_threads": {},
    }
    for t in sorted({1, *threads}):
        res["peak"][str(t)] = peak(t)
    for name, tree in where.items():
        res["flops"][name] = probe(tree, "flops")
    lat: dict = {name: {"tp": [], "full": [], "cv": []} for name in where}
    for _ in range(args.rounds):
        for name, tree in where.items():
            lat[name]["tp"].append(probe(tree, "latency", "--repeats", "60"))
            lat[name]["full"].append(probe(tree, "latency", "--full-graph", "--repeats", "20"))
            lat[name]["cv"].append(probe(tree, "latency", "--model", "cv", "--repeats", "60"))
    res["latency"] = {
        name: {k: _best(v, "cpu_ms") for k, v in d.items()} for name, d in lat.items()
    }
    with tempfile.TemporaryDirectory() as tmp:
        for t in threads:
            runs: dict = {name: [] for name in where}
            for _ in range(args.rounds):
                for name, tree in where.items():
                    runs[name].append(
                        probe(
                            tree, "evaluate", "--threads", str(t), "--save", f"{tmp}/{name}_{t}.npz"
                        )
                    )
            res["evaluate"][str(t)] = {name: _best(r, "seconds") for name, r in runs.items()}
        with np.load(f"{tmp}/today_1.npz") as a, np.load(f"{tmp}/new_1.npz") as b:
            diff = max(float(np.nanmax(np.abs(a[k] - b[k]), initial=0.0)) for k in a.files)
    res["evaluate_max_abs_diff_m"] = diff
    pb: dict = {name: [] for name in where}
    for _ in range(args.rounds):
        for name, tree in where.items():
            pb[name].append(probe(tree, "predict", "--threads", "1"))
    res["predict_batched"] = {name: _best(r, "batched_s") for name, r in pb.items()}
    for t in threads:
        runs = {name: [] for name in where}
        for _ in range(args.rounds):
            for name, tree in where.items():
                runs[name].append(
                    probe(tree, "epoch", "--threads", str(t), "--batches", str(args.batches))
                )
        res["epoch_by_threads"][str(t)] = {
            name: _best(r, "s_per_batch") for name, r in runs.items()
        }
    la, lb = (
        np.array(res["epoch_by_threads"][str(threads[0])][n]["losses"]) for n in ("today", "new")
    )
    res["epoch_loss_max_rel_diff"] = float(np.max(np.abs(la - lb) / np.abs(la)))
    res["load_after"] = load_note()
    # the new code's figures under the keys benchmarks.accuracy's closing note reads
    res["latency_ms"] = {
        "neighbourhood": res["latency"]["new"]["tp"]["cpu_ms"],
        "full": res["latency"]["new"]["full"]["cpu_ms"],
        "cv": res["latency"]["new"]["cv"]["cpu_ms"],
    }
    best = min(res["epoch_by_threads"].values(), key=lambda d: d["new"]["epoch_s"])["new"]
    res["epoch"] = {
        "batches": best["batches"],
        "seconds": best["epoch_s"],
        "threads": best["threads"],
    }
    md = _markdown(res)
    write_result(
        "model_speed", res, md, out=args.out, command=res["command"], threads=sorted({1, *threads})
    )
    print(md)


def _markdown(r: dict) -> str:
    fl, lat, ev, ep, pk = r["flops"], r["latency"], r["evaluate"], r["epoch_by_threads"], r["peak"]

    def frac(gf: float, t: int) -> str:
        return f"{gf:.1f} GFLOP/s = {100 * gf / pk[str(t)]['best']:.0f}% of peak"

    lines = [
        "# TrafficPredict speed",
        "",
        f"Command: `{r['command']}` (a 2-core machine shared with other jobs: {r['load_before']} "
        "before,",
        f'{r["load_after"]} after). "today" is commit',
        f'{r["baseline"]} (a git worktree, imported in its own processes), "new" this checkout; '
        "each figure is the best of",
        "interleaved rounds. FLOPs are those of the matrix products (torch.utils.flop_counter; "
        "two per multiply-add).",
        "",
        "## Peak on the model's shapes (this machine, torch " + torch.__version__ + ")",
        "",
        "| threads | addmm, best of the shapes | LSTMCell(64, 128), best batch | peak used below |",
        "|---:|---:|---:|---:|",
    ]
    for t, p in pk.items():
        lines.append(
            f"| {t} | {max(p['addmm'].values()):.1f} GFLOP/s | {max(p['lstm_cell'].values()):.1f} "
            f"GFLOP/s | {p['best']:.1f} GFLOP/s |"
        )
    lines += [
        "",
        "addmm by shape (rows x in x out), 1 thread: "
        + ", ".join(f"{k} {v:.0f}" for k, v in pk["1"]["addmm"].items())
        + " GFLOP/s.",
        "",
    ]
    n50 = fl["new"]["predict"]["50"]
    lines += [
        "## One scene, one thread (50 agents of mixed classes, obs 4 / pred 6; median of 60 calls)",
        "",
        "| predictor | today [ms] | new [ms] | new / today | MFLOP | new achieved |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for key, label in (
        ("tp", "TrafficPredict, class-pair neighbourhood (default)"),
        ("full", "TrafficPredict, full graph"),
        ("cv", "constant velocity"),
    ):
        a, b = lat["today"][key]["cpu_ms"], lat["new"][key]["cpu_ms"]
        extra = f"{n50 / 1e6:.0f} | {frac(n50 / (b / 1e3) / 1e9, 1)}" if key == "tp" else "- | -"
        lines.append(f"| {label} | {a:.2f} | {b:.2f} | {b / a:.2f} | {extra} |")
    lines += [
        "",
        f"CPU time of the calling thread (wall time, less robust to other jobs: today "
        f"{lat['today']['tp']['wall_ms']:.2f} ms, new {lat['new']['tp']['wall_ms']:.2f} ms). "
        "Target 10 ms.",
        "MFLOP per call by scene size: "
        + ", ".join(f"{k} agents {v / 1e6:.0f}" for k, v in fl["new"]["predict"].items())
        + ".",
        "",
    ]
    fw_a, fw_b = fl["today"]["evaluate_per_window"], fl["new"]["evaluate_per_window"]
    lines += [
        "## `evaluate` on the real data (shipped TP, obs 4 / pred 6, all 53 train files)",
        "",
        "| threads | windows | today [windows/s] | new [windows/s] | new / today | new achieved |",
        "|---:|---:|---:|---:|---:|---:|",
    ]
    for t, d in ev.items():
        a, b = d["today"], d["new"]
        lines.append(
            f"| {t} | {b['windows']} | {a['windows_per_s']:.0f} | {b['windows_per_s']:.0f} | "
            f"{b['windows_per_s'] / a['windows_per_s']:.2f} | "
            f"{frac(fw_b * b['windows_per_s'] / 1e9, int(t))} |"
        )
    one = ev[next(iter(ev))]
    lines += [
        "",
        f"Scoring alone (`evaluate_windows`), net of start-up, reading and model loading "
        f"({one['new']['startup_and_loading_s']:.1f} s, timed apart). MFLOP per window: today "
        f"{fw_a / 1e6:.0f} "
        f"(padded batches of 64), new {fw_b / 1e6:.0f}. Target 1,000 windows/s.",
        f"Same results: WSADE today {one['today']['wsade']:.6f} m, new {one['new']['wsade']:.6f} "
        "m; largest "
        f"difference of a predicted position {r['evaluate_max_abs_diff_m']:.2e} m (stated "
        "tolerance 1e-3 m).",
        "",
    ]
    pb = r["predict_batched"]
    lines += [
        "## Batched against per-scene prediction (the same scenes, one thread)",
        "",
        "| code | windows | one `predict_batch` call [windows/s] | one `predict` per scene "
        "[windows/s] | batched / per scene | "
        "largest difference [m] |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for name, d in pb.items():
        lines.append(
            f"| {name} | {d['windows']} | {d['batched_windows_per_s']:.0f} | "
            f"{d['per_scene_windows_per_s']:.0f} | "
            f"{d['batched_windows_per_s'] / d['per_scene_windows_per_s']:.2f} | "
            f"{d['max_abs_diff_m']:.1e} |"
        )
    lines += [""]
    fb_a, fb_b = fl["today"]["train_batch"], fl["new"]["train_batch"]
    first = next(iter(ep.values()))["new"]
    lines += [
        f"## Training epoch of the real train split ({first['windows']} windows, "
        f"{first['batches']} batches of 8, the default loss, Adam)",
        "",
        "| threads | today [ms/batch] | new [ms/batch] | today [s/epoch] | new [s/epoch] | new / "
        "today | new achieved |",
        "|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for t, d in ep.items():
        a, b = d["today"], d["new"]
        lines.append(
            f"| {t} | {1e3 * a['s_per_batch']:.0f} | {1e3 * b['s_per_batch']:.0f} | "
            f"{a['epoch_s']:.0f} | "
            f"{b['epoch_s']:.0f} | {b['s_per_batch'] / a['s_per_batch']:.2f} | "
            f"{frac(fb_b / b['s_per_batch'] / 1e9, int(t))} |"
        )
    lines += [
        "",
        f"Mean of {first['measured']} batches after 2 untimed ones, extrapolated. GFLOP per batch "
        "(forward and "
        f"backward): today {fb_a / 1e9:.2f} (padded rows), new {fb_b / 1e9:.2f}. Target 50 s on 2 "
        "threads.",
        f"Same training: the {first['measured'] + 2} losses differ by at most "
        f"{r['epoch_loss_max_rel_diff']:.1e} "
        "(relative; stated tolerance 1e-4).",
        "",
    ]
    return "\n".join(lines)


if __name__ == "__main__":
    main()
