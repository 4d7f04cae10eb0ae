"""Non-finite or absurd numbers in a scenario file: one line naming the key, before anything is
simulated."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from tpsim.cli.main import main
from tpsim.simulators.base import get_simulator

ROOT = Path(__file__).resolve().parents[2]

# case -> (scenario file, key as written in the TOML, new value)
CASES = {
    "vehicles_per_hour inf": ("crossroad", "vehicles_per_hour", "inf"),
    "vehicles_per_hour nan": ("crossroad", "vehicles_per_hour", "nan"),
    "vehicles_per_hour 1e9": ("crossroad", "vehicles_per_hour", "1e9"),
    "vehicles_per_hour -5": ("crossroad", "vehicles_per_hour", "-5.0"),
    "vehicles_per_hour a string": ("crossroad", "vehicles_per_hour", '"many"'),
    "bicycles_per_hour inf": ("crossroad", "bicycles_per_hour", "inf"),
    "pedestrians_crossing_per_hour 1e12": ("crossroad", "pedestrians_crossing_per_hour", "1e12"),
    "bus_share nan": ("crossroad", "bus_share", "nan"),
    "duration inf": ("crossroad", "duration", "inf"),
    "duration nan": ("crossroad", "duration", "nan"),
    "duration -1": ("crossroad", "duration", "-1.0"),
    "warmup inf": ("crossroad", "warmup", "inf"),
    "warmup nan": ("crossroad", "warmup", "nan"),
    "step_length inf": ("crossroad", "step_length", "inf"),
    "step_length nan": ("crossroad", "step_length", "nan"),
    "step_length 0": ("crossroad", "step_length", "0.0"),
    "log_radius nan": ("crossroad", "log_radius", "nan"),
    "log_radius inf": ("crossroad", "log_radius", "inf"),
    "lateral_resolution -1": ("crossroad", "lateral_resolution", "-1.0"),
    "lateral_resolution nan": ("crossroad", "lateral_resolution", "nan"),
    "seed -1": ("crossroad", "seed", "-1"),
    "seed 2^40": ("crossroad", "seed", str(2**40)),
    "highway-env duration inf": ("hw-intersection", "duration", "inf"),
    "highway-env spawn_probability nan": ("hw-intersection", "spawn_probability", "nan"),
    "highway-env initial_vehicle_count 1e9": (
        "hw-intersection",
        "initial_vehicle_count",
        "1000000000",
    ),
    "highway-env pedestrians_per_minute inf": ("hw-intersection", "pedestrians_per_minute", "inf"),
    "highway-env bicycles_per_minute 1e9": ("hw-intersection", "bicycles_per_minute", "1e9"),
}


def _scenario(tmp_path: Path, base: str, key: str, value: str) -> Path:
    text = (ROOT / "scenarios" / f"{base}.toml").read_text()
    new, n = re.subn(rf"(?m)^{key}\s*=\s*[^#\n]+", f"{key} = {value} ", text)
    assert n == 1, f"{key} not in {base}.toml"
    path = tmp_path / "bad.toml"
    path.write_text(new)
    return path


def _no_simulation(*args: object, **kwargs: object) -> None:
    raise AssertionError("the simulation started although the scenario is invalid")


@pytest.mark.parametrize("case", list(CASES))
def test_bad_number_in_a_scenario_names_the_key(
    tmp_path: Path, case: str, capsys: pytest.CaptureFixture, monkeypatch: pytest.MonkeyPatch
) -> None:
    for backend in ("sumo", "highway-env"):
        monkeypatch.setattr(get_simulator(backend), "run", _no_simulation)
    base, key, value = CASES[case]
    path = _scenario(tmp_path, base, key, value)
    out = tmp_path / "run"
    assert main(["generate", "--scenario", str(path), "--out", str(out), "--no-progress"]) == 1
    err = capsys.readouterr().err
    assert err.startswith("tpsim: error: ") and err.count("\n") == 1 and "Traceback" not in err, err
    assert key in err and "bad.toml" in err, err
    assert not out.exists()


@pytest.mark.parametrize("flags", [["--density", "100"], ["--density", "50"]])
def test_demand_cap_names_the_key_for_an_allowed_density(
    tmp_path: Path, flags: list[str], capsys: pytest.CaptureFixture, monkeypatch: pytest.MonkeyPatch
) -> None:
    """--density within its range can still ask for more arrivals per second than the cap."""
    monkeypatch.setattr(get_simulator("sumo"), "run", _no_simulation)
    path = _scenario(tmp_path, "crossroad", "vehicles_per_hour", "30000.0")
    assert (
        main(
            [
                "generate",
                "--scenario",
                str(path),
                "--out",
                str(tmp_path / "run"),
                "--no-progress",
                *flags,
            ]
        )
        == 1
    )
    err = capsys.readouterr().err
    assert (
        err.startswith("tpsim: error: ") and "vehicles_per_hour" in err and err.count("\n") == 1
    ), err
