"""The SUMO scenario configuration: dataclasses loaded from a scenario file's TOML table.

``default_config()`` gives every key with its default; a scenario file overrides any subset
(highway-env style). Unknown keys are errors naming the key, every number has its ``Range``
(``tpsim.config``); the resolved table is saved as ``scenario.toml`` next to every output.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Annotated, Any

from tpsim.config import Range, from_table, to_table
from tpsim.errors import TpsimError
from tpsim.format.tracks import FRAME_DT

CLASSES = ("car", "bus", "truck", "bicycle", "pedestrian")  # the vType ids tpsim writes
VCLASS = {
    "car": "passenger",
    "bus": "bus",
    "truck": "truck",
    "bicycle": "bicycle",
    "pedestrian": "pedestrian",
}

Size = Annotated[float, Range(0, 30, lo_open=True)]  # [m] a box side
Speed = Annotated[float, Range(0, 100, lo_open=True)]  # [m/s]
Accel = Annotated[float, Range(0, 50, lo_open=True)]  # [m/s^2]
Share = Annotated[float, Range(0, 1)]
PerHour = Annotated[
    float, Range(0, 36_000)
]  # [1/h] at density 1; density scales it (see check_arrivals)
Weight = Annotated[float, Range(0, 1e6, lo_open=True)]
Seconds = Annotated[float, Range(0, 86_400)]  # [s]


@dataclass(frozen=True)
class VTypeConfig:
    """One SUMO vType; ``None`` leaves SUMO's default for that vehicle class."""

    length: Size  # [m]
    width: Size  # [m]
    height: Size  # [m]
    max_speed: Speed | None = None  # [m/s]
    speed_factor: Annotated[float, Range(0, 5, lo_open=True)] = 1.0  # desired speed / speed limit
    speed_dev: Annotated[float, Range(0, 2)] = 0.1  # std of the speed factor across drivers
    accel: Accel | None = None  # [m/s^2]
    decel: Accel | None = None  # [m/s^2]
    sigma: Share | None = None  # driver imperfection (Krauss), 0..1
    tau: Annotated[float, Range(0, 10, lo_open=True)] | None = None  # [s] desired time headway
    min_gap: Annotated[float, Range(0, 50)] | None = None  # [m] standstill gap
    car_follow_model: str = "Krauss"
    lane_change_model: str = "SL2015"  # the sublane model; needed when lateral_resolution > 0
    lat_alignment: str | None = None  # preferred lateral position in the lane (sublane model)
    # [m] SL2015 lateral imperfection (lcSigma): drivers and riders drift within their lane
    lc_sigma: Annotated[float, Range(0, 5)] | None = None
    jm_crossing_gap: Annotated[float, Range(0, 100)] | None = (
        None  # [m] pedestrians: gap to vehicles when crossing
    )
    desired_max_speed: Speed | None = (
        None  # [m/s] SUMO desiredMaxSpeed (cruising speed where no limit binds)
    )
    # [s] Krauss sigmaStep: how long one random dawdling deceleration is held (default: one
    # step, which averages out within a 0.5 s frame; longer holds give speed changes one can see)
    sigma_step: Annotated[float, Range(0, 10, lo_open=True)] | None = None
    impatience: Share | None = None  # junction model: willingness to force a minor-road gap, 0..1
    jm_timegap_minor: Annotated[float, Range(0, 30)] | None = (
        None  # [s] accepted time gap at a minor link
    )
    max_speed_lat: Annotated[float, Range(0, 10, lo_open=True)] | None = (
        None  # [m/s] sublane: lateral speed
    )

    def check(self, source: str) -> None:
        for name in ("length", "width", "height"):
            if getattr(self, name) <= 0:
                raise TpsimError(
                    f"{source}: vtypes: {name} must be positive, not {getattr(self, name)}"
                )
        if self.speed_factor <= 0 or self.speed_dev < 0:
            raise TpsimError(f"{source}: vtypes: speed_factor must be > 0 and speed_dev >= 0")


SIGNAL_PROGRAMS = ("network", "static", "actuated")


@dataclass(frozen=True)
class SignalConfig:
    """Signal timing laid over the network's own traffic-light programs (the defaults keep them).

    ``program``: ``network`` keeps each light's control type, ``static`` or ``actuated`` (SUMO's
    gap-based control: a green ends early when no vehicle arrives) replaces it. Every green phase
    (one that shows a green and no yellow) lasts ``green_scale`` times its built duration (the
    start duration of an actuated one, which may run from ``min_green`` to ``max_green``);
    ``yellow`` [s] sets every yellow phase. Written as one additional file of ``<tlLogic>``
    elements (programID ``tpsim``), which SUMO makes the active programs.
    """

    program: str = "network"
    green_scale: Annotated[float, Range(0.1, 10)] = 1.0
    yellow: Annotated[float, Range(1, 20)] | None = None  # [s]; None keeps the network's
    min_green: Annotated[float, Range(1, 300)] = 5.0  # [s] actuated greens
    max_green: Annotated[float, Range(1, 300)] = 60.0  # [s]
    offset: Annotated[float, Range(0, 3600)] | None = (
        None  # [s] of every program; None keeps the network's
    )

    def check(self, source: str) -> None:
        if self.program not in SIGNAL_PROGRAMS:
            raise TpsimError(
                f"{source}: signals.program: must be one of {', '.join(SIGNAL_PROGRAMS)}, not "
                f"{self.program!r}"
            )
        if self.min_green > self.max_green:
            raise TpsimError(
                f"{source}: signals.min_green: must not exceed max_green ({self.max_green:g})"
            )

    @property
    def is_default(self) -> bool:
        """True when the network's programs run as built (no additional file)."""
        return (
            self.program == "network"
            and self.green_scale == 1.0
            and self.yellow is None
            and self.offset is None
        )


