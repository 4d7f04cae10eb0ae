from __future__ import annotations

import pytest

from tests.metrics.test_cases import scene_tracks
from tpsim.format.tracks import Tracks


@pytest.fixture
def scene() -> Tracks:
    """A car, a standing pedestrian and a turning bicycle over 10 frames (see
    tests/metrics/test_cases.py)."""
    return scene_tracks()
