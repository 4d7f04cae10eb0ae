"""``oracle``: the simulator's own future, as a predictor (an upper bound for the planners).

The oracle asks the env to look ahead (``env.unwrapped.lookahead(pred)``): the SUMO env saves
its state, runs the next ``pred`` env steps and restores it; the highway-env envs step a deep
copy. In both the ego is assumed to **hold its current speed** over the lookahead, so the
forecast is exact for the other road users only as far as they do not react to what the ego
really does next (SUMO drivers brake for the ego, highway-env IDM vehicles follow it).
Agents that leave the simulation during the lookahead keep their last seen position.
"""

from __future__ import annotations

import numpy as np

from tpsim.datasets.windows import Scene
from tpsim.envs.history import History
from tpsim.envs.road_users import LookaheadSource, RoadUserSource
from tpsim.errors import TpsimError
from tpsim.models.base import Prediction, Predictor


class OraclePredictor(Predictor):
    """Future positions read from the simulator; ``bind`` it to an env before use."""

    name = "oracle"

    def __init__(self) -> None:
        self._source: LookaheadSource | None = None
        self._history: History | None = None

    def bind(self, source: RoadUserSource, history: History) -> None:
        """Attach the env to look ahead in and the history that numbers its road users."""
        if not isinstance(source, LookaheadSource):
            raise TpsimError(f"{type(source).__name__}: env cannot look ahead, so it has no oracle predictor")
        self._source, self._history = source, history

    def predict(self, scene: Scene, pred: int) -> Prediction:
        if self._source is None or self._history is None:
            raise TpsimError("oracle predictor is not bound to an env (wrap the env with PredictionObservation)")
        row = {int(i): r for r, i in enumerate(scene.object_id)}
        mean = np.full((scene.n_agents, pred, 2), np.nan)
        for t, users in enumerate(self._source.lookahead(pred)):
            for j, key in enumerate(users.keys):
                oid = self._history.object_id(key, allocate=False)
                if oid is not None and oid in row:
                    mean[row[oid], t] = users.xy[j]
            if 0 in row:
                mean[row[0], t] = users.ego_xy
        # hold the last known position of agents that left (or of the first step: now)
        last = scene.positions[:, -1]
        for t in range(pred):
            gone = np.isnan(mean[:, t, 0])
            mean[gone, t] = last[gone] if t == 0 else mean[gone, t - 1]
        mean[~scene.current] = np.nan
        return Prediction(mean=mean)


def make_env_predictor(spec: str, obs: int = 4, pred: int = 6) -> Predictor:
    """``oracle``, ``none`` (agents static, i.e. ``still``) or any ``tpsim.models.make_predictor`` spec."""
    if spec == "oracle":
        return OraclePredictor()
    from tpsim.models.registry import make_predictor

    return make_predictor("still" if spec == "none" else spec, obs, pred)
