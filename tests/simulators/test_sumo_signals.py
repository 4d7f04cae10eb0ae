"""SUMO behaviour keys of issue 22: retimed signals (an additional file SUMO makes active) and the
new vType parameters."""

from __future__ import annotations

from pathlib import Path

import pytest

from tpsim.errors import TpsimError
from tpsim.simulators.sumo.config import scenario_from_table
from tpsim.simulators.sumo.demand import read_net, vtype_xml
from tpsim.simulators.sumo.runner import sumo_command
from tpsim.simulators.sumo.signals import signals_xml, write_signals
from tpsim.simulators.sumo.tools import resolve_network

BASE = {"network": "crossroad", "log_radius": 60.0, "warmup": 60.0}


def _scen(table: dict):  # noqa: ANN202
    return scenario_from_table({**BASE, **table}, "test.toml")


def test_default_timing_writes_nothing_and_loads_nothing(tmp_path: Path) -> None:
    scen = _scen({})
    net = read_net(resolve_network("crossroad", None))
    assert (
        signals_xml(net, scen.signals) is None
        and write_signals(net, scen.signals, tmp_path) is None
    )
    assert "--additional-files" not in sumo_command(
        scen, Path("n"), tmp_path / "r.rou.xml", Path("s")
    )


def test_retimed_programs_scale_greens_and_set_yellows(tmp_path: Path) -> None:
    net = read_net(resolve_network("crossroad", None))
    scen = _scen(
        {
            "signals": {
                "program": "actuated",
                "green_scale": 1.5,
                "yellow": 4.0,
                "min_green": 10.0,
                "max_green": 70.0,
            }
        }
    )
    path = write_signals(net, scen.signals, tmp_path)
    text = path.read_text()
    assert 'type="actuated" programID="tpsim"' in text
    # crossroad: greens of 37 and 5 s (x 1.5), yellows of 3 s (set to 4)
    assert (
        '<phase duration="55.5" state="gGggGGgrrrrrrrgGggGGgrrrrrrrrGrG" minDur="10" maxDur="70"/>'
        in text
    )
    assert (
        '<phase duration="7.5" state="gGggGGgrrrrrrrgGggGGgrrrrrrrrrrr" minDur="7.5" maxDur="70"/>'
        in text
    )
    assert (
        text.count('duration="4"') == 2 and "minDur" not in text.split("yyyy")[0].splitlines()[-1]
    )
    cmd = sumo_command(scen, Path("n"), tmp_path / "r.rou.xml", Path("s"))
    assert cmd[cmd.index("--additional-files") + 1] == str(path)
    static = signals_xml(net, _scen({"signals": {"green_scale": 2.0}}).signals)
    assert 'type="static"' in static and 'duration="74"' in static and "minDur" not in static


@pytest.mark.parametrize(
    ("signals", "key"),
    [
        ({"program": "adaptive"}, "signals.program"),
        ({"min_green": 50.0, "max_green": 20.0}, "signals.min_green"),
        ({"green_scale": 0.0}, "signals.green_scale"),
        ({"yellow": float("inf")}, "signals.yellow"),
    ],
)
def test_bad_signal_keys_are_named(signals: dict, key: str) -> None:
    with pytest.raises(TpsimError, match=key):
        _scen({"signals": signals})


def test_new_vtype_parameters_reach_sumo() -> None:
    scen = _scen(
        {
            "vtypes": {
                "car": {"sigma_step": 1.5, "impatience": 0.3, "jm_timegap_minor": 2.0},
                "bicycle": {"max_speed_lat": 1.8},
            }
        }
    )
    car = vtype_xml("car", scen.vtypes["car"])
    assert 'sigmaStep="1.5"' in car and 'impatience="0.3"' in car and 'jmTimegapMinor="2.0"' in car
    assert 'maxSpeedLat="1.8"' in vtype_xml("bicycle", scen.vtypes["bicycle"])
    assert "sigmaStep" not in vtype_xml("bus", scen.vtypes["bus"])
    with pytest.raises(TpsimError, match="vtypes.car.impatience"):
        _scen({"vtypes": {"car": {"impatience": 2.0}}})


def test_pausing_walkers_stand_with_sumo_stop_stages(tmp_path: Path) -> None:
    from tpsim.simulators.sumo.demand import PAUSE_FLOWS, write_demand

    net_path = resolve_network("crossroad", None)
    plain = write_demand(_scen({}), net_path, tmp_path / "plain").route_file.read_text()
    assert "<stop" not in plain
    text = write_demand(
        _scen({"pedestrian_pause": [0.5, 20.0]}), net_path, tmp_path / "pause"
    ).route_file.read_text()
    stops = [line for line in text.splitlines() if "<stop" in line]
    flows = [line for line in text.splitlines() if "<personFlow" in line]
    assert len(stops) == PAUSE_FLOWS * (
        len(flows) - len(stops)
    )  # each walk: itself, plus its pausing share
    assert all('lane="' in s and 'duration="' in s for s in stops)
    assert text.replace("\n", "") != plain.replace("\n", "")
    with pytest.raises(TpsimError, match="pedestrian_pause"):
        _scen({"pedestrian_pause": [1.5, 20.0]})


