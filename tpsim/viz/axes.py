"""Map-like axes: a square view at equal scale with a scale bar instead of tick labels."""

from __future__ import annotations

from typing import Any

import numpy as np

from tpsim.format.geometry import nice_length


def frame_axes(ax: Any, lo: np.ndarray, hi: np.ndarray, ticks: bool = False) -> None:
    """Limit ``ax`` to the box ``lo``..``hi`` [m] at equal axis scale and add a scale bar (lower
    left)."""
    from mpl_toolkits.axes_grid1.anchored_artists import AnchoredSizeBar

    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal", adjustable="box")
    if not ticks:
        ax.set_xticks([])
        ax.set_yticks([])
    length = nice_length(float(min(hi - lo)))
    bar = AnchoredSizeBar(
        ax.transData,
        length,
        f"{length:g} m",
        "lower left",
        pad=0.4,
        borderpad=0.5,
        sep=3,
        frameon=True,
        size_vertical=length / 25,
        fontproperties={"size": 7},
    )
    bar.patch.set_alpha(0.8)
    ax.add_artist(bar)
