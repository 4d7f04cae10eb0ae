"""The report's headline and findings, each sentence built from the sweep's numbers.

The headline compares every model with the first one (the baseline, e.g. ``cv``) per cell, on
moving agents (``tpsim.metrics.strata``), beside the cell's traffic regime: a jammed cell is
easy to predict for the wrong reason, so it is flagged and counted apart.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from tpsim.datasets.regime import PAIRS
from tpsim.sweep.config import Sweep
from tpsim.sweep.tables import (
    HEADLINE_STRATUM,
    SCORED,
    aggregate,
    cell_key,
    cell_keys,
    cell_label,
    counts,
    f2,
    key_order,
    regime_text,
    regimes,
    series_label,
    stat,
)

PAIR_SHORT = {p: "-".join(c[0] for c in p.split("-")) for p in PAIRS}  # vehicle-pedestrian -> v-p


def _pct(a: float, b: float) -> str:
    """``-8.8 %``: ``a`` relative to ``b``."""
    return f"{100 * (a / b - 1):+.1f} %" if math.isfinite(a) and math.isfinite(b) and b > 0 else "-"


def headline(
    sweep: Sweep, rows: Sequence[dict[str, Any]], det: Sequence[dict[str, Any]]
) -> list[str]:
    """Lines of the headline: per model vs the baseline, how many cells it wins on moving agents
    (flowing and jammed apart), then a table per cell with its regime."""
    m0, others = sweep.models[0], sweep.models[1:]
    st = HEADLINE_STRATUM
    ws = aggregate(rows, "wsade_m", stratum=st)
    n = counts(rows, "total", st)
    regs = regimes(det)
    keys = cell_keys(rows)
    synth = [k for k in keys if k[1] is not None]
    lines = []
    for m in others:
        won = {False: [0, 0], True: [0, 0]}  # jammed -> [cells m beats m0, cells scored]
        ratios = []
        for k in synth:
            a, b = ws[(*k, m)][0], ws[(*k, m0)][0]
            if math.isfinite(a) and math.isfinite(b):
                jam = regs[k]["jammed"]
                won[jam][1] += 1
                won[jam][0] += a < b
                ratios.append(a / b)
        if not ratios:
            continue
        text = (
            f"**{m} vs {m0}, {st} agents:** {m} has the lower WSADE in "
            f"{won[False][0] + won[True][0]} of "
            f"{won[False][1] + won[True][1]} synthetic cells (flowing: {won[False][0]} of "
            f"{won[False][1]}; "
            f"jammed: {won[True][0]} of {won[True][1]}); geometric mean ratio "
            f"×{math.exp(np.mean(np.log(ratios))):.3f}."
        )
        for k in keys:
            if k[1] is None:
                a, b = ws[(*k, m)][0], ws[(*k, m0)][0]
                text += f" On the real {k[0]}: {f2(a)} vs {f2(b)} m ({_pct(a, b)})."
        lines.append(f"- {text}")
    if not lines:
        lines.append(f"- {m0} alone: see the table for its WSADE on {st} agents per cell.")
    head = [
        "cell",
        "stopped vehicle frames",
        "vehicle moving speed [m/s]",
        "encounters /min (" + ", ".join(PAIR_SHORT[p] for p in PAIRS) + ")",
        f"{st} agents",
        *[f"{m} WSADE" for m in sweep.models],
        *[f"{m} vs {m0}" for m in others],
    ]
    lines += ["", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for k in keys:
        g = regs.get(k)
        share = (
            "-"
            if g is None or not math.isfinite(g["stopped_share"])
            else f"{100 * g['stopped_share']:.0f} %"
        )
        if g is not None and g["jammed"]:
            share += " **jammed**"
        enc = "-" if g is None else ", ".join(f2(g["encounters_per_minute"][p], 0) for p in PAIRS)
        cells = [
            cell_label(k),
            share,
            "-" if g is None else f2(g["vehicle_moving_speed_median"], 1),
            enc,
            str(n[(*k, m0)]),
            *[f2(ws[(*k, m)][0]) for m in sweep.models],
            *[_pct(ws[(*k, m)][0], ws[(*k, m0)][0]) for m in others],
        ]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def _series(keys: Sequence[tuple]) -> list[tuple]:
    """The synthetic cells grouped by everything but density: (scenario, observation, pedestrians,
    bicycles)."""
    return sorted(
        {(k[0], *k[2:]) for k in keys if k[1] is not None},
        key=lambda s: key_order((s[0], 0.0, *s[1:])),
    )


def findings(
    sweep: Sweep, rows: Sequence[dict[str, Any]], det: Sequence[dict[str, Any]]
) -> list[str]:
    """Findings beyond the headline: trends over density, the hardest class, synthetic vs real,
    horizon."""
    out: list[str] = []
    st = HEADLINE_STRATUM
    keys = cell_keys(rows)
    ws_m, ws_all = aggregate(rows, "wsade_m", stratum=st), aggregate(rows, "wsade_m")
    regs = regimes(det)
    real = [k for k in keys if k[1] is None]
    m0 = sweep.models[0]

    def densities(scenario: str) -> list[float]:
        return sorted(k[1] for k in keys if k[0] == scenario and k[1] is not None)

    for s in _series(keys):
        lo, hi = densities(s[0])[0], densities(s[0])[-1]
        kl, kh = (s[0], lo, *s[1:]), (s[0], hi, *s[1:])
        if lo != hi and kl in regs and kh in regs:
            parts = []
            for m in sweep.models:
                a, b = (
                    ws_m.get((*kl, m), (math.nan,) * 3)[0],
                    ws_m.get((*kh, m), (math.nan,) * 3)[0],
                )
                if math.isfinite(a) and math.isfinite(b) and a > 0:
                    parts.append(f"{m} {a:.2f} → {b:.2f} m (×{b / a:.2f})")
            if parts:
                out.append(
                    f"**{series_label((s[0], 1.0, *s[1:]))}, density {lo:g} → {hi:g}** (agents "
                    f"per frame {f2(regs[kl]['agents_per_frame'], 1)} → "
                    f"{f2(regs[kh]['agents_per_frame'], 1)}; {regime_text(regs[kl])} → "
                    f"{regime_text(regs[kh])}): "
                    f"WSADE on {st} agents {'; '.join(parts)}."
                )
        per_cat = {
            g: stat(
                [
                    r["ade_m"]
                    for r in rows
                    if (r["scenario"], *cell_key(r)[2:]) == s
                    and r["density"] is not None
                    and r["model"] == m0
                    and r["category"] == g
                    and r["stratum"] == st
                ]
            )
            for g in SCORED
        }
        present = {g: v for g, v in per_cat.items() if v[2] > 0}
        if present:
            hard = max(present, key=lambda g: present[g][0])
            txt = ", ".join(f"{g} {present[g][0]:.2f} m" for g in SCORED if g in present)
            absent = [g for g in SCORED if g not in present]
            out.append(
                f"**{series_label((s[0], 1.0, *s[1:]))}, {m0} ADE by class on {st} agents** (mean "
                f"over cells): {txt}; hardest: {hard}"
                + (f"; no scored {', '.join(absent)}." if absent else ".")
            )
    if real:
        rk = real[0]
        # per scenario, the density nearest its own (1)
        ref = {
            sc: min(densities(sc), key=lambda d: (abs(math.log(d)), d))
            for sc in {s[0] for s in _series(keys)}
        }
        for m in sweep.models:
            comps = []
            for s in _series(keys):
                k = (s[0], ref[s[0]], *s[1:])
                a, b = (
                    ws_m.get((*k, m), (math.nan,) * 3)[0],
                    ws_all.get((*k, m), (math.nan,) * 3)[0],
                )
                if math.isfinite(a):
                    comps.append(
                        f"{series_label(k)} at density {ref[s[0]]:g}: {a:.2f} m moving, {f2(b)} m "
                        "all"
                    )
            rv_m, rv = (
                ws_m.get((*rk, m), (math.nan,) * 3)[0],
                ws_all.get((*rk, m), (math.nan,) * 3)[0],
            )
            if comps:
                out.append(
                    f"**Synthetic vs real, {m}:** real {rk[0]} WSADE {f2(rv_m)} m moving, "
                    f"{f2(rv)} m all; "
                    f"{'; '.join(comps)}."
                )
        real_det = next((d for d in det if d["real"]), None)
        if real_det is not None:
            one_step = [
                d["per_step"][m0]["total"][0]
                for d in det
                if not d["real"] and d["density"] == ref[d["scenario"]]
            ]
            first = [v for v in one_step if v is not None]
            rf = real_det["per_step"][m0]["total"][0]
            if first and rf is not None:
                out.append(
                    f"**Observation noise:** {m0}'s error one step (0.5 s) ahead, which mostly "
                    "measures noise in "
                    f"the observed positions: {np.mean(first):.2f} m synthetic (the density "
                    "nearest 1, mean over "
                    f"cells) vs {rf:.2f} m real."
                )
    for m in sweep.models:
        steps = [d["per_step_moving"][m]["total"] for d in det if not d["real"]]
        steps = [s for s in steps if s and s[0] is not None and s[-1] is not None]
        if steps:
            head, last = (
                float(np.mean([s[0] for s in steps])),
                float(np.mean([s[-1] for s in steps])),
            )
            if head > 0:
                out.append(
                    f"**Horizon, {m}, {st} agents:** mean error over synthetic cells {head:.2f} m "
                    "at 0.5 s, "
                    f"{last:.2f} m at {len(steps[0]) * 0.5:g} s (×{last / head:.1f})."
                )
    return out
