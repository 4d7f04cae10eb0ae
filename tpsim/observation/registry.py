"""Every term of the observation model by name: one line per term, in the order they apply.

A term (``tpsim.observation.terms.base.Term``) brings its per-class parameters (the fields of
``ClassNoise``, in this order), its draws and its effect; the offline model and the online
observer run every registered term. The order matters where terms add to one effect (the
along-track error: position noise, then outliers). The registry is read when
``tpsim.observation.config`` builds ``ClassNoise``, so a term is registered here, in code,
not at run time.
"""

from __future__ import annotations

import numpy as np

from tpsim.observation.terms.base import Param, Term
from tpsim.observation.terms.detection import Fragments, Misses
from tpsim.observation.terms.pose import BoxSize, Heading, Outliers, PositionNoise, TimeJitter

TERMS: dict[str, Term] = {
    "position": PositionNoise(),  # AR(1) along / across the heading, growing with range
    "time_jitter": TimeJitter(),  # the position taken at t + tau
    "outliers": Outliers(),  # rare jumps along the heading and in time
    "heading": Heading(),  # white heading noise and flips by pi
    "size": BoxSize(),  # box size jitter
    "misses": Misses(),  # missed detections
    "fragments": Fragments(),  # a track continuing under a new id
}

# The order of the draws that shipped files and goldens were made with (seven normals, then four
# uniforms); draws of terms added later follow, in registry order, so that adding a term leaves
# the draws of the others as they were, and with its parameters at 0 every observed track.
PINNED_DRAWS = (
    *("w_al", "w_ac", "w_tau", "w_out", "w_out_t", "w_head", "w_size"),
    *("u_out", "u_flip", "u_miss", "u_frag"),
)


def params() -> tuple[Param, ...]:
    """Every registered term's parameters, in registry order (``ClassNoise``'s fields)."""
    out = tuple(p for term in TERMS.values() for p in term.params)
    names = [p.name for p in out]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ValueError(f"observation terms share the parameter {dup[0]!r}")
    return out


def draw_order() -> tuple[tuple[str, bool], ...]:
    """``(draw name, is a standard normal)`` in the order they are drawn: ``PINNED_DRAWS``, then
    the other terms' normals and uniforms, term by term."""
    kinds: dict[str, bool] = {}
    for term in TERMS.values():
        for names, normal in ((term.normals, True), (term.uniforms, False)):
            for n in names:
                if n in kinds:
                    raise ValueError(f"observation terms share the draw {n!r}")
                kinds[n] = normal
    pinned = [n for n in PINNED_DRAWS if n in kinds]
    return tuple((n, kinds[n]) for n in [*pinned, *(n for n in kinds if n not in pinned)])


def draw(rng: np.random.Generator, n: int) -> dict[str, np.ndarray]:
    """One draw per row ``[n]`` for every name of ``draw_order``, from ``rng`` in that order."""
    return {
        name: rng.standard_normal(n) if normal else rng.random(n) for name, normal in draw_order()
    }
