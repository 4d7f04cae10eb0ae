"""``tpsim generate``: simulate a scenario (SUMO or highway-env) into the trajectory format."""

from __future__ import annotations

from pathlib import Path

import typer

from tpsim.cli.options import DENSITY_RANGE, DURATION_RANGE, SEED_MAX, number


def generate(
    scenario: str | None = typer.Option(
        None,
        "--scenario",
        "-s",
        help="Scenario name (scenarios/NAME.toml) or path to a .toml file.",
    ),
    duration: float | None = typer.Option(
        None,
        "--duration",
        callback=number(DURATION_RANGE),
        help="Logged simulated time [s] (default: the scenario's).",
    ),
    density: float | None = typer.Option(
        None,
        "--density",
        callback=number(DENSITY_RANGE),
        help="Multiply every class's demand by this factor (default: the scenario's, 1).",
    ),
    seed: int | None = typer.Option(
        None, "--seed", min=0, max=SEED_MAX, help="Random seed (default: the scenario's)."
    ),
    out: Path | None = typer.Option(
        None, "--out", "-o", help="Output folder (default: runs/<scenario>)."
    ),
    net: Path | None = typer.Option(
        None, "--net", help="A SUMO .net.xml to run with random demand for every permitted class."
    ),
    observation: str | None = typer.Option(
        None,
        "--observation",
        help="Observation model: none | apollo | PATH.toml, optionally *LEVEL (apollo*2); "
        "default: the scenario's [observation] table, else none.",
    ),
    behaviour: str | None = typer.Option(
        None,
        "--behaviour",
        help="Behaviour overlay TOML (tpsim calibrate --behaviour) laid over the scenario, or "
        "none; default: the scenario's own behaviour key.",
    ),
    ground_truth: bool = typer.Option(
        False,
        "--ground-truth",
        help="Also write the exact tracks under OUT/ground_truth/ (same file names) with "
        "id_map.json.",
    ),
    overwrite: bool = typer.Option(False, "--overwrite", help="Replace an existing output folder."),
    progress: bool = typer.Option(True, "--progress/--no-progress", help="Show a progress bar."),
    list_: bool = typer.Option(False, "--list", help="List the known scenarios and exit."),
) -> None:
    """Simulate a scenario and write one 10-column file per simulated minute plus metadata.json."""
    from tpsim.format.io import check_output_folder
    from tpsim.simulators.scenario import generate_scenario, list_scenarios

    if list_:
        for name in list_scenarios():
            typer.echo(name)
        return
    if out is None:
        stem = scenario if scenario is not None else (net.name.split(".")[0] if net else "run")
        out = Path("runs") / Path(stem).stem
    check_output_folder(
        out, overwrite=overwrite, marker="metadata.json"
    )  # fail before simulating, not after
    path = generate_scenario(
        scenario,
        duration=duration,
        density=density,
        seed=seed,
        out=out,
        overwrite=overwrite,
        progress=progress,
        net=net,
        observation=observation,
        ground_truth=ground_truth,
        behaviour=behaviour,
    )
    typer.echo(f"wrote {path}")


def register(app: typer.Typer) -> None:
    app.command("generate")(generate)
