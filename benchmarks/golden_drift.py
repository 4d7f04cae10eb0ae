"""How far the golden runs drift between CPU code paths, against the fixtures the tests pin.

Command: python -m benchmarks.golden_drift   (writes results/golden_drift.md and .json)
Refresh the fixtures on purpose (after a change of what the simulators do):
         python -m benchmarks.golden_drift --refresh

Every run is a fresh process generating a golden scenario of tests/simulators/golden/:

- ``this machine``: the run exactly as tests/simulators/test_golden.py makes it;
- ``NPY_DISABLE_CPU_FEATURES=...``: numpy dispatching without the best SIMD paths this CPU has
  (AVX2 here, AVX-512 on a machine that has it);
- ``ulp k`` (highway-env only): numpy's transcendental ufuncs (sin, cos, tan, arcsin, arctan2,
  exp, power, ...) nudged by -1, 0 or +1 ulp per value, drawn with seed k: a stand-in for another
  CPU's SVML/SIMD results, which differ from glibc's by a few ulp. SUMO computes in C++ inside a
  worker process that the nudge does not reach; it is covered by the numpy dispatch rows only.

The same perturbations are applied to a denser hw-intersection (10 vehicles at reset, 0.6
spawns/s, 10 walkers/min, the golden configuration before 2026-12-18) and compared with its own
unperturbed run, to show how soon a decision flips in dense traffic.
"""

from __future__ import annotations

import argparse
import gzip
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from benchmarks._result import ROOT, timed, write_result
from tpsim.format.io import format_tracks, read_tracks, write_atomic

GOLDEN_DIR = ROOT / "tests" / "simulators" / "golden"
ULP_SEEDS = (1, 2, 3, 4, 5, 6)
DENSE = {
    "initial_vehicle_count = 4": "initial_vehicle_count = 10",
    "spawn_probability = 0.25": "spawn_probability = 0.6",
    "pedestrians_per_minute = 8.0": "pedestrians_per_minute = 10.0",
}
# numpy's transcendental ufuncs whose SIMD implementations differ between CPUs
NUDGED = (
    "sin",
    "cos",
    "tan",
    "arcsin",
    "arccos",
    "arctan",
    "arctan2",
    "exp",
    "log",
    "power",
    "hypot",
    "tanh",
)


def _install_ulp_nudge(seed: int) -> None:
    """Replace numpy's transcendental functions by versions that move each float64 result by
    -1, 0 or +1 ulp (drawn from ``seed``)."""
    rng = np.random.default_rng(seed)

    def nudged(f):
        def call(*args, **kwargs):
            r = f(*args, **kwargs)
            if isinstance(r, np.ndarray) and r.dtype == np.float64:
                step = rng.integers(-1, 2, size=r.shape)
                return np.where(
                    step > 0,
                    np.nextafter(r, np.inf),
                    np.where(step < 0, np.nextafter(r, -np.inf), r),
                )
            if isinstance(r, float | np.floating):
                step = int(rng.integers(-1, 2))
                return type(r)(np.nextafter(r, np.inf * step) if step else r)
            return r

        return call

    for name in NUDGED:
        setattr(np, name, nudged(getattr(np, name)))


def _one(scenario: Path, out: Path, ulp: int | None) -> None:
    if ulp is not None:
        _install_ulp_nudge(ulp)
    from tpsim.simulators.scenario import generate_scenario

    generate_scenario(scenario, density=1.0, out=out, progress=False)


def _run(scenario: Path, out: Path, *, ulp: int | None = None, disable: str | None = None) -> float:
    env = dict(os.environ)
    env.pop("NPY_DISABLE_CPU_FEATURES", None)
    if disable:
        env["NPY_DISABLE_CPU_FEATURES"] = disable
    cmd = [sys.executable, "-m", "benchmarks.golden_drift", "--one", str(scenario), str(out)]
    if ulp is not None:
        cmd += ["--ulp", str(ulp)]
    return timed(subprocess.run, cmd, env=env, cwd=ROOT, check=True, stdout=subprocess.DEVNULL).best


def _tracks(folder: Path):
    files = sorted(folder.glob("*_frame.txt*"))
    assert len(files) == 1, files
    return read_tracks(files[0])


def _drift(expected, actual, tolerance: float) -> dict:
    """Max deviations over the rows both runs have, and the first difference at ``tolerance``."""
    ka = expected.frame * 2**32 + expected.object_id
    kb = actual.frame * 2**32 + actual.object_id
    common, ia, ib = np.intersect1d(ka, kb, return_indices=True)
    dpos = np.hypot(expected.x[ia] - actual.x[ib], expected.y[ia] - actual.y[ib])
    dh = np.abs((expected.heading[ia] - actual.heading[ib] + np.pi) % (2 * np.pi) - np.pi)
    far = dpos > tolerance
    return {
        "rows": [len(expected), len(actual)],
        "rows_in_one_only": int(len(ka) + len(kb) - 2 * len(common)),
        "max_position_m": float(dpos.max()) if len(dpos) else 0.0,
        "max_heading_rad": float(dh.max()) if len(dh) else 0.0,
        "first_frame_beyond_tolerance": int(expected.frame[ia][far].min()) if far.any() else None,
        "difference": expected.difference(actual, atol=tolerance),
    }


def _cpu_features() -> tuple[str, list[str]]:
    from numpy._core._multiarray_umath import __cpu_features__ as features

    model = "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return model, sorted(k for k, v in features.items() if v)


