"""SUMO scenarios: networks, demand, the libsumo runner and SUMO -> format conversion.

Nothing here imports libsumo at import time; the backend (``backend.SUMO``, the
``Simulator`` that ``tpsim generate`` uses) runs SUMO in a worker process.
Public helpers for other users of SUMO (gym envs): ``write_demand`` (a scenario's route file),
``sumo_command`` (its command line), ``sumo_to_centre`` (front bumper + angle -> centre +
heading), ``object_type_of_vclass``.
"""

from tpsim.simulators.sumo.config import (
    DemandConfig,
    SumoScenario,
    VTypeConfig,
    default_config,
    scenario_from_table,
)
from tpsim.simulators.sumo.convert import (
    heading_from_sumo_angle,
    object_type_of_vclass,
    sumo_to_centre,
)
from tpsim.simulators.sumo.demand import write_demand
from tpsim.simulators.sumo.runner import SumoError, simulate, sumo_command
from tpsim.simulators.sumo.tools import known_networks, nets_dir, resolve_network

__all__ = [
    "DemandConfig",
    "SumoError",
    "SumoScenario",
    "VTypeConfig",
    "default_config",
    "heading_from_sumo_angle",
    "known_networks",
    "nets_dir",
    "object_type_of_vclass",
    "resolve_network",
    "scenario_from_table",
    "simulate",
    "sumo_command",
    "sumo_to_centre",
    "write_demand",
]
