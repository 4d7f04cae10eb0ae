"""CV one-step error per class: real train split vs simulated runs without and with observation.

Run: ``python -m benchmarks.observation_cv`` (writes results/observation_cv.md/.json).

The constant-velocity one-step error (predict t+1 from t-1 and t: |x_{t+1} - 2 x_t + x_{t-1}|)
over every run of three consecutive frames of one track, per class (vehicle = types 1-2,
pedestrian, bicycle), median and p90 [m], for all agents and for moving ones (speed of the
smoothed path >= 0.5 m/s, the same rule on real and simulated data). Runs: SUMO ``crossroad``
300 s and highway-env ``hw-intersection`` 180 s, density 1, seed 1, observation ``none`` and
``apollo``. Target: with ``apollo``, the median per class within 25 % of the real one.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np

from benchmarks._result import write_result
from tpsim.datasets.splits import apollo_dir, load_split
from tpsim.format.tracks import Tracks
from tpsim.observation.features import MOVING, second_differences, smooth
from tpsim.simulators.scenario import generate_scenario

RUNS = (("crossroad", 300.0), ("hw-intersection", 180.0))
OBSERVATIONS = ("none", "apollo")
CLASSES = ("vehicle", "pedestrian", "bicycle")
TOLERANCE = 0.25


def cv_errors(files: list[Tracks]) -> dict[str, dict[str, np.ndarray]]:
    """class -> {"all": errors, "moving": errors} [m] over the files."""
    cats, errs, speeds = [], [], []
    for t in files:
        d = second_differences(t, smooth(t), np.zeros(len(t)))
        cats.append(d.category)
        errs.append(np.hypot(d.along, d.across))
        speeds.append(d.speed)
    c, e, s = np.concatenate(cats), np.concatenate(errs), np.concatenate(speeds)
    return {
        name: {"all": e[c == k], "moving": e[(c == k) & (s >= MOVING)]}
        for k, name in enumerate(CLASSES)
    }


def _q(e: np.ndarray) -> dict[str, float | int | None]:
    if not len(e):
        return {"median": None, "p90": None, "n": 0}
    return {
        "median": round(float(np.median(e)), 3),
        "p90": round(float(np.percentile(e, 90)), 3),
        "n": int(len(e)),
    }


def main() -> dict:
    sets = {"real train": cv_errors(load_split(apollo_dir() / "prediction_train", "train"))}
    with tempfile.TemporaryDirectory() as tmp:
        for scenario, duration in RUNS:
            for obs in OBSERVATIONS:
                out = generate_scenario(
                    scenario,
                    duration=duration,
                    seed=1,
                    observation=obs,
                    out=Path(tmp) / f"{scenario}-{obs}",
                    progress=False,
                )
                sets[f"{scenario} {obs}"] = cv_errors(load_split(out))
    data = {
        name: {c: {k: _q(v) for k, v in per.items()} for c, per in s.items()}
        for name, s in sets.items()
    }
    real = data["real train"]
    md = [
        "# CV one-step error: real vs simulated, without and with the `apollo` observation model",
        "",
        "Median / p90 [m] of |x(t+1) - 2 x(t) + x(t-1)| per class (n = samples); density 1, seed "
        "1;",
        "crossroad 300 s (SUMO), hw-intersection 180 s (highway-env). Moving: smoothed speed >= "
        "0.5 m/s.",
        f"Ratio = median / real median; target with apollo: within {TOLERANCE:.0%} (0.75-1.25).",
        "",
    ]
    for subset in ("all", "moving"):
        md += [
            f"## {subset} agents",
            "",
            "| data | " + " | ".join(f"{c} median / p90 (n) | ratio" for c in CLASSES) + " |",
            "|---|" + "---:|---:|" * len(CLASSES),
        ]
        for name, per in data.items():
            cells = []
            for c in CLASSES:
                q, r = per[c][subset], real[c][subset]
                if q["median"] is None:
                    cells += ["-", "-"]
                    continue
                ratio = q["median"] / r["median"] if r["median"] else float("nan")
                flag = (
                    ""
                    if name.endswith("none") or name == "real train"
                    else (" ok" if abs(ratio - 1) <= TOLERANCE else " **miss**")
                )
                cells += [f"{q['median']:.3f} / {q['p90']:.3f} ({q['n']})", f"{ratio:.2f}{flag}"]
            md.append(f"| {name} | " + " | ".join(cells) + " |")
        md.append("")
    write_result("observation_cv", data, "\n".join(md), threads=1)
    print("\n".join(md))
    return data


if __name__ == "__main__":
    main()
