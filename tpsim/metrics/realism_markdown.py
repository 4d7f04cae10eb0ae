"""Markdown of a realism report (``tpsim.metrics.realism_report``): every number the mean over a
source's replicates, ``±`` their standard deviation (when there are several)."""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from typing import Any

import numpy as np

from tpsim.datasets.realism import CLASSES, FEATURES

VPB = " / ".join(CLASSES)  # how a "v / p / b" cell reads


def spread(values: Iterable[float | None]) -> tuple[float, float, float, float]:
    """Mean, standard deviation (ddof 1; NaN for one value), min and max of the finite ``values``
    (NaN if none)."""
    v = np.array([x for x in values if x is not None and math.isfinite(x)], dtype=float)
    if len(v) == 0:
        return (math.nan,) * 4
    sd = float(np.std(v, ddof=1)) if len(v) > 1 else math.nan
    return float(v.mean()), sd, float(v.min()), float(v.max())


def fmt(values: Sequence[float | None], digits: int = 3) -> str:
    """``mean ±sd`` of ``values`` (``-`` when none is finite)."""
    m, sd, _, _ = spread(values)
    if not math.isfinite(m):
        return "-"
    return f"{m:.{digits}f}" + (f"±{sd:.{digits}f}" if math.isfinite(sd) else "")


def _table(header: Sequence[str], rows: Iterable[Sequence[str]]) -> str:
    esc = [h.replace("|", "\\|") for h in header]
    text = "| " + " | ".join(esc) + " |\n|---|" + "---:|" * (len(header) - 1) + "\n"
    return text + "".join(
        "| " + " | ".join(c.replace("|", "\\|") for c in r) + " |\n" for r in rows
    )


def _labels(doc: dict[str, Any]) -> list[str]:
    return [s["label"] for s in doc["sources"]]


def _vpb(get: Callable[[str], Sequence[float | None]], digits: int) -> str:
    return " / ".join(fmt(get(c), digits) for c in CLASSES)


def _name(feature: str) -> str:
    f = FEATURES[feature]
    return f"{f.label} [{f.unit}]" if f.unit else f.label


def features_markdown(doc: dict[str, Any]) -> str:
    """Medians, W1 and likelihoods per feature; the structure function and its per-lag
    likelihood."""
    feats, ref = doc["features"], doc["reference"]["label"]
    labels = _labels(doc)
    out = []

    def of(reps: list[dict[str, Any]], *path: str) -> Callable[[str], list[float | None]]:
        """class -> the value at ``path`` (the class in place of ``"*"``) of every replicate."""

        def get(c: str) -> list[float | None]:
            values = []
            for rep in reps:
                node: Any = rep
                for key in path:
                    node = node[c if key == "*" else key]
                values.append(node)
            return values

        return get

    ref_rep = [feats["reference"]]
    rows = [
        [
            _name(n),
            _vpb(of(ref_rep, "summaries", "*", n, "median"), f.digits),
            *(
                _vpb(of(feats["sources"][s], "summaries", "*", n, "median"), f.digits)
                for s in labels
            ),
        ]
        for n, f in FEATURES.items()
    ]
    out.append(f"**Medians** ({VPB})\n\n" + _table(["feature", ref, *labels], rows))
    rows = [
        [
            _name(n),
            *(_vpb(of(feats["sources"][s], "summaries", "*", n, "w1"), f.digits) for s in labels),
        ]
        for n, f in FEATURES.items()
    ]
    out.append(
        f"**1-Wasserstein distance to `{ref}`** ({VPB}; 0 = the same distribution)\n\n"
        + _table(["feature", *labels], rows)
    )
    names = list(feats["sources"][labels[0]][0]["likelihood"]) if labels else []
    rows = [
        [
            FEATURES[n].label,
            *(_vpb(of(feats["sources"][s], "likelihood", n, "*"), 3) for s in labels),
        ]
        for n in names
    ]

    def mean_of_features(reps: list[dict[str, Any]]) -> Callable[[str], list[float | None]]:
        # |acceleration| is the CV one-step error / dt^2: the same histogram, counted once
        return lambda c: [
            float(
                np.nanmean(
                    [
                        v[c] if v[c] is not None else np.nan
                        for f, v in r["likelihood"].items()
                        if f != "accel"
                    ]
                )
            )
            for r in reps
        ]

    rows.append(
        [
            "mean of the features (|acceleration| counted once with the CV error)",
            *(_vpb(mean_of_features(feats["sources"][s]), 3) for s in labels),
        ]
    )
    out.append(
        f"**Likelihood of `{ref}`'s values under each source's histogram** ({VPB}; WOSAC-style, "
        "exp(mean log-probability), tpsim/datasets/likelihood.py; higher is closer, the ceiling "
        "row is the "
        "best a simulator can expect)\n\n" + _table(["feature", *labels], rows)
    )
    lags = doc["config"]["lags"]
    for cls in CLASSES:

        def med(sf: dict[str, Any], i: int, c: str = cls) -> float | None:
            return sf["classes"][c]["median_square"][i]

        rows = [
            [
                f"L = {lag}",
                fmt([med(feats["reference"]["structure"], i)], 4),
                *(fmt([med(r["structure"], i) for r in feats["sources"][s]], 4) for s in labels),
            ]
            for i, lag in enumerate(lags)
        ]
        rows.append(
            [
                "growth (log-log slope)",
                fmt([feats["reference"]["structure"]["classes"][cls]["growth_median"]], 2),
                *(
                    fmt(
                        [
                            r["structure"]["classes"][cls]["growth_median"]
                            for r in feats["sources"][s]
                        ],
                        2,
                    )
                    for s in labels
                ),
            ]
        )
        rows += [
            [
                f"likelihood of |D2_{lag}|",
                "-",
                *(
                    fmt([r["d2_likelihood"][str(lag)][cls] for r in feats["sources"][s]], 3)
                    for s in labels
                ),
            ]
            for lag in lags
        ]
        out.append(
            f"**Structure function, {cls}**: median of \\|p(t+L) - 2 p(t) + p(t-L)\\|^2 [m^2] per "
            "lag L "
            "(white sensor noise: flat; manoeuvring: grows; tpsim/datasets/structure.py), then "
            "the likelihood "
            f"of `{ref}`'s \\|D2_L\\| under each source's histogram\n\n"
            + _table(["lag", ref, *labels], rows)
        )
    return "\n".join(out)


