"""Whole sweeps with a test generator (no simulator): files, tables, findings, resume."""

from __future__ import annotations

import csv
import json
import shutil
from pathlib import Path

import pytest

from tests.sweep.fakes import CALLS_FILE, fail_dense_generate, fake_generate
from tpsim.errors import TpsimError
from tpsim.metrics.strata import STRATA
from tpsim.sweep import resolve_sweep, run_sweep
from tpsim.sweep.tables import COLUMNS


def fake_sweep(out: Path, **kw: object):
    cfg = {
        "models": ["cv", "kalman"],
        "scenarios": ["fakecross"],
        "densities": [0.5, 2],
        "seeds": 1,
        "duration": 40,
        "out": str(out),
        "workers": 1,
        "real_data": False,
        "overlay_windows": 2,
    }
    return resolve_sweep({**cfg, **kw})


@pytest.fixture(scope="module")
def done(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict]:
    out = tmp_path_factory.mktemp("sweep") / "full"
    summary = run_sweep(
        fake_sweep(out, real_data=True, workers=2),
        command="tpsim sweep (test)",
        generate=fake_generate,
        progress=False,
    )
    return out, summary


def test_outputs_exist_and_are_not_empty(done: tuple[Path, dict]) -> None:
    out, summary = done
    assert summary["cells"] == 2 and summary["generated"] == 2
    for name in ("table.csv", "table.json", "details.json", "report.md", "sweep.toml"):
        assert (out / name).stat().st_size > 100, name
    pngs = sorted(p.name for p in (out / "plots").glob("*.png"))
    assert pngs == sorted(
        [
            "error_vs_density_ade.png",
            "error_vs_density_fde.png",
            "error_vs_density_moving_ade.png",
            "error_vs_horizon.png",
            "traffic_per_cell.png",
            "regime_per_cell.png",
            "overlay_fakecross_d2_s0.png",
            "overlay_apollo-test.png",
        ]
    )
    for p in (out / "plots").glob("*.png"):
        assert 10_000 < p.stat().st_size < 300_000, p.name
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_table_is_tidy_and_matches_the_report(done: tuple[Path, dict]) -> None:
    out, _ = done
    rows = list(csv.DictReader((out / "table.csv").open()))
    assert tuple(rows[0]) == COLUMNS
    # 2 cells + real data, 2 models, 7 strata, 4 categories
    per_task = 2 * len(STRATA) * 4
    assert len(rows) == 3 * per_task
    assert [r["scenario"] for r in rows[::per_task]] == ["fakecross", "fakecross", "apollo-test"]
    assert rows[-1]["density"] == "" and rows[-1]["seed"] == ""
    j = json.loads((out / "table.json").read_text())
    assert j["columns"] == list(COLUMNS) and len(j["rows"]) == len(rows)
    every = [r for r in j["rows"] if r["stratum"] == "all"]
    total = [r for r in every if r["category"] == "total"]
    assert all(r["scored_agents"] > 0 and r["ade_m"] > 0 for r in total)
    # the per-category counts add up to the total, and each pair of strata splits all agents
    for t in total:
        same = [
            r
            for r in j["rows"]
            if (r["scenario"], r["density"], r["model"])
            == (t["scenario"], t["density"], t["model"])
        ]
        assert (
            sum(
                r["scored_agents"]
                for r in same
                if r["stratum"] == "all" and r["category"] != "total"
            )
            == t["scored_agents"]
        )
        for a, b in (("moving", "stopped"), ("straight", "turning"), ("interacting", "free")):
            assert (
                sum(
                    r["scored_agents"]
                    for r in same
                    if r["stratum"] in (a, b) and r["category"] == "total"
                )
                == t["scored_agents"]
            )
    assert all(
        isinstance(r["jammed"], bool) and r["stopped_vehicle_share"] is not None for r in j["rows"]
    )
    report = (out / "report.md").read_text()
    assert report.startswith("# Sweep `full`\n\nProduced by `tpsim sweep (test)`")
    dense_cv = next(r for r in total if r["density"] == 2 and r["model"] == "cv")
    assert f"{dense_cv['wsade_m']:.2f} ± " not in report  # one seed: no spread shown
    assert (
        f"| fakecross, density 2 | {dense_cv['agents_per_frame']:.1f} | {dense_cv['wsade_m']:.2f} |"
        in report
    )
    real_cv = next(r for r in total if r["scenario"] == "apollo-test" and r["model"] == "cv")
    assert f"m moving, {real_cv['wsade_m']:.2f} m all" in report
    assert (
        "## Headline: moving agents, per cell" in report
        and "kalman vs cv, moving agents:" in report
    )


