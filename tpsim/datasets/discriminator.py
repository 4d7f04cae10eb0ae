"""A classifier two-sample test: can a classifier tell one agent's motion in two data sets apart?

Per class (vehicle, pedestrian, bicycle) the sample is the set of *motion windows*: ``WINDOW`` (8)
consecutive frames of one object, described by its 7 steps rotated so that the window's chord
(last position minus first) points along +x: no position, no absolute direction, and (variant
``motion``) no box size or heading. Variant ``motion+box`` adds the box length and width of each
frame and the heading of each frame relative to the chord (cos, sin), so that artefacts of those
show too.

Protocol (seeded, deterministic): the same number of windows from each side (the smaller side's
count, at most ``max_per_side``, drawn without replacement), labelled 0 (reference) and 1
(candidate); 5-fold cross-validated ROC AUC of a classifier, with folds grouped by track
(``StratifiedGroupKFold``): overlapping windows of one track never sit on both sides of a split,
else the classifier could recognise a track it was trained on and tell two samples of one
distribution apart. AUC 0.5: the classifier cannot tell them apart; 1: it always can.

Classifiers: ``mlp`` (scikit-learn's ``MLPClassifier``, 2 x 64 ReLU, early stopping, on
standardised inputs: the protocol of issue 22) and ``gbt`` (``HistGradientBoostingClassifier``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from tpsim.format.tracks import Tracks, category_of

WINDOW = 8  # [frames] per motion window (7 steps, 3.5 s at 2 Hz)
CLASSES = (
    "vehicle",
    "pedestrian",
    "bicycle",
)  # Category values 0, 1, 2 (as tpsim.datasets.realism)
VARIANTS = ("motion", "motion+box")
CLASSIFIERS = ("mlp", "gbt")
FOLDS = 5
MAX_PER_SIDE = 4000  # windows per side and class at most (the cost of a fit grows with it)
MIN_PER_SIDE = 2 * FOLDS  # fewer windows than this on a side: no test (AUC NaN)


@dataclass(frozen=True)
class MotionWindows:
    """The motion windows of several files: ``features`` ``[K, D]``, ``category`` ``[K]`` (0-2) and
    ``track`` ``[K]`` (one integer per (file, object), for grouping folds)."""

    features: np.ndarray
    category: np.ndarray
    track: np.ndarray

    def of_class(self, cls: str) -> MotionWindows:
        """The windows of one class."""
        keep = self.category == CLASSES.index(cls)
        return MotionWindows(self.features[keep], self.category[keep], self.track[keep])


def _windows_of(
    t: Tracks, window: int, with_box: bool
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Features, categories and object ranks of every window of ``window`` consecutive frames of one
    object."""
    order = np.lexsort((t.frame, t.object_id))
    oid, frame = t.object_id[order], t.frame[order]
    n = len(order) - window + 1
    if n <= 0:
        return np.zeros((0, 0)), np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    start = np.flatnonzero(
        (oid[window - 1 :] == oid[:n]) & (frame[window - 1 :] - frame[:n] == window - 1)
    )
    idx = start[:, None] + np.arange(window)[None, :]  # [K, window] rows of `order`
    pos = np.stack([t.x[order], t.y[order]], axis=1)[idx]  # [K, window, 2]
    chord = pos[:, -1] - pos[:, 0]
    ang = np.arctan2(chord[:, 1], chord[:, 0])  # 0 for a window that ends where it began
    c, s = np.cos(ang)[:, None], np.sin(ang)[:, None]
    step = np.diff(pos, axis=1)  # [K, window - 1, 2]
    along, across = c * step[..., 0] + s * step[..., 1], -s * step[..., 0] + c * step[..., 1]
    parts = [along, across]
    if with_box:
        rel = t.heading[order][idx] - ang[:, None]
        parts += [t.length[order][idx], t.width[order][idx], np.cos(rel), np.sin(rel)]
    _, rank = np.unique(oid, return_inverse=True)
    return np.concatenate(parts, axis=1), category_of(t.object_type[order][start]), rank[start]


def motion_windows(
    tracks_list: Sequence[Tracks], window: int = WINDOW, with_box: bool = False
) -> MotionWindows:
    """The motion windows of every file (variant ``motion``, or ``motion+box`` with
    ``with_box``)."""
    feats, cats, tracks = [], [], []
    offset = 0
    for t in tracks_list:
        if with_box and len(t) and not t.has_box:
            raise ValueError(
                f"{t.source or 'tracks'}: no box columns (5-column file): no motion+box windows"
            )
        f, c, r = _windows_of(t, window, with_box)
        if len(c):
            feats.append(f)
            cats.append(c)
            tracks.append(r + offset)
            offset += int(r.max()) + 1
    width = 2 * (window - 1) + (4 * window if with_box else 0)
    if not feats:
        return MotionWindows(
            np.zeros((0, width)), np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
        )
    return MotionWindows(np.concatenate(feats), np.concatenate(cats), np.concatenate(tracks))


