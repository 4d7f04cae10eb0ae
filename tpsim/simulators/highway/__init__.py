"""highway-env scenarios with cars, trucks, buses, bicycles and pedestrians (hw-intersection ...).

``backend.HIGHWAY`` is the ``Simulator`` ``tpsim generate`` uses for ``simulator = "highway-env"``;
``make_env`` builds a configured, reset env for planning agents and ``road_users(env)`` lists
everyone on its road in tpsim's right-handed frame. highway-env is imported on first use.
"""

from __future__ import annotations

from typing import Any

SCENARIOS = ("hw-intersection", "hw-roundabout", "hw-highway", "hw-merge")


def make_env(
    name: str, table: dict[str, Any] | None = None, density: float = 1.0, seed: int | None = None
) -> Any:
    """A reset ``gymnasium.Env`` for scenario ``name`` with mixed traffic (see
    ``runner.make_env``)."""
    from tpsim.simulators.highway.runner import make_env as _make_env

    return _make_env(name, table, density, seed)


def road_users(env: Any) -> list[Any]:
    """Every vehicle, bicycle and pedestrian of ``env`` now: ``RoadUser`` records with tpsim ids,
    types, box centres [m] and headings [rad] in tpsim's right-handed frame."""
    from tpsim.simulators.highway.records import road_users as _road_users

    return _road_users(env)
