"""Closed-loop metrics over episodes, each rate with its 95 % Wilson interval and each mean with a
95 % percentile-bootstrap interval over episodes (``<name>_ci95`` = ``[low, high]``)."""

from __future__ import annotations

from dataclasses import asdict
from typing import Any

import numpy as np

from tpsim.format.tracks import CATEGORY_NAMES, FRAME_DT
from tpsim.metrics.intervals import bootstrap_mean, bootstrap_ratio, wilson
from tpsim.planning.loop_ade import weighted_ade
from tpsim.planning.score import comfort_share, episode_score

TTC_CAP = 10.0  # [s] a TTC above this (or none) counts as this in averages
HARD_BRAKE = -3.0  # [m/s^2] commanded accelerations at or below this are hard braking
BOOTSTRAP_SEED = 0  # the bootstrap's own generator: intervals are reproducible


def _rate(out: dict[str, Any], name: str, k: int, n: int) -> None:
    out[name] = k / n if n else 0.0
    out[f"{name}_ci95"] = list(wilson(k, n))


def _mean(out: dict[str, Any], name: str, values: list[float], rng: np.random.Generator) -> None:
    v = np.asarray([x for x in values if np.isfinite(x)], dtype=np.float64)
    out[name] = float(v.mean()) if v.size else float("nan")
    out[f"{name}_ci95"] = list(bootstrap_mean(v, rng))


def _steps(logs: list[Any], name: str) -> np.ndarray:
    """The per-step list ``name`` of every episode, concatenated ``[steps]``."""
    return (
        np.concatenate([np.asarray(getattr(lg, name), dtype=np.float64) for lg in logs])
        if logs
        else np.zeros(0)
    )


def summarize(logs: list[Any], ttc_bound: float = 1.5) -> dict[str, Any]:
    """Metrics of ``EpisodeLog``s. Episode rates (collision, at-fault collision, per class of the
    other party, route completion) have Wilson intervals over episodes; step shares (TTC under
    ``ttc_bound``, hard braking) Wilson intervals over steps, which treat steps as independent and
    are therefore too narrow; means (progress, episode minimum TTC, speed) bootstrap intervals over
    episodes, the pooled loop ADE a bootstrap of its ratio over episodes."""
    rng = np.random.default_rng(BOOTSTRAP_SEED)
    n = len(logs)
    ttc, accel, lat = (_steps(logs, name) for name in ("ttc", "accel", "latency"))
    out: dict[str, Any] = {"episodes": n, "steps": int(ttc.size)}
    hit = [lg for lg in logs if lg.collision]
    fault = [lg for lg in hit if lg.at_fault]
    _rate(out, "collision_rate", len(hit), n)
    _rate(out, "at_fault_collision_rate", len(fault), n)
    for key, group in (("collision_rate_by_class", hit), ("at_fault_rate_by_class", fault)):
        out[key], out[f"{key}_ci95"] = {}, {}
        for name in CATEGORY_NAMES:
            k = sum(lg.other_class == name for lg in group)
            out[key][name], out[f"{key}_ci95"][name] = (k / n if n else 0.0), list(wilson(k, n))
    out["collision_kinds"] = {
        kind: sum(lg.collision_kind == kind for lg in hit)
        for kind in sorted({lg.collision_kind for lg in hit})
    }
    per_ep_min = [min(min(lg.ttc, default=TTC_CAP), TTC_CAP) for lg in logs]
    out["min_ttc"] = float(min(ttc.min(), TTC_CAP)) if ttc.size else TTC_CAP
    _mean(out, "mean_episode_min_ttc", per_ep_min, rng)
    out["ttc_bound"] = ttc_bound
    _rate(out, "share_steps_ttc_under_bound", int((ttc < ttc_bound).sum()), int(ttc.size))
    _rate(out, "route_completion", sum(lg.arrived for lg in logs), n)
    _mean(
        out,
        "mean_progress",
        [min(lg.progress / max(lg.route_length, 1e-6), 1.0) for lg in logs],
        rng,
    )
    _mean(out, "mean_speed", [float(np.mean(lg.speed)) if lg.speed else 0.0 for lg in logs], rng)
    _rate(out, "hard_braking_rate", int((accel <= HARD_BRAKE).sum()), int(accel.size))
    ade_total, ade_count = sum(lg.ade_total for lg in logs), sum(lg.ade_count for lg in logs)
    out["loop_ade"] = ade_total / ade_count if ade_count else float("nan")
    out["loop_ade_points"] = int(ade_count)
    out["loop_ade_ci95"] = list(
        bootstrap_ratio(
            np.array([lg.ade_total for lg in logs]), np.array([lg.ade_count for lg in logs]), rng
        )
    )
    out["loop_wsade"] = (
        weighted_ade(
            np.sum([lg.ade_class_total for lg in logs], axis=0),
            np.sum([lg.ade_class_count for lg in logs], axis=0),
        )
        if logs
        else float("nan")
    )
    jt, jc = sum(lg.jitter_total for lg in logs), sum(lg.jitter_count for lg in logs)
    out["forecast_jitter"] = jt / jc if jc else float("nan")
    out["forecast_jitter_ci95"] = list(
        bootstrap_ratio(
            np.array([lg.jitter_total for lg in logs]),
            np.array([lg.jitter_count for lg in logs]),
            rng,
        )
    )
    scores = [episode_score(e, None)["score"] for e in episode_dicts(logs)]
    _mean(out, "mean_score", scores, rng)
    out["latency_ms_mean"] = float(lat.mean() * 1e3) if lat.size else 0.0
    out["latency_ms_p95"] = float(np.percentile(lat, 95) * 1e3) if lat.size else 0.0
    return out


def episode_dicts(logs: list[Any]) -> list[dict[str, Any]]:
    """Per-episode outcomes for result files: no per-step lists, but what the closed-loop score
    (``tpsim.planning.score``) needs: the least nuPlan TTC, the comfortable share of steps and the
    largest jerk and lateral acceleration."""
    keep = (
        "seed",
        "collision",
        "collision_type",
        "other_class",
        "collision_kind",
        "at_fault",
        "arrived",
        "drivable",
        "progress",
        "route_length",
        "steps",
        "ade_total",
        "ade_count",
        "ade_class_total",
        "ade_class_count",
        "jitter_total",
        "jitter_count",
    )
    out = []
    for lg in logs:
        d = {k: v for k, v in asdict(lg).items() if k in keep}
        share, jerk, lat = comfort_share(np.array(lg.speed), np.array(lg.heading), FRAME_DT)
        d.update(
            min_ttc=float(min(min(lg.ttc, default=TTC_CAP), TTC_CAP)),
            min_score_ttc=float(min(min(lg.score_ttc, default=TTC_CAP), TTC_CAP)),
            comfort=share,
            max_jerk=jerk,
            max_lat_accel=lat,
            latency_ms=float(np.mean(lg.latency) * 1e3) if lg.latency else 0.0,
        )
        out.append(d)
    return out
