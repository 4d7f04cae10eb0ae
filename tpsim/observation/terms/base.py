"""The ``Term`` protocol: one part of the observation model (a noise, a flip, a miss ...).

A term declares its per-class parameters (``Param``: they become fields of ``ClassNoise``, keys
of ``[observation.<class>]`` in TOML, scaled by the global level), the white draws it reads (one
standard normal or uniform per row, drawn by the driver in a pinned order) and ``apply``, which
adds its effect to the ``Rows`` of one pass. The same ``apply`` serves the offline model (whole
tracks, ``tpsim.observation.model``) and the online observer (one frame,
``tpsim.observation.online``): the drivers own what has memory (the AR(1) position states and
the heading-flip chain, offline over a track, online over frames) and hand their states in.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Annotated, Any, ClassVar, Literal, Protocol

import numpy as np

from tpsim.config import Range

Metres = Annotated[float, Range(0, 100)]  # [m] a noise amplitude
Seconds = Annotated[float, Range(0, 10)]  # [s] a time jitter
Rate = Annotated[float, Range(0, 1)]  # [1/frame] a probability per frame
Radians = Annotated[float, Range(0, math.pi)]  # [rad]
# how the global level scales a parameter: an amplitude times level, a rate times level capped
# at 1, a shape (a correlation, a gain) kept
Scale = Literal["amplitude", "rate", "shape"]


@dataclass(frozen=True)
class Param:
    """One per-class parameter of a term: its key, type with its ``Range``, level scaling and
    what it means (with its unit). Its default is 0 (the term off) unless ``default`` says."""

    name: str
    hint: Any  # Annotated[float, Range(...)]
    doc: str
    scale: Scale = "amplitude"
    default: float = 0.0


@dataclass(eq=False)
class Rows:
    """One pass over ``M`` rows (all ``[M]``): the truth, the drivers' states, the term
    parameters and draws, and the effects the terms add up.

    Truth: ``x, y`` [m] box centres, ``heading`` [rad], ``vx, vy`` [m/frame] velocity,
    ``noise_range`` [m] distance to the recorder. States: ``unit_al, unit_ac`` the unit-variance
    AR(1) position states along / across the heading, ``flipped`` the flip chain. ``p`` maps
    each ``Param`` name to its per-row value (level applied), ``d`` each draw name to its draws.

    Effects, starting at "exact and seen" (the additive ones at -0.0, IEEE's exact zero of a
    sum): ``e_al, e_ac`` [m] position error along / across the heading, ``tau`` [s] time offset
    (the position moves by ``v * tau``), ``heading_obs`` [rad] the observed heading (terms add
    to it; wrapped to [-pi, pi) at the end), ``grow`` the box size factor, ``seen`` whether the
    row is detected, ``cut`` whether its track restarts under a new id here.
    """

    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    vx: np.ndarray
    vy: np.ndarray
    noise_range: np.ndarray
    unit_al: np.ndarray
    unit_ac: np.ndarray
    flipped: np.ndarray
    p: dict[str, np.ndarray]
    d: dict[str, np.ndarray]

    def __post_init__(self) -> None:
        m = len(self.x)
        self.e_al, self.e_ac, self.tau = (np.full(m, -0.0) for _ in range(3))
        self.heading_obs = self.heading.copy()
        self.grow = np.ones(m)
        self.seen = np.ones(m, dtype=bool)
        self.cut = np.zeros(m, dtype=bool)


class Term(Protocol):
    """One part of the observation model (see the module docstring).

    ``normals`` / ``uniforms`` name the draws ``apply`` reads from ``rows.d`` (one standard normal
    / U(0, 1) per row each, drawn for every row whatever the parameters, so that changing one
    parameter does not reshuffle the randomness of the others); names are unique across terms.
    """

    name: ClassVar[str]
    params: ClassVar[tuple[Param, ...]]
    normals: ClassVar[tuple[str, ...]]
    uniforms: ClassVar[tuple[str, ...]]

    def apply(self, rows: Rows) -> None:
        """Add this term's effect to ``rows`` (in place)."""
        ...
