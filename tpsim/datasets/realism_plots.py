"""Overlaid histograms of the realism features: one figure per feature, classes as panels."""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from tpsim.datasets.realism import CLASSES, FEATURES, Samples
from tpsim.format.outputs import atomic_output

BINS = 40
TOP_PERCENTILE = 99.0  # the x range ends at this percentile of the pooled samples (long tails)


def write_figures(samples: Mapping[str, Samples], out_dir: str | os.PathLike[str]) -> list[Path]:
    """Write ``<out_dir>/<feature>.png`` for every feature; returns the paths.

    Each panel holds one class; each source is a step histogram normalised to a density over
    the same bins (0 to the pooled 99th percentile; larger values fall in the last bin).
    Each file is written to a temporary name of this process and renamed.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, feat in FEATURES.items():
        fig, axes = plt.subplots(1, len(CLASSES), figsize=(4.2 * len(CLASSES), 3.4))
        for ax, cls in zip(axes, CLASSES, strict=True):
            pooled = np.concatenate([s[name][cls] for s in samples.values()])
            top = float(np.percentile(pooled, TOP_PERCENTILE)) if len(pooled) else 1.0
            lo = min(0.0, float(pooled.min())) if len(pooled) else 0.0
            edges = np.linspace(lo, top if top > lo else lo + 1.0, BINS + 1)
            for source, s in samples.items():
                x = s[name][cls]
                if len(x) == 0:
                    continue
                ax.hist(
                    np.clip(x, edges[0], edges[-1]),
                    bins=edges,
                    density=True,
                    histtype="step",
                    linewidth=1.4,
                    label=f"{source} (n={len(x)})",
                )
            ax.set_title(cls)
            ax.set_xlabel(f"{feat.label} [{feat.unit}]" if feat.unit else feat.label)
            ax.set_ylabel("density")
            if ax.get_legend_handles_labels()[0]:
                ax.legend(fontsize=6)
        fig.tight_layout()
        path = out / f"{name}.png"
        try:
            with atomic_output(path, suffix=".png") as tmp:
                fig.savefig(tmp, format="png", dpi=110, metadata={"Software": None})
        finally:
            plt.close(fig)
        paths.append(path)
    return paths


def write_structure_figure(
    structure: Mapping[str, Mapping[str, Sequence[float]]],
    lags: Sequence[int],
    path: str | os.PathLike[str],
) -> Path:
    """The structure function (median of |D2_L|^2 per lag, ``tpsim.datasets.structure``) of every
    source, one log-log panel per class; written through a temporary file. ``structure``
    maps a source's label to class -> one value per lag. Values below ``FLOOR`` (the files' 1 mm
    rounding: standing or perfectly smooth agents) are drawn at it, so that float dust does not
    stretch the axis over twenty decades."""
    import matplotlib

    from tpsim.datasets.structure import FLOOR

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig, axes = plt.subplots(1, len(CLASSES), figsize=(4.2 * len(CLASSES), 3.4))
    for ax, cls in zip(axes, CLASSES, strict=True):
        for source, per in structure.items():
            y = np.asarray(per[cls], dtype=float)
            ok = np.isfinite(y)
            if ok.any():
                ax.plot(
                    np.asarray(lags)[ok],
                    np.maximum(y[ok], FLOOR),
                    marker="o",
                    markersize=3,
                    linewidth=1.2,
                    label=source,
                )
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xticks(list(lags), [str(v) for v in lags])
        ax.set_ylim(bottom=FLOOR / 2)
        ax.set_title(cls)
        ax.set_xlabel("lag L [frames of 0.5 s]")
        ax.set_ylabel("median |p(t+L) - 2p(t) + p(t-L)|^2 [m^2]")
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=6)
    fig.tight_layout()
    with atomic_output(path, suffix=".png") as tmp:
        fig.savefig(tmp, format="png", dpi=110, metadata={"Software": None})
    plt.close(fig)
    return path
