"""Failure mining: one row per scored agent of every window, with each model's error and the
agent's situation (speed, heading change, nearest neighbour), filtered and ranked."""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from tpsim.datasets.windows import Window
from tpsim.format.tracks import CATEGORY_NAMES, category_of
from tpsim.metrics.displacement import displacement_errors
from tpsim.metrics.query import Clause, matches
from tpsim.metrics.strata import window_strata
from tpsim.models.predictors.base import Prediction

SITUATION_FIELDS = ("speed", "heading_change", "nn")


@dataclass(frozen=True)
class Case:
    """Agent ``agent`` (index into ``windows[window]``) and its table ``row`` (column -> value)."""

    window: int
    agent: int
    row: dict[str, Any]


def error_fields(models: Sequence[str], versus: str | None = None) -> list[str]:
    """Numeric error columns: ``ade_<m>``, ``fde_<m>`` per model; ``ade``/``fde`` (the first
    model's); with ``versus``: ``delta_ade``/``delta_fde`` = first model minus ``versus``;
    ``travel`` and ``travel_<m>``: the true and each model's distance [m] from the last observed
    point to the last predicted one (a model that is too slow has ``travel_<m>`` < ``travel``)."""
    out = ["ade", "fde"]
    if versus is not None:
        out += ["delta_ade", "delta_fde"]
    for m in models:
        out += [f"ade_{m}", f"fde_{m}"]
    return [*out, "travel", *(f"travel_{m}" for m in models)]


def situation(w: Window, agents: np.ndarray) -> dict[str, np.ndarray]:
    """``[n]`` per scored agent ``agents`` of ``w`` (in ``np.nonzero(w.scored)`` order): ``speed``
    [m/s] and ``heading_change`` [deg] as the error strata define them (``tpsim.metrics.strata``:
    mean speed over the window; angle between the observed and the future chord, 0 where either
    is too short), ``nn`` [m] the distance to the nearest other agent present at the last observed
    frame (NaN if alone) and ``stratum`` the agent's three strata joined by ``+``."""
    st = window_strata(w)
    masks = st.masks()
    stratum = np.array(
        [
            "+".join(
                name
                for name in ("stopped", "moving", "straight", "turning", "interacting", "free")
                if masks[name][j]
            )
            for j in range(len(agents))
        ],
        dtype=object,
    )
    o, p = w.obs, w.positions
    now = np.nonzero(w.present[:, o - 1])[0]
    d = np.linalg.norm(p[agents, o - 1][:, None] - p[now, o - 1][None], axis=-1)  # [n, m]
    d[agents[:, None] == now[None]] = np.inf
    nn = d.min(axis=1) if len(now) > 1 else np.full(len(agents), np.inf)
    return {
        "speed": st.speed,
        "heading_change": np.degrees(st.heading_change),
        "nn": np.where(np.isfinite(nn), nn, np.nan),
        "stratum": stratum,
    }


def mine_cases(
    windows: Sequence[Window],
    predictions: Mapping[str, Sequence[Prediction]],
    versus: str | None = None,
) -> list[Case]:
    """One ``Case`` per scored agent of every window, in window then agent order.

    ``predictions[m][i]`` is model ``m``'s ``Prediction`` for ``windows[i]``; the first model is
    the one ranked.
    """
    models = list(predictions)
    first = models[0]
    out = []
    for i, w in enumerate(windows):
        s = np.nonzero(w.scored)[0]
        if len(s) == 0:
            continue
        err = {
            m: displacement_errors(predictions[m][i].mean[s], w.future[s]) for m in models
        }  # [n, P]
        sit = situation(w, s)
        cats = category_of(w.object_type[s])
        for j, a in enumerate(s):
            row: dict[str, Any] = {
                "file": Path(w.source).name,
                "frame": int(w.start_frame),
                "agent": int(w.object_id[a]),
                "class": CATEGORY_NAMES[int(cats[j])],
                "stratum": str(sit["stratum"][j]),
            }
            now = w.positions[a, w.obs - 1]
            for m in models:
                row[f"ade_{m}"] = float(err[m][j].mean())
                row[f"fde_{m}"] = float(err[m][j, -1])
            row["travel"] = float(np.linalg.norm(w.positions[a, -1] - now))
            for m in models:
                row[f"travel_{m}"] = float(np.linalg.norm(predictions[m][i].mean[a, -1] - now))
            row["ade"], row["fde"] = row[f"ade_{first}"], row[f"fde_{first}"]
            if versus is not None:
                row["delta_ade"] = row["ade"] - row[f"ade_{versus}"]
                row["delta_fde"] = row["fde"] - row[f"fde_{versus}"]
            for k in SITUATION_FIELDS:
                row[k] = float(sit[k][j])
            out.append(Case(window=i, agent=int(a), row=row))
    return out


def select_cases(
    cases: Iterable[Case],
    *,
    category: str | None = None,
    stratum: str | None = None,
    where: Sequence[Clause] = (),
    worst: int | None = None,
    key: str = "ade",
) -> list[Case]:
    """The cases of ``category`` and ``stratum`` that satisfy ``where``, largest ``key`` first
    (ties: file, frame, agent), at most ``worst`` of them. ``stratum`` is one of the names of
    ``tpsim.metrics.strata.STRATA`` (an agent is in three: speed, turning, interaction)."""
    keep = [
        c
        for c in cases
        if (category is None or c.row["class"] == category)
        and (stratum is None or stratum == "all" or stratum in c.row["stratum"].split("+"))
        and matches(where, c.row)
    ]

    def rank(c: Case) -> tuple[float, str, int, int]:
        v = c.row[key]
        return (
            -v if not math.isnan(v) else math.inf,
            c.row["file"],
            c.row["frame"],
            c.row["agent"],
        )

    keep.sort(key=rank)
    return keep if worst is None else keep[:worst]
