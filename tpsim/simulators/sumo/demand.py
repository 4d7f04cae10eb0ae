"""Demand for a SUMO scenario: vTypes, vehicle/bicycle flows and pedestrian flows in one route file.

Origin-destination pairs come from the scenario (``demand.od``) or, by default, from the
network with sumolib: every fringe edge where a class can enter, to every fringe edge of
another road where it can leave, kept only when sumolib finds a route for that class.
Arrivals are Poisson flows (``period="exp(rate)"``), so SUMO's ``--seed`` fixes them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any
from xml.sax.saxutils import quoteattr

import numpy as np

from tpsim.errors import TpsimError
from tpsim.simulators.sumo.config import VCLASS, SumoScenario, VTypeConfig
from tpsim.simulators.sumo.signals import write_signals

_VTYPE_ATTRS = (
    ("length", "length"),
    ("width", "width"),
    ("height", "height"),
    ("max_speed", "maxSpeed"),
    ("speed_factor", "speedFactor"),
    ("speed_dev", "speedDev"),
    ("accel", "accel"),
    ("decel", "decel"),
    ("sigma", "sigma"),
    ("tau", "tau"),
    ("min_gap", "minGap"),
    ("car_follow_model", "carFollowModel"),
    ("lane_change_model", "laneChangeModel"),
    ("lat_alignment", "latAlignment"),
    ("lc_sigma", "lcSigma"),
    ("jm_crossing_gap", "jmCrossingGap"),
    ("desired_max_speed", "desiredMaxSpeed"),
    ("sigma_step", "sigmaStep"),
    ("impatience", "impatience"),
    ("jm_timegap_minor", "jmTimegapMinor"),
    ("max_speed_lat", "maxSpeedLat"),
)


PAUSE_FLOWS = (
    4  # flows per walk that stand a while: the quartile midpoints of an exponential duration
)
_PAUSE_STREAM = 0x9A05  # seeds where pausing walkers stand


@dataclass
class DemandInfo:
    """What ``write_demand`` produced: the route file and what each class got."""

    route_file: Path
    od_pairs: dict[str, int] = field(default_factory=dict)  # class -> number of OD pairs used
    skipped: dict[str, str] = field(default_factory=dict)  # class -> why it has no demand
    signals_file: Path | None = None  # the retimed traffic-light programs (sumo.signals), if any


def read_net(path: Path) -> Any:
    """The network as a ``sumolib.net.Net`` (with sidewalk/crossing connections for walking
    routes)."""
    import sumolib

    try:
        return sumolib.net.readNet(str(path), withPedestrianConnections=True, withPrograms=True)
    except Exception as exc:  # sumolib raises whatever its XML parser raises
        raise TpsimError(f"{path}: cannot read SUMO network: {exc}") from None


def _allows(edge: Any, vclass: str) -> bool:
    return any(lane.allows(vclass) for lane in edge.getLanes())


def has_sidewalks(net: Any) -> bool:
    """Whether some lane is reserved for pedestrians (allows them, forbids cars)."""
    return any(
        lane.allows("pedestrian") and not lane.allows("passenger")
        for e in net.getEdges()
        for lane in e.getLanes()
    )


def _no_normal(conns: dict) -> bool:
    # walking areas (ids starting with ':') link sidewalks; they do not make an edge inner
    return not any(not other.getID().startswith(":") for other in conns)


def fringe_edges(net: Any, vclass: str) -> tuple[list[Any], list[Any]]:
    """Edges permitting ``vclass`` where traffic can enter (no incoming road) and leave (no
    outgoing).

    On networks without dead ends (a closed grid) every permitting edge is a candidate.
    """
    edges = [e for e in net.getEdges() if not e.getID().startswith(":") and _allows(e, vclass)]
    sources = [e for e in edges if _no_normal(e.getIncoming())]
    sinks = [e for e in edges if _no_normal(e.getOutgoing())]
    return sources or edges, sinks or edges


def _same_road(a: Any, b: Any) -> bool:
    return a.getID() == b.getID() or (
        a.getFromNode() == b.getToNode() and a.getToNode() == b.getFromNode()
    )


def auto_od_pairs(
    net: Any, vclass: str, max_pairs: int, rng: np.random.Generator
) -> list[tuple[str, str, float]]:
    """Fringe-to-fringe pairs (different roads) with a route for ``vclass``; a random subset
    of at most ``max_pairs`` when there are more; weight 1 each."""
    walk = vclass == "pedestrian"
    sources, sinks = fringe_edges(net, vclass)
    if walk:  # pedestrians walk both ways, so every fringe edge is an origin and a destination
        sources = sinks = sorted(
            {e.getID(): e for e in sources + sinks}.values(), key=lambda e: e.getID()
        )
    pairs = [(a, b) for a in sources for b in sinks if not _same_road(a, b)]
    order = rng.permutation(len(pairs)) if len(pairs) > max_pairs else np.arange(len(pairs))
    out: list[tuple[str, str, float]] = []
    for i in order:
        a, b = pairs[i]
        route, _ = net.getShortestPath(a, b, vClass=vclass, ignoreDirection=walk)
        if route is not None:
            out.append((a.getID(), b.getID(), 1.0))
            if len(out) >= max_pairs:
                break
    return sorted(out)


def sidewalk_lane(net: Any, edge: str) -> str:
    """The id of ``edge``'s first lane reserved for pedestrians (else its first that allows
    them)."""
    lanes = net.getEdge(edge).getLanes()
    walk = [la for la in lanes if la.allows("pedestrian")]
    only = [la for la in walk if not la.allows("passenger")]
    return (only or walk or lanes)[0].getID()


def along_edges(net: Any) -> list[str]:
    """Fringe edges with a sidewalk-like lane, for pedestrians walking along one road."""
    sources, sinks = fringe_edges(net, "pedestrian")
    return sorted({e.getID() for e in sources + sinks})


def vtype_xml(name: str, vt: VTypeConfig, vclass: str | None = None) -> str:
    """One ``<vType>`` element with id ``name``; its SUMO class is ``vclass`` or, by default,
    that of tpsim's class ``name`` (``car`` -> ``passenger``, ...)."""
    vclass = vclass or VCLASS[name]
    attrs = [f'id="{name}"', f'vClass="{vclass}"']
    for key, xml in _VTYPE_ATTRS:
        value = getattr(vt, key)
        if value is None or (
            vclass == "pedestrian" and key in ("car_follow_model", "lane_change_model")
        ):
            continue
        attrs.append(f"{xml}={quoteattr(str(value))}")
    return f"    <vType {' '.join(attrs)}/>"