@dataclass(frozen=True)
class DemandConfig:
    """Traffic demand at density 1; ``tpsim generate --density X`` multiplies every rate by X.

    Vehicles and bicycles enter at fringe edges and leave at fringe edges of another road
    (or follow ``od``); arrivals are Poisson (SUMO ``period="exp(rate)"``).
    """

    vehicles_per_hour: PerHour = 600.0  # [veh/h] motor vehicles over all origin-destination pairs
    bus_share: Share = 0.03  # of motor vehicles
    truck_share: Share = 0.05  # of motor vehicles
    bicycles_per_hour: PerHour = 150.0  # [bic/h]
    pedestrians_crossing_per_hour: PerHour = 200.0  # [ped/h] walking from one road to another
    pedestrians_along_per_hour: PerHour = 100.0  # [ped/h] walking along one road's sidewalk
    # [[from_edge, to_edge, weight], ...] for vehicles and bicycles; empty: every fringe pair
    od: list[tuple[str, str, Weight]] = field(default_factory=list)
    # [[from_edge, to_edge, weight], ...] for crossing pedestrians; empty: every fringe pair
    pedestrian_od: list[tuple[str, str, Weight]] = field(default_factory=list)
    max_od_pairs: Annotated[int, Range(1, 10_000)] = (
        60  # automatic OD pairs kept per class (a random subset)
    )

    def check(self, source: str) -> None:
        rates = (
            "vehicles_per_hour",
            "bicycles_per_hour",
            "pedestrians_crossing_per_hour",
            "pedestrians_along_per_hour",
        )
        for name in rates:
            if getattr(self, name) < 0:
                raise TpsimError(f"{source}: demand.{name} must be >= 0, not {getattr(self, name)}")
        if not (
            0 <= self.bus_share and 0 <= self.truck_share and self.bus_share + self.truck_share <= 1
        ):
            raise TpsimError(
                f"{source}: demand.bus_share and truck_share must be in [0, 1] and sum to <= 1"
            )
        for key in ("od", "pedestrian_od"):
            for i, (_, _, w) in enumerate(getattr(self, key)):
                if w <= 0:
                    raise TpsimError(
                        f"{source}: demand.{key}[{i}]: weight must be positive, not {w}"
                    )
        if self.max_od_pairs < 1:
            raise TpsimError(f"{source}: demand.max_od_pairs must be >= 1")


def default_vtypes() -> dict[str, VTypeConfig]:
    """Box sizes near the real data's medians; speed factors tuned on the crossroad (see
    results/)."""
    return {
        "car": VTypeConfig(
            length=4.6, width=1.8, height=1.5, speed_factor=0.9, speed_dev=0.15, sigma=0.5
        ),
        "bus": VTypeConfig(length=12.0, width=2.5, height=3.2, speed_factor=0.8, speed_dev=0.1),
        "truck": VTypeConfig(length=8.0, width=2.4, height=3.0, speed_factor=0.8, speed_dev=0.1),
        "bicycle": VTypeConfig(
            length=1.7,
            width=0.65,
            height=1.7,
            max_speed=6.0,
            speed_factor=0.75,
            speed_dev=0.2,
            lat_alignment="arbitrary",
        ),
        "pedestrian": VTypeConfig(
            length=0.4, width=0.5, height=1.7, max_speed=1.6, speed_factor=0.85, speed_dev=0.2
        ),
    }


