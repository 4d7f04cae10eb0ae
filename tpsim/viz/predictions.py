"""Predicted paths: each model's mean per step and, where the model gives one, its 1-sigma
ellipses."""

from __future__ import annotations

from typing import Any

import numpy as np

from tpsim.format.geometry import ellipse_params


def draw_paths(
    ax: Any,
    start: np.ndarray,
    mean: np.ndarray,
    colour: Any,
    marker: str,
    linestyle: Any,
    zorder: float = 6.0,
    label: str | None = None,
) -> Any:
    """Mean paths ``[N, P, 2]`` [m] joined to their last observed points ``start`` ``[N, 2]``.

    Drawn as one line with NaN breaks between agents, so a clip updates it with one call.
    """
    (line,) = ax.plot(
        *path_xy(start, mean),
        color=colour,
        ls=linestyle,
        lw=1.3,
        marker=marker,
        ms=3,
        mfc="none",
        zorder=zorder,
        label=label,
    )
    return line


def path_xy(start: np.ndarray, mean: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """x and y of ``draw_paths``'s single polyline: per agent its start and steps, then a NaN
    break."""
    n = len(mean)
    pts = np.concatenate([start[:, None], mean, np.full((n, 1, 2), np.nan)], axis=1).reshape(-1, 2)
    return pts[:, 0], pts[:, 1]


def draw_ellipses(ax: Any, gaussian: np.ndarray, colour: Any, zorder: float = 4.0) -> Any:
    """1-sigma ellipses of ``gaussian`` ``[N, P, 5]`` (mu, sigma, rho) in data units [m]."""
    from matplotlib.collections import EllipseCollection

    g = gaussian.reshape(-1, 5)
    g = g[np.isfinite(g).all(axis=1)]
    w, h, a = ellipse_params(g)
    ec = EllipseCollection(
        w,
        h,
        a,
        units="xy",
        offsets=g[:, :2],
        offset_transform=ax.transData,
        facecolors=colour,
        edgecolors=colour,
        alpha=0.12,
        linewidths=0.6,
        zorder=zorder,
    )
    ax.add_collection(ec)
    return ec
