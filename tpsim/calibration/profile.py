"""What behaviour calibration matches: a per-class motion profile and its distance to the real one.

A ``Profile`` holds, per class (vehicle, pedestrian, bicycle), the quantiles ``QUANTILES`` of

- ``speed``: moving speed [m/s] (``tpsim.datasets.realism``),
- ``accel``: |change of velocity| / dt [m/s^2] of frame triples,
- ``heading_rate``: change of the direction of motion of moving agents [rad/s],
- ``sf1`` .. ``sf6``: the structure function, |p(t+k) - 2 p(t) + p(t-k)| [m] at lags k = 1..6
  frames (``tpsim.datasets.structure``): flat in k for sensor noise, growing with k for manoeuvring,

- ``win_speed``, ``win_cv``, ``win_bend``: what the discriminator (``tpsim.datasets.discriminator``)
  sees in an 8-frame motion window: its mean speed [m/s] (standing windows included), and of the
  moving ones (mean above ``MOVING``) the variation of the step speeds (std / mean) and how far
  the path bends off its chord (1 - chord / path length),

``sf_slope``: the log-log slope of the median ``|D2_L|^2`` from lag 1 to lag 6
(``tpsim.datasets.structure.growth``: how manoeuvring grows over the lags, which the per-lag
quantiles weigh no more at lag 6 than at lag 1), and ``stop``: the share of its rows that stand
(``tpsim.datasets.regime.row_speeds`` below 0.5 m/s, the real data's 26 % for vehicles).
``distance`` compares two profiles: per feature the mean absolute difference of log quantiles
(``log(q + EPS)``: a factor, not metres, so that walkers and cars weigh alike), the slope by its
difference in units of ``SLOPE_SCALE``, the stop share in units of ``STOP_SCALE``; per class the
weighted mean over features, and the total the mean over classes.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from tpsim.datasets.discriminator import motion_windows
from tpsim.datasets.realism import feature_samples
from tpsim.datasets.regime import STOPPED_SPEED, row_speeds
from tpsim.datasets.structure import LAGS, d2_samples, growth
from tpsim.format.tracks import FRAME_DT, Tracks, category_of

CLASSES = ("vehicle", "pedestrian", "bicycle")
QUANTILES = (10, 25, 50, 75, 90)
# feature -> (EPS in its unit: below it a difference does not count, weight)
FEATURES: dict[str, tuple[float, float]] = {
    "speed": (0.2, 2.0),  # [m/s]; twice: the predictors' errors scale with it
    "accel": (0.1, 1.0),  # [m/s^2]
    "heading_rate": (0.02, 1.0),  # [rad/s]
    **{f"sf{k}": (0.02, 3.0 / len(LAGS)) for k in LAGS},  # [m]; the six lags weigh 3 together
    "win_speed": (0.2, 1.0),  # [m/s]
    "win_cv": (0.03, 1.0),  # [1]
    "win_bend": (0.003, 1.0),  # [1]
}
WINDOW_FEATURES = ("win_speed", "win_cv", "win_bend")
MOVING = 0.5  # [m/s] a window with a lower mean speed stands: no variation or bend of it
SLOPE_SCALE = 0.5  # a slope 0.5 off counts as much as a feature a factor e off
SLOPE_WEIGHT = 1.0
STOP_SCALE = 0.10  # a stop share 10 points off counts as much as a feature a factor e off
STOP_WEIGHT = 1.0
MISSING = 3.0  # the distance of a feature (or stop share) one side has no sample of
MIN_SAMPLES = 20  # fewer samples than this count as none


@dataclass(frozen=True)
class Profile:
    """Per class: feature -> ``[len(QUANTILES)]`` quantiles (None: too few samples), the stop
    share (NaN: no row) and the number of rows."""

    quantiles: dict[str, dict[str, np.ndarray | None]]
    stop: dict[str, float]
    rows: dict[str, int]

    def median(self, cls: str, feature: str) -> float:
        """The median of one feature (NaN when missing)."""
        q = self.quantiles[cls][feature]
        return float("nan") if q is None else float(q[QUANTILES.index(50)])

    def slope(self, cls: str) -> float:
        """``sf_slope``: log-log slope of the median ``|D2_L|^2`` over ``LAGS`` (NaN: missing)."""
        return growth(LAGS, [self.median(cls, f"sf{k}") ** 2 for k in LAGS])


def window_samples(files: Sequence[Tracks]) -> dict[str, dict[str, np.ndarray]]:
    """``WINDOW_FEATURES`` -> class -> one value per motion window (see the module docstring)."""
    w = motion_windows(files)
    half = w.features.shape[1] // 2
    along, across = w.features[:, :half], w.features[:, half:]
    step = np.hypot(along, across)  # [m] per frame
    mean = step.mean(axis=1) if len(step) else np.zeros(0)
    path = step.sum(axis=1)
    chord = np.hypot(along.sum(axis=1), across.sum(axis=1))
    moving = mean / FRAME_DT > MOVING
    with np.errstate(invalid="ignore", divide="ignore"):
        cv = step.std(axis=1) / mean
        bend = 1.0 - chord / path
    values = {"win_speed": mean / FRAME_DT, "win_cv": cv, "win_bend": np.clip(bend, 0.0, 1.0)}
    out: dict[str, dict[str, np.ndarray]] = {}
    for f, v in values.items():
        keep = np.ones(len(v), dtype=bool) if f == "win_speed" else moving
        out[f] = {cls: v[keep & (w.category == ci)] for ci, cls in enumerate(CLASSES)}
    return out


def profile(tracks_list: Sequence[Tracks]) -> Profile:
    """The profile of several files (each file's ids its own tracks)."""
    files = [t for t in tracks_list if len(t)]
    samples = feature_samples(files)
    sf = d2_samples(files)
    windows = window_samples(files)
    quantiles: dict[str, dict[str, np.ndarray | None]] = {}
    stop: dict[str, float] = {}
    rows: dict[str, int] = {}
    for ci, cls in enumerate(CLASSES):
        per: dict[str, np.ndarray] = {
            f: samples[f][cls] for f in ("speed", "accel", "heading_rate")
        }
        per.update({f"sf{k}": sf[k][cls] for k in LAGS})
        per.update({f: windows[f][cls] for f in WINDOW_FEATURES})
        quantiles[cls] = {
            f: (np.percentile(v, QUANTILES) if len(v) >= MIN_SAMPLES else None)
            for f, v in per.items()
        }
        speeds = [row_speeds(t)[category_of(t.object_type) == ci] for t in files]
        v = np.concatenate(speeds) if speeds else np.zeros(0)
        v = v[np.isfinite(v)]
        stop[cls] = float(np.mean(v < STOPPED_SPEED)) if len(v) >= MIN_SAMPLES else float("nan")
        rows[cls] = int(sum(int((category_of(t.object_type) == ci).sum()) for t in files))
    return Profile(quantiles=quantiles, stop=stop, rows=rows)


def feature_distance(sim: np.ndarray | None, real: np.ndarray | None, eps: float) -> float:
    """Mean |log(q_sim + eps) - log(q_real + eps)| over the quantiles; ``MISSING`` when one is
    None."""
    if sim is None or real is None:
        return MISSING if real is not None else 0.0
    return float(np.mean(np.abs(np.log(sim + eps) - np.log(real + eps))))


def distance(sim: Profile, real: Profile) -> tuple[float, dict[str, dict[str, float]]]:
    """``(total, {class: {feature, "sf_slope" or "stop": distance}})`` of ``sim`` to ``real``
    (see the module docstring)."""
    parts: dict[str, dict[str, float]] = {}
    totals = []
    for cls in CLASSES:
        d = {
            f: feature_distance(sim.quantiles[cls][f], real.quantiles[cls][f], eps)
            for f, (eps, _) in FEATURES.items()
        }
        s, r = sim.slope(cls), real.slope(cls)
        d["sf_slope"] = (
            (MISSING if np.isnan(s) else abs(s - r) / SLOPE_SCALE) if np.isfinite(r) else 0.0
        )
        s, r = sim.stop[cls], real.stop[cls]
        d["stop"] = (MISSING if np.isnan(s) else abs(s - r) / STOP_SCALE) if np.isfinite(r) else 0.0
        weights = {f: w for f, (_, w) in FEATURES.items()}
        weights |= {"sf_slope": SLOPE_WEIGHT, "stop": STOP_WEIGHT}
        totals.append(sum(weights[f] * d[f] for f in d) / sum(weights.values()))
        parts[cls] = d
    return float(np.mean(totals)), parts
