"""Who caused a collision: nuPlan's collision types and at-fault rule, on two oriented boxes.

nuPlan (``nuplan/planning/metrics/utils/collision_utils.py``) sorts every ego collision into

- ``stopped_ego``: the ego stood still (speed <= ``STOPPED_SPEED``) -- not at fault;
- ``stopped_track``: the other party stood still and the ego drove into it -- at fault;
- ``active_rear``: the other party's centre lies behind the ego (more than 150 degrees from its
  heading), i.e. it ran into the ego from behind -- not at fault;
- ``active_front``: the ego's front edge touches the other party's box -- at fault;
- ``active_lateral``: anything else, a side contact. nuPlan blames the ego for these only while
  it straddles lanes; tpsim's egos never change lanes, so tpsim blames the ego when it moved
  into the other party: along the ego's lateral axis (towards the other) the ego's velocity
  exceeds the other's velocity towards the ego. A car that sideswipes or T-bones a lane-keeping ego
  is at fault.

Inputs are the boxes at contact and the velocities just before it (a crashed simulator
vehicle brakes or bounces, so its velocity after the crash says nothing).
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

import numpy as np

from tpsim.envs.road_users import RoadUsers
from tpsim.format.tracks import category_of

STOPPED_SPEED = 0.05  # [m/s] nuPlan's stopped-speed threshold
BEHIND_ANGLE = np.deg2rad(150.0)  # [rad] nuPlan's is_agent_behind threshold
CONTACT_TOLERANCE = 0.3  # [m] boxes logged up to a sub-step after contact may have separated


class CollisionKind(StrEnum):
    """nuPlan's collision types (values are the names written into result files)."""

    STOPPED_EGO = "stopped_ego"
    STOPPED_TRACK = "stopped_track"
    ACTIVE_FRONT = "active_front"
    ACTIVE_REAR = "active_rear"
    ACTIVE_LATERAL = "active_lateral"


@dataclass(frozen=True)
class Box:
    """An oriented box at contact: centre ``xy`` ``[2]`` [m], ``heading`` [rad, CCW from +x],
    ``length``/``width`` [m], and the ``velocity`` ``[2]`` [m/s] just before contact."""

    xy: np.ndarray
    heading: float
    length: float
    width: float
    velocity: np.ndarray

    @property
    def speed(self) -> float:
        """[m/s]"""
        return float(np.hypot(*self.velocity))

    def axes(self) -> tuple[np.ndarray, np.ndarray]:
        """Unit vectors forward and left ``[2]`` each."""
        c, s = np.cos(self.heading), np.sin(self.heading)
        return np.array([c, s]), np.array([-s, c])


@dataclass(frozen=True)
class Verdict:
    """A collision's ``kind`` and whether the ego is ``at_fault``."""

    kind: CollisionKind
    at_fault: bool


def _segment_hits_box(p: np.ndarray, q: np.ndarray, box: Box, tol: float) -> bool:
    """Whether the segment ``p``-``q`` meets ``box`` grown by ``tol`` on every side (slab
    clipping)."""
    f, left = box.axes()
    d = q - p
    rel = p - box.xy
    t0, t1 = 0.0, 1.0
    for axis, half in ((f, box.length / 2 + tol), (left, box.width / 2 + tol)):
        a, b = float(rel @ axis), float(d @ axis)
        if abs(b) < 1e-12:
            if abs(a) > half:
                return False
            continue
        lo, hi = sorted(((-half - a) / b, (half - a) / b))
        t0, t1 = max(t0, lo), min(t1, hi)
        if t0 > t1:
            return False
    return True


def classify(ego: Box, other: Box, tol: float = CONTACT_TOLERANCE) -> Verdict:
    """nuPlan's collision type of the ego with ``other`` and the ego's fault (see the module
    doc)."""
    if ego.speed <= STOPPED_SPEED:
        return Verdict(CollisionKind.STOPPED_EGO, False)
    if other.speed <= STOPPED_SPEED:
        return Verdict(CollisionKind.STOPPED_TRACK, True)
    f, left = ego.axes()
    to_other = other.xy - ego.xy
    dist = float(np.hypot(*to_other))
    if dist > 1e-9 and np.arccos(np.clip(float(to_other @ f) / dist, -1.0, 1.0)) > BEHIND_ANGLE:
        return Verdict(CollisionKind.ACTIVE_REAR, False)
    nose = ego.xy + f * ego.length / 2
    if _segment_hits_box(nose - left * ego.width / 2, nose + left * ego.width / 2, other, tol):
        return Verdict(CollisionKind.ACTIVE_FRONT, True)
    # a side contact's normal is the ego's lateral axis, towards the other party
    n = left if float(to_other @ left) >= 0 else -left
    ego_closing = float(ego.velocity @ n)
    other_closing = float(-(other.velocity @ n))
    return Verdict(CollisionKind.ACTIVE_LATERAL, ego_closing > other_closing)


def discs(
    xy: np.ndarray, heading: np.ndarray, length: np.ndarray, width: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Three discs per box along its axis: centres ``[N, 3, 2]`` and radius ``[N]`` (half the
    width)."""
    off = np.maximum(length - width, 0.0)[:, None] / 2 * np.array([-1.0, 0.0, 1.0])  # [N, 3]
    d = np.stack([np.cos(heading), np.sin(heading)], axis=1)  # [N, 2]
    return xy[:, None, :] + off[..., None] * d[:, None, :], width / 2


def _other_party(users: RoadUsers, collision_type: int) -> int | None:
    """Row of ``users`` the ego collided with: the nearest box (disc gap) of the reported class."""
    if len(users) == 0:
        return None
    ac, ar = discs(users.xy, users.heading, users.length, users.width)
    ec, er = discs(
        users.ego_xy[None],
        np.array([users.ego_heading]),
        np.array([users.ego_length]),
        np.array([users.ego_width]),
    )
    gap = (
        (np.linalg.norm(ac[:, :, None, :] - ec[0][None, None], axis=-1) - ar[:, None, None] - er[0])
        .reshape(len(users), -1)
        .min(axis=1)
    )
    if collision_type >= 1:
        same = category_of(users.object_type) == category_of(np.array([collision_type]))[0]
        if same.any():
            gap = np.where(same, gap, np.inf)
    return int(np.argmin(gap))


def collision_verdict(
    before: RoadUsers, after: RoadUsers, collision_type: int, accel: float, dt: float
) -> Verdict | None:
    """nuPlan's verdict on the ego's collision logged in ``after`` (boxes at contact), with the
    velocities of ``before`` (one step earlier; the ego's advanced by its commanded ``accel``)."""
    j = _other_party(after, collision_type)
    if j is None:
        return None
    v_ego = max(0.0, before.ego_speed + accel * dt)
    ego = Box(
        after.ego_xy,
        after.ego_heading,
        after.ego_length,
        after.ego_width,
        v_ego * np.array([np.cos(before.ego_heading), np.sin(before.ego_heading)]),
    )
    key = after.keys[j]
    prev = {k: i for i, k in enumerate(before.keys)}.get(key)
    vel = before.velocity[prev] if prev is not None else after.velocity[j]
    other = Box(
        after.xy[j], float(after.heading[j]), float(after.length[j]), float(after.width[j]), vel
    )
    return classify(ego, other)
