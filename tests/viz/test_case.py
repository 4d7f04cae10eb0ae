from __future__ import annotations

from pathlib import Path

import numpy as np

from tpsim.datasets.windows import cut_windows
from tpsim.format.tracks import Tracks
from tpsim.models.predictors.registry import make_predictor
from tpsim.simulators.sumo.roadmap import sumo_roadmap
from tpsim.simulators.sumo.tools import nets_dir
from tpsim.viz.case import case_figure, draw_window
from tpsim.viz.style import CLASS_COLOURS, pyplot


def test_window_on_the_map(scene: Tracks) -> None:
    from matplotlib.collections import EllipseCollection, PolyCollection
    from matplotlib.colors import to_rgba
    from mpl_toolkits.axes_grid1.anchored_artists import AnchoredSizeBar

    w = cut_windows(scene, 4, 6)[0]
    preds = {m: make_predictor(m).predict(w.scene(), 6) for m in ("cv", "kalman")}
    road = sumo_roadmap(str(nets_dir() / "crossroad.net.xml"))
    fig, ax = pyplot().subplots()
    draw_window(ax, w, [2], preds, road)  # agent index 2: the bicycle
    polys = [
        c
        for c in ax.collections
        if isinstance(c, PolyCollection) and not isinstance(c, EllipseCollection)
    ]
    assert len(polys) == 6 + 1  # one per map area kind, then the agents' boxes
    boxes = polys[-1]
    assert len(boxes.get_paths()) == 3  # every agent present at the last observed frame
    faces = boxes.get_facecolors()[:, :3]
    np.testing.assert_allclose(
        faces[2], to_rgba(CLASS_COLOURS[2])[:3]
    )  # the shown bicycle: class colour
    ell = [c for c in ax.collections if isinstance(c, EllipseCollection)]
    assert (
        len(ell) == 1 and len(ell[0].get_offsets()) == 6
    )  # kalman only (cv has no Gaussian), one per step
    np.testing.assert_allclose(ell[0].get_offsets(), preds["kalman"].gaussian[2, :, :2])
    assert ax.get_aspect() == 1.0
    assert any(isinstance(a, AnchoredSizeBar) for a in ax.artists)
    lo, hi = np.array(ax.get_xlim()), np.array(ax.get_ylim())
    assert hi[0] - lo[0] == hi[1] - lo[1]  # square view
    pyplot().close(fig)


def test_case_figure_is_deterministic(scene: Tracks, tmp_path: Path) -> None:
    w = cut_windows(scene, 4, 6)[0]
    preds = {"kalman": make_predictor("kalman").predict(w.scene(), 6)}
    a = case_figure(w, 2, preds, None, "case", tmp_path / "a.png")
    b = case_figure(w, 2, preds, None, "case", tmp_path / "b.png")
    assert a.read_bytes()[:4] == b"\x89PNG" and a.read_bytes() == b.read_bytes()
