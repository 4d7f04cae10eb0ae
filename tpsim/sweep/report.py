"""The sweep's tidy table (CSV + JSON), per-cell details, and the Markdown report.

Every number in the report, headline findings included, is computed here from the task
results; nothing is typed by hand.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from tpsim.format.io import write_atomic
from tpsim.format.jsonio import to_json
from tpsim.format.tracks import CHALLENGE_WEIGHTS, Category
from tpsim.metrics.displacement import WEIGHTS_TEXT
from tpsim.sweep.config import Sweep

COLUMNS = (
    "scenario", "density", "seed", "model", "category", "ade_m", "fde_m", "wsade_m", "wsfde_m",
    "scored_agents", "agents_per_frame",
)
CATEGORIES = ("vehicle", "pedestrian", "bicycle", "total")
SCORED = CATEGORIES[:3]
DIGITS = 4  # table precision: 0.1 mm


def _r(v: float | None, digits: int = DIGITS) -> float | None:
    """Rounded, NaN -> None (JSON null, empty CSV field)."""
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return None
    return round(float(v), digits)


def sort_results(results: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """Synthetic cells by (scenario, density, seed), then the real data."""
    return sorted(results, key=lambda r: (r["real"], r["scenario"], r["density"] or 0.0, r["seed"] or 0))


def tidy_rows(results: Sequence[dict[str, Any]], models: Sequence[str]) -> list[dict[str, Any]]:
    """One row per (task, model, category), in a fixed order (see ``COLUMNS``)."""
    rows = []
    for r in sort_results(results):
        apf = _r(r["stats"]["agents_per_frame_mean"])
        for m in models:
            s = r["models"][m]
            for g in CATEGORIES:
                v = s["groups"][g]
                rows.append({
                    "scenario": r["scenario"], "density": r["density"], "seed": r["seed"], "model": m,
                    "category": g, "ade_m": _r(v["ade"]), "fde_m": _r(v["fde"]),
                    "wsade_m": _r(s["wsade"]), "wsfde_m": _r(s["wsfde"]),
                    "scored_agents": int(v["count"]), "agents_per_frame": apf,
                })
    return rows


def details(results: Sequence[dict[str, Any]], models: Sequence[str]) -> list[dict[str, Any]]:
    """Per task: its traffic statistics and per-step errors [m] per model and category (for the plots)."""
    out = []
    for r in sort_results(results):
        out.append({
            "scenario": r["scenario"], "density": r["density"], "seed": r["seed"], "cell": r["cell"],
            "real": r["real"], "stats": r["stats"],
            "per_step": {m: {g: [_r(x) for x in r["models"][m]["groups"][g]["per_step"]] for g in CATEGORIES} for m in models},
            "windows": {m: r["models"][m]["windows"] for m in models},
        })
    return out


def table_csv(rows: Sequence[dict[str, Any]]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=COLUMNS, lineterminator="\n")
    w.writeheader()
    for row in rows:
        w.writerow({k: "" if row[k] is None else row[k] for k in COLUMNS})
    return buf.getvalue()


def write_json(path: Path, data: Any) -> None:
    write_atomic(path, to_json(data, indent=1).encode())


def write_tables(out: Path, rows: list[dict[str, Any]], det: list[dict[str, Any]]) -> list[Path]:
    """``table.csv``, ``table.json`` and ``details.json`` under ``out``, atomically."""
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "table.csv", table_csv(rows).encode())
    write_json(out / "table.json", {"columns": list(COLUMNS), "rows": rows})
    write_json(out / "details.json", det)
    return [out / "table.csv", out / "table.json", out / "details.json"]


# ---- aggregation over seeds -------------------------------------------------------------------

def _stat(values: list[float | None]) -> tuple[float, float, int]:
    """(mean, sample sd, n) of the non-missing values; NaN when none."""
    v = np.array([x for x in values if x is not None], dtype=float)
    if len(v) == 0:
        return math.nan, math.nan, 0
    return float(v.mean()), float(v.std(ddof=1)) if len(v) > 1 else 0.0, len(v)


def aggregate(rows: Sequence[dict[str, Any]], field: str, category: str = "total") -> dict[tuple, tuple[float, float, int]]:
    """``{(scenario, density, model): (mean, sd, n)}`` of ``field`` over seeds, for one category."""
    groups: dict[tuple, list[float | None]] = {}
    for r in rows:
        if r["category"] == category:
            groups.setdefault((r["scenario"], r["density"], r["model"]), []).append(r[field])
    return {k: _stat(v) for k, v in groups.items()}


def _f(v: float, digits: int = 2) -> str:
    return "-" if v is None or not math.isfinite(v) else f"{v:.{digits}f}"


def _ms(stat: tuple[float, float, int], digits: int = 2) -> str:
    mean, sd, n = stat
    if n == 0:
        return "-"
    return f"{mean:.{digits}f} ± {sd:.{digits}f}" if n > 1 else f"{mean:.{digits}f}"


# ---- headline findings ------------------------------------------------------------------------

def _real_stats(det: Sequence[dict[str, Any]]) -> dict[str, Any] | None:
    real = [d for d in det if d["real"]]
    return real[0]["stats"] if real else None


def _cell_stat(det: Sequence[dict[str, Any]], scenario: str, density: float, fn: Any) -> float:
    v = [fn(d["stats"]) for d in det if not d["real"] and d["scenario"] == scenario and d["density"] == density]
    v = [x for x in v if x is not None and math.isfinite(x)]
    return float(np.mean(v)) if v else math.nan


def _speed(cat: str) -> Any:
    return lambda s: s["classes"][cat]["speed_median"]


def findings(sweep: Sweep, rows: Sequence[dict[str, Any]], det: Sequence[dict[str, Any]]) -> list[str]:
    """Headline findings, each a sentence built from the numbers."""
    out: list[str] = []
    ws = aggregate(rows, "wsade_m")
    apf = aggregate(rows, "agents_per_frame")
    synth = sorted({r["scenario"] for r in rows if r["density"] is not None})
    real_name = next((r["scenario"] for r in rows if r["density"] is None), None)
    dens = sorted(sweep.densities)
    lo, hi = dens[0], dens[-1]
    for sc in synth:
        if lo != hi:
            parts = []
            for m in sweep.models:
                a, b = ws.get((sc, lo, m), (math.nan,) * 3)[0], ws.get((sc, hi, m), (math.nan,) * 3)[0]
                if math.isfinite(a) and math.isfinite(b) and a > 0:
                    parts.append(f"{m} {a:.2f} → {b:.2f} m (×{b / a:.2f})")
            a_apf, b_apf = apf.get((sc, lo, sweep.models[0]), (math.nan,) * 3)[0], apf.get((sc, hi, sweep.models[0]), (math.nan,) * 3)[0]
            va, vb = _cell_stat(det, sc, lo, _speed("vehicle")), _cell_stat(det, sc, hi, _speed("vehicle"))
            if parts:
                out.append(
                    f"**{sc}, density {lo:g} → {hi:g}** (agents per frame {_f(a_apf, 1)} → {_f(b_apf, 1)}, "
                    f"vehicle median speed {_f(va, 1)} → {_f(vb, 1)} m/s): WSADE {'; '.join(parts)}."
                )
        if len(sweep.models) > 1:
            cells = sorted({(r["density"], r["seed"]) for r in rows if r["scenario"] == sc})
            wins = {m: 0 for m in sweep.models}
            scored = 0
            for d, s in cells:
                vals = {r["model"]: r["wsade_m"] for r in rows if r["scenario"] == sc and r["density"] == d
                        and r["seed"] == s and r["category"] == "total" and r["wsade_m"] is not None}
                if len(vals) == len(sweep.models):
                    scored += 1
                    wins[min(vals, key=lambda k: (vals[k], sweep.models.index(k)))] += 1
            means = {m: _stat([ws[(sc, d, m)][0] for d in dens if (sc, d, m) in ws])[0] for m in sweep.models}
            best = max(wins, key=lambda m: (wins[m], -sweep.models.index(m)))
            mean_txt = ", ".join(f"{m} {_f(means[m])} m" for m in sweep.models)
            out.append(f"**{sc}:** lowest WSADE is {best} in {wins[best]} of {scored} cells (mean over densities: {mean_txt}).")
        # hardest class for the first model, averaged over this scenario's cells
        m0 = sweep.models[0]
        per_cat = {g: _stat([r["ade_m"] for r in rows if r["scenario"] == sc and r["model"] == m0 and r["category"] == g])
                   for g in SCORED}
        present = {g: v for g, v in per_cat.items() if v[2] > 0}
        if present:
            hard = max(present, key=lambda g: present[g][0])
            txt = ", ".join(f"{g} {present[g][0]:.2f} m" for g in SCORED if g in present)
            absent = [g for g in SCORED if g not in present]
            out.append(
                f"**{sc}, {m0} ADE by class** (mean over cells): {txt}; hardest: {hard}"
                + (f"; no scored {', '.join(absent)}." if absent else ".")
            )
    real = _real_stats(det)
    if real is not None and real_name is not None and synth:
        ref = min(dens, key=lambda d: (abs(math.log(d)), d))  # the density nearest the scenarios' own
        for m in sweep.models:
            rv = next((r["wsade_m"] for r in rows if r["scenario"] == real_name and r["model"] == m and r["category"] == "total"), None)
            if rv is None:
                continue
            comps = []
            for sc in synth:
                sv = ws.get((sc, ref, m), (math.nan,) * 3)[0]
                if math.isfinite(sv):
                    word = "harder" if sv > rv else "easier"
                    comps.append(f"{sc} {sv:.2f} m ({word}, ×{sv / rv:.2f})")
            if comps:
                out.append(f"**Synthetic vs real, {m}:** real {real_name} WSADE {rv:.2f} m; at density {ref:g}: {'; '.join(comps)}.")
            by_class = []
            for g in SCORED:
                rg = next((r["ade_m"] for r in rows if r["scenario"] == real_name and r["model"] == m and r["category"] == g), None)
                sg = [f"{sc} {_f(aggregate(rows, 'ade_m', g).get((sc, ref, m), (math.nan,) * 3)[0])}" for sc in synth]
                by_class.append(f"{g} real {_f(rg if rg is not None else math.nan)} vs {', '.join(sg)}")
            out.append(f"**ADE [m] by class, {m}, real vs density {ref:g}:** " + "; ".join(by_class) + ".")
        why = []
        for sc in synth:
            bits = [f"agents per frame {_f(_cell_stat(det, sc, ref, lambda s: s['agents_per_frame_mean']), 1)} "
                    f"vs {_f(real['agents_per_frame_mean'], 1)} real"]
            for cat in SCORED:
                sv, rv2 = _cell_stat(det, sc, ref, _speed(cat)), real["classes"][cat]["speed_median"]
                share = _cell_stat(det, sc, ref, lambda s, c=cat: s["classes"][c]["share"])
                if math.isfinite(sv) and rv2 is not None:
                    bits.append(f"{cat} median speed {sv:.1f} vs {rv2:.1f} m/s, share {share:.2f} vs {real['classes'][cat]['share']:.2f}")
                elif share == 0 or not math.isfinite(share):
                    bits.append(f"no {cat}s (real share {real['classes'][cat]['share']:.2f})")
            why.append(f"{sc}: " + "; ".join(bits))
        m0 = sweep.models[0]
        real_first = next((d["per_step"][m0]["total"][0] for d in det if d["real"]), None)
        synth_first = [d["per_step"][m0]["total"][0] for d in det if not d["real"] and d["density"] == ref]
        synth_first = [v for v in synth_first if v is not None]
        if real_first is not None and synth_first:
            why.append(
                f"{m0}'s error one step (0.5 s) ahead, which mostly measures noise in the observed positions: "
                f"{np.mean(synth_first):.2f} m synthetic vs {real_first:.2f} m real"
            )
        out.append(
            "**Why (traffic at density " + f"{ref:g}" + " vs the real data):** " + ". ".join(why) + ". "
            "Displacement errors grow with speed (a fixed heading or speed error is multiplied by the distance "
            f"covered) and the weighted score leans on the slow pedestrians (weight {CHALLENGE_WEIGHTS[Category.PEDESTRIAN]:.2f}), so a faster mix or "
            "fewer pedestrians raises WSADE."
        )
    for m in sweep.models:
        steps = [d["per_step"][m]["total"] for d in det if not d["real"]]
        steps = [s for s in steps if s and s[0] is not None and s[-1] is not None]
        if steps:
            first, last = float(np.mean([s[0] for s in steps])), float(np.mean([s[-1] for s in steps]))
            out.append(
                f"**Horizon, {m}:** mean error over synthetic cells {first:.2f} m at 0.5 s, "
                f"{last:.2f} m at {len(steps[0]) * 0.5:g} s (×{last / first:.1f})." if first > 0 else ""
            )
    return [f for f in out if f]


# ---- markdown ---------------------------------------------------------------------------------

def markdown(
    sweep: Sweep, rows: list[dict[str, Any]], det: list[dict[str, Any]], command: str, figures: Sequence[Path],
    weights: dict[str, str] | None = None,
) -> str:
    """The report: command, setup, findings, figures, tables; ``weights`` names each learned
    model's checkpoint file and its SHA-256."""
    synth = [d for d in det if not d["real"]]
    dur = sweep.duration
    lines = [
        f"# Sweep `{sweep.name}`",
        "",
        f"Produced by `{command}` (resolved config: `sweep.toml`; tables: `table.csv`, `table.json`; "
        "per-step errors and traffic statistics: `details.json`). Regenerate with the same command.",
        "",
        f"- Models: {', '.join(f'`{m}`' for m in sweep.models)}; observe {sweep.obs} frames "
        f"({sweep.obs / 2:g} s), predict {sweep.pred} frames ({sweep.pred / 2:g} s)."
        + "".join(f" `{m}` weights: {w}." for m, w in (weights or {}).items()),
        f"- Scenarios: {', '.join(sweep.scenarios)}; densities {', '.join(f'{d:g}' for d in sweep.densities)}; "
        f"seeds {', '.join(str(s) for s in sweep.seeds)}: {len(synth)} cells of "
        + (f"{dur:g} s simulated each." if dur else "the scenario's own duration each."),
        "- Real data: " + (f"ApolloScape trajectory files, `{sweep.real_split}` split (sorted index % 5 == 4 for test)."
                           if sweep.real_data else "not scored (real_data = false)."),
        f"- Errors in metres; WSADE/WSFDE = {WEIGHTS_TEXT}, weights "
        "rescaled over the classes present where one is absent (e.g. no pedestrians on a highway); ± is the sample standard "
        "deviation over seeds.",
        "",
        "## Headline findings",
        "",
    ]
    lines += [f"- {f}" for f in findings(sweep, rows, det)] or ["- (no scored windows)"]
    lines += ["", "## Figures", ""]
    lines += [f"![{p.stem}](plots/{p.name})" for p in figures]
    lines += ["", "## WSADE / WSFDE [m] by cell (mean ± sd over seeds)", ""]
    ws, wf, apf = aggregate(rows, "wsade_m"), aggregate(rows, "wsfde_m"), aggregate(rows, "agents_per_frame")
    head = ["scenario", "density", "agents/frame"] + [f"{m} {k}" for m in sweep.models for k in ("WSADE", "WSFDE")]
    lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    keys = sorted({(r["scenario"], r["density"]) for r in rows}, key=lambda k: (k[1] is None, k[0], k[1] or 0.0))
    for sc, d in keys:
        cells = [sc, "real" if d is None else f"{d:g}", _ms(apf[(sc, d, sweep.models[0])], 1)]
        for m in sweep.models:
            cells += [_ms(ws[(sc, d, m)]), _ms(wf[(sc, d, m)])]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", "## ADE / FDE [m] by class (mean over seeds; scored agents summed)", ""]
    head = ["scenario", "density", "model"] + [f"{g} {k}" for g in SCORED for k in ("ADE", "FDE", "n")]
    lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    ade = {g: aggregate(rows, "ade_m", g) for g in SCORED}
    fde = {g: aggregate(rows, "fde_m", g) for g in SCORED}
    count: dict[tuple, int] = {}
    for r in rows:
        count[(r["scenario"], r["density"], r["model"], r["category"])] = count.get(
            (r["scenario"], r["density"], r["model"], r["category"]), 0) + r["scored_agents"]
    for sc, d in keys:
        for m in sweep.models:
            cells = [sc, "real" if d is None else f"{d:g}", m]
            for g in SCORED:
                cells += [_f(ade[g][(sc, d, m)][0]), _f(fde[g][(sc, d, m)][0]), str(count[(sc, d, m, g)])]
            lines.append("| " + " | ".join(cells) + " |")
    lines += ["", "## Traffic per cell (from `tpsim.datasets.stats`, moving steps only for speeds)", ""]
    head = ["cell", "agents/frame (mean, max)"] + [f"{g} share, median speed [m/s]" for g in SCORED]
    lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for d in det:
        s = d["stats"]
        cells = [d["cell"], f"{s['agents_per_frame_mean']:.1f}, {s['agents_per_frame_max']}"]
        for g in SCORED:
            c = s["classes"][g]
            cells.append(f"{c['share']:.2f}, {_f(c['speed_median'] if c['speed_median'] is not None else math.nan, 1)}")
        lines.append("| " + " | ".join(cells) + " |")
    lines.append("")
    return "\n".join(lines)
