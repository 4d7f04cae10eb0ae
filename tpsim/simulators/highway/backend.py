"""The highway-env backend of ``tpsim.simulators.base.Simulator`` (highway-env imported on first
use)."""

from __future__ import annotations

from typing import Any

from tpsim.simulators.base import COMMON_KEYS, CommonConfig, Recording, Scenario


class HighwaySimulator:
    """tpsim's mixed-traffic highway-env scenarios (``scenario_envs.ENVS``), run in this process."""

    name = "highway-env"
    default_seed: int | None = None  # drawn once and recorded
    default_duration = 60.0  # [s]
    # what a behaviour overlay (tpsim.simulators.overlay) may set: how road users move, not the road
    # or demand
    behaviour_keys = (
        "idm",
        "desired_speed",
        "pedestrian_speed",
        "pedestrian_wander",
        "pedestrian_jaywalk",
        "pedestrian_pause",
    )

    def build(self, table: dict[str, Any], common: CommonConfig, source: str) -> dict[str, Any]:
        """The env's full config (highway-env's defaults, tpsim's, the file's), density checked."""
        from tpsim.simulators.highway.config import scaled
        from tpsim.simulators.highway.scenario_envs import resolve_config

        config = resolve_config(
            {**table, "duration": common.duration, "seed": common.seed}, common.name or "", source
        )
        # refuses a demand that density and the class multipliers make absurd
        scaled(config, common.density, source, common.pedestrians, common.bicycles)
        return config

    def table(self, config: dict[str, Any]) -> dict[str, Any]:
        """The highway-env keys of the resolved scenario, sorted (highway-env's own included)."""
        from tpsim.simulators.highway.config import RESERVED

        return {k: config[k] for k in sorted(config) if k not in COMMON_KEYS and k not in RESERVED}

    def run(self, scenario: Scenario, *, progress: bool) -> Recording:
        """Simulate ``scenario.frames`` frames in this process."""
        from tpsim.simulators.highway.runner import simulate

        tracks, meta, collisions, road_json = simulate(
            scenario.config,
            name=scenario.name,
            frames=scenario.frames,
            density=scenario.density,
            seed=scenario.seed,
            progress=progress,
            where=scenario.source,
            pedestrians=scenario.pedestrians,
            bicycles=scenario.bicycles,
        )
        return Recording(
            tracks=tracks,
            metadata=meta,
            collisions=collisions,
            extra_files={"road.json": road_json},
        )

    def record(self, scenario: Scenario) -> Recording:
        """Simulate in this process (as ``run`` does: highway-env needs no worker of its own)."""
        return self.run(scenario, progress=False)


HIGHWAY = HighwaySimulator()
