"""``oracle``: the simulator's own future, as a predictor (an upper bound for the planners).

The oracle asks the env to look ahead (``env.unwrapped.lookahead(pred, ego_accel)``): the SUMO
env saves its state, runs the next ``pred`` env steps and restores it; the highway-env envs step
a deep copy. The ego follows ``ego_accel`` there: the rest of the plan its planner last shared
through ``set_ego_plan`` (``tpsim.planning.closed_loop.run_episode`` does this), so the other
road users react to the motion the ego intends, as SUMO drivers brake for it and highway-env's
IDM vehicles follow and yield to it. Without a shared plan the ego holds its speed (the
forecast is then exact only where nobody reacts to what the ego really does). Agents that leave
the simulation during the lookahead keep their last seen position.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable

import numpy as np

from tpsim.datasets.windows import Scene
from tpsim.envs.history import History
from tpsim.envs.road_users import LookaheadSource, RoadUserSource
from tpsim.errors import TpsimError
from tpsim.models.predictors.base import Prediction, Predictor


class OraclePredictor(Predictor):
    """Future positions read from the simulator; ``bind`` it to an env before use."""

    name = "oracle"

    def __init__(self) -> None:
        self._source: LookaheadSource | None = None
        self._history: History | None = None
        self._plan: np.ndarray | None = None
        self._true_key: Callable[[Hashable], Hashable] = lambda k: k

    def set_ego_plan(self, accels: np.ndarray) -> None:
        """The ego's planned accelerations ``[P]`` [m/s^2] from now, one per env step; the next
        forecast (made one step later) assumes the ego drives ``accels[1:]``, then holds the last."""
        a = np.asarray(accels, dtype=np.float64).reshape(-1)
        self._plan = a if a.size else None

    def bind(
        self,
        source: RoadUserSource,
        history: History,
        true_key: Callable[[Hashable], Hashable] | None = None,
    ) -> None:
        """Attach the env to look ahead in and the history that numbers its road users;
        ``true_key`` maps a history key (a perceived one, with perception in the loop) to the
        simulator's key (identity by default)."""
        if not isinstance(source, LookaheadSource):
            raise TpsimError(
                f"{type(source).__name__}: env cannot look ahead, so it has no oracle predictor"
            )
        self._source, self._history = source, history
        self._true_key = true_key or (lambda k: k)

    def predict(self, scene: Scene, pred: int) -> Prediction:
        if self._source is None or self._history is None:
            raise TpsimError(
                "oracle predictor is not bound to an env (wrap the env with PredictionObservation)"
            )
        # scene row of every road user's simulator key (the ego is id 0)
        row: dict[Hashable, int] = {}
        for r, i in enumerate(scene.object_id.tolist()):
            key = self._history.key_of(int(i))
            if i != 0 and key is not None:
                row[self._true_key(key)] = r
        mean = np.full((scene.n_agents, pred, 2), np.nan)
        ego_row = int(np.searchsorted(scene.object_id, 0)) if (scene.object_id == 0).any() else None
        plan = None
        if self._plan is not None:
            rest = self._plan[1:] if self._plan.size > 1 else self._plan
            plan = np.concatenate([rest, np.full(max(pred - rest.size, 0), rest[-1])])[:pred]
            self._plan = None  # a plan is used once: the next one comes with the next action
        for t, users in enumerate(self._source.lookahead(pred, plan)):
            for j, key in enumerate(users.keys):
                hit = row.get(key)
                if hit is not None:
                    mean[hit, t] = users.xy[j]
            if ego_row is not None:
                mean[ego_row, t] = users.ego_xy
        # hold the last known position of agents that left (or of the first step: now)
        last = scene.positions[:, -1]
        for t in range(pred):
            gone = np.isnan(mean[:, t, 0])
            mean[gone, t] = last[gone] if t == 0 else mean[gone, t - 1]
        mean[~scene.current] = np.nan
        return Prediction(mean=mean)


def make_env_predictor(spec: str, obs: int = 4, pred: int = 6) -> Predictor:
    """``oracle``, ``none`` (agents static, i.e. ``still``), ``<spec>+noise<sigma>`` (``spec``'s
    means plus Gaussian noise of ``sigma`` metres) or any ``tpsim.models.make_predictor`` spec."""
    if spec == "oracle":
        return OraclePredictor()
    from tpsim.models.predictors.noisy import NoisyPredictor, parse_noisy
    from tpsim.models.predictors.registry import make_predictor

    noisy = parse_noisy(spec)
    if noisy is not None:
        return NoisyPredictor(make_env_predictor(noisy[0], obs, pred), noisy[1])

    return make_predictor("still" if spec == "none" else spec, obs, pred)
