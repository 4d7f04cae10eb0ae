"""The observation model: exact (simulated) tracks -> what a perception stack would have logged.

Sits just above ``tpsim.format`` (imports only the format, ``tpsim.errors`` and numpy), so that
simulators, datasets and the CLI can all use it, and so that real clean data can be degraded too.
"""

from tpsim.observation.config import (
    LEVEL_RANGE,
    NONE,
    ClassNoise,
    ObservationConfig,
    RecorderConfig,
    config_from_table,
    config_to_table,
    list_presets,
    load_config,
    observation_from_spec,
    observation_from_table,
    preset,
)
from tpsim.observation.model import Observation, observe, observe_with_truth

__all__ = [
    "LEVEL_RANGE",
    "NONE",
    "ClassNoise",
    "Observation",
    "ObservationConfig",
    "RecorderConfig",
    "config_from_table",
    "config_to_table",
    "list_presets",
    "load_config",
    "observation_from_spec",
    "observation_from_table",
    "observe",
    "observe_with_truth",
    "preset",
]