def test_interrupted_sweep_resumes(tmp_path: Path, done: tuple[Path, dict]) -> None:
    out = tmp_path / "resume"
    with pytest.raises(RuntimeError, match="simulated crash while generating fakecross_d2_s0"):
        run_sweep(fake_sweep(out), generate=fail_dense_generate, progress=False)
    assert sorted(p.name for p in (out / "cells").iterdir()) == ["fakecross_d0.5_s0"]
    assert not (out / "table.csv").exists()
    summary = run_sweep(fake_sweep(out), generate=fake_generate, progress=False)
    assert (summary["reused"], summary["generated"]) == (1, 1)
    assert (out / CALLS_FILE).read_text().split() == ["fakecross_d0.5_s0", "fakecross_d2_s0"]
    # a killed run: the dense cell is gone, its half-written temporary folder is left behind
    shutil.rmtree(out / "cells" / "fakecross_d2_s0")
    partial = out / "cells" / ".fakecross_d2_s0.x1y2.partial" / "fakecross_d2_s0"
    partial.mkdir(parents=True)
    (partial / "fakecross_0_frame.txt").write_text("0 1 1 0.0")
    summary = run_sweep(fake_sweep(out), generate=fake_generate, progress=False)
    assert (summary["reused"], summary["generated"]) == (1, 1)
    assert sorted(p.name for p in (out / "cells").iterdir()) == [
        "fakecross_d0.5_s0",
        "fakecross_d2_s0",
    ]
    # same tables as the uninterrupted sweep (its real-data rows aside)
    full = [
        ln for ln in (done[0] / "table.csv").read_text().splitlines() if not ln.startswith("apollo")
    ]
    assert (out / "table.csv").read_text().splitlines() == full


def test_unknown_model_fails_before_any_cell(tmp_path: Path) -> None:
    with pytest.raises(TpsimError, match="unknown model 'nope'"):
        run_sweep(
            fake_sweep(tmp_path / "o", models=["cv", "nope"]),
            generate=fake_generate,
            progress=False,
        )
    assert not (tmp_path / "o").exists()


def test_unknown_scenario_fails_before_any_cell(tmp_path: Path) -> None:
    with pytest.raises(TpsimError, match="unknown scenario 'atlantis'"):
        run_sweep(fake_sweep(tmp_path / "o", scenarios=["atlantis"]), progress=False)
    assert not (tmp_path / "o").exists()


def test_pedestrian_and_bicycle_axes_make_their_own_cells(tmp_path: Path) -> None:
    out = tmp_path / "axes"
    sweep = fake_sweep(
        out, densities=[1], pedestrians=[2], bicycles="0,1", models=["cv"], overlay_windows=0
    )
    summary = run_sweep(sweep, generate=fake_generate, progress=False)
    names = sorted(p.name for p in (out / "cells").iterdir())
    assert summary["cells"] == 2 and names == ["fakecross_d1_p2_b0_s0", "fakecross_d1_p2_s0"]
    rows = json.loads((out / "table.json").read_text())["rows"]
    bic = {
        (r["pedestrians"], r["bicycles"]): r["scored_agents"]
        for r in rows
        if r["category"] == "bicycle" and r["stratum"] == "all"
    }
    assert bic[(2.0, 0.0)] == 0 and bic[(2.0, 1.0)] > 0
    report = (out / "report.md").read_text()
    assert "fakecross, density 1, ped x2, bic x0" in report
    # the multipliers are part of the cache key: a rerun reuses every cell, a new value makes a new
    # one
    again = run_sweep(sweep, generate=fake_generate, progress=False)
    assert (again["reused"], again["generated"]) == (2, 0)