@dataclass(frozen=True)
class TwoSampleTest:
    """The outcome of one test: ROC AUC per fold, how many windows each side gave."""

    fold_auc: tuple[float, ...]
    n_per_side: int  # windows per side used (equal counts)

    @property
    def auc(self) -> float:
        """Mean ROC AUC over the folds (NaN: too few windows)."""
        return float(np.mean(self.fold_auc)) if self.fold_auc else float("nan")

    @property
    def sd(self) -> float:
        """Standard deviation of the fold AUCs."""
        return float(np.std(self.fold_auc, ddof=1)) if len(self.fold_auc) > 1 else float("nan")

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form (NaN as None)."""
        auc, sd = self.auc, self.sd
        return {
            "auc": auc if auc == auc else None,
            "sd": sd if sd == sd else None,
            "fold_auc": list(self.fold_auc),
            "n_per_side": self.n_per_side,
        }


def _classifier(kind: str, seed: int) -> Any:
    if kind == "mlp":
        from sklearn.neural_network import MLPClassifier
        from sklearn.pipeline import make_pipeline
        from sklearn.preprocessing import StandardScaler

        return make_pipeline(
            StandardScaler(),
            MLPClassifier(
                hidden_layer_sizes=(64, 64), max_iter=300, early_stopping=True, random_state=seed
            ),
        )
    if kind == "gbt":
        from sklearn.ensemble import HistGradientBoostingClassifier

        return HistGradientBoostingClassifier(random_state=seed)
    raise ValueError(f"unknown classifier {kind!r} (choose from {', '.join(CLASSIFIERS)})")


def two_sample_test(
    reference: MotionWindows,
    candidate: MotionWindows,
    seed: int = 0,
    classifier: str = "mlp",
    folds: int = FOLDS,
    max_per_side: int = MAX_PER_SIDE,
) -> TwoSampleTest:
    """Cross-validated ROC AUC of ``classifier`` telling ``candidate`` windows (label 1) from
    ``reference`` ones (label 0), equal counts, folds grouped by track (see the module's
    docstring)."""
    import warnings

    from sklearn.exceptions import ConvergenceWarning
    from sklearn.metrics import roc_auc_score
    from sklearn.model_selection import StratifiedGroupKFold
    from threadpoolctl import threadpool_limits

    n = min(len(reference.track), len(candidate.track), max_per_side)
    if n < max(MIN_PER_SIDE, folds):
        return TwoSampleTest((), n)
    rng = np.random.default_rng([seed, n])
    pick = [
        np.sort(rng.choice(len(side.track), n, replace=False)) for side in (reference, candidate)
    ]
    x = np.concatenate([reference.features[pick[0]], candidate.features[pick[1]]])
    y = np.r_[np.zeros(n, dtype=np.int64), np.ones(n, dtype=np.int64)]
    groups = np.r_[
        reference.track[pick[0]], candidate.track[pick[1]] + int(reference.track.max()) + 1
    ]
    x = np.nan_to_num(x, nan=0.0, posinf=0.0, neginf=0.0)
    aucs = []
    split = StratifiedGroupKFold(n_splits=folds, shuffle=True, random_state=seed)
    for train, test in split.split(x, y, groups):
        if len(np.unique(y[test])) < 2 or len(np.unique(y[train])) < 2:
            continue  # a fold with one label (too few tracks on a side) has no AUC
        model = _classifier(classifier, seed)
        # one thread: the same sums in the same order on every run (and no OpenMP spinning on a busy
        # machine)
        with warnings.catch_warnings(), threadpool_limits(limits=1):
            warnings.simplefilter("ignore", ConvergenceWarning)
            model.fit(x[train], y[train])
            proba = model.predict_proba(x[test])[:, 1]
        aucs.append(float(roc_auc_score(y[test], proba)))
    return TwoSampleTest(tuple(aucs), n)


def discriminate(
    reference: Sequence[Tracks],
    candidate: Sequence[Tracks],
    seed: int = 0,
    classifier: str = "mlp",
    variants: Sequence[str] = VARIANTS,
    max_per_side: int = MAX_PER_SIDE,
) -> dict[str, dict[str, TwoSampleTest]]:
    """The two-sample test per variant and class: ``{variant: {class: TwoSampleTest}}``."""
    out: dict[str, dict[str, TwoSampleTest]] = {}
    for variant in variants:
        if variant not in VARIANTS:
            raise ValueError(f"unknown variant {variant!r} (choose from {', '.join(VARIANTS)})")
        box = variant == "motion+box"
        ref, cand = motion_windows(reference, with_box=box), motion_windows(candidate, with_box=box)
        out[variant] = {
            cls: two_sample_test(
                ref.of_class(cls), cand.of_class(cls), seed, classifier, max_per_side=max_per_side
            )
            for cls in CLASSES
        }
    return out
