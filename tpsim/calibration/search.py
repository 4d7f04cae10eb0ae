"""Behaviour calibration: fit a scenario's behaviour keys and its observation model to real tracks.

Each trial lays a candidate overlay (``space.overlay_table``) over the scenario, simulates
``minutes`` of it with each of ``runs`` fixed seeds (common random numbers: the trials differ only
by their parameters; more than one seed, so that a point that jams one demand draw of the
signals loses), observes the ground truth ``draws`` times through the observation model the overlay
refines, and scores the pooled tracks' ``profile`` against the real one (``profile.distance``)
plus ``COLLISION_WEIGHT`` per collision or teleport per simulated minute (behaviour that only
matches by crashing is no match). optuna's TPE sampler (seeded, multivariate) proposes the
points; ``workers`` trials run at a time in a pool of spawned processes, asked and told in a
fixed order, so a seed gives the same fit. Trial 0 is the uncalibrated behaviour (the scenario
file's own keys, no overlay) (``space.start_point``). The fit is then checked on seeds the
search never saw (``Budget.check_seeds``).
"""

from __future__ import annotations

import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from tpsim.calibration.profile import Profile, distance, profile
from tpsim.calibration.space import SPACES, Param, overlay_table, start_point
from tpsim.errors import TpsimError
from tpsim.format.tracks import Tracks
from tpsim.toml_writer import to_toml

COLLISION_WEIGHT = 0.05  # loss per collision (or SUMO teleport) per simulated minute
FAILED = 100.0  # the loss of a trial whose simulation failed
_DRAW_STREAM = 0xCA1B  # seeds the observation draws of a trial


@dataclass(frozen=True)
class Budget:
    """How much the search may spend."""

    trials: int = 150  # trials after the start point
    # of the sampler; the simulation seeds of the search are ``search_seeds``, the check's
    # ``check_seeds``
    seed: int = 0
    minutes: float = 3.0  # [min] simulated (logged) per trial and seed
    runs: int = 1  # simulation seeds pooled per trial
    workers: int = 2  # trials at a time (processes)
    draws: int = 2  # observation draws pooled per trial

    @property
    def search_seeds(self) -> tuple[int, ...]:
        """``seed + 1``, then ``seed + 11``, ``seed + 21``, ...: ``seed + 2`` stays the check's."""
        return tuple(self.seed + 1 + 10 * j for j in range(self.runs))

    @property
    def check_seeds(self) -> tuple[int, ...]:
        """``seed + 2``, then ``seed + 12``, ...: never searched."""
        return tuple(self.seed + 2 + 10 * j for j in range(self.runs))


@dataclass(frozen=True)
class Evaluation:
    """One simulated and observed run scored against the real profile."""

    loss: float  # distance + collision term
    distance: float
    parts: dict[str, dict[str, float]]  # class -> feature -> distance
    profile: Profile
    collisions_per_minute: float


@dataclass(frozen=True)
class BehaviourFit:
    """The outcome of ``calibrate_behaviour``."""

    scenario: str
    simulator: str
    table: dict[str, Any]  # the fitted overlay (meta keys, behaviour keys, [observation])
    point: dict[str, float | str]  # the best point of the space
    real: Profile
    before: Evaluation  # the scenario file alone (no overlay), search seed
    start: Evaluation  # trial 0: the start point as an overlay
    best: Evaluation  # the best trial, search seed
    check_before: Evaluation  # the scenario file alone on the check seed
    check_after: Evaluation  # the fitted overlay on the check seed
    losses: list[float] = field(default_factory=list)  # per trial, trial 0 first
    wall_s: float = 0.0
    budget: Budget = field(default_factory=Budget)


def run_trial(
    scenario: str,
    overlay: dict[str, Any] | None,
    seed: int,
    minutes: float,
    observation: str,
    draws: int,
) -> tuple[list[Tracks], float]:
    """Simulate and observe one candidate (call it through ``run_in_process``): the observed
    tracks of each draw and the collisions (and SUMO teleports) per simulated minute."""
    from tpsim.observation import observe
    from tpsim.simulators.base import get_simulator
    from tpsim.simulators.scenario import resolve_scenario

    with tempfile.TemporaryDirectory(prefix="tpsim-calib-") as tmp:
        path = None
        if overlay is not None:
            path = Path(tmp) / "overlay.toml"
            path.write_text(to_toml(overlay), encoding="utf-8")
        scen = resolve_scenario(
            scenario,
            duration=60.0 * minutes,
            seed=seed,
            observation=observation,
            behaviour=path if path is not None else "none",
        )
    recording = get_simulator(scen.simulator).record(scen)
    bad = recording.collisions + int(recording.metadata.get("teleports", 0))
    observed = [
        observe(recording.tracks, scen.observation, np.random.default_rng([seed, _DRAW_STREAM, j]))
        for j in range(draws)
    ]
    return observed, bad / minutes


def trial_profile(
    scenario: str,
    overlay: dict[str, Any] | None,
    seeds: Sequence[int],
    minutes: float,
    observation: str,
    draws: int,
) -> tuple[Profile, float]:
    """``run_trial``'s tracks of every seed, pooled, as a ``Profile`` (what a worker sends back:
    small), and the collisions per simulated minute."""
    tracks: list[Tracks] = []
    bad = []
    for seed in seeds:
        t, b = run_trial(scenario, overlay, seed, minutes, observation, draws)
        tracks += t
        bad.append(b)
    return profile(tracks), float(np.mean(bad))


