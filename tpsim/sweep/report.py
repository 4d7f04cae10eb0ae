"""The sweep's Markdown report: command, set-up, headline (moving agents per cell, with each
cell's regime), findings, figures and tables.

Every number in it is computed from the task results (``tpsim.sweep.tables``,
``tpsim.sweep.findings``); nothing is typed by hand.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from tpsim.datasets.regime import JAMMED_SHARE, PAIRS, STOPPED_SPEED
from tpsim.metrics.base import Column
from tpsim.metrics.displacement import WEIGHTS_TEXT
from tpsim.metrics.registry import METRICS, make_metrics
from tpsim.metrics.strata import STRATA, TURNING_ANGLE
from tpsim.sweep.config import Sweep
from tpsim.sweep.findings import findings, headline
from tpsim.sweep.tables import (
    CATEGORIES,
    COLUMNS,
    HEADLINE_STRATUM,
    SCORED,
    aggregate,
    cell_key,
    cell_keys,
    cell_label,
    counts,
    f2,
    key_order,
    metric_keys,
    ms,
    regimes,
)


def _table(head: list[str], body: list[list[str]]) -> list[str]:
    return ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)] + [
        "| " + " | ".join(r) + " |" for r in body
    ]


def _short(column: Column) -> str:
    """A column's header without its unit (the table's title gives it): ``ADE [m]`` -> ``ADE``."""
    return column.header.split(" [")[0]


def stratum_columns(pred: int) -> list[Column]:
    """The displacement metric's columns (``tpsim.metrics.registry``) that the sweep table keeps
    per stratum and class (``<key>_m``, weighted over the classes ``ws<key>_m``): ADE and FDE."""
    metric = METRICS["displacement"](pred, 0)
    return [c for c in metric.columns() if f"{c.key}_m" in COLUMNS and f"ws{c.key}_m" in COLUMNS]


def metric_table(rows: Sequence[dict[str, Any]], models: Sequence[str], pred: int) -> list[str]:
    """The other registered metrics' columns (``tpsim.sweep.tables.metric_keys``) per class, all
    agents, mean over seeds, headed and rounded as the metric's ``Column`` says (no lines
    when no such metric scored anything)."""
    keys = metric_keys(rows)
    if not keys:
        return []
    registered = {c.key: c for m in make_metrics(pred, samples=1) for c in m.columns()}
    cols = [registered.get(k, Column(k, k)) for k in keys]
    head = ["cell", "model"] + [f"{g} {c.header}" for c in cols for g in CATEGORIES]
    means = {(c.key, g): aggregate(rows, c.key, g) for c in cols for g in CATEGORIES}
    body = [
        [cell_label(k), m]
        + [f2(means[(c.key, g)][(*k, m)][0], c.digits or 0) for c in cols for g in CATEGORIES]
        for k in cell_keys(rows)
        for m in models
    ]
    return [
        "",
        "## Other metrics by class, all agents (mean over seeds)",
        "",
        *_table(head, body),
    ]


def regime_table(det: Sequence[dict[str, Any]]) -> list[str]:
    """Per cell (mean over seeds): agents per frame, stopped vehicle frames, vehicle moving speed,
    close encounters per minute by class pair, jammed."""
    regs = regimes(det)
    head = [
        "cell",
        "agents/frame",
        "stopped vehicle frames",
        "vehicle median moving speed [m/s]",
        *[f"{p} /min" for p in PAIRS],
        "jammed (seeds)",
    ]
    body = []
    for k in sorted(regs, key=key_order):
        g = regs[k]
        body.append(
            [
                cell_label(k),
                f2(g["agents_per_frame"], 1),
                f"{100 * g['stopped_share']:.0f} %" if math.isfinite(g["stopped_share"]) else "-",
                f2(g["vehicle_moving_speed_median"], 1),
                *[f2(g["encounters_per_minute"][p], 1) for p in PAIRS],
                ("**jammed**" if g["jammed"] else "no") + f" ({g['jammed_seeds']} of {g['seeds']})",
            ]
        )
    return _table(head, body)


def markdown(
    sweep: Sweep,
    rows: list[dict[str, Any]],
    det: list[dict[str, Any]],
    command: str,
    figures: Sequence[Path],
    weights: dict[str, str] | None = None,
    observations: dict[str, str] | None = None,
) -> str:
    """The report: command, setup, headline (moving agents, per cell, with its regime), findings,
    figures, tables; ``weights`` names each learned model's checkpoint file and its SHA-256,
    ``observations`` each observation spec's preset file and its SHA-256."""
    synth = [d for d in det if not d["real"]]
    dur = sweep.duration
    axes = [f"observation {', '.join(sweep.observation)}"]
    axes += [
        f"{k} ×{', '.join(f'{v:g}' for v in vals)}"
        for k, vals in (
            ("pedestrian demand", sweep.pedestrians),
            ("bicycle demand", sweep.bicycles),
        )
    ]
    per_scenario = "; ".join(
        f"{s} " + ", ".join(f"{d:g}" for d in sweep.densities_of(s)) for s in sweep.scenarios
    )
    lines = [
        f"# Sweep `{sweep.name}`",
        "",
        f"Produced by `{command}` (resolved config: `sweep.toml`; tables: `table.csv`, "
        "`table.json`; "
        "per-step errors, traffic statistics and regimes: `details.json`). Regenerate with the "
        "same command.",
        "",
        f"- Models: {', '.join(f'`{m}`' for m in sweep.models)}; observe {sweep.obs} frames "
        f"({sweep.obs / 2:g} s), predict {sweep.pred} frames ({sweep.pred / 2:g} s)."
        + "".join(f" `{m}` weights: {w}." for m, w in (weights or {}).items()),
        "- Scenarios and densities: "
        f"{per_scenario}; "
        f"{'; '.join(axes)}; seeds {', '.join(str(s) for s in sweep.seeds)}: {len(synth)} cells of "
        + (f"{dur:g} s simulated each." if dur else "the scenario's own duration each.")
        + "".join(f" Observation `{o}`: {f}." for o, f in (observations or {}).items()),
        "- Real data: "
        + (
            f"ApolloScape trajectory files, `{sweep.real_split}` split (sorted index % 5 == 4 for "
            "test)."
            if sweep.real_data
            else "not scored (real_data = false)."
        ),
        f"- Errors in metres; WSADE/WSFDE = {WEIGHTS_TEXT}, weights "
        "rescaled over the classes present where one is absent (e.g. no pedestrians on a "
        "highway); ± is the sample standard "
        "deviation over seeds.",
        "- Strata (`tpsim.metrics.strata`): an agent is *moving* when its mean speed over the "
        "window (net "
        f"displacement over the observed and predicted frames) is at least {STOPPED_SPEED:g} m/s, "
        "*turning* when its future direction "
        f"differs from its observed one by at least {TURNING_ANGLE:g} rad, *interacting* when "
        "another agent comes "
        "within its class pair's radius in the window. Regime (`tpsim.datasets.regime`): a cell "
        "is **jammed** when "
        f"more than {JAMMED_SHARE:.0%} of its vehicle frames stand (mean over seeds)"
        + (
            "; the regime of a cell seen through an observation model is measured on its ground "
            "truth."
            if any(d["regime"].get("measured_on") == "ground truth" for d in det)
            else "."
        ),
        "",
        f"## Headline: {HEADLINE_STRATUM} agents, per cell",
        "",
    ]
    lines += headline(sweep, rows, det)
    lines += ["", "## Findings", ""]
    lines += [f"- {f}" for f in findings(sweep, rows, det)] or ["- (no scored windows)"]
    lines += ["", "## Figures", ""]
    lines += [f"![{p.stem}](plots/{p.name})" for p in figures]
    lines += ["", "## Traffic regime per cell (mean over seeds)", ""]
    lines += regime_table(det)
    keys = cell_keys(rows)
    scored = stratum_columns(sweep.pred)  # ADE, FDE: their names and order from the metric
    first = scored[0]
    ws_names = [f"WS{_short(c)}" for c in scored]
    lines += [
        "",
        f"## {ws_names[0]} [m] by stratum (mean ± sd over seeds; scored agents summed over seeds "
        "in brackets)",
        "",
    ]
    head = ["cell", "model", *STRATA]
    ws = {s: aggregate(rows, f"ws{first.key}_m", stratum=s) for s in STRATA}
    n = {s: counts(rows, "total", s) for s in STRATA}
    body = [
        [cell_label(k), m, *[f"{ms(ws[s][(*k, m)])} ({n[s][(*k, m)]})" for s in STRATA]]
        for k in keys
        for m in sweep.models
    ]
    lines += _table(head, body)
    lines += [
        "",
        f"## {' / '.join(ws_names)} [m] by cell, all agents (mean ± sd over seeds)",
        "",
    ]
    weighted = {c.key: aggregate(rows, f"ws{c.key}_m") for c in scored}
    apf = aggregate(rows, "agents_per_frame")
    head = ["cell", "agents/frame"] + [f"{m} {x}" for m in sweep.models for x in ws_names]
    body = []
    for k in keys:
        cells = [cell_label(k), ms(apf[(*k, sweep.models[0])], 1)]
        for m in sweep.models:
            cells += [ms(weighted[c.key][(*k, m)]) for c in scored]
        body.append(cells)
    lines += _table(head, body)
    names = [_short(c) for c in scored]
    for stratum in ("all", HEADLINE_STRATUM):
        lines += [
            "",
            f"## {' / '.join(names)} [m] by class, {stratum} agents (mean over seeds; scored "
            "agents summed)",
            "",
        ]
        head = ["cell", "model"] + [f"{g} {x}" for g in SCORED for x in (*names, "n")]
        per = {
            (c.key, g): aggregate(rows, f"{c.key}_m", g, stratum) for c in scored for g in SCORED
        }
        cnt = {g: counts(rows, g, stratum) for g in SCORED}
        body = []
        for k in keys:
            for m in sweep.models:
                cells = [cell_label(k), m]
                for g in SCORED:
                    cells += [f2(per[(c.key, g)][(*k, m)][0]) for c in scored]
                    cells.append(str(cnt[g][(*k, m)]))
                body.append(cells)
        lines += _table(head, body)
    lines += metric_table(rows, sweep.models, sweep.pred)
    lines += [
        "",
        "## Traffic per cell (from `tpsim.datasets.stats`, moving steps only for speeds)",
        "",
    ]
    head = ["cell", "seed", "agents/frame (mean, max)"] + [
        f"{g} share, median speed [m/s]" for g in SCORED
    ]
    body = []
    for d in det:
        s = d["stats"]
        cells = [
            cell_label(cell_key(d)),
            "-" if d["seed"] is None else str(d["seed"]),
            f"{s['agents_per_frame_mean']:.1f}, {s['agents_per_frame_max']}",
        ]
        for g in SCORED:
            c = s["classes"][g]
            cells.append(
                f"{c['share']:.2f}, "
                f"{f2(c['speed_median'] if c['speed_median'] is not None else math.nan, 1)}"
            )
        body.append(cells)
    lines += _table(head, body)
    lines.append("")
    return "\n".join(lines)
