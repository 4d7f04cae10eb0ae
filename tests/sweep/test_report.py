"""Tidy rows, headline and findings from hand-made task results (numbers known in advance)."""

from __future__ import annotations

import math

import pytest

from tpsim.datasets.regime import PAIRS
from tpsim.metrics.strata import STRATA
from tpsim.sweep.config import resolve_sweep
from tpsim.sweep.findings import findings, headline
from tpsim.sweep.report import markdown
from tpsim.sweep.tables import cell_label, details, regimes, table_csv, tidy_rows


def stats(apf: float, vspeed: float) -> dict:
    cls = {
        "share": 0.5,
        "speed_median": vspeed,
        "tracks": 1,
        "rows": 1,
        "speed_p90": vspeed,
        "track_duration_mean": 1.0,
        "track_duration_median": 1.0,
        "track_path_mean": 1.0,
        "moving_steps": 1,
    }
    none = {**cls, "share": 0.0, "speed_median": None}
    return {
        "agents_per_frame_mean": apf,
        "agents_per_frame_max": int(apf) + 1,
        "files": 1,
        "frames": 1,
        "rows": 1,
        "classes": {
            "vehicle": cls,
            "pedestrian": none,
            "bicycle": {**cls, "speed_median": 4.0},
            "other": none,
        },
    }


def scores(ws: float) -> dict:
    g = {
        "vehicle": {"ade": ws, "fde": 2 * ws, "count": 3, "per_step": [ws / 2, ws, 1.5 * ws]},
        "pedestrian": {"ade": math.nan, "fde": math.nan, "count": 0, "per_step": [math.nan] * 3},
        "bicycle": {"ade": ws, "fde": 2 * ws, "count": 1, "per_step": [ws / 2, ws, 1.5 * ws]},
    }
    g["total"] = {"ade": ws, "fde": 2 * ws, "count": 4, "per_step": [ws / 2, ws, 1.5 * ws]}
    return {"groups": g, "wsade": ws, "wsfde": 2 * ws}


def model(ws: float) -> dict:
    """All agents score ``ws``, moving agents ``2 ws``, every other stratum ``ws``."""
    return {
        **scores(ws),
        "windows": 2,
        "strata": {s: scores(2 * ws if s == "moving" else ws) for s in STRATA},
    }


def regime(stopped: float, speed: float) -> dict:
    return {
        "minutes": 2.0,
        "vehicle_frames": 100,
        "stopped_share": stopped,
        "vehicle_moving_speed_median": speed,
        "encounters_per_minute": {p: float(i) for i, p in enumerate(PAIRS)},
        "jammed": stopped > 0.5,
    }


def result(
    density: float | None, seed: int | None, cv: float, tp: float, apf: float, stopped: float = 0.2
) -> dict:
    synth = density is not None
    return {
        "scenario": "x" if synth else "apollo-test",
        "density": density,
        "seed": seed,
        "observation": "none" if synth else None,
        "pedestrians": 1.0 if synth else None,
        "bicycles": 1.0 if synth else None,
        "variant": "",
        "cell": f"x_d{density:g}_s{seed}" if synth else "apollo-test",
        "real": not synth,
        "reused": False,
        "stats": stats(apf, 10.0 if synth else 5.0),
        "regime": regime(stopped, 6.0),
        "models": {"cv": model(cv), "tp": model(tp)},
    }


SWEEP = resolve_sweep(
    {"models": ["cv", "tp"], "scenarios": ["x"], "densities": [1, 4], "seeds": 2, "pred": 3}
)
# density 4 is jammed in one seed (0.9) and not in the other (0.3): mean 0.6 > 0.5, a jammed cell
RESULTS = [
    result(4, 1, 2.2, 1.0, 40, 0.3),
    result(1, 0, 1.0, 0.9, 10),
    result(None, None, 1.5, 1.2, 12),
    result(4, 0, 1.8, 1.4, 44, 0.9),
    result(1, 1, 1.0, 1.1, 10),
]