class _Workers:
    """A pool of spawned processes that evaluate trials (imports paid once per process, not per
    trial); a worker that dies (a simulator crash) fails its trials and the pool is rebuilt."""

    def __init__(self, n: int) -> None:
        self.n = n
        self.pool = self._new()

    def _new(self) -> Any:
        import multiprocessing as mp
        from concurrent.futures import ProcessPoolExecutor

        return ProcessPoolExecutor(max_workers=self.n, mp_context=mp.get_context("spawn"))

    def submit(self, *args: Any) -> Any:
        return self.pool.submit(trial_profile, *args)

    def result(self, future: Any, overlay: dict[str, Any] | None, real: Profile) -> Evaluation:
        """The evaluation of a finished trial; a failed trial (the simulator refused the point or
        crashed) gets ``FAILED``, unless it was the scenario alone (``overlay`` None), which
        raises."""
        from concurrent.futures.process import BrokenProcessPool

        try:
            prof, bad = future.result()
        except (TpsimError, BrokenProcessPool) as exc:
            if isinstance(exc, BrokenProcessPool):
                self.pool.shutdown(wait=False, cancel_futures=True)
                self.pool = self._new()
            if overlay is None:
                raise TpsimError(
                    f"calibrate --behaviour: the scenario failed to run without an overlay: {exc}"
                ) from None
            return Evaluation(
                loss=FAILED,
                distance=FAILED,
                parts={},
                profile=profile([]),
                collisions_per_minute=float("nan"),
            )
        d, parts = distance(prof, real)
        return Evaluation(
            loss=d + COLLISION_WEIGHT * bad,
            distance=d,
            parts=parts,
            profile=prof,
            collisions_per_minute=bad,
        )

    def close(self) -> None:
        self.pool.shutdown(wait=True, cancel_futures=True)


def _suggest(trial: Any, p: Param) -> float | str:
    if p.choices:
        return trial.suggest_categorical(p.key, list(p.choices))
    return trial.suggest_float(p.key, p.lo, p.hi, log=p.log)


def calibrate_behaviour(
    real_files: Sequence[Tracks],
    scenario: str,
    *,
    budget: Budget = Budget(),
    observation: str = "apollo",
    progress: Callable[[int, float], None] | None = None,
    space: tuple[Param, ...] | None = None,
) -> BehaviourFit:
    """Fit ``scenario``'s behaviour (``space``, default ``space.SPACES`` of its simulator) and the
    observation model ``observation`` (a preset name) to ``real_files``; ``progress(trials done,
    best loss)`` after each batch."""
    import optuna

    from tpsim.observation import observation_from_spec
    from tpsim.simulators.scenario import resolve_scenario

    if (
        budget.trials < 0
        or budget.workers < 1
        or budget.draws < 1
        or budget.runs < 1
        or budget.minutes <= 0
    ):
        raise TpsimError(
            "calibrate --behaviour: trials >= 0, workers >= 1, draws >= 1, runs >= 1 and "
            "minutes > 0 needed"
        )
    start_t = time.perf_counter()
    simulator = resolve_scenario(scenario, duration=60.0).simulator
    space = SPACES[simulator] if space is None else space
    preset = observation_from_spec(observation)
    if preset.is_identity or "*" in observation:
        raise TpsimError(
            "calibrate --behaviour: --observation must name a preset that observes "
            f"(e.g. apollo), not {observation!r}"
        )
    real = profile(real_files)
    search_seed, check_seed = budget.search_seeds, budget.check_seeds
    name = Path(scenario).stem if scenario.endswith(".toml") else scenario

    def table(point: dict[str, float | str]) -> dict[str, Any]:
        return overlay_table(space, point, simulator, preset, name)

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    sampler = optuna.samplers.TPESampler(
        seed=budget.seed, multivariate=True, n_startup_trials=max(10, budget.trials // 5)
    )
    study = optuna.create_study(direction="minimize", sampler=sampler)
    start = start_point(space)
    study.enqueue_trial(start)
    losses: list[float] = []
    evaluations: dict[int, Evaluation] = {}
    workers = _Workers(budget.workers)
    args = (budget.minutes, observation, budget.draws)
    try:
        before = workers.submit(scenario, None, search_seed, *args)
        done = 0
        total = budget.trials + 1
        while done < total:
            batch = [study.ask() for _ in range(min(budget.workers, total - done))]
            tables = [table({p.key: _suggest(t, p) for p in space}) for t in batch]
            futures = [workers.submit(scenario, tb, search_seed, *args) for tb in tables]
            for t, f, tb in zip(batch, futures, tables, strict=True):
                ev = workers.result(f, tb, real)
                study.tell(t, ev.loss)
                evaluations[t.number] = ev
                losses.append(ev.loss)
            done += len(batch)
            if progress is not None:
                progress(done, min(losses))
        before_ev = workers.result(before, None, real)
        best_trial = study.best_trial
        point = {p.key: best_trial.params[p.key] for p in space}
        fitted = table(point)
        checks = [(workers.submit(scenario, ov, check_seed, *args), ov) for ov in (None, fitted)]
        check_before, check_after = (workers.result(f, ov, real) for f, ov in checks)
    finally:
        workers.close()
    return BehaviourFit(
        scenario=name,
        simulator=simulator,
        table=fitted,
        point=point,
        real=real,
        before=before_ev,
        start=evaluations[0],
        best=evaluations[best_trial.number],
        check_before=check_before,
        check_after=check_after,
        losses=losses,
        wall_s=time.perf_counter() - start_t,
        budget=budget,
    )
