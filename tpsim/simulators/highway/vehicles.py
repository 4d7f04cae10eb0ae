"""Cars, trucks, buses and bicycles inside highway-env's road model.

All of them are IDM/MOBIL vehicles (``highway_env.vehicle.behavior.IDMVehicle``) with three
additions shared through ``MixedVehicle``:

- a desired speed of their own that survives highway-env's intersection regulation (which
  resets ``target_speed`` to the lane's speed limit after a vehicle has yielded);
- a lateral offset in the lane (bicycles keep to the right, cars shift left to pass a bicycle
  inside a single lane without touching it);
- yielding to pedestrians: the road (``road.MixedRoadMixin``) knows which crosswalk lanes are
  occupied, and each vehicle caps its IDM acceleration by the IDM term of a stopped virtual obstacle
  just before the first occupied crosswalk on its path.

Coordinates are highway-env's (y down); lateral offsets are positive to the driver's right.
"""

from __future__ import annotations

import copy
from typing import Any

import numpy as np
from highway_env import utils
from highway_env.vehicle.behavior import IDMVehicle

from tpsim.format.tracks import AgentType

# the keys of a scenario's ``idm.<kind>`` table (config.IDM_RANGES) -> the attribute each sets
BEHAVIOUR_KEYS = {
    "comfort_acc_max": "COMFORT_ACC_MAX",
    "comfort_acc_min": "COMFORT_ACC_MIN",
    "time_wanted": "TIME_WANTED",
    "jam_gap": "JAM_GAP",
    "politeness": "POLITENESS",
    "lane_offset": "LANE_OFFSET",
    "accel_noise": "ACCEL_NOISE",
    "accel_noise_tau": "ACCEL_NOISE_TAU",
    "lateral_wander": "LATERAL_WANDER",
    "lateral_wander_tau": "LATERAL_WANDER_TAU",
}


