"""Sweep figures (matplotlib, Agg): error vs density, error vs horizon, traffic per cell, overlays.

The figure functions read the sweep's ``table.json`` rows and ``details.json`` records, so
``tpsim plot --sweep DIR`` can redraw them without rerunning anything.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from tpsim.format.tracks import FRAME_DT
from tpsim.viz.style import CLASS_COLOURS, DPI, model_style
from tpsim.viz.style import pyplot as _pyplot
from tpsim.viz.style import save_png as _save

__all__ = [
    "CLASS_COLOURS",
    "DPI",
    "error_vs_density",
    "error_vs_horizon",
    "model_style",
    "overlay_figure",
    "overlays",
    "select_windows",
    "shown_agents",
    "traffic_per_cell",
]
CATEGORIES = ("vehicle", "pedestrian", "bicycle", "total")


def _models(rows: Sequence[dict[str, Any]]) -> list[str]:
    return list(dict.fromkeys(r["model"] for r in rows))


def summary_figures(
    rows: Sequence[dict[str, Any]], det: Sequence[dict[str, Any]], pdir: Path
) -> list[Path]:
    """The sweep's summary figures under ``pdir`` from its ``table.json`` rows and ``details.json``
    records: errors vs density (all agents and moving agents), error vs horizon, traffic and regime
    per cell. Each line is one series: a scenario with its observation model and multipliers."""
    from tpsim.sweep.tables import cell_key, series_label

    def by_series(records: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
        return [{**r, "scenario": series_label(cell_key(r))} for r in records]

    every = by_series([r for r in rows if r["stratum"] == "all"])
    moving = by_series([r for r in rows if r["stratum"] == "moving"])
    cells = by_series(det)
    return [
        error_vs_density(every, pdir / "error_vs_density_ade.png", "ade"),
        error_vs_density(every, pdir / "error_vs_density_fde.png", "fde"),
        error_vs_density(moving, pdir / "error_vs_density_moving_ade.png", "ade", "moving agents"),
        error_vs_horizon(
            [{**d, "per_step": d["per_step_moving"]} for d in cells],
            pdir / "error_vs_horizon.png",
            "moving agents",
        ),
        traffic_per_cell(cells, pdir / "traffic_per_cell.png"),
        regime_per_cell(cells, pdir / "regime_per_cell.png"),
    ]


def error_vs_density(
    rows: Sequence[dict[str, Any]], path: Path, metric: str = "ade", agents: str = "all agents"
) -> Path:
    """Rows: scenarios; columns: the three classes and the weighted score. Mean over seeds, bar =
    min..max.

    The real-data score of each model is a dashed horizontal line of the model's colour.
    """
    plt = _pyplot()
    synth = sorted({r["scenario"] for r in rows if r["density"] is not None})
    real = sorted({r["scenario"] for r in rows if r["density"] is None})
    models = _models(rows)
    fields = [(g, f"{metric}_m") for g in CATEGORIES[:3]] + [("total", f"ws{metric}_m")]
    fig, axes = plt.subplots(
        len(synth), 4, figsize=(13, 2.7 * len(synth) + 0.6), squeeze=False, sharex=True
    )
    for i, sc in enumerate(synth):
        for j, (g, field) in enumerate(fields):
            ax = axes[i, j]
            for k, m in enumerate(models):
                colour, marker, _ = model_style(k)
                by_d: dict[float, list[float]] = {}
                for r in rows:
                    if (
                        r["scenario"] == sc
                        and r["model"] == m
                        and r["category"] == g
                        and r[field] is not None
                    ):
                        by_d.setdefault(r["density"], []).append(r[field])
                if by_d:
                    d = np.array(sorted(by_d))
                    mean = np.array([np.mean(by_d[x]) for x in d])
                    lo = mean - np.array([np.min(by_d[x]) for x in d])
                    hi = np.array([np.max(by_d[x]) for x in d]) - mean
                    ax.errorbar(
                        d, mean, yerr=[lo, hi], color=colour, marker=marker, capsize=3, label=m
                    )
                for rs in real:
                    rv = [
                        r[field]
                        for r in rows
                        if r["scenario"] == rs and r["model"] == m and r["category"] == g
                    ]
                    if rv and rv[0] is not None:
                        ax.axhline(rv[0], color=colour, ls="--", lw=1, label=f"{m} ({rs})")
            ax.set_xscale("log", base=2)
            ax.grid(alpha=0.3)
            if i == 0:
                ax.set_title(
                    f"{'WS' + metric.upper() if g == 'total' else g + ' ' + metric.upper()} [m]"
                )
            if j == 0:
                ax.set_ylabel(sc)
            if i == len(synth) - 1:
                ax.set_xlabel("density (× scenario's own)")
    dens = sorted({r["density"] for r in rows if r["density"] is not None})
    for ax in axes[-1]:
        ax.set_xticks(dens, [f"{d:g}" for d in dens])
    handles, labels = axes[0, 3].get_legend_handles_labels()
    fig.legend(
        handles, labels, loc="lower center", ncol=min(len(labels), 6), fontsize=8, frameon=False
    )
    fig.suptitle(
        f"{metric.upper()} vs density, {agents} (mean over seeds, bars: min-max; dashed: real data)"
    )
    fig.tight_layout(rect=(0, 0.06, 1, 0.97))
    return _save(fig, path)


def error_vs_horizon(det: Sequence[dict[str, Any]], path: Path, agents: str = "all agents") -> Path:
    """Mean error [m] at each predicted step (0.5 s ... pred x 0.5 s), mean over seeds.

    Rows: scenarios (darker line = denser traffic) and the real data; columns: classes and all.
    """
    plt = _pyplot()
    names = list(dict.fromkeys(d["scenario"] for d in det))
    models = list(det[0]["per_step"]) if det else []
    fig, axes = plt.subplots(
        len(names), 4, figsize=(13, 2.5 * len(names) + 0.6), squeeze=False, sharex=True
    )
    for i, sc in enumerate(names):
        mine = [d for d in det if d["scenario"] == sc]
        dens = sorted({d["density"] for d in mine}, key=lambda x: x or 0.0)
        for j, g in enumerate(CATEGORIES):
            ax = axes[i, j]
            for k, m in enumerate(models):
                colour, marker, _ = model_style(k)
                for n, den in enumerate(dens):
                    curves = [d["per_step"][m][g] for d in mine if d["density"] == den]
                    arr = np.array(
                        [[np.nan if v is None else v for v in c] for c in curves], dtype=float
                    )
                    if np.isnan(arr).all():
                        continue
                    mean = np.nanmean(arr, axis=0)
                    t = FRAME_DT * np.arange(1, len(mean) + 1)
                    alpha = 0.35 + 0.65 * (n + 1) / len(dens)
                    label = m if den is None else f"{m}, density {den:g}"
                    ax.plot(t, mean, color=colour, marker=marker, ms=3, alpha=alpha, label=label)
            ax.grid(alpha=0.3)
            if i == 0:
                ax.set_title(f"{g} error [m]")
            if j == 0:
                ax.set_ylabel(sc)
            if i == len(names) - 1:
                ax.set_xlabel("prediction horizon [s]")
    handles: dict[str, Any] = {}
    for ax in axes.ravel():
        for h, lab in zip(*ax.get_legend_handles_labels(), strict=True):
            handles.setdefault(lab, h)
    fig.legend(
        handles.values(),
        handles.keys(),
        loc="lower center",
        ncol=min(len(handles), 5),
        fontsize=7,
        frameon=False,
    )
    fig.suptitle(f"Displacement error vs prediction horizon, {agents} (mean over seeds)")
    fig.tight_layout(rect=(0, 0.02 + 0.012 * math.ceil(len(handles) / 5), 1, 0.97))
    return _save(fig, path)


def traffic_per_cell(det: Sequence[dict[str, Any]], path: Path) -> Path:
    """Agents per frame and median moving speed per class against density (seeds: min-max bars)."""
    panels = [("agents per frame", lambda d: d["stats"]["agents_per_frame_mean"])] + [
        (f"{g} median speed [m/s]", lambda d, g=g: d["stats"]["classes"][g]["speed_median"])
        for g in CATEGORIES[:3]
    ]
    return _per_cell(det, path, panels, "Traffic per cell (mean over seeds; dashed: real data)")


def regime_per_cell(det: Sequence[dict[str, Any]], path: Path) -> Path:
    """The regime against density: stopped vehicle frames, vehicle median moving speed, close
    encounters per minute of vehicles with vehicles and with pedestrians (seeds: min-max bars)."""
    from tpsim.datasets.regime import JAMMED_SHARE

    panels = [
        (
            f"stopped vehicle frames (jammed > {JAMMED_SHARE:g})",
            lambda d: d["regime"]["stopped_share"],
        ),
        ("vehicle median moving speed [m/s]", lambda d: d["regime"]["vehicle_moving_speed_median"]),
        (
            "vehicle-vehicle encounters /min",
            lambda d: d["regime"]["encounters_per_minute"]["vehicle-vehicle"],
        ),
        (
            "vehicle-pedestrian encounters /min",
            lambda d: d["regime"]["encounters_per_minute"]["vehicle-pedestrian"],
        ),
    ]
    return _per_cell(
        det, path, panels, "Traffic regime per cell (mean over seeds; dashed: real data)"
    )


def _per_cell(
    det: Sequence[dict[str, Any]], path: Path, panels: Sequence[tuple[str, Any]], title: str
) -> Path:
    """One panel per ``(title, fn(detail))``: the value against density per series, real data
    dashed."""
    plt = _pyplot()
    synth = sorted({d["scenario"] for d in det if not d["real"]})
    real = [d for d in det if d["real"]]
    fig, axes = plt.subplots(1, len(panels), figsize=(13, 3.4), squeeze=False)
    for j, (name, fn) in enumerate(panels):
        ax = axes[0, j]
        for k, sc in enumerate(synth):
            colour = f"C{k}"
            by_d: dict[float, list[float]] = {}
            for d in det:
                if d["scenario"] == sc and fn(d) is not None:
                    by_d.setdefault(d["density"], []).append(fn(d))
            if by_d:
                x = np.array(sorted(by_d))
                mean = np.array([np.mean(by_d[v]) for v in x])
                err = [mean - [np.min(by_d[v]) for v in x], [np.max(by_d[v]) for v in x] - mean]
                ax.errorbar(x, mean, yerr=err, color=colour, marker="o", capsize=3, label=sc)
        for r in real:
            v = fn(r)
            if v is not None:
                ax.axhline(v, color="k", ls="--", lw=1, label=r["scenario"])
        ax.set_xscale("log", base=2)
        dens = sorted({d["density"] for d in det if not d["real"]})
        ax.set_xticks(dens, [f"{v:g}" for v in dens])
        ax.set_title(name, fontsize=10)
        ax.set_xlabel("density")
        ax.grid(alpha=0.3)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(
        handles,
        labels,
        loc="lower center",
        ncol=min(max(len(labels), 1), 4),
        fontsize=8,
        frameon=False,
    )
    fig.suptitle(title)
    fig.tight_layout(rect=(0, 0.08, 1, 0.95))
    return _save(fig, path)


def select_windows(windows: Sequence[Any], n: int, rng: np.random.Generator) -> list[Any]:
    """``n`` windows drawn without replacement, preferring those with >= 2 scored agents that
    move."""

    def moving(w: Any) -> int:
        s = w.scored
        if not s.any():
            return 0
        step = np.linalg.norm(w.positions[s, -1] - w.positions[s, 0], axis=-1)
        return int((step > 1.0).sum())

    good = (
        [w for w in windows if moving(w) >= 2]
        or [w for w in windows if moving(w) >= 1]
        or list(windows)
    )
    if not good:
        return []
    pick = rng.choice(len(good), size=min(n, len(good)), replace=False)
    return [good[i] for i in sorted(pick)]


def shown_agents(w: Any, max_agents: int) -> np.ndarray:
    """Indices of up to ``max_agents`` scored agents of ``w``: the one that travels farthest in
    the window and its nearest scored neighbours at the last observed frame (a local view, as in
    the paper's Fig. 5)."""
    s = np.nonzero(w.scored)[0]
    travel = np.linalg.norm(np.diff(w.positions[s], axis=1), axis=-1).sum(axis=1)
    focus = s[int(np.argmax(travel))]
    now = w.positions[s, w.obs - 1]
    dist = np.linalg.norm(now - w.positions[focus, w.obs - 1], axis=-1)
    return np.sort(s[np.argsort(dist, kind="stable")[:max_agents]])


def overlays(
    windows: Sequence[Any],
    predictions: Mapping[str, Sequence[Any]],
    path: Path,
    title: str,
    max_agents: int = 6,
    road: Any = None,
) -> Path:
    """Fig. 5-style panels drawn by ``tpsim.viz.case.draw_window``: per window, the observed path
    (solid), ground truth (dashed) and every model's predicted path (model's marker) of
    ``shown_agents``, coloured by class, on the road map ``road`` when there is one; other
    agents in grey. ``predictions[model][i]`` is the ``Prediction`` for ``windows[i]``.
    """
    from tpsim.viz.case import draw_window, legend_handles

    plt = _pyplot()
    n = max(len(windows), 1)
    cols = min(n, 2)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(6 * cols, 5 * rows), squeeze=False)
    models = list(predictions)
    gaussian = False
    for i, w in enumerate(windows):
        ax = axes[i // cols, i % cols]
        preds = {m: predictions[m][i] for m in models}
        gaussian |= any(p.gaussian is not None for p in preds.values())
        draw_window(ax, w, shown_agents(w, max_agents), preds, road)
        ax.set_title(f"{Path(w.source).name} frame {w.start_frame}", fontsize=9)
    for j in range(len(windows), rows * cols):
        axes[j // cols, j % cols].axis("off")
    fig.legend(
        handles=legend_handles(models, gaussian),
        loc="lower center",
        ncol=5,
        fontsize=8,
        frameon=False,
    )
    fig.suptitle(title)
    fig.tight_layout(rect=(0, 0.05 if rows > 1 else 0.1, 1, 0.96))
    return _save(fig, path)


def overlay_figure(
    tracks: Sequence[Any],
    models: Sequence[str],
    path: Path,
    title: str,
    obs: int = 4,
    pred: int = 6,
    windows: int = 4,
    seed: int = 0,
) -> Path | None:
    """Cut windows from ``tracks``, pick ``windows`` of them with ``seed``, predict with every
    model, draw.

    Returns None when the data has no window.
    """
    from tpsim.datasets.windows import cut_windows
    from tpsim.models.predictors.registry import make_predictor

    all_windows = [w for t in tracks for w in cut_windows(t, obs, pred)]
    chosen = select_windows(all_windows, windows, np.random.default_rng(seed))
    if not chosen:
        return None
    preds = {}
    for m in models:
        predictor = make_predictor(m, obs, pred)
        preds[m] = predictor.predict_batch([w.scene() for w in chosen], pred)
    from tpsim.viz.maps import map_for_run

    source = Path(chosen[0].source)
    road = map_for_run(source) if source.exists() else None
    return overlays(chosen, preds, path, title, road=road)
