"""Read every vehicle and person of the running libsumo simulation at once: one reader for the
recorder (``runner.simulate``) and the ego env (``tpsim.envs.sumo_ego``).

The state is read in bulk with variable subscriptions (position, angle, type, optionally speed)
and ``getAllSubscriptionResults``; subscriptions are made once per agent, when a read first
sees it (SUMO drops a subscription when its agent leaves). Positions come back as box centres
and headings in tpsim's convention (``convert.sumo_to_centre``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from tpsim.simulators.sumo.convert import object_type_of_vclass, sumo_to_centre

INVALID = -1e9  # SUMO reports INVALID_DOUBLE_VALUE (-2^30) for agents off the network (teleporting)


class TypeTable:
    """Per vType id: (object_type, length, width, height, reported-at-front), looked up once."""

    def __init__(self, ls: Any) -> None:
        self._ls = ls
        self._cache: dict[str, tuple[int, float, float, float, bool]] = {}

    def __call__(self, type_id: str) -> tuple[int, float, float, float, bool]:
        row = self._cache.get(type_id)
        if row is None:
            vt = self._ls.vehicletype
            vclass = vt.getVehicleClass(type_id)
            row = (
                object_type_of_vclass(vclass),
                vt.getLength(type_id),
                vt.getWidth(type_id),
                vt.getHeight(type_id),
                vclass != "pedestrian",
            )
            self._cache[type_id] = row
        return row


@dataclass(frozen=True, eq=False)
class Frame:
    """Every agent on the network now (``N``): SUMO ids, ``person`` flags, AgentType values,
    box centres ``x``, ``y`` [m], ``heading`` [rad], box ``length``/``width``/``height`` [m] and
    ``speed`` [m/s] (zeros unless the reader reads speeds). Vehicles first, then persons."""

    ids: list[str]
    person: np.ndarray
    object_type: np.ndarray
    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    length: np.ndarray
    width: np.ndarray
    height: np.ndarray
    speed: np.ndarray

    def __len__(self) -> int:
        return len(self.ids)

    def select(self, keep: np.ndarray) -> Frame:
        """The agents where ``keep`` (bool ``[N]``) holds."""
        idx = np.flatnonzero(keep)
        return Frame([self.ids[i] for i in idx], *(getattr(self, f)[idx] for f in _ARRAYS))


_ARRAYS = ("person", "object_type", "x", "y", "heading", "length", "width", "height", "speed")


class FrameReader:
    """Bulk reads of the running libsumo simulation ``ls`` (make one per started simulation)."""

    def __init__(self, ls: Any, speed: bool = False) -> None:
        self._ls = ls
        c = ls.constants
        self._c = c
        self._speed = speed
        self.variables = (
            c.VAR_POSITION,
            c.VAR_ANGLE,
            c.VAR_TYPE,
            *((c.VAR_SPEED,) if speed else ()),
        )
        self.types = TypeTable(ls)
        self._seen: tuple[set[str], set[str]] = (set(), set())

    def forget(self) -> None:
        """Subscribe everyone again at the next read (after a state was loaded)."""
        self._seen = (set(), set())

    def read(self) -> Frame:
        """Every vehicle and person now (agents off the network, teleporting, left out)."""
        ls, c = self._ls, self._c
        rows: list[tuple[float, ...]] = []
        ids: list[str] = []
        for person, domain in enumerate((ls.vehicle, ls.person)):
            seen = self._seen[person]
            for aid in domain.getIDList():
                if aid not in seen:
                    seen.add(aid)
                    domain.subscribe(aid, self.variables)
            for key, r in domain.getAllSubscriptionResults().items():
                x, y = r[c.VAR_POSITION]
                if x < INVALID:
                    continue
                otype, length, width, height, front = self.types(r[c.VAR_TYPE])
                ids.append(key)
                rows.append(
                    (
                        person,
                        otype,
                        x,
                        y,
                        r[c.VAR_ANGLE],
                        length,
                        width,
                        height,
                        front,
                        r[c.VAR_SPEED] if self._speed else 0.0,
                    )
                )
        a = np.array(rows, dtype=np.float64).reshape(-1, 10)
        cx, cy, heading = sumo_to_centre(a[:, 2], a[:, 3], a[:, 4], a[:, 5], a[:, 8])
        return Frame(
            ids,
            a[:, 0].astype(bool),
            a[:, 1].astype(np.int64),
            cx,
            cy,
            heading,
            a[:, 5],
            a[:, 6],
            a[:, 7],
            a[:, 9],
        )
