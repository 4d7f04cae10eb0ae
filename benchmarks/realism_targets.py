"""Issue 22's targets on a realism benchmark run (benchmarks/realism.py), per seed, and the
sentences that say which is furthest off and why, computed from the report's numbers.

Targets (on the observed cells, i.e. what a user stress-tests with):
- discriminator: ROC AUC on motion windows <= 0.65 per class, by every classifier (the larger AUC
  of gbt and mlp counts);
- profile: Kalman / CV and TP (real train) / CV within 0.05 of the same ratio on the real test
  split;
- TSTR: TP trained on synthetic data only at most 10 % worse than TP trained on the real train
  split;
- features (issue 14's 20 checks): CV one-step median per class within 25 % of the real train
  split's; W1 of the CV one-step error and of |acceleration| at most 30 % of the exact run's (same
  seed); CV's WSADE within 30 % of its real test-split figure.

Each check's *miss* is its distance from the target in units of the tolerance (> 1: missed), so
that checks of different kinds can be ranked.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from tpsim.datasets.realism import CLASSES
from tpsim.metrics.realism_markdown import fmt, spread

SCENARIOS = ("crossroad", "hw-intersection")
CEILING = "real test split (ceiling)"
TP_REAL = "TP (real train)"
AUC_MAX, AUC_FLOOR = 0.65, 0.5
PROFILE_TOL = 0.05
TSTR_TOL = 0.10
MEDIAN_TOL, W1_RATIO, WSADE_TOL = 0.25, 0.30, 0.30


def _check(
    family: str,
    cell: str,
    target: str,
    values: list[float],
    met: list[bool],
    miss: list[float],
    digits: int = 3,
    **extra: Any,
) -> dict[str, Any]:
    return {
        "family": family,
        "cell": cell,
        "target": target,
        "values": values,
        "met": met,
        "miss": miss,
        "digits": digits,
        "met_all": bool(all(met)),
        "met_seeds": int(sum(met)),
        **extra,
    }


def _auc(doc: dict[str, Any], cell: str, k: int, cls: str, variant: str = "motion") -> float:
    vals = [d[cell][k][variant][cls]["auc"] for d in doc["discriminator"].values()]
    vals = [v for v in vals if v is not None]
    return max(vals) if vals else math.nan


def targets(
    doc: dict[str, Any], tstr: dict[str, Any], seeds: list[int], obs: str
) -> list[dict[str, Any]]:
    """Every check, with its value, whether it holds and its miss per seed."""
    n = len(seeds)
    out: list[dict[str, Any]] = []
    models, feats = doc["models"]["sources"], doc["features"]
    for scen in SCENARIOS:
        cell, twin = f"{scen}, {obs}", f"{scen}, exact"
        for cls in CLASSES:
            v = [_auc(doc, cell, k, cls) for k in range(n)]
            out.append(
                _check(
                    "discriminator",
                    cell,
                    f"AUC (motion) <= {AUC_MAX}, {cls}",
                    v,
                    [x <= AUC_MAX for x in v],
                    [(x - AUC_FLOOR) / (AUC_MAX - AUC_FLOOR) for x in v],
                    cls=cls,
                )
            )
        for model in ("kalman", TP_REAL):
            real = models[CEILING][0]["ratio_to_cv"][model]
            v = [models[cell][k]["ratio_to_cv"][model] for k in range(n)]
            out.append(
                _check(
                    "profile",
                    cell,
                    f"{model} / CV within {PROFILE_TOL} of the real test split's {real:.3f}",
                    v,
                    [abs(x - real) <= PROFILE_TOL for x in v],
                    [abs(x - real) / PROFILE_TOL for x in v],
                    model=model,
                    real=real,
                )
            )
        for cls in CLASSES:
            real = feats["reference"]["summaries"][cls]["cv_error"]["median"]
            v = [
                feats["sources"][cell][k]["summaries"][cls]["cv_error"]["median"] for k in range(n)
            ]
            q = [x / real - 1 for x in v]
            out.append(
                _check(
                    "features",
                    cell,
                    f"CV one-step median, {cls}: within {MEDIAN_TOL:.0%} of real ({real:.3f} m)",
                    v,
                    [abs(x) <= MEDIAN_TOL for x in q],
                    [abs(x) / MEDIAN_TOL for x in q],
                    cls=cls,
                )
            )
            for feat, label in (("cv_error", "CV one-step error"), ("accel", "|acceleration|")):
                w = [
                    feats["sources"][cell][k]["summaries"][cls][feat]["w1"]
                    / feats["sources"][twin][k]["summaries"][cls][feat]["w1"]
                    for k in range(n)
                ]
                out.append(
                    _check(
                        "features",
                        cell,
                        f"W1 of {label}, {cls}: <= {W1_RATIO:.0%} of the exact run's",
                        w,
                        [x <= W1_RATIO for x in w],
                        [x / W1_RATIO for x in w],
                        digits=2,
                        cls=cls,
                    )
                )
        real = models[CEILING][0]["wsade"]["cv"]
        v = [models[cell][k]["wsade"]["cv"] for k in range(n)]
        out.append(
            _check(
                "features",
                cell,
                f"CV WSADE within {WSADE_TOL:.0%} of the real test split's ({real:.3f} m)",
                v,
                [abs(x / real - 1) <= WSADE_TOL for x in v],
                [abs(x / real - 1) / WSADE_TOL for x in v],
            )
        )
    q = [s["wsade"] / tstr["tp_real"] - 1 for s in tstr["synthetic"].values()]
    out.append(
        _check(
            "tstr",
            "real test split",
            f"TP trained on synthetic only within {TSTR_TOL:.0%} of {TP_REAL} "
            f"({tstr['tp_real']:.3f} m)",
            q,
            [x <= TSTR_TOL for x in q],
            [x / TSTR_TOL for x in q],
        )
    )
    return out


# what a motion window sees: the likelihood of each motion feature and of |D2_L| per lag
_MOTION: dict[str, Any] = {
    **{
        f: (lambda r, c, f=f: r["likelihood"][f][c])
        for f in ("speed", "accel", "heading_rate", "cv_error")
    },
    **{f"|D2_{lag}|": (lambda r, c, lag=lag: r["d2_likelihood"][str(lag)][c]) for lag in (2, 4, 6)},
}


def _why(check: dict[str, Any], doc: dict[str, Any], checks: list[dict[str, Any]]) -> str:
    """One computed sentence on the cause of a miss, from the feature level."""
    feats = doc["features"]
    fam, cell = check["family"], check["cell"]
    if fam == "tstr":
        aucs = [c for c in checks if c["family"] == "discriminator"]
        worst = max(aucs, key=lambda c: np.mean(c["values"])) if aucs else None
        return (
            "a model learns only what the synthetic sets show; the discriminator tells their "
            "motion from the real "
            + (
                f"with AUC up to {np.mean(worst['values']):.2f} ({worst['cell']}, {worst['cls']})"
                if worst
                else "data"
            )
            + ", so what TP learns there does not carry over"
        )
    classes = [check["cls"]] if "cls" in check else list(CLASSES)
    parts = []
    for cls in classes:
        loss = {}
        for name, get in _MOTION.items():
            base = get(feats["sources"][CEILING][0], cls)
            vals = [get(r, cls) for r in feats["sources"][cell]]
            if base and all(v for v in vals):
                loss[name] = math.log(base) - float(np.mean([math.log(v) for v in vals]))
        ref = feats["reference"]["structure"]["classes"][cls]
        sf = [r["structure"]["classes"][cls] for r in feats["sources"][cell]]
        s1 = spread(r["median_square"][0] for r in sf)[0] / ref["median_square"][0]
        s6 = spread(r["median_square"][-1] for r in sf)[0] / ref["median_square"][-1]
        g = spread(r["growth_median"] for r in sf)[0]
        text = f"{cls}: "
        if loss:
            f = max(loss, key=loss.__getitem__)
            text += (
                f"of the motion features the furthest from the real one is {f} "
                f"(likelihood {math.exp(-loss[f]):.2f} x the ceiling's, "
                f"{loss[f]:.2f} nats lost per value); "
            )
        text += (
            f"the structure function is {s1:.2f} x the real one at lag 1 and {s6:.2f} x at lag 6, "
            "growth "
            f"{g:.2f} against the real {ref['growth_median']:.2f} ("
            + (
                "flatter: more of the motion is white noise a filter removes"
                if g < ref["growth_median"]
                else "steeper: smoother at short lags than the real tracks"
            )
            + ")"
        )
        parts.append(text)
    return "; ".join(parts)


def targets_markdown(
    checks: list[dict[str, Any]], seeds: list[int], doc: dict[str, Any] | None = None
) -> str:
    """The targets: a table per family, what holds on every seed, the furthest off and why."""
    text = []
    for fam in ("discriminator", "profile", "tstr", "features"):
        rows = [c for c in checks if c["family"] == fam]
        held = sum(c["met_all"] for c in rows)
        text.append(f"**{fam}**: {held} of {len(rows)} hold on all {len(seeds)} seeds.\n")
        text.append(
            "| cell | target | mean ± sd | "
            + " | ".join(f"seed {s}" for s in seeds)
            + " | met on |\n"
            "|---|---|---:|" + "---:|" * len(seeds) + "---|"
        )
        for c in rows:
            d = c["digits"]
            vals = " | ".join(
                f"{v:.{d}f}" + ("" if m else " ✗")
                for v, m in zip(c["values"], c["met"], strict=True)
            )
            text.append(
                f"| {c['cell']} | {c['target'].replace('|', chr(92) + '|')} | "
                f"{fmt(c['values'], d)} | {vals} | "
                f"{c['met_seeds']} of {len(seeds)} |"
            )
        text.append("")
    if doc is not None:
        missed = [c for c in checks if not c["met_all"]]
        if missed:
            worst = max(missed, key=lambda c: float(np.mean(c["miss"])))
            text.append(
                f"**Furthest off**: {worst['family']}, {worst['cell']}: {worst['target']}: "
                f"{fmt(worst['values'], worst['digits'])}, {np.mean(worst['miss']):.1f} "
                "tolerances from the "
                f"target. Why (from the feature level): {_why(worst, doc, checks)}.\n"
            )
            for fam in ("discriminator", "profile", "tstr", "features"):
                rows = [c for c in missed if c["family"] == fam]
                if rows and rows[0] is not worst:
                    w = max(rows, key=lambda c: float(np.mean(c["miss"])))
                    if w is not worst:
                        text.append(
                            f"- furthest {fam} miss: {w['cell']}: {w['target']}: "
                            f"{fmt(w['values'], w['digits'])} "
                            f"({np.mean(w['miss']):.1f} tolerances). Why: {_why(w, doc, checks)}."
                        )
        else:
            text.append("Every target holds on every seed.")
    return "\n".join(text) + "\n"


def headline(doc: dict[str, Any], tstr: dict[str, Any], obs: str) -> dict[str, Any]:
    """The numbers a before/after comparison sets side by side (means over seeds)."""
    n = len(tstr["synthetic"])
    out: dict[str, Any] = {"auc": {}, "profile": {}, "tstr": {}}
    for scen in SCENARIOS:
        for kind in ("exact", obs):
            cell = f"{scen}, {kind}"
            out["auc"][cell] = {
                c: spread(_auc(doc, cell, k, c) for k in range(n))[0] for c in CLASSES
            }
            out["profile"][cell] = {
                m: spread(r["ratio_to_cv"][m] for r in doc["models"]["sources"][cell])[0]
                for m in ("kalman", TP_REAL)
            }
    out["profile"]["real test split"] = {
        m: doc["models"]["sources"][CEILING][0]["ratio_to_cv"][m] for m in ("kalman", TP_REAL)
    }
    out["auc"]["real test split"] = {c: _auc(doc, CEILING, 0, c) for c in CLASSES}
    out["tstr"] = {
        "synthetic": spread(s["wsade"] for s in tstr["synthetic"].values())[0],
        "tp_real": tstr["tp_real"],
        "cv": tstr["cv"],
    }
    return out


TSTR_ORDER = ("synthetic", "tp_real", "cv")  # the order of compare_markdown's TSTR row


def _kalman_tp(ratios: dict[str, float]) -> str:
    """``"Kalman / TP"`` ratios of one profile cell, by name: a JSON file read back has its keys
    sorted, so the order of ``values()`` is not the order the report names."""
    tp = next(v for k, v in ratios.items() if k != "kalman")
    return f"{ratios['kalman']:.3f} / {tp:.3f}"


def compare_markdown(before: dict[str, Any], after: dict[str, Any]) -> str:
    """Headline numbers of a previous run (``before``) beside this one's."""
    b, a = before.get("headline"), after["headline"]
    if not b:
        return "The file given to --compare has no headline numbers (an older report).\n"
    rows = []
    for cell in a["auc"]:
        if cell in b["auc"]:
            rows.append(
                [
                    f"AUC (motion, larger of gbt/mlp), {cell}",
                    " / ".join(f"{b['auc'][cell][c]:.3f}" for c in CLASSES),
                    " / ".join(f"{a['auc'][cell][c]:.3f}" for c in CLASSES),
                ]
            )
    for cell in a["profile"]:
        if cell in b["profile"]:
            rows.append(
                [
                    f"Kalman / CV, TP / CV: {cell}",
                    _kalman_tp(b["profile"][cell]),
                    _kalman_tp(a["profile"][cell]),
                ]
            )
    rows.append(
        [
            "TSTR WSADE [m]: synthetic-only TP / TP real / CV",
            " / ".join(f"{b['tstr'][k]:.3f}" for k in TSTR_ORDER),
            " / ".join(f"{a['tstr'][k]:.3f}" for k in TSTR_ORDER),
        ]
    )
    return (
        "| statistic (vehicle / pedestrian / bicycle where per class) | before | after |\n"
        "|---|---|---|\n" + "".join(f"| {r[0]} | {r[1]} | {r[2]} |\n" for r in rows)
    )
