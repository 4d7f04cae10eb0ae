"""benchmarks/realism.py's own parts on tiny hand-made data: TSTR (train on synthetic, test on
real, beside TP trained on real with the same budget; trained models reused), and the issue's
targets and the markdown computed from a three-level report with the benchmark's cell names."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import torch

from benchmarks import realism
from benchmarks.realism_targets import headline, targets, targets_markdown
from tpsim.format.tracks import Tracks
from tpsim.metrics.evaluation import evaluate_tracks
from tpsim.metrics.realism_report import ReportConfig, Source, realism_report
from tpsim.models.predictors.registry import make_predictor


def _files(seed: int, n: int, noise: float, frames: int = 24, turn: float = 0.1) -> list[Tracks]:
    """``n`` files of ``frames`` frames: 3 agents of each of the types 1, 3 and 4 on wandering
    paths."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        cols: dict[str, list[np.ndarray]] = {
            k: [] for k in ("frame", "object_id", "object_type", "x", "y", "heading")
        }
        for obj in range(9):
            otype = (1, 3, 4)[obj % 3]
            ang = rng.uniform(0, 2 * np.pi) + np.cumsum(rng.normal(0, turn, frames))
            step = {1: 3.0, 3: 0.6, 4: 1.5}[otype] * np.stack([np.cos(ang), np.sin(ang)], 1)
            pos = rng.uniform(0, 40, 2) + np.cumsum(step, 0) + rng.normal(0, noise, (frames, 2))
            for k, v in (
                ("frame", np.arange(frames)),
                ("object_id", np.full(frames, obj + 1)),
                ("object_type", np.full(frames, otype)),
                ("x", pos[:, 0]),
                ("y", pos[:, 1]),
                ("heading", ang),
            ):
                cols[k].append(v)
        c = {k: np.concatenate(v) for k, v in cols.items()}
        n_rows = len(c["frame"])
        out.append(
            Tracks.from_columns(
                **c, length=np.full(n_rows, 2.0), width=np.full(n_rows, 1.0)
            ).sorted()
        )
    return out


BUDGET = {"epochs": 1, "batches": 2, "train_seed": 0}


def test_tstr_trains_on_synthetic_only_scores_on_real_and_reuses_models(tmp_path: Path) -> None:
    torch.set_num_threads(1)
    real_train, real_test = _files(0, 8, 0.05), _files(1, 3, 0.05)
    tp_real, info = realism.trained(
        realism.TP_REAL, "trafficpredict", [real_train], ["real"], BUDGET, tmp_path, "real"
    )
    assert Path(info["run"]).parent == tmp_path / "models"
    synthetic = {
        str(s): (
            [_files(10 + s, 8, 0.0), _files(20 + s, 8, 0.0, turn=0.02)],
            [f"cr_s{s}", f"hw_s{s}"],
        )
        for s in (1, 2)
    }
    t = realism.train_synthetic_test_real(synthetic, tp_real, real_test, BUDGET, tmp_path)
    assert list(t["synthetic"]) == ["1", "2"]
    assert t["cv"] == pytest.approx(
        evaluate_tracks(make_predictor("cv"), real_test, obs=4, pred=6).wsade
    )
    assert t["tp_real"] == pytest.approx(realism._wsade(tp_real, real_test))
    runs = {v["run"] for v in t["synthetic"].values()} | {info["run"]}
    assert len(runs) == 3  # one model per seed, none shared with the real one
    for v in t["synthetic"].values():
        assert math.isfinite(v["wsade"]) and v["wsade"] > 0
        log = json.loads((Path(v["run"]) / "log.json").read_text())
        assert log["epochs_done"] == 1 and [s["path"] for s in log["sources"]] in (
            ["cr_s1", "hw_s1"],
            ["cr_s2", "hw_s2"],
        )
    mtimes = {r: (Path(r) / "best.safetensors").stat().st_mtime_ns for r in runs}
    again = realism.train_synthetic_test_real(synthetic, tp_real, real_test, BUDGET, tmp_path)
    assert again["synthetic"] == t["synthetic"]  # reused, not retrained
    assert {r: (Path(r) / "best.safetensors").stat().st_mtime_ns for r in runs} == mtimes
    md = realism.tstr_markdown(t)
    assert "seeds 1, 2" in md and f"| CV | {t['cv']:.3f} |" in md and "1 epochs x 2 batches" in md


