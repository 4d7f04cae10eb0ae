"""Tidy rows and headline findings from hand-made task results (numbers known in advance)."""

from __future__ import annotations

import math

from tpsim.sweep.config import resolve_sweep
from tpsim.sweep.report import details, findings, markdown, table_csv, tidy_rows


def stats(apf: float, vspeed: float) -> dict:
    cls = {"share": 0.5, "speed_median": vspeed, "tracks": 1, "rows": 1, "speed_p90": vspeed,
           "track_duration_mean": 1.0, "track_duration_median": 1.0, "track_path_mean": 1.0, "moving_steps": 1}
    none = {**cls, "share": 0.0, "speed_median": None}
    return {"agents_per_frame_mean": apf, "agents_per_frame_max": int(apf) + 1, "files": 1, "frames": 1, "rows": 1,
            "classes": {"vehicle": cls, "pedestrian": none, "bicycle": {**cls, "speed_median": 4.0}, "other": none}}


def scores(ws: float) -> dict:
    g = {"vehicle": {"ade": ws, "fde": 2 * ws, "count": 3, "per_step": [ws / 2, ws, 1.5 * ws]},
         "pedestrian": {"ade": math.nan, "fde": math.nan, "count": 0, "per_step": [math.nan] * 3},
         "bicycle": {"ade": ws, "fde": 2 * ws, "count": 1, "per_step": [ws / 2, ws, 1.5 * ws]}}
    g["total"] = {"ade": ws, "fde": 2 * ws, "count": 4, "per_step": [ws / 2, ws, 1.5 * ws]}
    return {"groups": g, "wsade": ws, "wsfde": 2 * ws, "windows": 2}


def result(density: float | None, seed: int | None, cv: float, tp: float, apf: float) -> dict:
    return {"scenario": "x" if density else "apollo-test", "density": density, "seed": seed,
            "cell": f"x_d{density:g}_s{seed}" if density else "apollo-test", "real": density is None,
            "reused": False, "stats": stats(apf, 10.0 if density else 5.0), "models": {"cv": scores(cv), "tp": scores(tp)}}


SWEEP = resolve_sweep({"models": ["cv", "tp"], "scenarios": ["x"], "densities": [1, 4], "seeds": 2, "pred": 3})
RESULTS = [result(4, 1, 2.2, 1.0, 40), result(1, 0, 1.0, 0.9, 10), result(None, None, 1.5, 1.2, 12),
           result(4, 0, 1.8, 1.4, 44), result(1, 1, 1.0, 1.1, 10)]


def test_rows_sorted_and_complete() -> None:
    rows = tidy_rows(RESULTS, SWEEP.models)
    assert len(rows) == 5 * 2 * 4
    keys = [(r["scenario"], r["density"], r["seed"]) for r in rows[::8]]
    assert keys == [("x", 1, 0), ("x", 1, 1), ("x", 4, 0), ("x", 4, 1), ("apollo-test", None, None)]
    assert rows[0]["category"] == "vehicle" and rows[0]["model"] == "cv"
    ped = rows[1]
    assert ped["category"] == "pedestrian" and ped["ade_m"] is None and ped["scored_agents"] == 0
    assert ",pedestrian,,,1.0,2.0,0,10.0\n" in table_csv(rows)
    # order of the results does not matter
    assert tidy_rows(RESULTS[::-1], SWEEP.models) == rows


def test_findings_follow_the_numbers() -> None:
    rows = tidy_rows(RESULTS, SWEEP.models)
    det = details(RESULTS, SWEEP.models)
    text = "\n".join(findings(SWEEP, rows, det))
    # cv: mean 1.0 at density 1, mean 2.0 at density 4
    assert "**x, density 1 → 4** (agents per frame 10.0 → 42.0, vehicle median speed 10.0 → 10.0 m/s): WSADE cv 1.00 → 2.00 m (×2.00); tp 1.00 → 1.20 m (×1.20)" in text
    # tp lower in 3 of 4 cells (cv wins x_d1_s1: 1.0 < 1.1)
    assert "lowest WSADE is tp in 3 of 4 cells" in text
    assert "real apollo-test WSADE 1.50 m; at density 1: x 1.00 m (easier, ×0.67)" in text
    assert "vehicle median speed 10.0 vs 5.0 m/s" in text and "no pedestrians" in text
    assert "cells 0.75 m at 0.5 s, 2.25 m at 1.5 s (×3.0)" in text  # cv horizon: mean WSADE 1.5 over 4 cells
    md = markdown(SWEEP, rows, det, "tpsim sweep --test", [])
    assert "| x | 4 | 42.0 ± 2.8 | 2.00 ± 0.28 | 4.00 ± 0.57 | 1.20 ± 0.28 | 2.40 ± 0.57 |" in md
    # one-step error: cv per_step[0] = ws / 2 -> cells at density 1: 0.5, 0.5; real 0.75
    assert "0.50 m synthetic vs 0.75 m real" in text
