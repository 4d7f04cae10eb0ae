"""highway-env scenarios with cars, trucks, buses, bicycles and pedestrians (hw-intersection ...).

``generate`` is what ``tpsim generate`` calls for ``simulator = "highway-env"`` scenarios;
``make_env`` builds a configured, reset env for planning agents and ``road_users(env)`` lists
everyone on its road in tpsim's right-handed frame. highway-env is imported on first use.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

SCENARIOS = ("hw-intersection", "hw-roundabout", "hw-highway", "hw-merge")


def generate(
    table: dict[str, Any], *, name: str, source: Path | None, duration: float | None,
    density: float, seed: int | None, out: Path, overwrite: bool, progress: bool,
    pedestrians: float = 1.0, bicycles: float = 1.0,
) -> Path:
    """Simulate scenario ``name`` (its TOML ``table`` minus ``simulator``) and write ``out``."""
    from tpsim.simulators.highway.runner import generate as _generate

    return _generate(table, name=name, source=source, duration=duration, density=density,
                     seed=seed, out=out, overwrite=overwrite, progress=progress,
                     pedestrians=pedestrians, bicycles=bicycles)


def make_env(name: str, table: dict[str, Any] | None = None, density: float = 1.0,
             seed: int | None = None) -> Any:
    """A reset ``gymnasium.Env`` for scenario ``name`` with mixed traffic (see ``runner.make_env``)."""
    from tpsim.simulators.highway.runner import make_env as _make_env

    return _make_env(name, table, density, seed)


def road_users(env: Any) -> list[Any]:
    """Every vehicle, bicycle and pedestrian of ``env`` now: ``RoadUser`` records with tpsim ids,
    types, box centres [m] and headings [rad] in tpsim's right-handed frame."""
    from tpsim.simulators.highway.scenarios import road_users as _road_users

    return _road_users(env)
