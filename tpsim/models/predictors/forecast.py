"""Forecast beyond the observed sequences of a file: the challenge's submission layout."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from tpsim.datasets.sequences import ObservedSequence, observed_sequences
from tpsim.errors import TpsimError
from tpsim.format.tracks import Tracks
from tpsim.models.predictors.base import Prediction, Predictor


def forecast_sequences(
    predictor: Predictor, sequences: Sequence[ObservedSequence], pred: int, batch_size: int = 1024
) -> list[Prediction]:
    """One ``Prediction`` per sequence (``mean`` ``[N, pred, 2]`` metres), in batches of
    ``batch_size`` scenes."""
    out: list[Prediction] = []
    for lo in range(0, len(sequences), batch_size):
        out.extend(
            predictor.predict_batch([s.scene for s in sequences[lo : lo + batch_size]], pred)
        )
    return out


def forecast_tracks(
    predictor: Predictor, tracks: Tracks, obs: int, pred: int, batch_size: int = 1024
) -> Tracks:
    """The ``pred`` frames after each run of consecutive frames of ``tracks`` for every agent of the
    run's last frame, as result-layout ``Tracks`` (frame ids ``last + 1 .. last + pred``).

    Raises ``TpsimError`` if a run's predicted frames are frames of the file (runs must be separated
    by at least ``pred`` missing frames, as in the challenge's test file) or if the predictor leaves
    an agent without a finite position.
    """
    seqs = observed_sequences(tracks, obs)
    for a, b in zip(seqs, seqs[1:], strict=False):
        if b.first_frame <= a.last_frame + pred:
            raise TpsimError(
                f"{tracks.source}: the {pred} frames to predict after frame {a.last_frame} "
                "overlap the next "
                f"sequence (frame {b.first_frame}); sequences must be at least {pred} frames apart"
            )
    preds = forecast_sequences(predictor, seqs, pred, batch_size)
    cols: dict[str, list[np.ndarray]] = {
        k: [] for k in ("frame", "object_id", "object_type", "x", "y")
    }
    steps = np.arange(1, pred + 1)
    for s, p in zip(seqs, preds, strict=True):
        cur = np.nonzero(s.scene.current)[0]
        mean = p.mean[cur]
        bad = ~np.isfinite(mean).all(axis=(1, 2))
        if bad.any():
            raise TpsimError(
                f"{tracks.source}: {predictor.name} gave no finite forecast for object "
                f"{int(s.scene.object_id[cur][bad][0])} after frame {s.last_frame}"
            )
        n = len(cur)
        cols["frame"].append(np.tile(s.last_frame + steps, n))
        cols["object_id"].append(np.repeat(s.scene.object_id[cur], pred))
        cols["object_type"].append(np.repeat(s.scene.object_type[cur], pred))
        cols["x"].append(mean[:, :, 0].ravel())
        cols["y"].append(mean[:, :, 1].ravel())
    out: dict[str, Any] = {k: np.concatenate(v) if seqs else np.zeros(0) for k, v in cols.items()}
    return Tracks.from_columns(**out, source=tracks.source)
