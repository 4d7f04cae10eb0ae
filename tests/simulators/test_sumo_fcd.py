"""Reading SUMO's floating car data (``runner.read_fcd``, ``runner.record_fcd``) on hand-written
files."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from tpsim.simulators.recording import TrackRecorder
from tpsim.simulators.scenario import resolve_scenario
from tpsim.simulators.sumo.runner import fcd_options, read_fcd, record_fcd

HEADER = "timestep_time;vehicle_id;vehicle_x;vehicle_y;vehicle_angle;vehicle_type\n"


class _Types:
    """vType id -> (object_type, length, width, height, front), as runner._TypeTable answers."""

    TABLE = {"car": (1, 4.0, 2.0, 1.5, True), "pedestrian": (3, 0.5, 0.5, 1.7, False)}

    def __call__(self, type_id: str):
        return self.TABLE[type_id]


def test_rows_are_framed_at_the_step_before(tmp_path: Path) -> None:
    scen, _ = resolve_scenario("crossroad", duration=2.0).config
    w = scen.warmup - scen.step_length  # SUMO stamps a step's state with the step's start
    lines = [
        f"{w - 0.5:.3f};car_a;1.0;2.0;90.0;car\n",  # still the warm-up: dropped
        f"{w:.3f};car_b;10.123456789012345;-3.5;0.0;car\n",
        f"{w:.3f};p1;5.0;5.0;180.0;pedestrian\n",
        f"{w + 0.5:.3f};;;;;\n",  # a step without anyone
        f"{w + 1.0:.3f};car_b;11.0;-3.5;0.0;car\n",
        f"{w + 2.0:.3f};car_b;12.0;-3.5;0.0;car\n",
    ]  # past the last frame (duration 2 s: frames 0..3)
    path = tmp_path / "fcd.csv"
    path.write_text(HEADER + "".join(lines))
    frame, ids, kinds, xya = read_fcd(path, scen, 4)
    assert (
        frame.tolist() == [0, 0, 2]
        and ids == ["car_b", "p1", "car_b"]
        and kinds == ["car", "pedestrian", "car"]
    )
    assert xya[0, 0] == 10.123456789012345  # the decimals SUMO wrote, exactly
    assert f"{w:.6f}" in fcd_options(path, scen)


def test_frames_list_vehicles_then_persons_by_id(tmp_path: Path) -> None:
    scen, _ = resolve_scenario("crossroad", duration=2.0).config
    w = scen.warmup - scen.step_length
    rows = [
        ("p9", "pedestrian"),
        ("car_2", "car"),
        ("p10", "pedestrian"),
        ("car_10", "car"),
        ("x", "car"),
        ("x", "pedestrian"),
    ]  # a vehicle and a person may share an id
    path = tmp_path / "fcd.csv"
    path.write_text(
        HEADER + "".join(f"{w:.3f};{i};{k};0.0;90.0;{t}\n" for k, (i, t) in enumerate(rows))
    )
    rec = TrackRecorder()
    record_fcd(rec, path, scen, 4, _Types())
    tracks = rec.tracks()
    order = [("v", "car_10"), ("v", "car_2"), ("v", "x"), ("p", "p10"), ("p", "p9"), ("p", "x")]
    assert [rec.object_id(k) for k in order] == [1, 2, 3, 4, 5, 6]
    assert len(tracks) == 6 and len(np.unique(tracks.object_id)) == 6
    car = tracks.select(
        tracks.object_id == 2
    )  # car_2 at x = 1: moved back half its length along +x
    assert np.isclose(float(car.x[0]), 1.0 - 2.0)
