"""The terms that move a detection: position noise, time jitter, outliers, heading, box size."""

from __future__ import annotations

from typing import Annotated, ClassVar

import numpy as np

from tpsim.config import Range
from tpsim.observation.terms.base import Metres, Param, Radians, Rate, Rows, Seconds

_MIN_SIZE = 0.1  # a jittered box keeps at least this fraction of its true size


class PositionNoise:
    """Temporally correlated position noise: an AR(1) process per axis in the box's heading
    frame (the driver runs the process; this scales its unit states), its amplitude times
    ``1 + range_gain * range`` to the recorder."""

    name: ClassVar[str] = "position"
    params: ClassVar[tuple[Param, ...]] = (
        Param("sigma_along", Metres, "[m] stationary std along the heading"),
        Param("sigma_across", Metres, "[m] stationary std across the heading"),
        Param(
            "rho",
            Annotated[float, Range(0, 1, hi_open=True)],
            "lag-1 (one frame, 0.5 s) autocorrelation of that process",
            "shape",
        ),
        Param(
            "range_gain",
            Annotated[float, Range(0, 10)],
            "[1/m] position noise amplitude x (1 + range_gain * range to recorder)",
            "shape",
        ),
    )
    normals: ClassVar[tuple[str, ...]] = ("w_al", "w_ac")
    uniforms: ClassVar[tuple[str, ...]] = ()

    def apply(self, rows: Rows) -> None:
        p = rows.p
        amp = 1.0 + p["range_gain"] * rows.noise_range
        rows.e_al = rows.e_al + rows.unit_al * p["sigma_along"] * amp
        rows.e_ac = rows.e_ac + rows.unit_ac * p["sigma_across"] * amp


class TimeJitter:
    """Along-track noise that grows with speed: the position is taken at ``t + tau``,
    ``tau ~ N(0, time_jitter)``."""

    name: ClassVar[str] = "time_jitter"
    params: ClassVar[tuple[Param, ...]] = (Param("time_jitter", Seconds, "[s]"),)
    normals: ClassVar[tuple[str, ...]] = ("w_tau",)
    uniforms: ClassVar[tuple[str, ...]] = ()

    def apply(self, rows: Rows) -> None:
        rows.tau = rows.tau + rows.d["w_tau"] * rows.p["time_jitter"]


class Outliers:
    """Heavy tail: with probability ``outlier_rate`` a row jumps along its heading by
    ``N(0, outlier_sigma)`` and along its motion by ``v * N(0, outlier_time)`` (a frame stamped
    far from its true time)."""

    name: ClassVar[str] = "outliers"
    params: ClassVar[tuple[Param, ...]] = (
        Param("outlier_rate", Rate, "[1/frame]", "rate"),
        Param("outlier_sigma", Metres, "[m]"),
        Param("outlier_time", Seconds, "[s]"),
    )
    normals: ClassVar[tuple[str, ...]] = ("w_out", "w_out_t")
    uniforms: ClassVar[tuple[str, ...]] = ("u_out",)

    def apply(self, rows: Rows) -> None:
        p, d = rows.p, rows.d
        outlier = d["u_out"] < p["outlier_rate"]
        rows.e_al = rows.e_al + np.where(outlier, d["w_out"] * p["outlier_sigma"], 0.0)
        rows.tau = rows.tau + np.where(outlier, d["w_out_t"] * p["outlier_time"], 0.0)


class Heading:
    """Heading: white noise plus a two-state Markov chain "flipped by pi" (the driver runs the
    chain from ``flip_on`` / ``flip_off`` and ``u_flip``; this turns a flipped row round)."""

    name: ClassVar[str] = "heading"
    params: ClassVar[tuple[Param, ...]] = (
        Param("heading_sigma", Radians, "[rad]"),
        Param("flip_on", Rate, "[1/frame] probability of entering the flipped state", "rate"),
        Param("flip_off", Rate, "[1/frame] probability of leaving it", "rate"),
    )
    normals: ClassVar[tuple[str, ...]] = ("w_head",)
    uniforms: ClassVar[tuple[str, ...]] = ("u_flip",)

    def apply(self, rows: Rows) -> None:
        rows.heading_obs = (
            rows.heading_obs
            + rows.d["w_head"] * rows.p["heading_sigma"]
            + np.where(rows.flipped, np.pi, 0.0)
        )


class BoxSize:
    """Box size: white relative jitter of length, width and height (at least ``_MIN_SIZE`` of
    the true size)."""

    name: ClassVar[str] = "size"
    params: ClassVar[tuple[Param, ...]] = (
        Param("size_sigma", Annotated[float, Range(0, 10)], "[fraction of the true size]"),
    )
    normals: ClassVar[tuple[str, ...]] = ("w_size",)
    uniforms: ClassVar[tuple[str, ...]] = ()

    def apply(self, rows: Rows) -> None:
        rows.grow = rows.grow * np.maximum(1.0 + rows.d["w_size"] * rows.p["size_sigma"], _MIN_SIZE)
