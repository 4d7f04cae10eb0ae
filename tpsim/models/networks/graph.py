"""Scenes as padded tensors with masks, and the spatial edges between their agents.

Every learned model works on a ``Graph``: a batch of ``B`` scenes padded to ``N`` agents,
positions in metres relative to a per-scene origin (the mean position of the agents present
in the last observed frame), so nothing depends on where the world frame lies. Spatial edges
are a flat list of directed agent pairs of the same scene, kept when the pair comes within a
per-class-pair radius in some observed frame (or every pair: the full graph).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import torch

from tpsim.datasets.windows import Scene, Window
from tpsim.format.tracks import category_of


@dataclass
class Graph:
    """A padded batch of scenes.

    ``pos`` ``[B, N, T, 2]`` metres relative to ``origin`` ``[B, 2]`` (0 where absent),
    ``present`` ``[B, N, T]``, ``category`` ``[B, N]`` (0-3, 0 on padding), ``valid`` ``[B, N]``
    (False on padding). ``T`` is ``obs`` for scenes to predict and ``obs + pred`` for training
    windows. ``src``/``dst`` ``[E]`` are flat agent indices ``b * N + i`` of directed spatial edges
    (messages flow from ``dst`` to ``src``), ``radius`` ``[E]`` [m] (inf for the full graph).
    ``extra`` ``[B, N, T, 4]``: the box heading as a unit vector (cos, sin) in the scene's frame and
    the box length / 4 m and width / 2 m (0 where absent or unknown); ``None`` when not given.
    """

    pos: torch.Tensor
    present: torch.Tensor
    category: torch.Tensor
    valid: torch.Tensor
    origin: np.ndarray
    obs: int
    src: torch.Tensor
    dst: torch.Tensor
    radius: torch.Tensor
    extra: torch.Tensor | None = None

    @property
    def batch(self) -> int:
        return int(self.pos.shape[0])

    @property
    def n(self) -> int:
        return int(self.pos.shape[1])

    @property
    def current(self) -> torch.Tensor:
        """``[B, N]`` agents present in the last observed frame: the ones to forecast."""
        return self.present[:, :, self.obs - 1]

    def repeat(self, k: int) -> Graph:
        """The batch repeated ``k`` times along ``B`` (scene-major), for drawing ``k`` samples at
        once."""
        m = self.batch * self.n
        offs = torch.arange(k).repeat_interleave(self.src.numel()) * m
        return Graph(
            pos=self.pos.repeat(k, 1, 1, 1),
            present=self.present.repeat(k, 1, 1),
            category=self.category.repeat(k, 1),
            valid=self.valid.repeat(k, 1),
            origin=np.tile(self.origin, (k, 1)),
            obs=self.obs,
            src=self.src.repeat(k) + offs,
            dst=self.dst.repeat(k) + offs,
            radius=self.radius.repeat(k),
            extra=None if self.extra is None else self.extra.repeat(k, 1, 1, 1),
        )


def _pad(arrays: Sequence[np.ndarray], n: int, fill: float | bool) -> np.ndarray:
    out = np.full((len(arrays), n, *arrays[0].shape[1:]), fill, dtype=arrays[0].dtype)
    for b, a in enumerate(arrays):
        out[b, : len(a)] = a
    return out


def make_graph(
    positions: Sequence[np.ndarray],
    present: Sequence[np.ndarray],
    object_type: Sequence[np.ndarray],
    obs: int,
    radius: np.ndarray | None,
    rotation: np.ndarray | None = None,
    reflect: np.ndarray | None = None,
    heading: Sequence[np.ndarray] | None = None,
    size: Sequence[np.ndarray | None] | None = None,
) -> Graph:
    """Pad scenes (``positions[b]`` ``[N_b, T, 2]`` metres, NaN where absent) into a ``Graph``.

    ``radius`` ``[4, 4]`` [m] limits spatial edges to pairs closer than the radius of their class
    pair in some observed frame; ``None`` joins every pair (full graph). ``rotation`` ``[B]``
    [rad] turns each scene about its origin and ``reflect`` ``[B]`` bool mirrors it first (y -> -y;
    training augmentation). ``heading[b]`` ``[N_b, T]`` [rad] and ``size[b]`` ``[N_b, T, 2]`` [m]
    (NaN where unknown) give ``Graph.extra``, turned and mirrored with the positions.
    """
    n = max(1, max(len(p) for p in positions))
    pres = _pad([np.asarray(p, dtype=bool) for p in present], n, False)
    pos = _pad([np.nan_to_num(np.asarray(p, dtype=np.float64)) for p in positions], n, 0.0)
    cat = _pad([category_of(np.asarray(t, dtype=np.int64)) for t in object_type], n, 0)
    valid = _pad([np.ones(len(p), dtype=bool) for p in positions], n, False)
    last = pres[:, :, obs - 1]
    cnt = last.sum(axis=1, keepdims=True)
    origin = (pos[:, :, obs - 1] * last[..., None]).sum(axis=1) / np.maximum(cnt, 1)
    rel = (pos - origin[:, None, None, :]) * pres[..., None]
    if reflect is not None:
        rel[..., 1] *= np.where(np.asarray(reflect, dtype=bool), -1.0, 1.0)[:, None, None]
    if rotation is not None:
        c, s = np.cos(rotation)[:, None, None], np.sin(rotation)[:, None, None]
        rel = np.stack(
            [c * rel[..., 0] - s * rel[..., 1], s * rel[..., 0] + c * rel[..., 1]], axis=-1
        )
    # candidate pairs: both present in some observed frame and within the class-pair radius there
    o = rel[:, :, :obs]
    both = pres[:, :, None, :obs] & pres[:, None, :, :obs]
    pair = valid[:, :, None] & valid[:, None, :] & ~np.eye(n, dtype=bool)[None]
    if radius is None:
        keep = pair & both.any(axis=-1)
        r_pair = np.full(keep.shape, np.inf)
    else:
        d = np.linalg.norm(o[:, :, None] - o[:, None, :], axis=-1)  # [B, N, N, obs]
        r_pair = np.asarray(radius)[cat[:, :, None], cat[:, None, :]]
        keep = pair & (both & (d < r_pair[..., None])).any(axis=-1)
    b, i, j = np.nonzero(keep)
    extra = None if heading is None else _extra(heading, size, n, rotation, reflect)
    return Graph(
        extra=extra,
        pos=torch.from_numpy(rel.astype(np.float32)),
        present=torch.from_numpy(pres),
        category=torch.from_numpy(cat.astype(np.int64)),
        valid=torch.from_numpy(valid),
        origin=origin,
        obs=obs,
        src=torch.from_numpy(b * n + i),
        dst=torch.from_numpy(b * n + j),
        radius=torch.from_numpy(r_pair[b, i, j].astype(np.float32)),
    )


BOX_SCALE = (4.0, 2.0)  # [m]: box length and width enter the networks divided by these


def _extra(
    heading: Sequence[np.ndarray],
    size: Sequence[np.ndarray | None] | None,
    n: int,
    rotation: np.ndarray | None,
    reflect: np.ndarray | None,
) -> torch.Tensor:
    """``[B, N, T, 4]`` heading vector and scaled box size (see ``Graph.extra``)."""
    h = _pad([np.asarray(a, dtype=np.float64) for a in heading], n, np.nan)
    if reflect is not None:
        h = np.where(np.asarray(reflect, dtype=bool)[:, None, None], -h, h)
    if rotation is not None:
        h = h + np.asarray(rotation)[:, None, None]
    vec = np.nan_to_num(np.stack([np.cos(h), np.sin(h)], axis=-1), nan=0.0)
    sizes = [
        np.full((*np.shape(a), 2), np.nan) if s is None else np.asarray(s, dtype=np.float64)
        for a, s in zip(heading, size if size is not None else [None] * len(heading), strict=True)
    ]
    box = np.nan_to_num(_pad(sizes, n, np.nan) / np.asarray(BOX_SCALE), nan=0.0)
    return torch.from_numpy(np.concatenate([vec, box], axis=-1).astype(np.float32))


def graph_of_scenes(scenes: Sequence[Scene], radius: np.ndarray | None) -> Graph:
    """Graph of the observed frames of ``scenes`` (all with the same ``obs``)."""
    return make_graph(
        [s.positions for s in scenes],
        [s.present for s in scenes],
        [s.object_type for s in scenes],
        scenes[0].obs,
        radius,
        heading=[s.heading for s in scenes],
        size=[s.box for s in scenes],
    )


def graph_of_windows(
    windows: Sequence[Window],
    radius: np.ndarray | None,
    rotation: np.ndarray | None = None,
    reflect: np.ndarray | None = None,
) -> Graph:
    """Graph of whole windows (observed + future frames), for training and validation."""
    return make_graph(
        [w.positions for w in windows],
        [w.present for w in windows],
        [w.object_type for w in windows],
        windows[0].obs,
        radius,
        rotation,
        reflect,
        heading=[w.heading for w in windows],
        size=[w.box for w in windows],
    )
