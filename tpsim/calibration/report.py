"""The text of a fitted behaviour overlay: a header that says how it was made and how well it
matches, then the overlay's TOML (``tpsim.toml_writer.to_toml``)."""

from __future__ import annotations

import numpy as np

from tpsim.calibration.profile import CLASSES, Profile
from tpsim.calibration.search import BehaviourFit, Evaluation
from tpsim.toml_writer import to_toml

# medians in the header; then the structure function's slope and the stop share
SHOWN = ("speed", "accel", "heading_rate", "sf1", "sf3", "sf6", "win_speed", "win_cv", "win_bend")


def _median(p: Profile, cls: str, feature: str) -> str:
    if feature in ("stop", "sf_slope"):
        v = p.stop[cls] if feature == "stop" else p.slope(cls)
        return "-" if not np.isfinite(v) else f"{v:.2f}"
    v = p.median(cls, feature)
    return "-" if not np.isfinite(v) else f"{v:.3g}"


def _class_loss(ev: Evaluation, cls: str) -> str:
    parts = ev.parts.get(cls)
    return "-" if not parts else f"{np.mean(list(parts.values())):.3f}"


def _marks(n: int) -> list[int]:
    """1, then doubling, then n: where the header reports the best loss so far."""
    out, k = [], 1
    while k < n:
        out.append(k)
        k *= 2
    return [*out, n] if n else []


def _seeds(seeds: tuple[int, ...]) -> str:
    return f"seed{'s' if len(seeds) > 1 else ''} {', '.join(map(str, seeds))}"


def header_lines(fit: BehaviourFit, command: str) -> list[str]:
    """The header comment lines (without ``#``)."""
    b = fit.budget
    search, check = _seeds(b.search_seeds), _seeds(b.check_seeds)
    before, after = fit.check_before, fit.check_after
    lines = [
        f"Behaviour overlay for {fit.scenario} ({fit.simulator}), fitted by "
        "`tpsim calibrate --behaviour` (tpsim/calibration/).",
        f"command: {command}",
        f"search: optuna TPE (seed {b.seed}), the uncalibrated behaviour + {b.trials} trials, "
        f"{b.minutes:g} min simulated per trial and seed ({search}, pooled), {b.draws} observation "
        f"draws, {b.workers} at a time; {fit.wall_s:.0f} s wall",
        "objective (lower is better: per-class profile distance to the real data, "
        "tpsim/calibration/profile.py, plus collisions per minute):",
        f"  search {search}: uncalibrated {fit.before.loss:.3f} -> fitted {fit.best.loss:.3f} "
        f"(trial 0, the start point as an overlay: {fit.start.loss:.3f}; it sets what the file "
        "leaves to the simulator's defaults, and buses and trucks share the cars' imperfections)",
        f"  check {check}, not searched: uncalibrated {before.loss:.3f} -> fitted "
        f"{after.loss:.3f}; collisions per minute {before.collisions_per_minute:.2f} -> "
        f"{after.collisions_per_minute:.2f}",
        "  best so far after n trials (search seeds): "
        + ", ".join(f"{n} {min(fit.losses[:n]):.3f}" for n in _marks(len(fit.losses))),
        "medians on the check seeds, observed: real | uncalibrated | fitted "
        "(class distance uncalibrated -> fitted)",
    ]
    for cls in CLASSES:
        cells = [
            f"{f} {_median(fit.real, cls, f)} | {_median(before.profile, cls, f)} | "
            f"{_median(after.profile, cls, f)}"
            for f in (*SHOWN, "sf_slope", "stop")
        ]
        lines.append(
            f"  {cls} ({_class_loss(before, cls)} -> {_class_loss(after, cls)}): "
            + "; ".join(cells[:4])
        )
        lines.append("      " + "; ".join(cells[4:8]))
        lines.append("      " + "; ".join(cells[8:]))
    lines.append(
        "(sf k: median |p(t+k) - 2 p(t) + p(t-k)| [m], k frames; sf_slope: log-log slope of its "
        "square from lag 1 to 6;"
    )
    lines.append(
        " win_*: 8-frame windows' mean speed [m/s], step-speed variation and bend (profile.py); "
        "stop: share of standing rows)"
    )
    return lines


def render(fit: BehaviourFit, command: str) -> str:
    """The overlay file's text."""
    return to_toml(fit.table, header="\n".join(header_lines(fit, command)))
