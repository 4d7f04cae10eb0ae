"""The one home of tpsim's figure style: class colours, model styles, the Agg backend, PNG
saving."""

from __future__ import annotations

from pathlib import Path
from typing import Any

# Category value -> colour, used by every figure and clip (vehicle, pedestrian, bicycle, other)
CLASS_COLOURS = {0: "tab:blue", 1: "tab:red", 2: "tab:green", 3: "0.6"}
CONTEXT_COLOUR = "0.72"  # other agents' tracks
EGO_COLOUR = "m"  # magenta: no class or model uses it
DPI = 100
_MODEL_STYLES = (
    ("tab:orange", "o", ":"),
    ("tab:purple", "s", "-."),
    ("tab:brown", "^", (0, (1, 1))),
    ("tab:olive", "D", (0, (3, 1, 1, 1))),
    ("tab:cyan", "v", (0, (5, 2))),
)


def model_style(i: int) -> tuple[str, str, Any]:
    """(colour, marker, linestyle) of the i-th model."""
    return _MODEL_STYLES[i % len(_MODEL_STYLES)]


def pyplot() -> Any:
    """``matplotlib.pyplot`` on the Agg backend (files only; never a window)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save_png(fig: Any, path: Path, dpi: int = DPI) -> Path:
    """Write ``fig`` to ``path`` atomically, without a timestamp (same figure, same bytes); closes
    it."""
    from tpsim.format.outputs import atomic_output

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        with atomic_output(
            path, suffix=".png"
        ) as tmp:  # a name of this process: concurrent writers never share one
            fig.savefig(tmp, format="png", dpi=dpi, metadata={"Software": None})
    finally:
        pyplot().close(fig)
    return path