def test_observed_cells_measure_their_regime_on_the_ground_truth(tmp_path: Path) -> None:
    from tests.sweep.fakes import fake_tracks, observed_generate
    from tpsim.datasets.regime import traffic_regime

    out = tmp_path / "observed"
    run_sweep(
        fake_sweep(out, densities=[2], models=["cv"], overlay_windows=0),
        generate=observed_generate,
        progress=False,
    )
    (det,) = json.loads((out / "details.json").read_text())
    assert det["regime"]["measured_on"] == "ground truth"
    truth = traffic_regime([fake_tracks(2.0, 0, 40.0)])
    assert det["regime"]["vehicle_moving_speed_median"] == pytest.approx(
        truth.vehicle_moving_speed_median, abs=1e-4
    )
    assert "measured on its ground truth" in (out / "report.md").read_text()


def _snapshot(out: Path) -> dict[str, bytes]:
    return {
        p.relative_to(out).as_posix(): p.read_bytes() for p in sorted(out.rglob("*")) if p.is_file()
    }


@pytest.mark.parametrize(
    "where", ["tpsim.sweep.report.markdown", "tpsim.sweep.plots.traffic_per_cell"]
)
def test_an_interrupted_rerun_leaves_the_previous_results_whole(
    tmp_path: Path, where: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    import importlib

    out = tmp_path / "sw"
    run_sweep(fake_sweep(out, overlay_windows=0), generate=fake_generate, progress=False)
    before = _snapshot(out)
    module, name = where.rsplit(".", 1)

    def interrupted(*args: object, **kwargs: object) -> None:
        raise KeyboardInterrupt

    monkeypatch.setattr(importlib.import_module(module), name, interrupted)
    with pytest.raises(
        KeyboardInterrupt
    ):  # a rerun with another model set: every table would change
        run_sweep(
            fake_sweep(out, models=["cv"], overlay_windows=0),
            generate=fake_generate,
            progress=False,
        )
    assert _snapshot(out) == before  # the old report, tables and every old plot, nothing new
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sw"]  # no staging folder left beside it
    monkeypatch.undo()
    summary = run_sweep(
        fake_sweep(out, models=["cv"], overlay_windows=0), generate=fake_generate, progress=False
    )
    assert summary["reused"] == 2 and "kalman" not in (out / "table.csv").read_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sw"]


def test_a_second_sweep_into_the_same_folder_is_refused(tmp_path: Path) -> None:
    from tpsim.format.outputs import exclusive

    out = tmp_path / "sw"
    out.mkdir()
    with (
        exclusive(out, "sweep"),
        pytest.raises(TpsimError, match="another tpsim sweep is writing into this folder"),
    ):
        run_sweep(fake_sweep(out), generate=fake_generate, progress=False)
    assert list(out.iterdir()) == []


def test_a_foreign_folder_is_refused_before_any_cell(tmp_path: Path) -> None:
    out = tmp_path / "thesis"
    out.mkdir()
    (out / "thesis.tex").write_text("precious")
    with pytest.raises(
        TpsimError, match=r"not an output folder tpsim wrote \(no sweep.toml or cells/\)"
    ):
        run_sweep(fake_sweep(out), generate=fake_generate, progress=False)
    assert [p.name for p in out.iterdir()] == ["thesis.tex"]


def test_two_scenario_files_of_one_name_are_refused(tmp_path: Path) -> None:
    sweep = fake_sweep(tmp_path / "o", scenarios=["a/fakecross.toml", "b/fakecross.toml"])
    with pytest.raises(TpsimError, match="have the same name 'fakecross'"):
        run_sweep(sweep, generate=fake_generate, progress=False)
    assert not (tmp_path / "o").exists()
