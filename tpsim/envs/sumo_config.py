"""Settings of ``tpsim/Crossroad-v0`` (``tpsim.envs.sumo_ego``): the scenario families and the
config dataclass that ``default_config()`` lists and ``make_config`` merges a user's dict into.

Kept apart from the env so that the registration table, the docs and the tests read the settings
without importing gymnasium's env machinery or libsumo.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated, Any

from tpsim.config import Range, from_table, to_table
from tpsim.errors import TpsimError
from tpsim.format.tracks import FRAME_DT
from tpsim.simulators.base import DENSITY_RANGE

Speed = Annotated[float, Range(0, 100, lo_open=True)]  # [m/s]
Weight = Annotated[float, Range(0, 1000)]


@dataclass(frozen=True)
class CrossroadFamily:
    """What a scenario family asks of the ego and of the traffic around it.

    ``turn``: the ego's routes (``""`` any, ``"l"`` left turns only, by sumolib's connection
    direction); ``vehicles_per_hour`` [veh/h] at density 1 (``None``: the library's default);
    ``through_weight``: weight of the straight origin-destination pairs against the turning ones
    (1: the library's uniform pairs), so that oncoming traffic runs straight on.
    """

    turn: str = ""
    vehicles_per_hour: float | None = None
    through_weight: float = 1.0


FAMILIES: dict[str, CrossroadFamily] = {
    # a random route through the junction, the library's demand
    "mixed": CrossroadFamily(),
    # an unprotected left turn: the signal gives left turns and oncoming through traffic green
    # together (netconvert's permissive 'g'), the ego has no right of way to lean on (speed mode
    # 32), and the oncoming cars and bicycles keep coming. Whether the gap in front of the
    # next oncoming car is long enough is a forecast of where that car will be in 2-3 s (and of
    # the walkers on the crossing the ego turns into): a forecast too slow sends the ego into
    # the car, one too fast or too jumpy keeps it waiting for the whole green.
    "left_turn": CrossroadFamily(turn="l", vehicles_per_hour=900.0, through_weight=3.0),
}


@dataclass(frozen=True)
class CrossroadConfig:
    """Settings of the SUMO ego env (``default_config()`` merged with the user's dict)."""

    network: str = "crossroad"  # sumo_nets/<name>.net.xml or a path
    scenario_family: str = "mixed"  # a FAMILIES key
    density: Annotated[float, DENSITY_RANGE] = (
        1.0  # multiplies every demand rate of the SUMO DemandConfig
    )
    duration: Annotated[float, Range(0, 3600, lo_open=True)] = (
        80.0  # [s] time limit (truncation): a 90 s signal cycle may hold the ego 45 s
    )
    warmup: Annotated[float, Range(0, 3600)] = (
        40.0  # [s] simulated before the ego enters, so the junction is busy
    )
    step_length: Annotated[float, Range(0, 0.5, lo_open=True)] = 0.1  # [s] SUMO step
    ego_speed: Annotated[float, Range(0, 100)] = 8.0  # [m/s] speed at which the ego enters
    v_ref: Speed = 11.11  # [m/s] the speed the progress reward is normalised by (the limit)
    v_max: Speed = 15.0  # [m/s] the ego never goes faster
    path_ahead: Annotated[float, Range(1, 1000)] = 100.0  # [m] of route given to the planner
    collision_penalty: Weight = 10.0
    comfort_weight: Weight = 0.1

    def check(self, source: str) -> None:
        if abs(FRAME_DT / self.step_length - round(FRAME_DT / self.step_length)) > 1e-9:
            raise TpsimError(
                f"{source}: step_length must divide {FRAME_DT} s, not {self.step_length}"
            )
        if self.scenario_family not in FAMILIES:
            raise TpsimError(
                f"{source}: scenario_family: {self.scenario_family!r} is not one of "
                f"{', '.join(FAMILIES)}"
            )


def default_config() -> dict[str, Any]:
    """Every key of ``CrossroadConfig`` with its default."""
    return to_table(CrossroadConfig())


def make_config(config: dict[str, Any] | None) -> CrossroadConfig:
    """Merge ``config`` into the defaults; unknown keys and out-of-range values are errors naming
    the key."""
    return from_table(CrossroadConfig, dict(config or {}), "Crossroad config")