_PROBE = """
import json, sys
import libsumo
cmd = json.loads(sys.argv[1])
libsumo.start(cmd)
v, vt = libsumo.vehicle, libsumo.vehicletype
for _ in range(2000):  # until a car is on the network
    libsumo.simulationStep()
    cars = [i for i in v.getIDList() if v.getTypeID(i) == "car"]
    if cars:
        break
car = cars[0]
print(json.dumps({
    "sigma": vt.getImperfection("car"), "tau": vt.getTau("car"), "accel": vt.getAccel("car"),
    "min_gap": vt.getMinGap("car"), "max_speed_lat": vt.getMaxSpeedLat("bicycle"),
    "jm_timegap_minor": float(vt.getParameter("car", "junctionModel.jmTimegapMinor")),
    "lc_sigma": float(v.getParameter(car, "laneChangeModel.lcSigma")),
    "impatience": v.getImpatience(car),
    "programs": [libsumo.trafficlight.getProgram(t) for t in libsumo.trafficlight.getIDList()],
}))
libsumo.close()
"""


def test_behaviour_knobs_reach_the_running_simulation(tmp_path: Path) -> None:
    """What SUMO itself reports (libsumo, in a process of its own) for the knobs an overlay sets."""
    import json
    import subprocess
    import sys

    from tpsim.simulators.sumo.demand import write_demand

    knobs = {
        "sigma": 0.7,
        "tau": 1.3,
        "accel": 2.2,
        "min_gap": 3.1,
        "sigma_step": 1.5,
        "impatience": 0.3,
        "jm_timegap_minor": 2.0,
        "lc_sigma": 0.4,
    }
    scen = _scen(
        {
            "warmup": 10.0,
            "duration": 60.0,
            "lateral_resolution": 0.8,
            "signals": {"program": "actuated"},
            "vtypes": {"car": knobs, "bicycle": {"max_speed_lat": 1.8}},
        }
    )
    net = resolve_network("crossroad", None)
    info = write_demand(scen, net, tmp_path)
    cmd = sumo_command(scen, net, info.route_file, tmp_path / "stats.xml")
    done = subprocess.run(
        [sys.executable, "-c", _PROBE, json.dumps(cmd)], capture_output=True, text=True, timeout=120
    )
    assert done.returncode == 0, done.stderr  # SUMO accepted every attribute (sigmaStep included)
    got = json.loads(done.stdout.strip().splitlines()[-1])
    for key in ("sigma", "tau", "accel", "min_gap", "impatience", "jm_timegap_minor", "lc_sigma"):
        assert got[key] == pytest.approx(knobs[key]), key
    assert got["max_speed_lat"] == pytest.approx(1.8) and got["programs"] == [
        "tpsim"
    ]  # the retimed program runs


def _longest_stands(tracks) -> list[int]:  # noqa: ANN001
    """Per walker, the longest run of frames it stands (moves under 5 cm a frame)."""
    import numpy as np

    out = []
    for oid in np.unique(tracks.object_id[tracks.object_type == 3]):
        m = tracks.object_id == oid
        still = np.hypot(np.diff(tracks.x[m]), np.diff(tracks.y[m])) < 0.05
        best = cur = 0
        for s in still:
            cur = cur + 1 if s else 0
            best = max(best, cur)
        out.append(best)
    return out


def test_pauses_show_in_the_recorded_walker_tracks(tmp_path: Path) -> None:
    """SUMO's stop stages make walkers stand where the tracks are recorded (the whole network here:
    the stops lie on each walk's first edge), beyond the standing at red lights both runs have."""
    from tpsim.calibration.profile import profile
    from tpsim.simulators.base import get_simulator
    from tpsim.simulators.scenario import resolve_scenario

    stands, stop = {}, {}
    for name, pause in (("plain", "[0.0, 20.0]"), ("pausing", "[1.0, 30.0]")):
        path = tmp_path / f"{name}.toml"
        path.write_text(
            'simulator = "sumo"\nnetwork = "crossroad"\nwarmup = 60.0\npedestrian_pause = '
            f"{pause}\n"
        )
        tracks = get_simulator("sumo").record(resolve_scenario(path, duration=120.0, seed=3)).tracks
        stands[name] = _longest_stands(tracks)
        stop[name] = profile([tracks]).stop["pedestrian"]
    long = {
        k: sum(s >= 20 for s in v) / len(v) for k, v in stands.items()
    }  # stood 10 s or more at once
    assert stop["pausing"] > 1.5 * stop["plain"] and long["pausing"] > long["plain"] + 0.1, (
        stop,
        long,
    )
