"""``tpsim calibrate --behaviour`` end to end on a tiny real fixture (three real files, a small
SUMO scenario, 2 trials of 30 s): the overlay it writes is one generate accepts, its header names
the command, its output is checked before the search, and bad usage is one line."""

from __future__ import annotations

import shutil
import tomllib
from pathlib import Path

import pytest

from tpsim.cli.main import main
from tpsim.simulators.scenario import resolve_scenario

TINY = """simulator = "sumo"
network = "crossroad"
warmup = 30.0
log_radius = 60.0
"""


@pytest.fixture
def fixture(real_train: Path, tmp_path: Path) -> tuple[Path, Path]:
    real = tmp_path / "real"
    real.mkdir()
    for f in sorted(real_train.glob("*.txt"))[:3]:
        shutil.copy(f, real / f.name)
    scen = tmp_path / "tiny.toml"
    scen.write_text(TINY)
    return real, scen


def test_a_tiny_calibration_writes_an_overlay_generate_accepts(
    fixture: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    real, scen = fixture
    out = tmp_path / "fitted.toml"
    args = [
        "calibrate",
        "--behaviour",
        str(real),
        "--scenario",
        str(scen),
        "--out",
        str(out),
        "--trials",
        "2",
        "--minutes",
        "0.5",
        "--workers",
        "1",
        "--seed",
        "4",
        "--no-progress",
    ]
    assert main(args) == 0
    printed = capsys.readouterr().out
    assert "objective: uncalibrated" in printed and f"wrote {out}" in printed
    text = out.read_text()
    assert text.startswith("# Behaviour overlay for tiny (sumo)")
    assert (
        f"# command: tpsim calibrate --behaviour {real} --split all --scenario {scen} --out {out} "
        "--trials 2 --seed 4" in text
    )
    assert "the uncalibrated behaviour + 2 trials" in text and "check seed 6, not searched" in text
    table = tomllib.loads(text)
    assert (
        table["simulator"] == "sumo"
        and table["scenario"] == "tiny"
        and table["observation"]["preset"] == "apollo"
    )
    fitted = resolve_scenario(scen, duration=10.0, behaviour=out, observation="apollo")
    assert fitted.behaviour == str(out)
    car = fitted.config[0].vtypes["car"]  # the written values reach the scenario the fit was for
    assert (car.sigma, car.tau, car.accel) == tuple(
        table["vtypes"]["car"][k] for k in ("sigma", "tau", "accel")
    )
    assert fitted.observation.vehicle.sigma_along == table["observation"]["vehicle"]["sigma_along"]
    # a second run does not replace it without --overwrite, and says so before any search
    before = out.read_bytes()
    assert main(args) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--overwrite" in err and out.read_bytes() == before


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--scenario", "nosuch"], "nosuch"),
        ([], "--behaviour needs --scenario"),
        (["--scenario", "SCEN", "REAL"], "not both"),
        (["--scenario", "SCEN", "--out", "REALFILE"], "REALFILE"),
        (["--scenario", "SCEN", "--out", "SCEN"], "SCEN"),
    ],
)
def test_bad_usage_is_one_line_before_any_work(
    fixture: tuple[Path, Path],
    tmp_path: Path,
    extra: list[str],
    message: str,
    capsys: pytest.CaptureFixture,
) -> None:
    real, scen = fixture
    real_file = sorted(real.glob("*.txt"))[0]
    names = {"SCEN": str(scen), "REAL": str(real), "REALFILE": str(real_file)}
    extra = [names.get(a, a) for a in extra]
    args = [
        "calibrate",
        "--behaviour",
        str(real),
        "--trials",
        "1",
        "--minutes",
        "0.5",
        "--no-progress",
    ]
    if "--out" not in extra:
        args += ["--out", str(tmp_path / "o.toml")]
    positional = [a for a in extra if a == str(real)]
    code = main(args[:1] + positional + args[1:] + [a for a in extra if a != str(real)])
    err = capsys.readouterr().err
    assert code == 1 and err.startswith("tpsim: error: ") and err.count("\n") == 1
    assert names.get(message, message) in err
    assert not (tmp_path / "o.toml").exists()
    assert real_file.stat().st_size > 0 and scen.read_text() == TINY  # inputs untouched


@pytest.mark.parametrize(
    "flag", [["--minutes", "nan"], ["--minutes", "0.1"], ["--trials", "-1"], ["--workers", "0"]]
)
def test_out_of_range_options_are_usage_errors(
    fixture: tuple[Path, Path], tmp_path: Path, flag: list[str]
) -> None:
    real, scen = fixture
    code = main(
        [
            "calibrate",
            "--behaviour",
            str(real),
            "--scenario",
            str(scen),
            "--out",
            str(tmp_path / "o.toml"),
            *flag,
        ]
    )
    assert code == 2 and not (tmp_path / "o.toml").exists()
