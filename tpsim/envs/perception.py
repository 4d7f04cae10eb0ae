"""Perception in the loop: every road user but the ego passes through the observation model, online.

``Perception(spec)`` wraps ``tpsim.observation.online.OnlineObserver`` for ``RoadUsers``
snapshots: ``apply(truth)`` is what the ego's perception stack reports (noisy boxes and
headings, misses, fragments under new keys ``(true key, segment)``, the range limit measured
from the ego), with the ego's own state and route left exact. The truth stays with the caller
for collisions, fault attribution and scoring; ``true_key`` maps a reported key back.

``spec`` is an observation spec (``none``, ``apollo``, ``apollo*2``, a TOML path; see
``tpsim.observation.observation_from_spec``), ``level`` multiplies its level. The noise is seeded
from the episode seed on its own stream, so the traffic of a seed is the same with and without
perception and the same seed gives the same noise.
"""

from __future__ import annotations

from collections.abc import Hashable
from dataclasses import replace

import numpy as np

from tpsim.envs.road_users import RoadUsers
from tpsim.observation import observation_from_spec
from tpsim.observation.online import OnlineObserver

STREAM = (
    0x0B5E  # the perception's entry in the episode seed's SeedSequence (apart from the simulator's)
)


class Perception:
    """What the ego's perception reports of a ``RoadUsers`` snapshot; ``reset(seed)`` per
    episode."""

    def __init__(self, spec: str = "none", level: float = 1.0) -> None:
        config = observation_from_spec(spec)
        self.spec = spec if level == 1.0 else f"{spec}*{level:g}"
        self.observer = OnlineObserver(replace(config, level=config.level * level))
        self._seq = np.random.SeedSequence([0, STREAM])

    @property
    def is_identity(self) -> bool:
        """True when the reports are the truth (``none`` or level 0)."""
        return self.observer.is_identity

    def reset(self, seed: int | None) -> None:
        """New episode: seeded from ``seed``, or the next child of the last seed's stream
        (autoreset)."""
        self._seq = (
            np.random.SeedSequence([int(seed), STREAM])
            if seed is not None
            else self._seq.spawn(1)[0]
        )
        self.observer.reset(self._seq)

    def apply(self, truth: RoadUsers) -> RoadUsers:
        """The perceived snapshot of ``truth`` (keys ``(true key, segment)``; ego fields exact)."""
        if self.is_identity:
            return truth
        p = self.observer.observe(
            truth.keys,
            truth.object_type,
            truth.xy,
            truth.heading,
            truth.length,
            truth.width,
            truth.velocity,
            truth.ego_xy,
        )
        return replace(
            truth,
            keys=p.keys,
            object_type=truth.object_type[p.rows],
            xy=p.xy,
            heading=p.heading,
            velocity=p.velocity,
            length=p.length,
            width=p.width,
        )

    def true_key(self, key: Hashable) -> Hashable:
        """The simulator key behind a reported key (the key itself without perception)."""
        return key if self.is_identity else key[0]  # type: ignore[index]
