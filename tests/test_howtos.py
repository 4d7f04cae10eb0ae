"""The how-tos followed once: a toy metric and a toy predictor, each registered with one line,
show up in ``tpsim evaluate``'s report (docs/howto/add-metric.md, docs/howto/add-predictor.md)."""

from __future__ import annotations

import inspect
import json
import math
import re
import textwrap
from collections.abc import Mapping
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
import pytest

from tpsim.cli.main import main
from tpsim.datasets.windows import Scene, Window
from tpsim.metrics.base import MAIN_SECTION, Column
from tpsim.metrics.displacement import GROUPS, displacement_errors, group_masks
from tpsim.metrics.registry import METRICS
from tpsim.models.predictors.base import Prediction, Predictor
from tpsim.models.predictors.kinds import PREDICTORS, PredictorSpec
from tpsim.models.predictors.physics import last_positions, velocity

DOCS = Path(__file__).resolve().parents[1] / "docs" / "howto"


class MissRate:
    name: ClassVar[str] = "miss_rate"
    section: ClassVar[str] = MAIN_SECTION
    needs: ClassVar[frozenset[str]] = frozenset({"mean"})

    def __init__(self, pred: int, samples: int = 0) -> None:
        self.missed = dict.fromkeys(GROUPS, 0)
        self.agents = dict.fromkeys(GROUPS, 0)

    def columns(self) -> list[Column]:
        return [Column("miss_rate", "MR@2m")]

    def update(self, window: Window, prediction: Prediction, draws: np.ndarray | None) -> None:
        s = window.scored
        last = displacement_errors(prediction.mean[s], window.future[s])[:, -1]
        for g, sel in group_masks(window.object_type[s]).items():
            self.missed[g] += int((last[sel] > 2.0).sum())
            self.agents[g] += int(sel.sum())

    def compute(self) -> dict[str, dict[str, Any]]:
        return {
            g: {"miss_rate": self.missed[g] / self.agents[g] if self.agents[g] else math.nan}
            for g in GROUPS
        }

    def summary(self, groups: Mapping[str, Mapping[str, Any]]) -> dict[str, Any]:
        return {}

    def lines(self, summary: Mapping[str, Any]) -> list[str]:
        return []


class HalfSpeed(Predictor):
    """Constant velocity at half the last observed speed (a physics toy)."""

    name = "half-cv"

    def predict(self, scene: Scene, pred: int) -> Prediction:
        steps = np.arange(1, pred + 1)[None, :, None] * scene.frame_dt
        return Prediction(
            mean=last_positions(scene)[:, None]
            + 0.5 * velocity(scene, window=False)[:, None] * steps
        )


def _straight(tmp_path: Path) -> Path:
    """A car at 2 m per frame along x, a pedestrian at 0.5 m per frame along y, 12 frames."""
    data = tmp_path / "d.txt"
    data.write_text(
        "".join(
            f"{f} 1 1 {2.0 * f:.3f} 0 0 4 2 1.5 0\n{f} 2 3 0 {0.5 * f:.3f} 0 .5 .5 1.7 0\n"
            for f in range(12)
        )
    )
    return data


def _evaluate(tmp_path: Path, model: str, name: str) -> dict[str, Any]:
    rc = main(
        [
            "evaluate",
            "--model",
            model,
            "--data",
            str(_straight(tmp_path)),
            "--obs",
            "4",
            "--pred",
            "4",
            "--out",
            str(tmp_path / "res"),
            "--name",
            name,
            "--no-progress",
        ]
    )
    assert rc == 0
    result: dict[str, Any] = json.loads((tmp_path / "res" / f"{name}.json").read_text())
    return result


def test_the_metric_howto_gives_a_report_column(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    d = _evaluate(tmp_path, "still", "before")
    assert "miss_rate" not in d["groups"]["total"] and "MR@2m" not in capsys.readouterr().out
    monkeypatch.setitem(METRICS, "miss_rate", MissRate)  # the how-to's one registry line
    d = _evaluate(tmp_path, "still", "still")
    # standing still, the car is 8 m off after 4 frames (a miss), the pedestrian exactly 2 m (not
    # one)
    assert [d["groups"][g]["miss_rate"] for g in GROUPS] == [1.0, 0.0, None, 0.5]
    assert d["groups"]["vehicle"]["ade"] == pytest.approx(5.0)  # the other columns are unchanged
    out = capsys.readouterr().out
    assert "MR@2m" in out and "1.000" in out
    md = (tmp_path / "res" / "still.md").read_text()
    assert "| category | ADE [m] | FDE [m] | ADE [norm] | FDE [norm] | agents | MR@2m |" in md
    assert "| bicycle | - | - | - | - | 0 | - |" in md
    assert _evaluate(tmp_path, "cv", "cv")["groups"]["total"]["miss_rate"] == 0.0
    # a sweep scores it too: the table's extra column (tpsim.sweep.tables.metric_columns)
    from tpsim.format.io import read_tracks
    from tpsim.sweep.evaluation import score_tracks

    scores = score_tracks([read_tracks(tmp_path / "d.txt")], ("still",), 4, 4)["still"]
    mr = scores["columns"]["miss_rate"]
    assert [mr[g] for g in ("vehicle", "pedestrian", "total")] == [1.0, 0.0, 0.5] and math.isnan(
        mr["bicycle"]
    )


def test_the_predictor_howto_makes_a_model_evaluate_takes(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    assert (
        main(
            [
                "evaluate",
                "--model",
                "half-cv",
                "--data",
                str(_straight(tmp_path)),
                "--out",
                str(tmp_path),
            ]
        )
        == 1
    )
    assert "unknown model 'half-cv'" in capsys.readouterr().err
    monkeypatch.setitem(
        PREDICTORS,
        "half-cv",
        PredictorSpec("half the last speed", make=lambda obs, pred: HalfSpeed()),
    )
    d = _evaluate(tmp_path, "half-cv", "half")
    # half the speed: the car falls behind 1, 2, 3, 4 m, the pedestrian 0.25 ... 1 m
    assert d["model"] == "half-cv"
    assert d["groups"]["vehicle"]["ade"] == pytest.approx(2.5) and d["groups"]["vehicle"][
        "fde"
    ] == pytest.approx(4.0)
    assert d["groups"]["pedestrian"]["ade"] == pytest.approx(0.625)
    from tpsim.models.predictors.registry import available_predictors, model_help

    assert "half-cv" in available_predictors() and "half-cv" in model_help()


@pytest.mark.parametrize(
    ("page", "obj"), [("add-metric.md", MissRate), ("add-predictor.md", HalfSpeed)]
)
def test_the_howto_code_is_the_code_tested(page: str, obj: type) -> None:
    """The class the how-to shows is, line for line, the one this test registers."""
    blocks = re.findall(
        r"```python\n(.*?)```", (DOCS / page).read_text(encoding="utf-8"), flags=re.S
    )
    assert textwrap.dedent(inspect.getsource(obj)) in [textwrap.dedent(b) for b in blocks]


def test_the_howtos_name_the_registry_lines() -> None:
    assert '"miss_rate": MissRate,' in (DOCS / "add-metric.md").read_text(encoding="utf-8")
    assert (
        '"half-cv": PredictorSpec("half the last speed", make=lambda obs, pred: HalfSpeed()),'
        in (DOCS / "add-predictor.md").read_text(encoding="utf-8")
    )
