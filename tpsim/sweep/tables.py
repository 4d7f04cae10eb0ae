"""The sweep's tidy table (CSV + JSON), per-cell details, and their aggregation over seeds.

Every number of the report (``tpsim.sweep.report``, ``tpsim.sweep.findings``) comes from here.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from tpsim.datasets.regime import PAIRS
from tpsim.format.io import write_atomic
from tpsim.format.jsonio import to_json
from tpsim.metrics.strata import STRATA
from tpsim.sweep.cells import Cell

AXES = (
    "scenario",
    "density",
    "observation",
    "pedestrians",
    "bicycles",
)  # what makes a cell, besides its seed
COLUMNS = (
    *AXES,
    "seed",
    "model",
    "stratum",
    "category",
    "ade_m",
    "fde_m",
    "wsade_m",
    "wsfde_m",
    "scored_agents",
    "agents_per_frame",
    "stopped_vehicle_share",
    "vehicle_moving_speed_m_s",
    "jammed",
)
CATEGORIES = ("vehicle", "pedestrian", "bicycle", "total")
SCORED = CATEGORIES[:3]
DIGITS = 4  # table precision: 0.1 mm
HEADLINE_STRATUM = "moving"  # the report's headline scores moving agents only


def _r(v: float | None, digits: int = DIGITS) -> float | None:
    """Rounded, NaN -> None (JSON null, empty CSV field)."""
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return None
    return round(float(v), digits)


def cell_key(r: dict[str, Any]) -> tuple:
    """The (scenario, density, observation, pedestrians, bicycles) of a result, row or detail."""
    return tuple(r[a] for a in AXES)


def key_order(key: tuple) -> tuple:
    """Sort key of a cell key: synthetic cells by their axes, the real data last."""
    sc, d, o, p, b = key
    return (
        d is None,
        sc,
        d or 0.0,
        o not in (None, "none"),
        o or "",
        p if p is not None else 1.0,
        b if b is not None else 1.0,
    )


def sort_results(results: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """Synthetic cells by (scenario, density, observation, pedestrians, bicycles, seed), then the
    real data."""
    return sorted(results, key=lambda r: (*key_order(cell_key(r)), r["seed"] or 0))


def cell_keys(rows: Sequence[dict[str, Any]]) -> list[tuple]:
    """The distinct cell keys of ``rows`` in report order (synthetic first, real last)."""
    return sorted({cell_key(r) for r in rows}, key=key_order)


def series_label(key: tuple) -> str:
    """A cell's scenario and variant without its density (``crossroad, obs apollo``): the line a
    plot over density draws; the real data's name for the real data."""
    sc, d, o, p, b = key
    if d is None:
        return sc
    variant = Cell(
        scenario=sc, density=d, seed=0, duration=None, observation=o, pedestrians=p, bicycles=b
    ).variant
    return sc + (f", {variant}" if variant else "")


def cell_label(key: tuple) -> str:
    """``crossroad, density 1, obs apollo`` for a synthetic cell, ``apollo-test (real)`` for the
    real data."""
    sc, d = key[0], key[1]
    if d is None:
        return f"{sc} (real)"
    return series_label(key).replace(sc, f"{sc}, density {d:g}", 1)


def metric_columns(results: Sequence[dict[str, Any]], models: Sequence[str]) -> list[str]:
    """The columns after ``COLUMNS``: every other registered metric's (``columns`` of each
    model's scores, ``tpsim.sweep.evaluation.metric_columns``), in the order they first appear."""
    keys = (k for r in results for m in models for k in r["models"][m].get("columns", {}))
    return [k for k in dict.fromkeys(keys) if k not in COLUMNS]


def tidy_rows(results: Sequence[dict[str, Any]], models: Sequence[str]) -> list[dict[str, Any]]:
    """One row per (task, model, stratum, category), in a fixed order (see ``COLUMNS``), then the
    other metrics' columns (``metric_columns``: scored over all agents, so empty in the other
    strata)."""
    rows = []
    extra = metric_columns(results, models)
    for r in sort_results(results):
        apf = _r(r["stats"]["agents_per_frame_mean"])
        reg = r["regime"]
        for m in models:
            for stratum in STRATA:
                s = r["models"][m]["strata"][stratum]
                for g in CATEGORIES:
                    v = s["groups"][g]
                    rows.append(
                        {
                            **{a: r[a] for a in AXES},
                            "seed": r["seed"],
                            "model": m,
                            "stratum": stratum,
                            "category": g,
                            "ade_m": _r(v["ade"]),
                            "fde_m": _r(v["fde"]),
                            "wsade_m": _r(s["wsade"]),
                            "wsfde_m": _r(s["wsfde"]),
                            "scored_agents": int(v["count"]),
                            "agents_per_frame": apf,
                            "stopped_vehicle_share": _r(reg["stopped_share"]),
                            "vehicle_moving_speed_m_s": _r(reg["vehicle_moving_speed_median"]),
                            "jammed": reg["jammed"],
                            **{
                                k: _r(r["models"][m].get("columns", {}).get(k, {}).get(g))
                                if stratum == "all"
                                else None
                                for k in extra
                            },
                        }
                    )
    return rows


