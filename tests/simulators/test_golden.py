"""Golden runs: a short run of each backend, pinned by a committed fixture within a tolerance.

The scenarios (tests/simulators/golden/*.toml) write every behaviour key out, so tuning the shipped
``scenarios/*.toml`` does not move them; only a change of what the simulators do with the same
configuration does (then refresh the fixtures on purpose: ``python -m benchmarks.golden_drift
--refresh``, saying why in the commit). The comparison is within ``TOLERANCE`` and structural (the
same frames, agents and classes), because numpy's transcendental functions differ in the last bits
between CPUs (results/golden_drift.md); on one machine runs are byte-identical, which
``test_resolved_scenario_replays_byte_identical`` checks.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tpsim.format.io import read_tracks
from tpsim.simulators.scenario import generate_scenario

GOLDEN_DIR = Path(__file__).parent / "golden"
GOLDEN = ("crossroad", "hw-intersection")
TOLERANCE = 2e-3  # [m], [rad]: 1 mm of the files' rounding, plus what other CPUs' numpy moves
# A real change of behaviour, one per golden scenario: the comparison must see it.
CHANGED = {
    "crossroad": (
        "speed_factor = 0.69639\nspeed_dev = 0.21286",
        "speed_factor = 0.71639\nspeed_dev = 0.21286",
    ),
    "hw-intersection": ("car = [8.7055, 10.253]", "car = [8.7055, 10.553]"),
}


def _generate(text: str, name: str, tmp_path: Path) -> Path:
    scenario = tmp_path / f"{name}.toml"
    scenario.write_text(text)
    return generate_scenario(scenario, density=1.0, out=tmp_path / "out", progress=False)


def _run_tracks(out: Path):
    files = sorted(out.glob("*_frame.txt"))
    assert len(files) == 1, files
    return read_tracks(files[0])


@pytest.mark.parametrize("name", GOLDEN)
def test_golden_run_matches_its_fixture(name: str, tmp_path: Path) -> None:
    expected = read_tracks(GOLDEN_DIR / f"{name}_0_frame.txt.gz")
    out = _generate((GOLDEN_DIR / f"{name}.toml").read_text(), name, tmp_path)
    actual = _run_tracks(out)
    assert len(expected) > 200 and len(expected.object_ids) >= 5  # not a vacuous pin
    difference = expected.difference(actual, atol=TOLERANCE)
    assert difference is None, f"{name} moved from its golden fixture: {difference}"


@pytest.mark.parametrize("name", GOLDEN)
def test_golden_comparison_sees_a_real_change(name: str, tmp_path: Path) -> None:
    """A test of the test: a small change of one behaviour key fails the comparison, and the
    message names the frame and agent where the runs part."""
    before, after = CHANGED[name]
    text = (GOLDEN_DIR / f"{name}.toml").read_text()
    assert before in text
    actual = _run_tracks(_generate(text.replace(before, after), name, tmp_path))
    expected = read_tracks(GOLDEN_DIR / f"{name}_0_frame.txt.gz")
    difference = expected.difference(actual, atol=TOLERANCE)
    assert difference is not None and difference.startswith("frame ") and "agent " in difference


@pytest.mark.parametrize(("name", "drop_seed"), [("crossroad", False), ("hw-intersection", True)])
def test_resolved_scenario_replays_byte_identical(
    name: str, drop_seed: bool, tmp_path: Path
) -> None:
    """``tpsim generate --scenario <run>/scenario.toml`` reruns the same traffic, byte for byte on
    one machine, at the run's density, and with the seed it drew when none was given."""
    text = (GOLDEN_DIR / f"{name}.toml").read_text()
    if drop_seed:
        text = text.replace("seed = 3\n", "")
    scenario = tmp_path / f"{name}.toml"
    scenario.write_text(text)
    a = generate_scenario(scenario, density=1.5, duration=10.0, out=tmp_path / "a", progress=False)
    b = generate_scenario(a / "scenario.toml", out=tmp_path / "b", progress=False)
    files = sorted(p.name for p in a.glob("*_frame.txt"))
    assert files and files == sorted(p.name for p in b.glob("*_frame.txt"))
    for f in files:
        assert (a / f).read_bytes() == (b / f).read_bytes(), f
    assert (a / "scenario.toml").read_bytes() == (b / "scenario.toml").read_bytes()
    meta_a, meta_b = (json.loads((d / "metadata.json").read_text()) for d in (a, b))
    for key in ("simulator", "seed", "density", "duration_s", "scenario"):
        assert meta_a[key] == meta_b[key], key
    assert meta_b["density"] == 1.5 and meta_b["duration_s"] == 10.0
    assert (meta_b["seed"] == 3) != drop_seed
