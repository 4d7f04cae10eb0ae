"""``calibrate`` recovers a known observation model, and ``tpsim calibrate`` on real files."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from tpsim.cli.main import main
from tpsim.format import Tracks
from tpsim.observation import ClassNoise, ObservationConfig, observation_from_spec, observe
from tpsim.observation.calibrate import calibrate

KNOWN = ClassNoise(
    sigma_along=0.12,
    sigma_across=0.06,
    rho=0.7,
    time_jitter=0.02,
    heading_sigma=0.05,
    flip_on=0.05,
    flip_off=0.1,
    size_sigma=0.1,
    miss_rate=0.02,
)


def _clean_files(n_files: int, rng: np.random.Generator) -> list[Tracks]:
    """Files of 60 frames with 40 vehicles on straight lines at 0-12 m/s, random headings."""
    files = []
    for _ in range(n_files):
        f, i = np.meshgrid(np.arange(60), np.arange(1, 41), indexing="ij")
        f, i = f.ravel(), i.ravel()
        speed, head = rng.uniform(0, 12, 41)[i], rng.uniform(-np.pi, np.pi, 41)[i]
        x0, y0 = rng.uniform(-30, 30, 41)[i], rng.uniform(-30, 30, 41)[i]
        d = speed * f * 0.5
        files.append(
            Tracks.from_columns(
                frame=f,
                object_id=i,
                object_type=np.ones(len(f)),
                x=x0 + d * np.cos(head),
                y=y0 + d * np.sin(head),
                z=np.zeros(len(f)),
                length=np.full(len(f), 4.5),
                width=np.full(len(f), 1.9),
                height=np.full(len(f), 1.5),
                heading=head,
            )
        )
    return files


def test_calibrate_recovers_a_known_model():
    rng = np.random.default_rng(0)
    cfg = ObservationConfig(vehicle=KNOWN)
    files = [observe(t, cfg, k) for k, t in enumerate(_clean_files(3, rng))]
    cal = calibrate(files, seed=0, iters=100)
    v = cal.config.vehicle
    assert v.sigma_along == pytest.approx(KNOWN.sigma_along, rel=0.3)
    assert v.sigma_across == pytest.approx(KNOWN.sigma_across, rel=0.3)
    assert v.rho == pytest.approx(KNOWN.rho, abs=0.15)
    assert v.time_jitter == pytest.approx(KNOWN.time_jitter, rel=0.4)
    assert v.flip_on == pytest.approx(KNOWN.flip_on, abs=0.015)
    assert v.flip_off == pytest.approx(KNOWN.flip_off, abs=0.03)
    assert v.size_sigma == pytest.approx(KNOWN.size_sigma, rel=0.2)
    assert v.heading_sigma == pytest.approx(KNOWN.heading_sigma, rel=0.25)
    assert v.miss_rate == pytest.approx(KNOWN.miss_rate, rel=0.3)
    assert cal.config.recorder.mode == "moving" and cal.config.recorder.reid_after >= 2
    # the fitted model, re-applied to the smoothed paths, reproduces the CV one-step errors
    med, p90, n = cal.cv_real["vehicle"]
    refit_med, refit_p90, _ = cal.cv_refit["vehicle"]
    assert (
        n > 3000
        and refit_med == pytest.approx(med, rel=0.15)
        and refit_p90 == pytest.approx(p90, rel=0.2)
    )
    assert cal.cv_smoothed["vehicle"][0] < 0.5 * med  # the smoothing did remove most of the noise
    assert "pedestrian" not in cal.position and cal.config.pedestrian == ClassNoise()


def test_cli_calibrate_on_real_files(
    real_train: Path, tmp_path: Path, capsys: pytest.CaptureFixture
):
    data = tmp_path / "real"
    data.mkdir()
    for f in sorted(real_train.glob("*.txt"))[:4]:
        shutil.copy(f, data / f.name)
    out = tmp_path / "obs.toml"
    assert main(["calibrate", str(data), "--out", str(out), "--iters", "15"]) == 0
    text = out.read_text()
    assert text.startswith("# Observation model fitted by `tpsim calibrate`")
    assert f"# command: tpsim calibrate {data} --split all --out {out}" in text
    cfg = observation_from_spec(f"{out}*2")
    assert cfg.level == 2.0 and cfg.vehicle.sigma_along > 0 and cfg.pedestrian.flip_on > 0
    assert "real median" in capsys.readouterr().out
    assert main(["calibrate", str(tmp_path / "nothing"), "--out", str(tmp_path / "x.toml")]) == 1
    assert (
        "no such file or folder" in capsys.readouterr().err and not (tmp_path / "x.toml").exists()
    )


@pytest.mark.parametrize("rows", [1, 40])
def test_too_little_data_is_said_naming_the_file(
    tmp_path: Path, rows: int, capsys: pytest.CaptureFixture
):
    """Issue 23, 21: a 1-row file said "recorder.range: must be a positive number"."""
    data = tmp_path / "few.txt"
    data.write_text("".join(f"{f} 1 1 {f * 0.5:.3f} 0 0 4 2 1.5 0\n" for f in range(rows)))
    assert main(["calibrate", str(data), "--out", str(tmp_path / "o.toml"), "--iters", "1"]) == 1
    err = capsys.readouterr().err
    assert (
        err.startswith(f"tpsim: error: {data}: too little data to calibrate: {rows} rows ")
        and err.count("\n") == 1
    )
    assert "recorder" not in err and not (tmp_path / "o.toml").exists()
