"""``tpsim plan-eval``: closed-loop metrics of a planner fed by a predictor in a tpsim env."""

from __future__ import annotations

from pathlib import Path

import typer

from tpsim.cli.common import check_results_folder, file_name, print_table, slug, write_result
from tpsim.cli.options import DENSITY_RANGE, SEED_MAX, number


def plan_eval(
    env: str = typer.Option(
        "tpsim/Crossroad-v0",
        "--env",
        help="Gymnasium id (tpsim/Crossroad-v0, tpsim/IntersectionPredict-v0, "
        "tpsim/MergePredict-v0, tpsim/StreetPredict-v0, tpsim/HighwayPredict-v0).",
    ),
    family: str = typer.Option(
        None,
        "--family",
        help="Scenario family of the env (Crossroad: mixed, left_turn; IntersectionPredict: "
        "yielding, left_turn; MergePredict: dense_merge, cyclist_merge; StreetPredict: "
        "pedestrian_stepout) [default: the env's first].",
    ),
    observation: str = typer.Option(
        "none",
        "--observation",
        help="Perception in the loop: none, apollo, apollo*2 or an observation TOML file (every "
        "other road user passes through it before the predictor and planner see it).",
    ),
    planner: str = typer.Option("predictive", help="Planner: predictive."),
    predictor: str = typer.Option(
        "cv",
        help="none (agents static), still, cv, kalman, trafficpredict, oracle or a checkpoint "
        "path.",
    ),
    episodes: int = typer.Option(50, min=1, help="Episodes (seeds seed, seed+1, ...)."),
    seed: int = typer.Option(0, min=0, max=SEED_MAX, help="First episode seed."),
    density: float = typer.Option(
        1.0, callback=number(DENSITY_RANGE), help="Traffic density factor."
    ),
    max_steps: int = typer.Option(
        None,
        min=1,
        help="Cut episodes after this many 0.5 s steps [default: the env's time limit].",
    ),
    out: Path = typer.Option(Path("results"), help="Folder for <name>.json and <name>.md."),
    name: str = typer.Option(
        None,
        help="Result name [default: plan_<env>_<family>_<observation>_<predictor>_d<density>].",
    ),
    progress: bool = typer.Option(True, help="Show a progress bar."),
    render: int = typer.Option(
        0,
        min=0,
        help="Record the first N episodes as GIF clips (ego, its plan, the predictions it saw) in "
        "<out>/<name>_clips/.",
    ),
) -> None:
    """Run the planner for --episodes seeded episodes and print at-fault and total collision rates
    (by class of the other party, nuPlan's fault rules), route completion, progress, TTC, comfort
    and latency, with 95 % intervals."""
    import gymnasium as gym

    import tpsim  # noqa: F401  (registers the ids)
    from tpsim.envs.registration import SPECS
    from tpsim.errors import TpsimError
    from tpsim.planning.closed_loop import episode_dicts, evaluate

    if name is not None:
        file_name(name)
    known = [i for i in gym.registry if i.startswith("tpsim/")]
    if env not in known:  # another package's env (CartPole-v1) has no traffic for a planner
        raise TpsimError(f"unknown env {env!r} (known: {', '.join(known)})")
    fam = family or SPECS[env].families[0]
    if fam not in SPECS[env].families:  # before the results folder is checked
        raise TpsimError(f"{env}: --family {fam!r} is not one of {', '.join(SPECS[env].families)}")
    name = name or slug(f"plan_{env.split('/')[-1]}_{fam}_{observation}_{predictor}_d{density:g}")
    out = check_results_folder(out, [name])  # before the episodes
    clips: list = []
    summary, logs = evaluate(
        env,
        predictor,
        episodes,
        seed=seed,
        density=density,
        max_steps=max_steps,
        planner=planner,
        progress=progress,
        render=render,
        clips=clips,
        observation=observation,
        scenario_family=family,
    )
    fam = summary["scenario_family"]
    rows = summary_rows(summary)
    print_table(
        f"{planner} + {predictor} on {env} ({fam}), perception {observation}, density {density}: "
        f"{episodes} episodes "
        f"from seed {seed}",
        ["metric", "value"],
        rows,
    )
    md = (
        "\n".join(
            [
                f"<!-- produced by: tpsim plan-eval --env {env} --family {fam} --observation "
                f"{observation} --planner {planner} "
                f"--predictor {predictor} --episodes {episodes} --seed {seed} --density "
                f"{density:g} -->",
                f"# {planner} + {predictor} on {env} ({fam}, perception {observation}, density "
                f"{density:g})",
                "",
                "| metric | value |",
                "|---|---|",
                *[f"| {a.strip()} | {b} |" for a, b in rows],
            ]
        )
        + "\n"
    )
    j, m = write_result(out, name, {**summary, "episodes_detail": episode_dicts(logs)}, md)
    typer.echo(f"wrote {j} and {m}")
    if clips:
        from tpsim.viz.animation import write_clip

        for s, frames, road in clips:
            path = write_clip(
                frames,
                out / f"{name}_clips" / f"seed{s}.gif",
                road=road,
                title=f"{planner} + {predictor} on {env}, seed {s}",
                view=_ego_view(frames),
            )
            typer.echo(f"wrote {path} ({len(frames)} frames)")