def test_rows_sorted_and_complete() -> None:
    rows = tidy_rows(RESULTS, SWEEP.models)
    per_task = 2 * len(STRATA) * 4
    assert len(rows) == 5 * per_task
    keys = [(r["scenario"], r["density"], r["seed"]) for r in rows[::per_task]]
    assert keys == [("x", 1, 0), ("x", 1, 1), ("x", 4, 0), ("x", 4, 1), ("apollo-test", None, None)]
    assert (
        rows[0]["category"] == "vehicle"
        and rows[0]["model"] == "cv"
        and rows[0]["stratum"] == "all"
    )
    ped = rows[1]
    assert ped["category"] == "pedestrian" and ped["ade_m"] is None and ped["scored_agents"] == 0
    moving = next(r for r in rows if r["stratum"] == "moving" and r["category"] == "total")
    assert moving["wsade_m"] == 2.0  # cv at x_d1_s0 scores 1.0, its moving agents 2.0
    jam = [r for r in rows if r["density"] == 4 and r["seed"] == 0]
    assert all(r["jammed"] and r["stopped_vehicle_share"] == 0.9 for r in jam)
    assert "x,1,none,1.0,1.0,0,cv,all,pedestrian,,,1.0,2.0,0,10.0,0.2,6.0,False\n" in table_csv(
        rows
    )
    # order of the results does not matter
    assert tidy_rows(RESULTS[::-1], SWEEP.models) == rows


def test_regime_per_cell_and_jam_flag() -> None:
    regs = regimes(details(RESULTS, SWEEP.models))
    dense = regs[("x", 4, "none", 1.0, 1.0)]
    assert dense["jammed"] and dense["jammed_seeds"] == 1 and dense["seeds"] == 2
    assert math.isclose(dense["stopped_share"], 0.6)
    assert not regs[("x", 1, "none", 1.0, 1.0)]["jammed"]
    assert cell_label(("x", 4, "apollo*2", 2.0, 1.0)) == "x, density 4, obs apollo*2, ped x2"


def test_headline_compares_models_per_cell_on_moving_agents() -> None:
    rows = tidy_rows(RESULTS, SWEEP.models)
    det = details(RESULTS, SWEEP.models)
    text = "\n".join(headline(SWEEP, rows, det))
    # moving: cv 2.0 at density 1 (both seeds), 4.0 at density 4; tp 2.0 at 1 (mean of 1.8, 2.2),
    # 2.4 at 4
    assert (
        "tp has the lower WSADE in 1 of 2 synthetic cells (flowing: 0 of 1; jammed: 1 of 1)" in text
    )
    assert "On the real apollo-test: 2.40 vs 3.00 m (-20.0 %)." in text
    assert (
        "| x, density 4 | 60 % **jammed** | 6.0 | 0, 1, 2, 3, 4, 5 | 8 | 4.00 | 2.40 | -40.0 % |"
        in text
    )
    assert "| x, density 1 | 20 % | 6.0 |" in text


def test_findings_follow_the_numbers() -> None:
    rows = tidy_rows(RESULTS, SWEEP.models)
    det = details(RESULTS, SWEEP.models)
    text = "\n".join(findings(SWEEP, rows, det))
    assert "**x, density 1 → 4** (agents per frame 10.0 → 42.0; 20 % stopped vehicle frames" in text
    assert "WSADE on moving agents cv 2.00 → 4.00 m (×2.00); tp 2.00 → 2.40 m (×1.20)" in text
    assert (
        "real apollo-test WSADE 3.00 m moving, 1.50 m all; x at density 1: 2.00 m moving, 1.00 m "
        "all" in text
    )
    # moving per_step = [ws, 2 ws, 3 ws] with ws = 2 * WSADE(all): cv at 0.5 s: mean of 2, 2, 4.4,
    # 3.6
    assert (
        "**Horizon, cv, moving agents:** mean error over synthetic cells 1.50 m at 0.5 s, 4.50 m "
        "at 1.5 s (×3.0)" in text
    )
    assert "0.50 m synthetic (the density nearest 1, mean over cells) vs 0.75 m real" in text
    md = markdown(SWEEP, rows, det, "tpsim sweep --test", [])
    assert "## Headline: moving agents, per cell" in md
    assert (
        "| x, density 4 | 42.0 ± 2.8 | 2.00 ± 0.28 | 4.00 ± 0.57 | 1.20 ± 0.28 | 2.40 ± 0.57 |"
        in md
    )
    assert (
        "| x, density 4 | 42.0 | 60 % | 6.0 | 0.0 | 1.0 | 2.0 | 3.0 | 4.0 | 5.0 | **jammed** (1 "
        "of 2) |" in md
    )


