"""Failure mining: one row per scored agent of every window, with each model's error and the
agent's situation (speed, heading change, nearest neighbour), filtered and ranked."""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from tpsim.datasets.windows import Window
from tpsim.format.tracks import CATEGORY_NAMES, category_of
from tpsim.metrics.displacement import displacement_errors
from tpsim.metrics.query import Clause, matches
from tpsim.models.base import Prediction

MIN_CHORD = 1.0  # [m] a path shorter than this has no direction (heading change is then NaN)
SITUATION_FIELDS = ("speed", "heading_change", "nn")


@dataclass(frozen=True)
class Case:
    """Agent ``agent`` (index into ``windows[window]``) and its table ``row`` (column -> value)."""

    window: int
    agent: int
    row: dict[str, Any]


def error_fields(models: Sequence[str], versus: str | None = None) -> list[str]:
    """Numeric error columns: ``ade_<m>``, ``fde_<m>`` per model; ``ade``/``fde`` (the first model's);
    with ``versus``: ``delta_ade``/``delta_fde`` = first model minus ``versus``."""
    out = ["ade", "fde"]
    if versus is not None:
        out += ["delta_ade", "delta_fde"]
    for m in models:
        out += [f"ade_{m}", f"fde_{m}"]
    return out


def situation(w: Window, agents: np.ndarray) -> dict[str, np.ndarray]:
    """``[n]`` per agent of ``w``: ``speed`` [m/s] over the last observed step, ``heading_change``
    [deg] between the observed chord (first to last observed point) and the future chord (last
    observed to last true point), NaN where either is under ``MIN_CHORD``, and ``nn`` [m] the
    distance to the nearest other agent present at the last observed frame (NaN if alone)."""
    o, p = w.obs, w.positions
    dt = 0.5
    if o >= 2:
        speed = np.linalg.norm(p[agents, o - 1] - p[agents, o - 2], axis=-1) / dt
    else:
        speed = np.full(len(agents), np.nan)
    c_obs = p[agents, o - 1] - p[agents, 0]
    c_fut = p[agents, -1] - p[agents, o - 1]
    ok = (np.linalg.norm(c_obs, axis=-1) >= MIN_CHORD) & (np.linalg.norm(c_fut, axis=-1) >= MIN_CHORD)
    turn = np.arctan2(c_fut[:, 1], c_fut[:, 0]) - np.arctan2(c_obs[:, 1], c_obs[:, 0])
    turn = np.abs(np.degrees(np.mod(turn + np.pi, 2 * np.pi) - np.pi))
    heading_change = np.where(ok, turn, np.nan)
    now = np.nonzero(w.present[:, o - 1])[0]
    d = np.linalg.norm(p[agents, o - 1][:, None] - p[now, o - 1][None], axis=-1)  # [n, m]
    d[agents[:, None] == now[None]] = np.inf
    nn = d.min(axis=1) if len(now) > 1 else np.full(len(agents), np.inf)
    return {"speed": speed, "heading_change": heading_change, "nn": np.where(np.isfinite(nn), nn, np.nan)}


def mine_cases(
    windows: Sequence[Window], predictions: Mapping[str, Sequence[Prediction]], versus: str | None = None,
    strata: Callable[[Window], Sequence[str]] | None = None,
) -> list[Case]:
    """One ``Case`` per scored agent of every window, in window then agent order.

    ``predictions[m][i]`` is model ``m``'s ``Prediction`` for ``windows[i]``; the first model is
    the one ranked. ``strata(w)``, when given, names the stratum of each scored agent of ``w``.
    """
    models = list(predictions)
    first = models[0]
    out = []
    for i, w in enumerate(windows):
        s = np.nonzero(w.scored)[0]
        if len(s) == 0:
            continue
        err = {m: displacement_errors(predictions[m][i].mean[s], w.future[s]) for m in models}  # [n, P]
        sit = situation(w, s)
        stratum = list(strata(w)) if strata is not None else None
        cats = category_of(w.object_type[s])
        for j, a in enumerate(s):
            row: dict[str, Any] = {
                "file": Path(w.source).name, "frame": int(w.start_frame), "agent": int(w.object_id[a]),
                "class": CATEGORY_NAMES[int(cats[j])],
            }
            if stratum is not None:
                row["stratum"] = stratum[j]
            for m in models:
                row[f"ade_{m}"] = float(err[m][j].mean())
                row[f"fde_{m}"] = float(err[m][j, -1])
            row["ade"], row["fde"] = row[f"ade_{first}"], row[f"fde_{first}"]
            if versus is not None:
                row["delta_ade"] = row["ade"] - row[f"ade_{versus}"]
                row["delta_fde"] = row["fde"] - row[f"fde_{versus}"]
            for k in SITUATION_FIELDS:
                row[k] = float(sit[k][j])
            out.append(Case(window=i, agent=int(a), row=row))
    return out


def select_cases(
    cases: Iterable[Case], *, category: str | None = None, stratum: str | None = None,
    where: Sequence[Clause] = (), worst: int | None = None, key: str = "ade",
) -> list[Case]:
    """The cases of ``category`` and ``stratum`` that satisfy ``where``, largest ``key`` first
    (ties: file, frame, agent), at most ``worst`` of them."""
    keep = [c for c in cases
            if (category is None or c.row["class"] == category)
            and (stratum is None or stratum in str(c.row.get("stratum", "")).split("+"))
            and matches(where, c.row)]

    def rank(c: Case) -> tuple[float, str, int, int]:
        v = c.row[key]
        return (-v if not math.isnan(v) else math.inf, c.row["file"], c.row["frame"], c.row["agent"])

    keep.sort(key=rank)
    return keep if worst is None else keep[:worst]