class MixedVehicle(IDMVehicle):
    """An IDM vehicle with a desired speed, a lane offset and pedestrian yielding.

    IDM drives at exactly the speed it wants; people do not. ``ACCEL_NOISE`` [m/s2] adds a
    drifting error to the acceleration (an Ornstein-Uhlenbeck process with correlation time
    ``ACCEL_NOISE_TAU`` [s]; it never moves a stopped vehicle off, and while IDM brakes hard it
    may only add to the braking) and ``LATERAL_WANDER`` [m] one to the lateral target in the lane
    (weaving, time ``LATERAL_WANDER_TAU``). Both are 0 by default; they draw from the vehicle's own
    generator.
    """

    TPSIM_TYPE: int = int(AgentType.SMALL_VEHICLE)
    HEIGHT: float = 1.5  # [m]
    KIND: str = "car"
    DESIRED_SPEED: tuple[float, float] = (8.0, 10.0)  # [m/s] range a new vehicle draws from
    speed: float  # [m/s] highway-env's (declared for the type checker: highway-env ships no types)
    LANE_OFFSET: float = 0.0  # [m] lateral target in its lane, + = right
    CAN_PASS_IN_LANE: bool = True  # may pass a bicycle inside its own lane
    PASS_OFFSET: float = -0.8  # [m] lateral target while passing a bicycle in-lane
    YIELD_TIME_GAP: float = 1.0  # [s] IDM time gap kept to a crosswalk being crossed
    YIELD_STOP_GAP: float = 1.5  # [m] stop this far before the crosswalk edge
    JAM_GAP: float = 5.0  # [m] bumper-to-bumper IDM jam distance
    ACCEL_NOISE: float = 0.0  # [m/s2]
    ACCEL_NOISE_TAU: float = 2.0  # [s]
    LATERAL_WANDER: float = 0.0  # [m]
    LATERAL_WANDER_TAU: float = 4.0  # [s]

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        self.desired_speed = float("inf")
        self.lateral_target = self.LANE_OFFSET
        self._passing: MixedVehicle | None = None
        self._passing_clear = False
        self._noise_rng: np.random.Generator | None = None
        self._accel_error = 0.0  # [m/s2]
        self._lateral_error = 0.0  # [m]
        super().__init__(*args, **kwargs)

    def set_behaviour(self, params: dict[str, float], rng: np.random.Generator) -> None:
        """Set this vehicle's parameters from a scenario's ``idm.<kind>`` table
        (``BEHAVIOUR_KEYS``); the noises, if on, draw from a generator spawned from ``rng`` (no draw
        from ``rng`` itself)."""
        for key, value in params.items():
            setattr(self, BEHAVIOUR_KEYS[key], float(value))
        self.lateral_target = self.LANE_OFFSET
        if self.ACCEL_NOISE > 0 or self.LATERAL_WANDER > 0:
            self._noise_rng = rng.spawn(1)[0]

    # -- desired speed ---------------------------------------------------------------------
    @property
    def target_speed(self) -> float:
        return min(self._target_speed, self.desired_speed)

    @target_speed.setter
    def target_speed(self, value: float) -> None:
        self._target_speed = float(value)

    def set_desired_speed(self, speed: float) -> None:
        """Fix the cruising speed [m/s] (the lane speed limit still caps it)."""
        self.desired_speed = float(speed)
        self._target_speed = max(self._target_speed, float(speed))

    # -- copies ----------------------------------------------------------------------------
    def __deepcopy__(self, memo: dict) -> MixedVehicle:
        # highway-env deep-copies vehicles to predict them (intersection regulation, several
        # times a second per pair); sharing the road and lanes instead of copying the whole
        # road network keeps that cheap and leaves the prediction unchanged.
        new = self.__class__.__new__(self.__class__)
        memo[id(self)] = new
        for k, v in self.__dict__.items():
            setattr(new, k, v if k in ("road", "lane", "_passing") else copy.deepcopy(v, memo))
        return new

    # -- behaviour -------------------------------------------------------------------------
    def act(self, action: dict | str | None = None) -> None:
        """In-lane passing of bicycles, IDM + MOBIL, then yielding to pedestrians."""
        if self.crashed:
            return
        self._update_passing()
        if self._passing is None:
            self.lateral_target += self._lateral_error
        super().act(action)
        if self._accel_error and not (self.speed <= 0.1 and self.action["acceleration"] <= 0):
            # a drifting error on top of IDM; while IDM brakes hard it may only add to the braking
            a = self.action["acceleration"]
            e = self._accel_error if a > -1.0 else min(self._accel_error, 0.0)
            self.action["acceleration"] = float(np.clip(a + e, -self.ACC_MAX, self.ACC_MAX))
        yield_acc = getattr(self.road, "crosswalk_acceleration", None)
        if yield_acc is not None:
            a = yield_acc(self)
            if a is not None:
                self.action["acceleration"] = float(
                    np.clip(min(self.action["acceleration"], a), -self.ACC_MAX, self.ACC_MAX)
                )

    def step(self, dt: float) -> None:
        """highway-env's kinematics, without rolling backwards when IDM brakes at a standstill;
        then the noises (if any) drift by ``dt``."""
        super().step(dt)
        if self.speed < 0:
            self.speed = 0.0
        rng = self._noise_rng
        if rng is not None:
            for attr, sigma, tau in (
                ("_accel_error", self.ACCEL_NOISE, self.ACCEL_NOISE_TAU),
                ("_lateral_error", self.LATERAL_WANDER, self.LATERAL_WANDER_TAU),
            ):
                if sigma > 0:
                    a = float(np.exp(-dt / tau))
                    setattr(
                        self,
                        attr,
                        getattr(self, attr) * a
                        + sigma * np.sqrt(1 - a * a) * float(rng.standard_normal()),
                    )

    def _update_passing(self) -> None:
        """Start, keep or end an in-lane pass of a slower bicycle ahead (single-lane roads only)."""
        self.lateral_target = self.LANE_OFFSET
        self._passing_clear = False
        if not self.CAN_PASS_IN_LANE or len(self.road.network.all_side_lanes(self.lane_index)) != 1:
            self._passing = None
            return
        if self._passing is not None:
            bike = self._passing
            if bike not in self.road.vehicles or self.lane_distance_to(bike) < -(
                self.LENGTH / 2 + bike.LENGTH / 2 + 2.0
            ):
                self._passing = None
        if self._passing is None:
            front, _ = self.road.neighbour_vehicles(self, self.lane_index)
            if (
                isinstance(front, Bicycle)
                and front.lane_index[:2] == self.lane_index[:2]
                and 0 < self.lane_distance_to(front) < 30.0
                # room to finish the pass before the lane ends (turns, junctions)
                and self.lane.length - self.lane.local_coordinates(self.position)[0] > 45.0
            ):
                self._passing = front
        if self._passing is not None:
            self.lateral_target = self.PASS_OFFSET
            # Until the car has actually moved over, the bicycle stays its front vehicle.
            self._passing_clear = _laterally_clear(self, self._passing, margin=0.4)

    def acceleration(
        self, ego_vehicle: Any, front_vehicle: Any = None, rear_vehicle: Any = None
    ) -> float:
        if (
            ego_vehicle is self
            and self._passing is not None
            and front_vehicle is self._passing
            and self._passing_clear
        ):
            front_vehicle = _front_beyond(self, self._passing)
        return super().acceleration(ego_vehicle, front_vehicle, rear_vehicle)

    def desired_gap(
        self, ego_vehicle: Any, front_vehicle: Any = None, projected: bool = True
    ) -> float:
        """IDM's desired centre distance [m], counting both real lengths (highway-env assumes
        every vehicle is 5 m long, which lets a car run into the back of a bus)."""
        ab = -self.COMFORT_ACC_MAX * self.COMFORT_ACC_MIN
        dv = (
            np.dot(ego_vehicle.velocity - front_vehicle.velocity, ego_vehicle.direction)
            if projected
            else ego_vehicle.speed - front_vehicle.speed
        )
        d0 = self.JAM_GAP + (ego_vehicle.LENGTH + front_vehicle.LENGTH) / 2
        return float(
            d0 + ego_vehicle.speed * self.TIME_WANTED + ego_vehicle.speed * dv / (2 * np.sqrt(ab))
        )

    def steering_control(self, target_lane_index: Any) -> float:
        """highway-env's lane-keeping controller, tracking ``lateral_target`` instead of 0."""
        target_lane = self.road.network.get_lane(target_lane_index)
        long, lat = target_lane.local_coordinates(self.position)
        lat -= self.lateral_target
        future_heading = target_lane.heading_at(long + self.speed * self.TAU_PURSUIT)
        lateral_speed_command = -self.KP_LATERAL * lat
        heading_command = np.arcsin(
            np.clip(lateral_speed_command / utils.not_zero(self.speed), -1, 1)
        )
        heading_ref = future_heading + np.clip(heading_command, -np.pi / 4, np.pi / 4)
        heading_rate_command = self.KP_HEADING * utils.wrap_to_pi(heading_ref - self.heading)
        slip_angle = np.arcsin(
            np.clip(self.LENGTH / 2 / utils.not_zero(self.speed) * heading_rate_command, -1, 1)
        )
        # arctan(2 tan(slip)) written as arctan2: at a saturated slip of +-pi/2 the tangent's sign
        # is decided by the last bit of arcsin's result, so a slow car's full lock flipped sides
        # between CPUs (numpy's SIMD paths); the two-argument form keeps the commanded side.
        steering_angle = np.arctan2(2 * np.sin(slip_angle), np.cos(slip_angle))
        return float(np.clip(steering_angle, -self.MAX_STEERING_ANGLE, self.MAX_STEERING_ANGLE))

    def yield_acceleration(self, gap: float) -> float:
        """IDM acceleration [m/s2] towards a stopped obstacle ``gap`` metres ahead of the front
        bumper."""
        v = max(self.speed, 0.0)
        gap = gap - self.YIELD_STOP_GAP
        if gap <= 0.1:
            return -self.ACC_MAX
        ab = -self.COMFORT_ACC_MAX * self.COMFORT_ACC_MIN
        s_star = 0.5 + v * self.YIELD_TIME_GAP + v * v / (2 * np.sqrt(ab))
        v0 = utils.not_zero(min(self.target_speed, self.lane.speed_limit or np.inf))
        return float(
            self.COMFORT_ACC_MAX * (1 - np.power(v / abs(v0), self.DELTA) - (s_star / gap) ** 2)
        )