def _dispatch_variants(found: list[str]) -> list[str]:
    """NPY_DISABLE_CPU_FEATURES values that change numpy's dispatch on this CPU."""
    variants = []
    if "AVX512F" in found:
        variants.append("X86_V4 AVX512_ICL AVX512_SPR")
    if "AVX2" in found:
        variants.append("X86_V3 X86_V4 AVX512_ICL AVX512_SPR" if "AVX512F" in found else "X86_V3")
    return variants


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--refresh",
        action="store_true",
        help="rewrite the golden fixtures from this machine's runs",
    )
    parser.add_argument("--one", nargs=2, metavar=("SCENARIO", "OUT"), help=argparse.SUPPRESS)
    parser.add_argument("--ulp", type=int, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.one:
        _one(Path(args.one[0]), Path(args.one[1]), args.ulp)
        return
    sys.path.insert(0, str(ROOT))
    from tests.simulators.test_golden import GOLDEN, TOLERANCE

    model, found = _cpu_features()
    variants = _dispatch_variants(found)
    rows: list[dict] = []
    with tempfile.TemporaryDirectory(prefix="tpsim-golden-") as tmp:
        tmp_dir = Path(tmp)
        for name in GOLDEN:
            scenario = GOLDEN_DIR / f"{name}.toml"
            base_out = tmp_dir / f"{name}-base"
            seconds = _run(scenario, base_out)
            base = _tracks(base_out)
            if args.refresh:
                fixture = GOLDEN_DIR / f"{name}_0_frame.txt.gz"
                write_atomic(fixture, gzip.compress(format_tracks(base).encode(), mtime=0))
                print(f"wrote {fixture.relative_to(ROOT)} ({len(base)} rows)")
            expected = read_tracks(GOLDEN_DIR / f"{name}_0_frame.txt.gz")
            rows.append(
                {
                    "scenario": name,
                    "run": "this machine",
                    "seconds": round(seconds, 1),
                    **_drift(expected, base, TOLERANCE),
                }
            )
            perturbations: list[tuple[str, dict]] = [
                (f"NPY_DISABLE_CPU_FEATURES={v}", {"disable": v}) for v in variants
            ]
            if "highway" in scenario.read_text():
                perturbations += [(f"ulp {k}", {"ulp": k}) for k in ULP_SEEDS]
            for label, how in perturbations:
                out = tmp_dir / f"{name}-{len(rows)}"
                _run(scenario, out, **how)
                rows.append(
                    {"scenario": name, "run": label, **_drift(expected, _tracks(out), TOLERANCE)}
                )
            if "highway" in scenario.read_text():
                text = scenario.read_text()
                for a, b in DENSE.items():
                    assert a in text, a
                    text = text.replace(a, b)
                dense = tmp_dir / f"{name}.toml"
                dense.write_text(text)
                _run(dense, tmp_dir / "dense-base")
                dense_base = _tracks(tmp_dir / "dense-base")
                for label, how in [(f"ulp {k}", {"ulp": k}) for k in ULP_SEEDS]:
                    out = tmp_dir / f"dense-{len(rows)}"
                    _run(dense, out, **how)
                    rows.append(
                        {
                            "scenario": f"{name} (dense)",
                            "run": label,
                            **_drift(dense_base, _tracks(out), TOLERANCE),
                        }
                    )
    _write(rows, model, found, variants)


def _write(rows: list[dict], model: str, found: list[str], variants: list[str]) -> None:
    from tests.simulators.test_golden import TOLERANCE

    passed = [r for r in rows if "(dense)" not in r["scenario"]]
    lines = [
        "# Golden runs across CPU code paths",
        "",
        f"CPU: {model}; numpy {np.__version__} dispatch features found: "
        f"{', '.join(f for f in found if f.startswith(('AVX', 'X86', 'FMA')))}.",
        "",
        "Each run is compared with the committed fixture (tests/simulators/golden/) at the "
        "tests' tolerance "
        f"{TOLERANCE:g} m / rad (the files round to 1 mm, so a value on a rounding edge moves by "
        "1 mm). "
        f"{sum(r['difference'] is None for r in passed)} of {len(passed)} golden runs agree with "
        "their fixture. "
        "The dense rows compare a denser hw-intersection with its own unperturbed run.",
        "",
        "| scenario | run | rows | rows in one only | max position diff [m] | max heading diff "
        "[rad] | first frame beyond tolerance | verdict |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        verdict = "agrees" if r["difference"] is None else r["difference"]
        first = (
            "-" if r["first_frame_beyond_tolerance"] is None else r["first_frame_beyond_tolerance"]
        )
        lines.append(
            f"| {r['scenario']} | {r['run']} | {r['rows'][1]} | {r['rows_in_one_only']} | "
            f"{r['max_position_m']:.4f} | "
            f"{r['max_heading_rad']:.4f} | {first} | {verdict} |"
        )
    lines += [
        "",
        "What is byte-identical and what is not: on one machine with the same library versions "
        "every run "
        "is byte-identical (the tests replay runs and compare bytes). Across CPUs, numpy's "
        "transcendental "
        "functions may differ in the last bits; the golden runs are then identical within the "
        "tolerance "
        "above, and a denser highway-env run may part after a decision flips (the dense rows).",
        "",
    ]
    payload = {
        "cpu": model,
        "numpy": np.__version__,
        "features": found,
        "dispatch_variants": variants,
        "tolerance": TOLERANCE,
        "rows": rows,
    }
    write_result("golden_drift", payload, "\n".join(lines), threads=1)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