def details(results: Sequence[dict[str, Any]], models: Sequence[str]) -> list[dict[str, Any]]:
    """Per task: its traffic statistics and regime, per-step errors [m] per model and category (all
    agents and moving agents, for the plots)."""
    out = []
    for r in sort_results(results):
        regime = {k: _r(v) if isinstance(v, float) else v for k, v in r["regime"].items()}
        regime["encounters_per_minute"] = {
            p: _r(v) for p, v in r["regime"]["encounters_per_minute"].items()
        }
        out.append(
            {
                **{a: r[a] for a in AXES},
                "seed": r["seed"],
                "cell": r["cell"],
                "real": r["real"],
                "stats": r["stats"],
                "regime": regime,
                "per_step": {
                    m: {
                        g: [_r(x) for x in r["models"][m]["groups"][g]["per_step"]]
                        for g in CATEGORIES
                    }
                    for m in models
                },
                "per_step_moving": {
                    m: {
                        g: [
                            _r(x)
                            for x in r["models"][m]["strata"][HEADLINE_STRATUM]["groups"][g][
                                "per_step"
                            ]
                        ]
                        for g in CATEGORIES
                    }
                    for m in models
                },
                "windows": {m: r["models"][m]["windows"] for m in models},
            }
        )
    return out


def metric_keys(rows: Sequence[dict[str, Any]]) -> list[str]:
    """The other metrics' columns the rows carry (after ``COLUMNS``), in order."""
    return [k for k in (rows[0] if rows else {}) if k not in COLUMNS]


def table_columns(rows: Sequence[dict[str, Any]]) -> list[str]:
    """``COLUMNS``, then the other metrics' columns the rows carry."""
    return [*COLUMNS, *metric_keys(rows)]


def table_csv(rows: Sequence[dict[str, Any]]) -> str:
    columns = table_columns(rows)
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=columns, lineterminator="\n")
    w.writeheader()
    for row in rows:
        w.writerow({k: "" if row[k] is None else row[k] for k in columns})
    return buf.getvalue()


def write_json(path: Path, data: Any) -> None:
    write_atomic(path, to_json(data, indent=1).encode())


def write_tables(out: Path, rows: list[dict[str, Any]], det: list[dict[str, Any]]) -> list[Path]:
    """``table.csv``, ``table.json`` and ``details.json`` under ``out``, atomically."""
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "table.csv", table_csv(rows).encode())
    write_json(out / "table.json", {"columns": table_columns(rows), "rows": rows})
    write_json(out / "details.json", det)
    return [out / "table.csv", out / "table.json", out / "details.json"]


# ---- aggregation over seeds -------------------------------------------------------------------


def stat(values: Sequence[float | None]) -> tuple[float, float, int]:
    """(mean, sample sd, n) of the non-missing values; NaN when none."""
    v = np.array([x for x in values if x is not None and math.isfinite(x)], dtype=float)
    if len(v) == 0:
        return math.nan, math.nan, 0
    return float(v.mean()), float(v.std(ddof=1)) if len(v) > 1 else 0.0, len(v)


def aggregate(
    rows: Sequence[dict[str, Any]], field: str, category: str = "total", stratum: str = "all"
) -> dict[tuple, tuple[float, float, int]]:
    """``{(*cell_key, model): (mean, sd, n)}`` of ``field`` over seeds, for one category and
    stratum."""
    groups: dict[tuple, list[float | None]] = {}
    for r in rows:
        if r["category"] == category and r["stratum"] == stratum:
            groups.setdefault((*cell_key(r), r["model"]), []).append(r[field])
    return {k: stat(v) for k, v in groups.items()}


def counts(rows: Sequence[dict[str, Any]], category: str, stratum: str = "all") -> dict[tuple, int]:
    """``{(*cell_key, model): scored agents summed over seeds}``."""
    out: dict[tuple, int] = {}
    for r in rows:
        if r["category"] == category and r["stratum"] == stratum:
            k = (*cell_key(r), r["model"])
            out[k] = out.get(k, 0) + r["scored_agents"]
    return out


def regimes(det: Sequence[dict[str, Any]]) -> dict[tuple, dict[str, Any]]:
    """``{cell_key: regime}`` averaged over seeds, with ``jammed_seeds`` / ``seeds`` and ``jammed``
    (the mean stopped share is above the jam threshold)."""
    from tpsim.datasets.regime import JAMMED_SHARE

    by: dict[tuple, list[dict[str, Any]]] = {}
    for d in det:
        by.setdefault(cell_key(d), []).append(d)
    out = {}
    for k, ds in by.items():
        reg = [d["regime"] for d in ds]
        share = stat([g["stopped_share"] for g in reg])[0]
        out[k] = {
            "seeds": len(ds),
            "jammed_seeds": sum(bool(g["jammed"]) for g in reg),
            "stopped_share": share,
            "jammed": bool(share > JAMMED_SHARE),
            "vehicle_moving_speed_median": stat([g["vehicle_moving_speed_median"] for g in reg])[0],
            "encounters_per_minute": {
                p: stat([g["encounters_per_minute"][p] for g in reg])[0] for p in PAIRS
            },
            "agents_per_frame": stat([d["stats"]["agents_per_frame_mean"] for d in ds])[0],
        }
    return out


def f2(v: float | None, digits: int = 2) -> str:
    """``v`` with ``digits`` decimals, ``-`` when missing."""
    return "-" if v is None or not math.isfinite(v) else f"{v:.{digits}f}"


def ms(s: tuple[float, float, int], digits: int = 2) -> str:
    """``mean ± sd`` (``mean`` alone for one seed, ``-`` for none)."""
    mean, sd, n = s
    if n == 0:
        return "-"
    return f"{mean:.{digits}f} ± {sd:.{digits}f}" if n > 1 else f"{mean:.{digits}f}"


def regime_text(reg: dict[str, Any]) -> str:
    """``35 % stopped vehicle frames, vehicle median moving speed 6.1 m/s`` (+ ``, JAMMED``)."""
    return (
        f"{100 * reg['stopped_share']:.0f} % stopped vehicle frames, vehicle median moving speed "
        f"{f2(reg['vehicle_moving_speed_median'], 1)} m/s"
        + (", **jammed**" if reg["jammed"] else "")
    )