def _laterally_clear(a: IDMVehicle, b: IDMVehicle, margin: float) -> bool:
    """Whether ``a`` and ``b`` are side by side with at least ``margin`` metres between them."""
    lane = b.lane
    _, lat_a = lane.local_coordinates(a.position)
    _, lat_b = lane.local_coordinates(b.position)
    return abs(lat_a - lat_b) >= (a.WIDTH + b.WIDTH) / 2 + margin


def _front_beyond(vehicle: IDMVehicle, skip: IDMVehicle) -> Any:
    """The nearest object ahead of ``vehicle`` in its lane other than ``skip``."""
    lane = vehicle.lane
    s = lane.local_coordinates(vehicle.position)[0]
    best, best_s = None, None
    for v in vehicle.road.vehicles + vehicle.road.objects:
        if v is vehicle or v is skip:
            continue
        s_v, lat_v = lane.local_coordinates(v.position)
        if not lane.on_lane(v.position, s_v, lat_v, margin=1) or s_v < s:
            continue
        if best_s is None or s_v < best_s:
            best, best_s = v, s_v
    return best


class Car(MixedVehicle):
    """A passenger car (type 1), highway-env's default 5 x 2 m box."""


class HeavyVehicle(MixedVehicle):
    """A long, slow vehicle (type 2): softer acceleration, longer gaps, no in-lane passing."""

    TPSIM_TYPE = int(AgentType.BIG_VEHICLE)
    CAN_PASS_IN_LANE = False
    COMFORT_ACC_MAX = 1.5  # [m/s2]
    COMFORT_ACC_MIN = -4.0  # [m/s2]
    TIME_WANTED = 2.0  # [s]
    POLITENESS = 0.3
    LANE_CHANGE_MIN_ACC_GAIN = 0.4  # [m/s2]


