"""SUMO behaviour options of issue 14: lateral imperfection, driverstate device, striping
dawdling."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tpsim.datasets.realism import feature_samples
from tpsim.errors import TpsimError
from tpsim.format.io import read_folder
from tpsim.simulators.scenario import generate_scenario
from tpsim.simulators.sumo.config import scenario_from_table
from tpsim.simulators.sumo.demand import vtype_xml
from tpsim.simulators.sumo.runner import sumo_command
from tpsim.toml_writer import to_toml

BASE = {"network": "crossroad", "log_radius": 60.0, "warmup": 60.0}


def _command(table: dict) -> list[str]:
    scen = scenario_from_table({**BASE, **table}, "test.toml")
    return sumo_command(scen, Path("n.net.xml"), Path("r.rou.xml"), Path("s.xml"))


def test_options_reach_sumo_only_when_set() -> None:
    plain = _command({})
    assert not any("driverstate" in a or "dawdling" in a for a in plain)
    cmd = _command(
        {"driverstate_probability": 0.5, "driverstate_awareness": 0.4, "striping_dawdling": 0.2}
    )
    i = cmd.index("--device.driverstate.probability")
    assert (
        cmd[i + 1] == "0.5" and cmd[cmd.index("--device.driverstate.initialAwareness") + 1] == "0.4"
    )
    assert cmd[cmd.index("--pedestrian.striping.dawdling") + 1] == "0.2"
    scen = scenario_from_table({**BASE, "vtypes": {"car": {"lc_sigma": 0.6}}}, "test.toml")
    assert 'lcSigma="0.6"' in vtype_xml("car", scen.vtypes["car"])
    assert "lcSigma" not in vtype_xml("bus", scen.vtypes["bus"])


@pytest.mark.parametrize(
    ("table", "key"),
    [
        ({"vtypes": {"car": {"lc_sigma": -0.1}}}, "vtypes.car.lc_sigma"),
        ({"driverstate_probability": 1.5}, "driverstate_probability"),
        ({"driverstate_awareness": 0.0}, "driverstate_awareness"),
        ({"striping_dawdling": float("nan")}, "striping_dawdling"),
    ],
)
def test_bad_values_name_the_key(table: dict, key: str) -> None:
    with pytest.raises(TpsimError, match=key.replace(".", r"\.")):
        scenario_from_table({**BASE, **table}, "test.toml")


def _vehicle_heading_rates(tmp: Path, name: str, extra: dict) -> np.ndarray:
    scenario = tmp / f"{name}.toml"
    scenario.write_text(to_toml({"simulator": "sumo", **BASE, **extra}))
    out = generate_scenario(scenario, duration=60.0, seed=2, out=tmp / name, progress=False)
    return feature_samples(read_folder(out))["heading_rate"]["vehicle"]


def test_lateral_imperfection_makes_vehicles_drift(tmp_path: Path) -> None:
    plain = _vehicle_heading_rates(tmp_path, "plain", {})
    drift = _vehicle_heading_rates(tmp_path, "drift", {"vtypes": {"car": {"lc_sigma": 0.8}}})
    # straight driving is exactly straight without lcSigma; with it, cars weave within the lane
    assert np.median(plain) < 1e-3
    assert np.mean(drift > 0.01) > np.mean(plain > 0.01) + 0.1