def test_targets_and_markdown_from_a_three_level_report() -> None:
    real_train, real_test = _files(0, 4, 0.05), _files(1, 2, 0.05)
    exact = {s: _files(30 + s, 2, 0.0) for s in (1, 2)}
    observed = {s: _files(30 + s, 2, 0.2) for s in (1, 2)}
    sources = [Source(realism.CEILING, "ceiling", (tuple(real_test),))]
    for scen in realism.SCENARIOS:
        sources += [
            Source(f"{scen}, exact", "synthetic", tuple(tuple(exact[s]) for s in (1, 2))),
            Source(f"{scen}, apollo", "synthetic", tuple(tuple(observed[s]) for s in (1, 2))),
        ]
    # a stand-in for TP trained on real data: the label is what the targets read
    predictors = {
        "cv": make_predictor("cv"),
        "kalman": make_predictor("kalman"),
        realism.TP_REAL: make_predictor("cv-window"),
    }
    report = realism_report(
        real_train,
        "real train",
        sources,
        ReportConfig(classifiers=("gbt",), max_per_side=20),
        predictors,
    )
    tstr = {
        "synthetic": {"1": {"wsade": 1.05}, "2": {"wsade": 1.30}},
        "tp_real": 1.0,
        "cv": 1.1,
        "budget": "b",
    }
    checks = targets(report.doc, tstr, [1, 2], "apollo")
    fam = [c["family"] for c in checks]
    assert (
        fam.count("discriminator") == 6
        and fam.count("profile") == 4
        and fam.count("features") == 20
    )
    (t,) = [c for c in checks if c["family"] == "tstr"]
    assert (
        t["values"] == pytest.approx([0.05, 0.30])
        and t["met"] == [True, False]
        and not t["met_all"]
    )
    for c in checks:
        assert len(c["values"]) == 2 and len(c["met"]) == 2
        assert all(
            m == (x <= 1 + 1e-9)
            for m, x in zip(c["met"], c["miss"], strict=True)
            if math.isfinite(x)
        ), c
    text = targets_markdown(checks, [1, 2], report.doc)
    assert "**tstr**: 0 of 1 hold on all 2 seeds." in text and "**Furthest off**" in text
    doc = {
        "setup": {
            "scenarios": {n: n for n in realism.SCENARIOS},
            "extra": {n: [] for n in realism.SCENARIOS},
            "seeds": [1, 2],
            "duration_s": 48.0,
            "observation": "apollo",
            "observed_label": "apollo",
            "command": "python -m benchmarks.realism",
        },
        "report": report.doc,
        "tstr": tstr,
        "targets": checks,
        "headline": headline(report.doc, tstr, "apollo"),
    }
    md = realism.markdown(doc)
    for part in (
        "## Targets (issue 22)",
        "## Train on synthetic, test on real (TSTR)",
        "### Discriminator",
        "### Models",
        "Command: `python -m benchmarks.realism`",
    ):
        assert part in md, part
    before = realism.markdown(doc, before=doc)
    assert "## Before and after" in before


def test_generated_data_is_keyed_on_the_overlay_a_scenario_names(tmp_path: Path) -> None:
    """A refitted overlay regenerates the cached cells: the key hashes every file a run reads."""
    overlay = tmp_path / "fit.toml"
    overlay.write_text('simulator = "highway-env"\n[idm.car]\ntime_wanted = 1.2\n')
    scenario = tmp_path / "hw.toml"
    scenario.write_text('simulator = "highway-env"\nenv = "intersection"\nbehaviour = "fit.toml"\n')
    first = realism._scenario_fingerprint(str(scenario))
    assert realism._scenario_fingerprint(str(scenario)) == first
    overlay.write_text('simulator = "highway-env"\n[idm.car]\ntime_wanted = 1.3\n')
    second = realism._scenario_fingerprint(str(scenario))
    assert second != first
    other = tmp_path / "other.toml"
    other.write_text('simulator = "highway-env"\n[idm.car]\ntime_wanted = 2.0\n')
    assert realism._scenario_fingerprint(str(scenario), ["--behaviour", str(other)]) != second


def test_the_before_and_after_table_names_each_number_by_its_key() -> None:
    """A --compare file is JSON read back with sorted keys: the before column must still put
    Kalman before TP and the TSTR numbers in the row's order (it once printed them swapped)."""
    from benchmarks.realism_targets import compare_markdown

    after = {
        "headline": {
            "auc": {},
            "profile": {"real test split": {"kalman": 0.99, "TP (real train)": 0.94}},
            "tstr": {"synthetic": 1.5, "tp_real": 1.1, "cv": 1.2},
        }
    }
    before = json.loads(json.dumps(after, sort_keys=True))
    table = compare_markdown(before, after)
    assert "| Kalman / CV, TP / CV: real test split | 0.990 / 0.940 | 0.990 / 0.940 |" in table
    assert "| 1.500 / 1.100 / 1.200 | 1.500 / 1.100 / 1.200 |" in table
