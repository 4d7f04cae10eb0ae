"""Error strata: which scored agents of a window are stopped or moving, straight or turning,
interacting or free, and ADE / FDE per stratum and class.

A mean error over all agents mixes the trivial (a car waiting at a red light) with the hard
(a car turning through traffic); the strata separate them. Every stratum is decided from the
window's own positions (observed and future frames), so it is the same for every model:

- **stopped / moving**: the agent's mean speed over the whole window, from its net
  displacement ``|p[T-1] - p[0]| / ((T-1) dt)``, is below / at least ``STOPPED_SPEED``. The net
  displacement is used, not the step speeds, so position jitter of a standing agent (the real
  data's, or an observation model's) does not make it move.
- **straight / turning**: the angle between the agent's observed direction of motion
  (``p[obs-1] - p[0]``) and its future direction (``p[T-1] - p[obs-1]``), wrapped to [0, pi],
  is below / at least ``TURNING_ANGLE``: constant velocity extrapolates the first and is scored
  on the second. When either chord is shorter than ``MIN_CHORD`` (a stopped or starting agent)
  the direction is undefined and the agent counts as straight, with heading change 0.
- **interacting / free**: some other agent present in the window (any type, scored or not)
  comes within the class pair's radius (``tpsim.datasets.proximity.PAIR_RADIUS``, the radii of
  TrafficPredict's spatial edges) in a frame where both are present.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np

from tpsim.datasets.proximity import default_radius
from tpsim.datasets.regime import STOPPED_SPEED  # [m/s] mean speed below which an agent is stopped
from tpsim.datasets.windows import Window
from tpsim.format.tracks import FRAME_DT, category_of
from tpsim.metrics.displacement import DisplacementMetric, displacement_errors

TURNING_ANGLE = 0.35  # [rad] (20 deg) observed-to-future change of direction from which it turns
MIN_CHORD = 0.5  # [m] shortest chord whose direction counts
STRATA = ("all", "moving", "stopped", "straight", "turning", "interacting", "free")


@dataclass(frozen=True)
class AgentStrata:
    """The strata of the scored agents of one window, ``[n]`` arrays in the order of
    ``np.nonzero(window.scored)``.

    ``speed`` [m/s] mean speed over the window (net displacement / duration); ``heading_change``
    [rad] in [0, pi] (0 where undefined); ``proximity`` the smallest distance to another agent
    divided by the pair's radius over the window (inf when alone: < 1 means interacting).
    """

    object_type: np.ndarray
    speed: np.ndarray
    heading_change: np.ndarray
    proximity: np.ndarray
    stopped_speed: float = STOPPED_SPEED
    turning_angle: float = TURNING_ANGLE

    @property
    def stopped(self) -> np.ndarray:
        return self.speed < self.stopped_speed

    @property
    def turning(self) -> np.ndarray:
        return self.heading_change >= self.turning_angle

    @property
    def interacting(self) -> np.ndarray:
        return self.proximity < 1.0

    def masks(self) -> dict[str, np.ndarray]:
        """``{stratum: [n] bool}`` for every name in ``STRATA``."""
        stopped, turning, inter = self.stopped, self.turning, self.interacting
        return {
            "all": np.ones_like(stopped),
            "moving": ~stopped,
            "stopped": stopped,
            "straight": ~turning,
            "turning": turning,
            "interacting": inter,
            "free": ~inter,
        }


def _angle_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``[n]`` unsigned angle [rad] between 2-d vectors ``a`` and ``b`` ``[n, 2]``."""
    cross = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    dot = (a * b).sum(axis=1)
    return np.abs(np.arctan2(cross, dot))


def window_strata(
    window: Window,
    stopped_speed: float = STOPPED_SPEED,
    turning_angle: float = TURNING_ANGLE,
    radius: np.ndarray | None = None,
    frame_dt: float = FRAME_DT,
) -> AgentStrata:
    """Strata of ``window``'s scored agents; ``radius`` ``[4, 4]`` [m] by Category pair (default
    ``default_radius()``)."""
    radius = default_radius() if radius is None else np.asarray(radius, dtype=np.float64)
    s = np.nonzero(window.scored)[0]
    pos = window.positions  # [N, T, 2], NaN where absent
    own = pos[s]  # [n, T, 2]: scored agents are present in every frame
    t = pos.shape[1]
    speed = np.linalg.norm(own[:, -1] - own[:, 0], axis=-1) / max((t - 1) * frame_dt, frame_dt)
    split = max(window.obs - 1, 1) if t > 2 else 0
    before, after = own[:, split] - own[:, 0], own[:, -1] - own[:, split]
    defined = (np.linalg.norm(before, axis=-1) >= MIN_CHORD) & (
        np.linalg.norm(after, axis=-1) >= MIN_CHORD
    )
    heading = np.where(defined, _angle_between(before, after), 0.0)
    cat = category_of(window.object_type)
    d = np.linalg.norm(
        own[:, None] - pos[None], axis=-1
    )  # [n, N, T], NaN where the other is absent
    d = np.where(np.isnan(d), np.inf, d)
    d[np.arange(len(s)), s] = np.inf  # not oneself
    ratio = d.min(axis=-1) / radius[cat[s][:, None], cat[None, :]]  # [n, N]
    proximity = ratio.min(axis=1) if ratio.shape[1] else np.full(len(s), np.inf)
    return AgentStrata(
        object_type=window.object_type[s],
        speed=speed,
        heading_change=heading,
        proximity=proximity,
        stopped_speed=stopped_speed,
        turning_angle=turning_angle,
    )


class StrataMetric:
    """Streaming ADE / FDE per stratum and class: ``update`` per window, ``compute`` at the end.

    One ``tpsim.metrics.DisplacementMetric`` per stratum, fed the errors of that stratum's agents.
    """

    def __init__(self, pred: int, **strata_options: Any) -> None:
        self.pred = pred
        self.options = strata_options  # keyword arguments of window_strata
        self._metrics = {name: DisplacementMetric(pred) for name in STRATA}

    def update_errors(self, errors: np.ndarray, strata: AgentStrata) -> None:
        """Add ``errors`` ``[n, pred]`` [m] of the agents that ``strata`` describes."""
        for name, mask in strata.masks().items():
            self._metrics[name].update(errors[mask], strata.object_type[mask])

    def update(self, window: Window, mean: np.ndarray) -> AgentStrata:
        """Score the predicted means ``[N, pred, 2]`` of all agents of ``window``; returns its
        strata."""
        s = window.scored
        strata = window_strata(window, **self.options)
        self.update_errors(displacement_errors(mean[s], window.future[s]), strata)
        return strata

    def compute(self) -> dict[str, dict[str, dict[str, Any]]]:
        """``{stratum: {group: {ade, fde, count, ...}}}`` (``DisplacementMetric.compute`` per
        stratum)."""
        return {name: m.compute() for name, m in self._metrics.items()}


def strata_errors(
    windows: Iterable[Window], means: Iterable[np.ndarray], pred: int, **strata_options: Any
) -> dict[str, Any]:
    """ADE / FDE per stratum and class of predicted means (one ``[N, pred, 2]`` per window)."""
    metric = StrataMetric(pred, **strata_options)
    for w, m in zip(windows, means, strict=True):
        metric.update(w, m)
    return metric.compute()
