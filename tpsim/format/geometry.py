"""Plain numpy geometry for drawing: box corners, lane ribbons, 1-sigma ellipses, square views."""

from __future__ import annotations

import numpy as np


def box_corners(
    xy: np.ndarray, heading: np.ndarray, length: np.ndarray, width: np.ndarray
) -> np.ndarray:
    """``[N, 4, 2]`` corners [m] of boxes centred at ``xy`` ``[N, 2]`` with yaw ``heading`` ``[N]``
    [rad].

    Order: rear-right, front-right, front-left, rear-left (counter-clockwise).
    """
    c, s = np.cos(heading), np.sin(heading)
    hl, hw = np.asarray(length) / 2, np.asarray(width) / 2
    local = np.array(
        [[-1, -1], [1, -1], [1, 1], [-1, 1]], dtype=float
    )  # [4, 2] in (length, width) units
    dx = local[None, :, 0] * hl[:, None]
    dy = local[None, :, 1] * hw[:, None]
    x = xy[:, None, 0] + dx * c[:, None] - dy * s[:, None]
    y = xy[:, None, 1] + dx * s[:, None] + dy * c[:, None]
    return np.stack([x, y], axis=-1)


def ribbon(shape: np.ndarray, width: float) -> np.ndarray:
    """``[2K, 2]`` polygon of a polyline ``shape`` ``[K, 2]`` widened to ``width`` [m] (mitred
    joints)."""
    p = np.asarray(shape, dtype=float)
    if len(p) < 2:
        return np.zeros((0, 2))
    seg = np.diff(p, axis=0)
    seg /= np.maximum(np.linalg.norm(seg, axis=1, keepdims=True), 1e-9)
    normals = np.stack([-seg[:, 1], seg[:, 0]], axis=1)  # left of each segment
    n = np.vstack([normals[:1], normals[:-1] + normals[1:], normals[-1:]])  # per vertex: bisector
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-9)
    # mitre length 1 / cos(half the turn), capped so sharp corners do not spike
    cos_half = np.clip(np.einsum("ij,ij->i", n, np.vstack([normals[:1], normals])), 0.5, 1.0)
    off = n * (width / 2 / cos_half)[:, None]
    return np.vstack([p + off, (p - off)[::-1]])


def ellipse_params(gaussian: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """1-sigma ellipses of bivariate Gaussians ``[..., 5]`` (mu_x, mu_y, sigma_x, sigma_y, rho).

    Returns full axis lengths ``width`` and ``height`` [m] and the angle [degrees, CCW] of the
    ``width`` axis, each of shape ``[...]`` (matplotlib's ``EllipseCollection`` convention).
    """
    sx, sy, rho = gaussian[..., 2], gaussian[..., 3], gaussian[..., 4]
    cxy = rho * sx * sy
    cov = np.stack([np.stack([sx**2, cxy], -1), np.stack([cxy, sy**2], -1)], -2)  # [..., 2, 2]
    vals, vecs = np.linalg.eigh(cov)  # ascending
    vals = np.sqrt(np.maximum(vals, 0.0))
    angle = np.degrees(np.arctan2(vecs[..., 1, 1], vecs[..., 0, 1]))
    return 2 * vals[..., 1], 2 * vals[..., 0], angle


def square_view(
    points: np.ndarray, margin: float = 5.0, min_half: float = 10.0
) -> tuple[np.ndarray, np.ndarray]:
    """(lower-left, upper-right) [m] of a square that holds the finite ``points`` ``[K, 2]``."""
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    pts = pts[np.isfinite(pts).all(axis=1)]
    if len(pts) == 0:
        return np.array([-min_half, -min_half]), np.array([min_half, min_half])
    centre = (pts.min(axis=0) + pts.max(axis=0)) / 2
    half = max((pts.max(axis=0) - pts.min(axis=0)).max() / 2 + margin, min_half)
    return centre - half, centre + half


def nice_length(span: float) -> float:
    """A round length (1, 2, 5 x 10^k metres) of about a fifth of ``span`` [m], for a scale bar."""
    target = max(span / 5, 1e-3)
    k = 10 ** np.floor(np.log10(target))
    for m in (5, 2, 1):
        if m * k <= target:
            return float(m * k)
    return float(k)