class Truck(HeavyVehicle):
    """A rigid truck, 10 x 2.5 m."""

    KIND = "truck"
    LENGTH = 10.0  # [m]
    WIDTH = 2.5  # [m]
    HEIGHT = 3.6  # [m]
    DESIRED_SPEED = (6.0, 8.0)


class Bus(HeavyVehicle):
    """A city bus, 12 x 2.55 m."""

    KIND = "bus"
    LENGTH = 12.0  # [m]
    WIDTH = 2.55  # [m]
    HEIGHT = 3.2  # [m]
    DESIRED_SPEED = (6.0, 8.0)


class Bicycle(MixedVehicle):
    """A bicycle with its rider (type 4): 1.8 x 0.6 m, 4-6 m/s, riding at the right of its lane."""

    TPSIM_TYPE = int(AgentType.BICYCLE)
    KIND = "bicycle"
    LENGTH = 1.8  # [m]
    WIDTH = 0.6  # [m]
    HEIGHT = 1.7  # [m]
    DESIRED_SPEED = (4.0, 6.0)  # [m/s]
    LANE_OFFSET = 1.2  # [m] to the right of the lane centre (lane width 4 m)
    CAN_PASS_IN_LANE = False
    MAX_SPEED = 10.0  # [m/s]
    ACC_MAX = 2.0  # [m/s2]
    COMFORT_ACC_MAX = 1.0  # [m/s2]
    COMFORT_ACC_MIN = -3.0  # [m/s2]
    JAM_GAP = 2.0  # [m]
    TIME_WANTED = 1.0  # [s]
    POLITENESS = 0.5
    LANE_CHANGE_MIN_ACC_GAIN = 1.5  # [m/s2] bicycles rarely change lane
    LANE_CHANGE_MAX_BRAKING_IMPOSED = 1.0  # [m/s2]
    LANE_CHANGE_DELAY = 2.0  # [s]
    YIELD_STOP_GAP = 1.0  # [m]


VEHICLE_CLASSES: dict[str, type[MixedVehicle]] = {
    "car": Car,
    "truck": Truck,
    "bus": Bus,
    "bicycle": Bicycle,
}