def pause_span(net: Any, edge: str, scen: SumoScenario) -> tuple[float, float]:
    """Where on ``edge`` (shares of its length) walkers pause: 0.2-0.8 of it, cut to the part
    within ``log_radius`` of ``log_centre`` when the scenario logs only there (a walker who stands
    out of sight adds nothing to the recording); the whole 0.2-0.8 when no part is."""
    if scen.log_radius <= 0:
        return 0.2, 0.8
    from sumolib.geomhelper import positionAtShapeOffset

    e = net.getEdge(edge)
    shares = np.linspace(0.2, 0.8, 61)
    shape = e.getShape()
    xy = np.array([positionAtShapeOffset(shape, float(f) * e.getLength()) for f in shares])
    inside = shares[np.hypot(*(xy - np.asarray(scen.log_centre)).T) <= scen.log_radius]
    return (float(inside.min()), float(inside.max())) if len(inside) else (0.2, 0.8)


def _check_edges(net: Any, od: list[tuple[str, str, float]], where: str) -> None:
    for a, b, _ in od:
        for e in (a, b):
            if not net.hasEdge(e):
                raise TpsimError(f"{where}: edge {e!r} is not in the network")


def write_demand(
    scen: SumoScenario,
    net_path: Path,
    folder: Path,
    *,
    density: float = 1.0,
    source: str = "scenario",
    pedestrians: float = 1.0,
    bicycles: float = 1.0,
    net: Any = None,
    extra_vtypes: dict[str, tuple[str, VTypeConfig]] | None = None,
) -> DemandInfo:
    """Write ``folder/demand.rou.xml`` for ``scen`` on the network ``net_path``.

    Every rate is multiplied by ``density``, the pedestrian and bicycle rates further by
    ``pedestrians`` and ``bicycles``. Flows run from 0 to warm-up + duration. Raises
    ``TpsimError`` when the scenario asks for pedestrians on a network without sidewalks
    (unless ``scen.random_demand``, which then leaves pedestrians out and says so in ``skipped``).
    ``net`` is the network already read (``read_net``); ``extra_vtypes`` adds vTypes beyond
    tpsim's classes (id -> (SUMO vClass, config)), e.g. a gym env's ego.
    """
    net = read_net(net_path) if net is None else net
    rng = np.random.default_rng(scen.seed)
    d = scen.demand
    end = scen.warmup + scen.duration
    info = DemandInfo(route_file=folder / "demand.rou.xml")
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<routes>"]
    lines += [vtype_xml(name, vt) for name, vt in scen.vtypes.items()]
    lines += [vtype_xml(name, vt, vclass) for name, (vclass, vt) in (extra_vtypes or {}).items()]

    share, mean_pause = scen.pedestrian_pause
    pause_rng = np.random.default_rng(
        [scen.seed, _PAUSE_STREAM]
    )  # its own stream: OD sampling is unchanged

    def walker_flows(fid: str, rate: float, walk: str, edge: str, rest: str, attrs: str) -> None:
        """The flow of one walk; with pauses, a share of it split into ``PAUSE_FLOWS`` flows that
        stand on ``edge`` for the quantiles of an exponential duration, then walk on (``rest``)."""
        head = f'    <personFlow id="{fid}" type="pedestrian" begin="0" end="{end:g}"'
        plain = rate * (1 - share)
        if plain > 0:
            lines.append(f'{head} period="exp({plain:.9g})"{attrs}>{walk}</personFlow>')
        if share <= 0:
            return
        lane = sidewalk_lane(net, edge)
        length = net.getEdge(edge).getLength()
        lo, hi = pause_span(net, edge, scen)
        for j in range(PAUSE_FLOWS):
            pos = float(pause_rng.uniform(lo, hi)) * length
            wait = mean_pause * -math.log(1 - (j + 0.5) / PAUSE_FLOWS)
            lines.append(
                f"{head.replace(fid, f'{fid}_p{j}')} "
                f'period="exp({rate * share / PAUSE_FLOWS:.9g})"{attrs}>'
                f'<walk edges="{edge}" arrivalPos="{pos:.2f}"/><stop lane="{lane}" '
                f'endPos="{pos:.2f}" '
                f'duration="{wait:.1f}"/>{rest}</personFlow>'
            )

    def flows(cls: str, per_hour: float, od: list[tuple[str, str, float]]) -> None:
        rate = per_hour * density / 3600.0  # [1/s] over all pairs
        if rate <= 0:
            return
        if not od:
            info.skipped[cls] = "no origin-destination pair with a route for this class"
            return
        info.od_pairs[cls] = len(od)
        total = sum(w for _, _, w in od)
        for i, (a, b, w) in enumerate(od):
            r = rate * w / total
            if cls == "pedestrian":
                walker_flows(
                    f"ped_x{i}",
                    r,
                    f'<walk from="{a}" to="{b}"/>',
                    a,
                    f'<walk from="{a}" to="{b}"/>',
                    "",
                )
            else:
                lines.append(
                    f'    <flow id="{cls}_{i}" type="{cls}" begin="0" end="{end:g}" '
                    f'period="exp({r:.9g})" '
                    f'from="{a}" to="{b}" departLane="best" departSpeed="desired"/>'
                )

    def vehicle_od(vclass: str) -> list[tuple[str, str, float]]:
        if d.od and not scen.random_demand:
            _check_edges(net, d.od, f"{source}: demand.od")
            return [
                p
                for p in d.od
                if net.getShortestPath(net.getEdge(p[0]), net.getEdge(p[1]), vClass=vclass)[0]
            ]
        return auto_od_pairs(net, vclass, d.max_od_pairs, rng)

    motor = d.vehicles_per_hour
    flows("car", motor * (1 - d.bus_share - d.truck_share), vehicle_od("passenger"))
    flows("bus", motor * d.bus_share, vehicle_od("bus"))
    flows("truck", motor * d.truck_share, vehicle_od("truck"))
    flows("bicycle", d.bicycles_per_hour * bicycles, vehicle_od("bicycle"))

    crossing, walking_along = (
        d.pedestrians_crossing_per_hour * pedestrians,
        d.pedestrians_along_per_hour * pedestrians,
    )
    walkers = crossing + walking_along
    if walkers > 0 and not has_sidewalks(net):
        if not scen.random_demand:
            raise TpsimError(
                f"{source}: the scenario asks for pedestrians but network {net_path.name} has no "
                "sidewalks "
                "(lanes reserved for pedestrians); rebuild it with sidewalks (netconvert "
                "--sidewalks.guess "
                "--crossings.guess) or set demand.pedestrians_*_per_hour = 0"
            )
        info.skipped["pedestrian"] = "the network has no sidewalks"
    elif walkers > 0:
        if d.pedestrian_od and not scen.random_demand:
            _check_edges(net, d.pedestrian_od, f"{source}: demand.pedestrian_od")
            ped_od = list(d.pedestrian_od)
        else:
            ped_od = auto_od_pairs(net, "pedestrian", d.max_od_pairs, rng)
        flows("pedestrian", crossing, ped_od)
        along = along_edges(net)
        rate = walking_along * density / 3600.0 / max(len(along), 1)
        for i, e in enumerate(along if rate > 0 else []):
            length = net.getEdge(e).getLength()
            walk = f'<walk edges="{e}" arrivalPos="{max(length - 0.5, 0.0):.2f}"/>'
            walker_flows(f"ped_a{i}", rate, walk, e, walk, ' departPos="0"')
        if along and rate > 0:
            info.od_pairs["pedestrian_along"] = len(along)
    if (
        not info.od_pairs and info.skipped
    ):  # demand was asked for, but the network carries none of it
        reasons = "; ".join(f"{k}: {v}" for k, v in sorted(info.skipped.items()))
        raise TpsimError(
            f"{source}: network {net_path.name} has no route for any class with demand ({reasons})"
        )
    lines.append("</routes>")
    folder.mkdir(parents=True, exist_ok=True)
    info.route_file.write_text("\n".join(lines) + "\n", encoding="utf-8")
    info.signals_file = write_signals(net, scen.signals, folder)
    if not math.isfinite(end):
        raise TpsimError(f"{source}: duration and warmup must be finite")
    return info
