"""``tpsim realism REAL SYN... --out DIR``: the realism report at three levels (features,
discriminator, models) of synthetic data against real data (``tpsim.metrics.realism_report``)."""

from __future__ import annotations

from pathlib import Path

import typer

from tpsim.cli.options import HORIZON_MAX, SEED_MAX, number
from tpsim.config import Range

DEFAULT_MODELS = "cv,kalman,cv-window,still"


def parse_source(spec: str, seeds: list[int] | None) -> tuple[str, list[str]]:
    """``[LABEL=]PATH[,PATH...]`` -> (label, paths); ``{seed}`` in a path is expanded with every
    seed of ``seeds`` (the replicates of one cell); the label defaults to the spec itself."""
    from tpsim.errors import TpsimError

    label, sep, rest = spec.partition("=")
    if not sep:
        label, rest = spec, spec
    paths = [p for p in rest.split(",") if p]
    if not label or not paths:
        raise TpsimError(f"{spec!r}: a source is PATH or LABEL=PATH[,PATH...]")
    if any("{seed}" in p for p in paths):
        if not seeds:
            raise TpsimError(f"{spec!r}: '{{seed}}' in a path needs --seeds")
        paths = [p.replace("{seed}", str(s)) for p in paths for s in seeds]
    return label, paths


def _predictors(spec: str, obs: int, pred: int) -> dict:
    """``cv,kalman,LABEL=PATH,...`` -> label -> Predictor (CV always first: the ratios'
    baseline)."""
    from tpsim.errors import TpsimError
    from tpsim.models.predictors.registry import make_predictor

    items = [s.strip() for s in spec.split(",") if s.strip()]
    if "cv" not in items:
        items.insert(0, "cv")
    out = {}
    for item in items:
        label, sep, what = item.partition("=")
        label, what = (label, what) if sep else (item, item)
        if label in out:
            raise TpsimError(f"--models: {label!r} given twice")
        out[label] = make_predictor(what, obs, pred)
    return out


def realism(
    real: Path = typer.Argument(
        ..., help="Real trajectory folder (e.g. prediction_train): the reference."
    ),
    sources: list[str] = typer.Argument(
        ...,
        help="Synthetic data: PATH or LABEL=PATH[,PATH...] (replicates of one cell, "
        "e.g. seeds); '{seed}' in a path is expanded with --seeds.",
    ),
    out: Path = typer.Option(
        ..., "--out", "-o", help="Output folder: realism.md, realism.json, figures/."
    ),
    split: str = typer.Option(
        "train",
        "--split",
        help="Files of REAL that are the reference: train, test or all. With train "
        "or test the other split is added as the ceiling (a second real sample).",
    ),
    seeds: str = typer.Option(
        None, "--seeds", help="Comma-separated seeds that replace '{seed}' in source paths."
    ),
    levels: str = typer.Option(
        "features,discriminator,models", "--levels", help="Which levels to compute."
    ),
    models: str = typer.Option(
        DEFAULT_MODELS,
        "--models",
        help="Predictors of the profile: registered names or "
        "LABEL=CHECKPOINT, comma-separated (cv is always included).",
    ),
    classifier: str = typer.Option(
        "gbt,mlp",
        "--classifier",
        help="Discriminator(s), comma-separated: gbt (gradient "
        "boosting) and/or mlp (a 2 x 64 MLP).",
    ),
    max_windows: int = typer.Option(
        4000,
        "--max-windows",
        min=20,
        max=1_000_000,
        help="Motion windows per side and class at most.",
    ),
    seed: int = typer.Option(
        0,
        "--seed",
        min=0,
        max=SEED_MAX,
        help="Seed of the discriminator (windows, folds, initialisation).",
    ),
    obs: int = typer.Option(
        4, "--obs", min=1, max=HORIZON_MAX, help="Observed frames of the profile's windows."
    ),
    pred: int = typer.Option(
        6, "--pred", min=1, max=HORIZON_MAX, help="Predicted frames of the profile's windows."
    ),
    moving_speed: float = typer.Option(
        0.5,
        "--moving-speed",
        callback=number(Range(0, 100)),
        help="Steps slower than this (m/s) count as standing.",
    ),
    figures: bool = typer.Option(True, "--figures/--no-figures", help="Write the figures."),
    overwrite: bool = typer.Option(
        False,
        "--overwrite",
        help="Replace an existing report folder (one that tpsim realism wrote).",
    ),
) -> None:
    """Compare synthetic traffic with real traffic at three levels: feature distributions (W1,
    WOSAC-style likelihood, structure function), a classifier two-sample test on motion windows, and
    the predictor profile (WSADE ratio to CV). Every source may have replicates; numbers come with
    their spread."""
    from tpsim.cli.stats import _read
    from tpsim.datasets.splits import SPLITS
    from tpsim.errors import TpsimError
    from tpsim.format.outputs import check_output_folder
    from tpsim.metrics.realism_markdown import report_markdown
    from tpsim.metrics.realism_report import (
        ReportConfig,
        Source,
        realism_report,
        write_report_folder,
    )

    if split not in SPLITS:
        raise TpsimError(f"--split: unknown split {split!r} (choose from {', '.join(SPLITS)})")
    try:
        seed_list = [int(s) for s in seeds.split(",") if s.strip()] if seeds else None
    except ValueError:
        raise TpsimError(f"--seeds: {seeds!r} is not a comma-separated list of integers") from None
    cfg = ReportConfig(
        levels=tuple(v.strip() for v in levels.split(",") if v.strip()),
        seed=seed,
        classifiers=tuple(c.strip() for c in classifier.split(",") if c.strip()),
        max_per_side=max_windows,
        obs=obs,
        pred=pred,
        moving_speed=moving_speed,
    )
    check_output_folder(out, overwrite=overwrite, marker="realism.json")  # before any work
    predictors = _predictors(models, obs, pred) if "models" in cfg.levels else None
    reference = _read(real, split)
    ref_label = f"real {split}" if split != "all" else "real"
    parsed = [parse_source(s, seed_list) for s in sources]
    srcs = []
    if split != "all":
        other = "test" if split == "train" else "train"
        srcs.append(
            Source(
                f"real {other} split (ceiling)",
                "ceiling",
                (tuple(_read(real, other)),),
                (f"{real} ({other})",),
            )
        )
    for label, paths in parsed:
        srcs.append(
            Source(label, "synthetic", tuple(tuple(_read(Path(p))) for p in paths), tuple(paths))
        )
    report = realism_report(
        reference, ref_label, srcs, cfg, predictors, log=lambda m: typer.echo(m, err=True)
    )
    command = "tpsim realism " + " ".join(
        [str(real), *sources, "--out", str(out), "--split", split]
    )
    md = report_markdown(
        report.doc,
        title=f"Realism: {', '.join(s.label for s in srcs)} against {ref_label}",
        command=command,
    )
    write_report_folder(report, md, out, figures=figures, overwrite=overwrite)
    typer.echo(f"wrote {out / 'realism.md'}")


def register(app: typer.Typer) -> None:
    app.command("realism")(realism)