@dataclass(frozen=True)
class SumoScenario:
    """A SUMO scenario: network, timing, demand, vehicle types and model settings."""

    network: str = (
        "crossroad"  # name in sumo_nets/ or a .net.xml path (relative to the scenario file)
    )
    description: str = ""
    duration: Annotated[float, Range(0, 86_400, lo_open=True)] = (
        600.0  # [s] logged after the warm-up
    )
    warmup: Seconds = 120.0  # [s] simulated before logging starts, so the network fills up
    step_length: Annotated[float, Range(0, 0.5, lo_open=True)] = (
        0.1  # [s] SUMO step; divides FRAME_DT
    )
    seed: Annotated[int, Range(0, 2**31 - 1)] = 0  # SUMO --seed and tpsim's own demand sampling
    lateral_resolution: Annotated[float, Range(0, 10)] = (
        0.8  # [m] sublane width (bicycles beside cars); 0 disables
    )
    pedestrian_model: str = (
        "striping"  # SUMO --pedestrian.model: striping | nonInteracting | jupedsim
    )
    collision_action: str = "warn"  # SUMO --collision.action: none | warn | teleport | remove
    time_to_teleport: Annotated[float, Range(-1, 86_400)] = (
        120.0  # [s] SUMO --time-to-teleport; < 0 never
    )
    # a sensor's view like the real data's recording car: log only agents within log_radius
    # [m] of log_centre [m]; 0 logs the whole network
    log_radius: Annotated[float, Range(0, 1e5)] = 0.0
    log_centre: tuple[Annotated[float, Range(-1e7, 1e7)], Annotated[float, Range(-1e7, 1e7)]] = (
        0.0,
        0.0,
    )
    random_demand: bool = (
        False  # ignore od lists; pick random fringe pairs for every permitted class
    )
    # SUMO's driverstate device (perception errors of headway and speeds that grow as awareness
    # falls): share of vehicles that carry one, and their awareness (1 = no error); 0 = no device
    driverstate_probability: Share = 0.0
    driverstate_awareness: Annotated[float, Range(0.1, 1)] = 1.0
    # SUMO --pedestrian.striping.dawdling: random slow-downs of striping pedestrians, 0..1
    striping_dawdling: Share | None = None
    signals: SignalConfig = field(default_factory=SignalConfig)
    # [rad, s] walkers drift off the line SUMO walks them along (tpsim.simulators.wander, as
    # highway-env's): std of the deviation of their direction and its correlation time; applied
    # to the logged paths (SUMO's pedestrian models have no such drift, and vehicles do not see
    # it); 0 rad logs SUMO's paths as they are
    pedestrian_wander: tuple[Annotated[float, Range(0, 1.5)], Annotated[float, Range(0.1, 60)]] = (
        0.0,
        2.0,
    )
    # [share, s] walkers who stand a while on their way (SUMO's own stop stage of a person's plan,
    # at a random point of their first edge): the share of every walk, and the mean of the
    # (exponential) standing time; 0 walks on without stopping
    pedestrian_pause: tuple[Share, Annotated[float, Range(1, 600)]] = (0.0, 20.0)
    demand: DemandConfig = field(default_factory=DemandConfig)
    vtypes: dict[str, VTypeConfig] = field(default_factory=default_vtypes)

    def check(self, source: str) -> None:
        if self.duration <= 0 or self.warmup < 0:
            raise TpsimError(f"{source}: duration must be > 0 and warmup >= 0")
        steps = FRAME_DT / self.step_length if self.step_length > 0 else 0.0
        if self.step_length <= 0 or abs(steps - round(steps)) > 1e-9:
            raise TpsimError(
                f"{source}: step_length must divide {FRAME_DT} s (e.g. 0.1), not {self.step_length}"
            )
        unknown = sorted(set(self.vtypes) - set(CLASSES))
        if unknown:
            raise TpsimError(
                f"{source}: vtypes.{unknown[0]}: unknown key (known: {', '.join(CLASSES)})"
            )
        if self.log_radius < 0:
            raise TpsimError(
                f"{source}: log_radius must be >= 0 (0 logs everything), not {self.log_radius}"
            )
        if self.pedestrian_model not in ("striping", "nonInteracting", "jupedsim"):
            raise TpsimError(
                f"{source}: pedestrian_model must be striping, nonInteracting or jupedsim"
            )
        if self.collision_action not in ("none", "warn", "teleport", "remove"):
            raise TpsimError(f"{source}: collision_action must be none, warn, teleport or remove")

    @property
    def steps_per_frame(self) -> int:
        """SUMO steps between two logged frames (5 at 0.1 s steps and 2 Hz)."""
        return round(FRAME_DT / self.step_length)


def default_config() -> dict[str, Any]:
    """The full default table (what a scenario file overrides)."""
    return to_table(SumoScenario())


def scenario_from_table(table: dict[str, Any], source: str) -> SumoScenario:
    """A ``SumoScenario`` from a scenario file's table (``simulator`` removed).

    ``vtypes`` entries merge key by key with the defaults, so a file can set only
    ``[vtypes.car] speed_factor = 1.1``.
    """
    table = dict(table)
    user_vtypes = table.pop("vtypes", {})
    if not isinstance(user_vtypes, dict):
        raise TpsimError(f"{source}: vtypes: expected a table, found {user_vtypes!r}")
    scen = from_table(SumoScenario, table, source)
    merged = {k: to_table(v) for k, v in default_vtypes().items()}
    for name, sub in user_vtypes.items():
        if name not in merged:
            raise TpsimError(f"{source}: vtypes.{name}: unknown key (known: {', '.join(CLASSES)})")
        if not isinstance(sub, dict):
            raise TpsimError(f"{source}: vtypes.{name}: expected a table, found {sub!r}")
        merged[name] = {**merged[name], **sub}
    vtypes = {k: from_table(VTypeConfig, v, source, f"vtypes.{k}.") for k, v in merged.items()}
    return replace(scen, vtypes=vtypes)
