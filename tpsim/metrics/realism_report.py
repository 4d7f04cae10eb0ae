"""The realism report at three levels: how far synthetic traffic is from a real reference.

- *features* (``tpsim.datasets.realism``, ``.likelihood``, ``.structure``): per class the
  distributions of speed, |acceleration|, heading change, CV one-step error, nearest neighbour,
  track duration and gaps, each source's 1-Wasserstein distance to the reference and the WOSAC-style
  likelihood of the reference's values under the source's histogram; the structure function of
  positions over lags 1-6 and the likelihood of ``|D2_L|`` per lag;
- *discriminator* (``tpsim.datasets.discriminator``): the classifier two-sample test per class on
  motion windows, and on motion windows with box size and heading;
- *models* (``tpsim.metrics.profile``): the predictor profile, each predictor's WSADE as a ratio
  to CV's, on the reference and on every source.

A *source* has replicates (e.g. three simulation seeds of one scenario): every number is computed
per replicate; ``tpsim.metrics.realism_markdown`` gives the mean and the spread. A source's role is
``ceiling`` (a second real sample, e.g. the real test split against the train split: the best a
simulator can score) or ``synthetic``. The report is a plain JSON-ready dict so that a benchmark
can aggregate it and rewrite its markdown from the JSON alone.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from tpsim.datasets.discriminator import CLASSIFIERS, MAX_PER_SIDE, VARIANTS, discriminate
from tpsim.datasets.likelihood import d2_likelihoods, feature_likelihoods
from tpsim.datasets.realism import CLASSES, FEATURES, Samples, compare, feature_samples
from tpsim.datasets.stats import MOVING_SPEED
from tpsim.datasets.structure import LAGS, d2_samples, structure_function
from tpsim.errors import TpsimError
from tpsim.format.tracks import Tracks
from tpsim.metrics.profile import BASELINE, predictor_profile
from tpsim.models.predictors.base import Predictor

LEVELS = ("features", "discriminator", "models")
ROLES = ("ceiling", "synthetic")


@dataclass(frozen=True)
class Source:
    """One compared data set: ``label``, ``role`` (``ceiling`` or ``synthetic``), its replicates
    (each a list of files, e.g. one per simulation seed) and where each replicate was read from."""

    label: str
    role: str
    replicates: tuple[tuple[Tracks, ...], ...]
    paths: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if self.role not in ROLES:
            raise TpsimError(
                f"source {self.label!r}: unknown role {self.role!r} (choose from "
                f"{', '.join(ROLES)})"
            )
        if not self.replicates or any(len(r) == 0 for r in self.replicates):
            raise TpsimError(f"source {self.label!r}: no trajectory files")


@dataclass(frozen=True)
class ReportConfig:
    """What the report computes and how (every randomness seeded by ``seed``)."""

    levels: tuple[str, ...] = LEVELS
    seed: int = 0  # the discriminator's draw of windows, folds and initialisation
    classifiers: tuple[str, ...] = (
        "gbt",
        "mlp",
    )  # each runs the test; gbt was the stronger on every set tried
    max_per_side: int = MAX_PER_SIDE  # motion windows per side and class in the discriminator
    variants: tuple[str, ...] = VARIANTS
    obs: int = 4
    pred: int = 6
    moving_speed: float = MOVING_SPEED  # [m/s]
    lags: tuple[int, ...] = LAGS  # [frames] of the structure function

    def __post_init__(self) -> None:
        bad = [lv for lv in self.levels if lv not in LEVELS]
        if bad or not self.levels:
            raise TpsimError(
                f"levels: unknown level(s) {', '.join(bad) or '(none given)'} (choose from "
                f"{', '.join(LEVELS)})"
            )
        bad = [c for c in self.classifiers if c not in CLASSIFIERS]
        if bad or not self.classifiers:
            raise TpsimError(
                f"classifier: unknown {', '.join(map(repr, bad)) or '(none given)'} (choose from "
                f"{', '.join(CLASSIFIERS)})"
            )
        bad = [v for v in self.variants if v not in VARIANTS]
        if bad:
            raise TpsimError(
                f"variants: unknown {', '.join(bad)} (choose from {', '.join(VARIANTS)})"
            )


@dataclass
class RealismReport:
    """The report (``doc``, JSON-ready) and the pooled feature samples per source (for figures)."""

    doc: dict[str, Any]
    samples: dict[str, Samples] = field(default_factory=dict)
    structure: dict[str, dict[str, list[float]]] = field(
        default_factory=dict
    )  # label -> class -> S(L) median


def _summaries(r: Any, label: str) -> dict[str, dict[str, dict[str, Any]]]:
    d = r.to_dict()["summaries"][label]
    return {c: {f: dict(v) for f, v in fs.items()} for c, fs in d.items()}


def _pool(parts: Sequence[Samples]) -> Samples:
    return {f: {c: np.concatenate([p[f][c] for p in parts]) for c in CLASSES} for f in parts[0]}


def _features(
    reference: Sequence[Tracks],
    sources: Sequence[Source],
    cfg: ReportConfig,
    log: Callable[[str], None],
    report: RealismReport,
) -> dict[str, Any]:
    ref_samples = feature_samples(reference, cfg.moving_speed)
    ref_d2 = d2_samples(reference, cfg.lags)
    ref_sf = structure_function(reference, cfg.lags)
    ref_label = report.doc["reference"]["label"]
    report.samples[ref_label] = ref_samples
    report.structure[ref_label] = {c: ref_sf.median_square[c].tolist() for c in CLASSES}
    own = compare({"ref": ref_samples}, "ref", cfg.moving_speed)
    out: dict[str, Any] = {
        "reference": {"summaries": _summaries(own, "ref"), "structure": ref_sf.to_dict()},
        "sources": {},
    }
    for src in sources:
        rows, pooled, sf_median = [], [], []
        for k, tracks in enumerate(src.replicates):
            log(f"features: {src.label} [{k + 1}/{len(src.replicates)}]")
            s = feature_samples(tracks, cfg.moving_speed)
            sf = structure_function(tracks, cfg.lags)
            r = compare({"ref": ref_samples, "src": s}, "ref", cfg.moving_speed)
            rows.append(
                {
                    "summaries": _summaries(r, "src"),
                    "likelihood": feature_likelihoods(ref_samples, s),
                    "structure": sf.to_dict(),
                    "d2_likelihood": {
                        str(lag): v
                        for lag, v in d2_likelihoods(ref_d2, d2_samples(tracks, cfg.lags)).items()
                    },
                }
            )
            pooled.append(s)
            sf_median.append(sf.median_square)
        out["sources"][src.label] = rows
        report.samples[src.label] = _pool(pooled)
        report.structure[src.label] = {
            c: np.mean([m[c] for m in sf_median], axis=0).tolist() for c in CLASSES
        }
    return out


def _discriminator(
    reference: Sequence[Tracks],
    sources: Sequence[Source],
    cfg: ReportConfig,
    log: Callable[[str], None],
) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for clf in cfg.classifiers:
        per: dict[str, Any] = {}
        for src in sources:
            rows = []
            for k, tracks in enumerate(src.replicates):
                log(f"discriminator ({clf}): {src.label} [{k + 1}/{len(src.replicates)}]")
                tests = discriminate(
                    reference,
                    tracks,
                    seed=cfg.seed,
                    classifier=clf,
                    variants=cfg.variants,
                    max_per_side=cfg.max_per_side,
                )
                rows.append(
                    {
                        v: {c: t.to_dict() for c, t in by_class.items()}
                        for v, by_class in tests.items()
                    }
                )
            per[src.label] = rows
        out[clf] = per
    return out


def _models(
    reference: Sequence[Tracks],
    sources: Sequence[Source],
    predictors: Mapping[str, Predictor],
    cfg: ReportConfig,
    log: Callable[[str], None],
    ref_label: str,
) -> dict[str, Any]:
    if BASELINE not in predictors:
        raise TpsimError(
            f"models: the profile needs {BASELINE!r} among the predictors (the ratios' baseline)"
        )
    log(f"models: {ref_label}")
    out: dict[str, Any] = {
        "predictors": list(predictors),
        "reference": predictor_profile(predictors, reference, cfg.obs, cfg.pred).to_dict(),
        "sources": {},
    }
    for src in sources:
        rows = []
        for k, tracks in enumerate(src.replicates):
            log(f"models: {src.label} [{k + 1}/{len(src.replicates)}]")
            rows.append(predictor_profile(predictors, tracks, cfg.obs, cfg.pred).to_dict())
        out["sources"][src.label] = rows
    return out


def realism_report(
    reference: Sequence[Tracks],
    reference_label: str,
    sources: Sequence[Source],
    cfg: ReportConfig = ReportConfig(),
    predictors: Mapping[str, Predictor] | None = None,
    log: Callable[[str], None] = lambda m: None,
) -> RealismReport:
    """Compute the levels of ``cfg`` for every source against ``reference`` (see the module's
    docstring).

    ``predictors`` (label -> predictor, one labelled ``cv``) is needed for the ``models`` level.
    """
    if not reference:
        raise TpsimError(f"{reference_label}: no trajectory files in the reference")
    labels = [s.label for s in sources]
    if len(set(labels)) != len(labels) or reference_label in labels:
        raise TpsimError(
            f"source labels must differ from each other and from the reference: {', '.join(labels)}"
        )
    doc: dict[str, Any] = {
        "reference": {"label": reference_label, "files": len(reference)},
        "config": {
            **asdict(cfg),
            "levels": list(cfg.levels),
            "variants": list(cfg.variants),
            "lags": list(cfg.lags),
            "classifiers": list(cfg.classifiers),
        },
        "features_meta": {k: {"label": f.label, "unit": f.unit} for k, f in FEATURES.items()},
        "sources": [
            {
                "label": s.label,
                "role": s.role,
                "replicates": len(s.replicates),
                "paths": list(s.paths),
                "files": [len(r) for r in s.replicates],
            }
            for s in sources
        ],
    }
    report = RealismReport(doc)
    if "features" in cfg.levels:
        doc["features"] = _features(reference, sources, cfg, log, report)
    if "discriminator" in cfg.levels:
        doc["discriminator"] = _discriminator(reference, sources, cfg, log)
    if "models" in cfg.levels:
        if not predictors:
            raise TpsimError("models: no predictors given for the predictor profile")
        doc["models"] = _models(reference, sources, predictors, cfg, log, reference_label)
    return report


def write_report(
    report: RealismReport,
    markdown: str,
    out_dir: str | os.PathLike[str],
    stem: str = "realism",
    figures_dir: str | os.PathLike[str] | None = None,
    figures: bool = True,
    json_doc: dict[str, Any] | None = None,
) -> list[Path]:
    """Write ``<stem>.md``, ``<stem>.json`` (``report.doc``, or ``json_doc`` that holds it) and
    (with ``figures``) the PNGs (into ``figures_dir``, default ``out_dir/figures``) each through a
    temporary file; returns the paths written."""
    from tpsim.format.jsonio import write_json
    from tpsim.format.outputs import write_atomic

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = [write_json(out / f"{stem}.json", report.doc if json_doc is None else json_doc)]
    write_atomic(out / f"{stem}.md", markdown.encode("utf-8"))
    paths.append(out / f"{stem}.md")
    if figures:
        paths += write_figures(
            report, Path(figures_dir) if figures_dir is not None else out / "figures"
        )
    return paths


def write_report_folder(
    report: RealismReport,
    markdown: str,
    out: str | os.PathLike[str],
    figures: bool = True,
    overwrite: bool = True,
) -> Path:
    """``write_report`` into the folder ``out`` as a whole (``tpsim.format.outputs.staged_folder``):
    built in a hidden sibling folder and renamed into place, so that a failure leaves no partial
    output and ``out`` is never half old, half new."""
    from tpsim.format.outputs import staged_folder

    with staged_folder(out, overwrite=overwrite) as tmp:
        write_report(report, markdown, tmp, figures=figures)
    return Path(out)


def write_figures(report: RealismReport, out_dir: Path) -> list[Path]:
    """The feature histograms (one PNG per feature) and the structure function
    (``structure.png``)."""
    from tpsim.datasets.realism_plots import write_figures as feature_figures
    from tpsim.datasets.realism_plots import write_structure_figure

    paths = feature_figures(report.samples, out_dir) if report.samples else []
    if report.structure:
        paths.append(
            write_structure_figure(
                report.structure, report.doc["config"]["lags"], out_dir / "structure.png"
            )
        )
    return paths