def _ego_view(frames: list, margin: float = 25.0):  # noqa: ANN202  ((lower-left, upper-right) [m])
    """A square around everywhere the ego went, ``margin`` metres wider (the ego's surroundings)."""
    import numpy as np

    from tpsim.format.geometry import square_view

    ego = np.array(
        [f.xy[f.ego] for f in frames] + [p for f in frames if f.plan is not None for p in f.plan]
    )
    return square_view(ego, margin=margin)


def _ci(summary: dict, name: str, fmt: str = ".3f", sub: str | None = None) -> str:
    """``value [low, high]`` of a summary entry with a ``_ci95`` sibling."""
    v = summary[name] if sub is None else summary[name][sub]
    lo, hi = summary[f"{name}_ci95"] if sub is None else summary[f"{name}_ci95"][sub]
    return f"{v:{fmt}} [{lo:{fmt}}, {hi:{fmt}}]"


def summary_rows(summary: dict) -> list[list[str]]:
    """The table rows of a ``tpsim.planning.summarize`` result (95 % intervals in brackets)."""
    return [
        ["at-fault collision rate", _ci(summary, "at_fault_collision_rate")],
        *[
            [f"  with {k}", _ci(summary, "at_fault_rate_by_class", sub=k)]
            for k in summary["at_fault_rate_by_class"]
        ],
        ["collision rate (any fault)", _ci(summary, "collision_rate")],
        *[
            [f"  with {k}", _ci(summary, "collision_rate_by_class", sub=k)]
            for k in summary["collision_rate_by_class"]
        ],
        [
            "collision kinds (nuPlan)",
            ", ".join(f"{k} {n}" for k, n in summary["collision_kinds"].items()) or "-",
        ],
        ["route completion", _ci(summary, "route_completion")],
        ["mean progress", _ci(summary, "mean_progress")],
        ["min TTC [s]", f"{summary['min_ttc']:.2f}"],
        ["mean episode min TTC [s]", _ci(summary, "mean_episode_min_ttc", ".2f")],
        [f"steps with TTC < {summary['ttc_bound']} s", _ci(summary, "share_steps_ttc_under_bound")],
        ["mean speed [m/s]", _ci(summary, "mean_speed", ".2f")],
        ["hard-braking rate", _ci(summary, "hard_braking_rate")],
        ["loop ADE [m]", _ci(summary, "loop_ade")],
        ["loop WSADE [m]", f"{summary['loop_wsade']:.3f}"],
        ["forecast jitter [m]", _ci(summary, "forecast_jitter")],
        ["mean score (nuPlan-style, own reference)", f"{summary['mean_score']:.3f}"],
        [
            "predictor latency [ms/step]",
            f"{summary['latency_ms_mean']:.2f} (p95 {summary['latency_ms_p95']:.2f})",
        ],
    ]


def register(app: typer.Typer) -> None:
    app.command("plan-eval")(plan_eval)