def discriminator_markdown(doc: dict[str, Any]) -> str:
    """Per classifier and variant: the ROC AUC per class and source (mean over replicates ±sd; the
    folds' sd)."""
    cfg = doc["config"]
    out = []
    for clf, disc in doc["discriminator"].items():
        for variant in cfg["variants"]:
            rows = []
            for s in _labels(doc):
                reps = [r[variant] for r in disc[s]]
                cells = []
                for c in CLASSES:
                    cell = fmt([r[c]["auc"] for r in reps], 3)
                    fold = spread(r[c]["sd"] for r in reps)[0]
                    n = min(r[c]["n_per_side"] for r in reps)
                    cells.append(cell if cell == "-" else f"{cell} (folds ±{fold:.3f}, n {n})")
                rows.append([s, *cells])
            out.append(
                f"**{variant}** windows, classifier `{clf}`: ROC AUC, 0.5 = cannot tell from "
                f"`{doc['reference']['label']}`\n\n" + _table(["source", *CLASSES], rows)
            )
    note = (
        f"Classifiers: `gbt` gradient boosting, `mlp` 2 x 64 MLP; {cfg['max_per_side']} windows "
        "per side at most "
        "(equal counts), 5-fold cross-validation grouped by track, seed "
        f"{cfg['seed']} (tpsim/datasets/discriminator.py). `±`: over the source's replicates; "
        "`folds ±`: the "
        "mean standard deviation of the 5 fold AUCs; n: windows per side (the smallest over "
        "replicates)."
    )
    return "\n".join(out) + "\n" + note + "\n"


def models_markdown(doc: dict[str, Any]) -> str:
    """The predictor profile: CV's WSADE and every other predictor's WSADE as a ratio to CV's."""
    m = doc["models"]
    others = [p for p in m["predictors"] if p != "cv"]
    header = ["data", "windows", "CV WSADE [m]", *(f"{p} / CV" for p in others)]

    def row(label: str, profiles: list[dict[str, Any]]) -> list[str]:
        return [
            label,
            str(min(p["windows"] for p in profiles)),
            fmt([p["wsade"]["cv"] for p in profiles], 3),
            *(fmt([p["ratio_to_cv"][o] for p in profiles], 3) for o in others),
        ]

    rows = [row(f"{doc['reference']['label']} (reference)", [m["reference"]])]
    rows += [row(s, m["sources"][s]) for s in _labels(doc)]
    cfg = doc["config"]
    return (
        _table(header, rows)
        + f"\nWSADE at obs {cfg['obs']} / pred {cfg['pred']} (tpsim/metrics/profile.py); a ratio "
        "below 1 beats constant velocity on that data.\n"
    )


def report_markdown(
    doc: dict[str, Any], title: str = "Realism report", command: str | None = None
) -> str:
    """The whole report: a header naming the reference and the sources, then each level computed."""
    lines = [f"# {title}", ""]
    if command:
        lines += [f"Command: `{command}`", ""]
    lines += [
        f"Reference: `{doc['reference']['label']}` ({doc['reference']['files']} files). Sources:",
        "",
    ]
    for s in doc["sources"]:
        paths = ", ".join(f"`{p}`" for p in s["paths"]) or "-"
        lines.append(f"- `{s['label']}` ({s['role']}; {s['replicates']} replicate(s): {paths})")
    lines.append("")
    for level, render in (
        ("features", features_markdown),
        ("discriminator", discriminator_markdown),
        ("models", models_markdown),
    ):
        if level in doc:
            lines += [f"## {level.capitalize()}", "", render(doc), ""]
    return "\n".join(lines)
