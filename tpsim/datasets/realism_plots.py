"""Overlaid histograms of the realism features: one figure per feature, classes as panels."""

from __future__ import annotations

import os
from collections.abc import Mapping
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
                ax.hist(np.clip(x, edges[0], edges[-1]), bins=edges, density=True, histtype="step",
                        linewidth=1.4, label=f"{source} (n={len(x)})")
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
