"""``tpsim sweep`` end to end on the real SUMO crossroad: both executors give identical tables."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tpsim.cli.main import main

ARGS = [
    "sweep",
    "--model",
    "cv",
    "--scenario",
    "crossroad",
    "--density",
    "0.5,2",
    "--seeds",
    "1",
    "--duration",
    "30",
    "--no-real",
    "--no-progress",
    "--workers",
    "2",
]


@pytest.fixture(scope="module")
def both(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    root = tmp_path_factory.mktemp("cli-sweep")
    outs = {}
    for executor in ("local", "ray"):
        out = root / executor
        assert main([*ARGS, "--executor", executor, "--out", str(out)]) == 0
        outs[executor] = out
    return outs


def test_local_and_ray_tables_are_identical(both: dict[str, Path]) -> None:
    local, ray = both["local"], both["ray"]
    for name in ("table.csv", "table.json", "details.json"):
        assert (local / name).read_bytes() == (ray / name).read_bytes(), name
    rows = json.loads((local / "table.json").read_text())["rows"]
    assert {(r["scenario"], r["density"], r["seed"]) for r in rows} == {
        ("crossroad", 0.5, 0),
        ("crossroad", 2.0, 0),
    }
    dense = {r["density"]: r["agents_per_frame"] for r in rows}
    assert dense[2.0] > dense[0.5] > 0  # density scales the traffic
    # each executor generated its own cells: generation is deterministic too
    for cell in ("crossroad_d0.5_s0", "crossroad_d2_s0"):
        a = sorted((local / "cells" / cell).glob("*_frame.txt"))
        assert a and [p.read_bytes() for p in a] == [
            (ray / "cells" / cell / p.name).read_bytes() for p in a
        ]


def test_report_plots_and_resolved_config(both: dict[str, Path]) -> None:
    out = both["local"]
    report = (out / "report.md").read_text()
    assert "Produced by `tpsim sweep --model cv --scenario crossroad" in report
    assert (
        "## Headline: moving agents, per cell" in report and "crossroad, density 0.5 → 2" in report
    )
    assert "## Traffic regime per cell" in report and "stopped vehicle frames" in report
    for p in [
        "error_vs_density_ade",
        "error_vs_density_moving_ade",
        "error_vs_horizon",
        "traffic_per_cell",
        "regime_per_cell",
        "overlay_crossroad_d2_s0",
    ]:
        f = out / "plots" / f"{p}.png"
        assert f.stat().st_size > 10_000 and f"](plots/{p}.png)" in report
    assert 'executor = "local"' in (out / "sweep.toml").read_text()


def test_rerun_from_saved_config_reuses_cells(
    both: dict[str, Path], capsys: pytest.CaptureFixture[str]
) -> None:
    out = both["local"]
    before = (out / "table.csv").read_bytes()
    assert main(["sweep", "--config", str(out / "sweep.toml"), "--no-progress"]) == 0
    assert "2 cells (0 generated, 2 cached)" in capsys.readouterr().out
    assert (out / "table.csv").read_bytes() == before


def test_malformed_config_is_a_clear_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text('models = ["cv"\n')
    assert main(["sweep", "--config", str(bad)]) == 1
    err = capsys.readouterr().err
    assert err.startswith(f"tpsim: error: {bad}: invalid TOML") and "Traceback" not in err
    bad.write_text('models = ["cv"]\nscenario = ["crossroad"]\n')
    assert main(["sweep", "--config", str(bad)]) == 1
    assert (
        f"{bad}:2: scenario: unknown key" in capsys.readouterr().err
    )  # the file, its line and the key


def test_unknown_model_is_a_clear_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert (
        main(
            [
                "sweep",
                "--model",
                "cv",
                "--model",
                "magic",
                "--out",
                str(tmp_path / "o"),
                "--no-real",
            ]
        )
        == 1
    )
    assert "tpsim: error: unknown model 'magic'" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()
