"""Who is near whom: the neighbourhood radius per class pair, the one table of tpsim.

TrafficPredict's spatial edges (``tpsim.models.networks.graph``), the ``interacting`` error stratum
(``tpsim.metrics.strata``) and the close encounters of a sweep cell's regime
(``tpsim.datasets.regime``) all use these radii, so "interacting" means the same everywhere.
"""

from __future__ import annotations

import numpy as np

from tpsim.format.tracks import CATEGORY_NAMES

N_CLASSES = len(CATEGORY_NAMES)  # Category: vehicle, pedestrian, bicycle, other
OTHER_RADIUS = 10.0  # [m] any pair with an ``other`` (type 5) agent

# Neighbourhood radius [m] per class pair (symmetric), in the spirit of Trajectron++: vehicles
# interact over longer distances than pedestrians at 2 Hz.
PAIR_RADIUS = {
    ("vehicle", "vehicle"): 20.0,
    ("vehicle", "pedestrian"): 10.0,
    ("vehicle", "bicycle"): 15.0,
    ("pedestrian", "pedestrian"): 5.0,
    ("pedestrian", "bicycle"): 7.5,
    ("bicycle", "bicycle"): 10.0,
}
SCORED_PAIRS = tuple(PAIR_RADIUS)  # the six pairs of scored classes, in a fixed order


def default_radius() -> np.ndarray:
    """``[4, 4]`` neighbourhood radius [m] by (Category, Category); ``OTHER_RADIUS`` for pairs with
    ``other``."""
    r = np.full((N_CLASSES, N_CLASSES), OTHER_RADIUS)
    for (a, b), v in PAIR_RADIUS.items():
        i, j = CATEGORY_NAMES.index(a), CATEGORY_NAMES.index(b)
        r[i, j] = r[j, i] = v
    return r


def pair_name(a: int, b: int) -> str:
    """``"vehicle-pedestrian"`` for Categories (0, 1) or (1, 0): the order of ``PAIR_RADIUS``."""
    na, nb = CATEGORY_NAMES[a], CATEGORY_NAMES[b]
    return f"{na}-{nb}" if (na, nb) in PAIR_RADIUS or (nb, na) not in PAIR_RADIUS else f"{nb}-{na}"