def test_another_metrics_columns_join_the_table_after_the_fixed_ones() -> None:
    """A registered metric besides the displacement one (``columns`` of the scores) becomes table
    columns, filled over all agents and empty in the strata."""
    from tpsim.sweep.tables import COLUMNS, table_columns

    with_mr = [
        {
            **r,
            "models": {
                m: {
                    **s,
                    "columns": {
                        "miss_rate": {
                            "vehicle": 0.25,
                            "pedestrian": math.nan,
                            "bicycle": 1.0,
                            "total": 0.4,
                        }
                    },
                }
                for m, s in r["models"].items()
            },
        }
        for r in RESULTS
    ]
    rows = tidy_rows(with_mr, SWEEP.models)
    assert table_columns(rows) == [*COLUMNS, "miss_rate"]
    assert [r["miss_rate"] for r in rows[:4]] == [0.25, None, 1.0, 0.4]  # stratum "all"
    assert all(r["miss_rate"] is None for r in rows if r["stratum"] != "all")
    assert table_csv(rows).splitlines()[0].endswith(",jammed,miss_rate")
    assert (
        "x,1,none,1.0,1.0,0,cv,all,vehicle,1.0,2.0,1.0,2.0,3,10.0,0.2,6.0,False,0.25\n"
        in table_csv(rows)
    )
    assert table_columns(tidy_rows(RESULTS, SWEEP.models)) == list(
        COLUMNS
    )  # none: the table as before


def test_a_registered_metrics_columns_join_the_written_report(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """The report's columns come from the metric registry: its ADE / FDE tables are the
    displacement metric's columns, and another registered metric's columns get a table of their
    own, headed as the metric's ``Column`` says; without one the report has no such table."""
    from tpsim.metrics.base import Column
    from tpsim.metrics.registry import METRICS
    from tpsim.sweep.report import stratum_columns

    assert [c.key for c in stratum_columns(3)] == ["ade", "fde"]
    det = details(RESULTS, SWEEP.models)
    plain = markdown(SWEEP, tidy_rows(RESULTS, SWEEP.models), det, "tpsim sweep --test", [])
    assert "Other metrics" not in plain

    class MissRate:  # only its columns matter to the report
        def __init__(self, pred: int, samples: int) -> None:
            self.needs = frozenset({"mean"})

        def columns(self) -> list[Column]:
            return [Column("miss_rate", "miss rate", 2)]

    monkeypatch.setitem(METRICS, "miss_rate", MissRate)
    mr = {"vehicle": 0.25, "pedestrian": math.nan, "bicycle": 1.0, "total": 0.4}
    with_mr = [
        {**r, "models": {m: {**s, "columns": {"miss_rate": mr}} for m, s in r["models"].items()}}
        for r in RESULTS
    ]
    md = markdown(SWEEP, tidy_rows(with_mr, SWEEP.models), det, "tpsim sweep --test", [])
    before, after = plain.split("\n## Traffic per cell")  # the other tables as they were
    assert md.startswith(before) and md.endswith("\n## Traffic per cell" + after)
    assert "## Other metrics by class, all agents (mean over seeds)" in md
    assert (
        "| cell | model | vehicle miss rate | pedestrian miss rate | bicycle miss rate "
        "| total miss rate |" in md
    )
    assert "| x, density 1 | cv | 0.25 | - | 1.00 | 0.40 |" in md
