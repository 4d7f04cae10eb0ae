"""Behaviour overlays: strict reading (FILE:LINE errors), merging key by key, the scenario key,
the observation refinement, and byte-identical replays of a run made with an overlay."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tpsim.cli.main import main
from tpsim.config import key_lines, line_of
from tpsim.errors import TpsimError
from tpsim.observation import observation_from_spec
from tpsim.simulators.scenario import generate_scenario, resolve_scenario, scenario_files
from tpsim.sweep.cells import Cell, input_fingerprints

SCENARIO = """simulator = "sumo"
network = "crossroad"
warmup = 20.0
log_radius = 60.0
[vtypes.car]
speed_factor = 0.7
"""

OVERLAY = """# a hand-written overlay
simulator = "sumo"
scenario = "tiny"
striping_dawdling = 0.4
pedestrian_wander = [0.3, 2.0]

[vtypes.car]
sigma = 0.7
sigma_step = 1.0

[vtypes.bicycle]
max_speed = 9.0
lc_sigma = 0.6

[signals]
program = "actuated"
max_green = 40.0

[observation]
preset = "apollo"
[observation.vehicle]
sigma_along = 0.01
"""


def _write(tmp: Path, name: str, text: str) -> Path:
    p = tmp / name
    p.write_text(text)
    return p


def test_key_lines_find_tables_dotted_keys_and_values() -> None:
    lines = key_lines(OVERLAY)
    assert (
        lines["striping_dawdling"] == 4
        and lines["vtypes.car"] == 7
        and lines["vtypes.car.sigma_step"] == 9
    )
    assert lines["observation.vehicle.sigma_along"] == 22
    assert line_of(lines, "vtypes.car.accel") == 7  # not set: the table's line
    assert line_of(lines, "pedestrian_wander[1]") == 5 and line_of(lines, "nope") is None
    assert key_lines('a.b = 1\n[t]\nc = "x = 2"\n')["a.b"] == 1


@pytest.mark.parametrize(
    ("change", "line", "message"),
    [
        ("striping_dawdling = 0.4", 4, r"striping_dawdling: must be in \[0, 1\], not 1.5"),
        ("sigma = 0.7", 8, r"vtypes.car.sigma: must be in \[0, 1\], not 1.5"),
        ("sigma_step = 1.0", 9, r"vtypes.car.sigma_stpe: unknown key"),
        ("max_green = 40.0", 17, r"signals.max_green: must be in \[1, 300\]"),
        ('program = "actuated"', 16, r"signals.program: must be one of network, static, actuated"),
        ('scenario = "tiny"', 3, r"network: not a behaviour key of a sumo scenario"),
        (
            'simulator = "sumo"',
            2,
            r"simulator: this overlay is for 'highway-env', the scenario runs 'sumo'",
        ),
        ("sigma_along = 0.01", 22, r"observation.vehicle.sigma_alng: unknown key"),
    ],
)
def test_bad_overlay_names_file_line_and_key(
    tmp_path: Path, change: str, line: int, message: str
) -> None:
    replacement = {
        "striping_dawdling = 0.4": "striping_dawdling = 1.5",
        "sigma = 0.7": "sigma = 1.5",
        "sigma_step = 1.0": "sigma_stpe = 1.0",
        "max_green = 40.0": "max_green = 1e9",
        'program = "actuated"': 'program = "adaptive"',
        'scenario = "tiny"': 'scenario = "tiny"\nnetwork = "roundabout"',
        'simulator = "sumo"': 'simulator = "highway-env"',
        "sigma_along = 0.01": "sigma_alng = 0.01",
    }[change]
    scen = _write(tmp_path, "tiny.toml", SCENARIO)
    bad = _write(tmp_path, "bad.toml", OVERLAY.replace(change, replacement, 1))
    if change == 'scenario = "tiny"':
        line = 4
    with pytest.raises(TpsimError, match=rf"^{bad}:{line}: (.*){message}"):
        resolve_scenario(scen, behaviour=bad)


def test_overlay_merges_key_by_key_and_the_scenario_key_finds_it(tmp_path: Path) -> None:
    overlay = _write(tmp_path, "mine.toml", OVERLAY)
    text = SCENARIO.replace(
        'network = "crossroad"', 'network = "crossroad"\nbehaviour = "mine.toml"'
    )
    scen = _write(tmp_path, "tiny.toml", text)
    cfg, _ = resolve_scenario(scen).config
    assert (
        cfg.vtypes["car"].speed_factor == 0.7 and cfg.vtypes["car"].sigma == 0.7
    )  # scenario's and overlay's
    assert cfg.vtypes["car"].sigma_step == 1.0 and cfg.vtypes["bicycle"].max_speed == 9.0
    assert cfg.signals.program == "actuated" and cfg.pedestrian_wander == (0.3, 2.0)
    assert resolve_scenario(scen).behaviour == str(overlay)
    bare, _ = resolve_scenario(scen, behaviour="none").config
    assert bare.vtypes["car"].sigma == 0.5 and bare.signals.is_default
    assert {scen.resolve(), overlay.resolve()} <= set(scenario_files(scen))
    cell = Cell(str(scen), 1.0, 0, None)
    before = input_fingerprints(cell)
    overlay.write_text(OVERLAY.replace("sigma = 0.7", "sigma = 0.6"))
    assert input_fingerprints(cell) != before  # sweep caches see the overlay change
    scen.write_text(text.replace("mine.toml", "missing.toml"))
    with pytest.raises(TpsimError, match="no such behaviour overlay"):
        resolve_scenario(scen)
    with pytest.raises(TpsimError, match="unknown behaviour overlay 'nope'"):
        resolve_scenario(scen, behaviour="nope")


def test_observation_is_refined_only_for_the_named_preset(tmp_path: Path) -> None:
    scen = _write(tmp_path, "tiny.toml", SCENARIO)
    overlay = _write(tmp_path, "mine.toml", OVERLAY)
    apollo = observation_from_spec("apollo")
    for spec, level in (("apollo", 1.0), ("apollo*2", 2.0)):
        obs = resolve_scenario(scen, behaviour=overlay, observation=spec).observation
        assert obs.vehicle.sigma_along == 0.01 and obs.level == level and obs.name == spec
        assert obs.pedestrian == apollo.pedestrian and obs.vehicle.rho == apollo.vehicle.rho
    assert resolve_scenario(scen, behaviour=overlay, observation="none").observation.is_identity
    assert resolve_scenario(
        scen, behaviour=overlay
    ).observation.is_identity  # no observation asked for: none
    own = _write(
        tmp_path,
        "own.toml",
        SCENARIO + '[observation]\npreset = "apollo"\n[observation.recorder]\nmode = "none"\n',
    )
    obs = resolve_scenario(own, behaviour=overlay).observation  # the file's own table, refined
    assert obs.vehicle.sigma_along == 0.01 and obs.recorder.mode == "none"


def test_a_run_with_an_overlay_replays_byte_identical(tmp_path: Path) -> None:
    scen = _write(tmp_path, "tiny.toml", SCENARIO)
    overlay = _write(tmp_path, "mine.toml", OVERLAY)
    a = generate_scenario(
        scen,
        duration=20.0,
        seed=4,
        out=tmp_path / "a",
        progress=False,
        behaviour=overlay,
        observation="apollo",
    )
    b = generate_scenario(a / "scenario.toml", out=tmp_path / "b", progress=False)
    plain = generate_scenario(
        scen, duration=20.0, seed=4, out=tmp_path / "plain", progress=False, observation="apollo"
    )
    files = sorted(p.name for p in a.glob("*_frame.txt"))
    assert files and all((a / f).read_bytes() == (b / f).read_bytes() for f in files)
    assert any(
        (a / f).read_bytes() != (plain / f).read_bytes() for f in files
    )  # the overlay did something
    meta = json.loads((a / "metadata.json").read_text())
    assert meta["behaviour"]["file"] == "mine.toml" and len(meta["behaviour"]["sha256"]) == 64
    resolved = (a / "scenario.toml").read_text()
    assert "behaviour overlay mine.toml" in resolved and "sigma_step = 1.0" in resolved
    assert 'program = "actuated"' in resolved and "sigma_along = 0.01" in resolved


def test_cli_refuses_a_bad_overlay_in_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    scen = _write(tmp_path, "tiny.toml", SCENARIO)
    bad = _write(tmp_path, "bad.toml", OVERLAY.replace("sigma = 0.7", "sigma = nan"))
    out = tmp_path / "out"
    code = main(
        [
            "generate",
            "--scenario",
            str(scen),
            "--behaviour",
            str(bad),
            "--out",
            str(out),
            "--no-progress",
        ]
    )
    err = capsys.readouterr().err.strip()
    assert code != 0 and not out.exists()
    assert err.count("\n") == 0 and f"{bad}:8: vtypes.car.sigma: must be a finite number" in err
