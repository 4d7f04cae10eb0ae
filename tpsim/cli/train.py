"""``tpsim train``: train TrafficPredict, an ablation or a learned baseline on trajectory files."""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any, Literal, cast

import typer

from tpsim.cli.common import default_data, require_data
from tpsim.cli.options import HORIZON_MAX, SEED_MAX, THREADS_MAX, number
from tpsim.config import Range
from tpsim.errors import TpsimError
from tpsim.models.predictors.registry import model_help
from tpsim.observation import LEVEL_RANGE

# the schedule flags' bounds: TrainConfig's own (tpsim.models.training.loop), which the CLI cannot
# import at
# module level without torch
LR_SCHEDULES = ("staircase", "cosine")
WARMUP_MAX = 10**9
PATIENCE_MAX = 100_000


def one_of(choices: tuple[str, ...]) -> Callable[[str], str]:
    """A typer callback accepting one of ``choices`` (a usage error, exit 2, otherwise)."""

    def check(value: str) -> str:
        if value not in choices:
            raise typer.BadParameter(f"{value!r} is not one of {', '.join(choices)}")
        return value

    return check


def train(
    model: str = typer.Option(
        "trafficpredict", "--model", "-m", help=f"{model_help(learned_only=True)}."
    ),
    data: list[Path] = typer.Option(
        None,
        "--data",
        "-d",
        help="Trajectory file or folder; repeat to mix sources "
        "(real files, `tpsim generate` output, sweep cells) [default: "
        "$TPSIM_APOLLO_DIR/prediction_train].",
    ),
    split: str = typer.Option(
        "train",
        help="Files of each source to train on: train, test or all (validation is carved out of "
        "each).",
    ),
    weights: str = typer.Option(
        None,
        help="Share of each --data source in every epoch, e.g. 0.7,0.3 [default: "
        "proportional to their windows].",
    ),
    observation: str = typer.Option(
        None,
        help="Augment: observe each training file through this observation spec "
        "(e.g. apollo) at a random level per file and epoch.",
    ),
    max_level: float = typer.Option(
        None,
        callback=number(LEVEL_RANGE),
        help="With --observation: levels are drawn from U(0, max-level) [default: 2].",
    ),
    exact_share: float = typer.Option(
        None,
        callback=number(Range(0, 1)),
        help="With --observation: the chance that a file "
        "is left exact in an epoch instead (clean tracks to learn from as well) [default: 0].",
    ),
    inputs: str = typer.Option(
        "xy",
        help="Node inputs: xy (the paper's displacements) or xy+heading+size "
        "(also the box heading and size).",
    ),
    reflect: bool = typer.Option(
        False, help="Augment: mirror each training scene with probability 1/2 (with --scene-frame)."
    ),
    epochs: int = typer.Option(10, min=1, help="Training epochs."),
    obs: int = typer.Option(4, min=1, max=HORIZON_MAX, help="Observed frames (2 per second)."),
    pred: int = typer.Option(6, min=1, max=HORIZON_MAX, help="Predicted frames."),
    seed: int = typer.Option(
        0, min=0, max=SEED_MAX, help="Seed (initialisation, order, augmentation)."
    ),
    batch_size: int = typer.Option(8, min=1, help="Scenes per batch."),
    lr: float = typer.Option(
        1e-3,
        callback=number(Range(0, 10, lo_open=True)),
        help="Initial learning rate (staircase decay per epoch).",
    ),
    max_batches: int = typer.Option(
        None, min=1, help="Batches per epoch at most (a reproducible budget)."
    ),
    max_minutes: float = typer.Option(
        None,
        callback=number(Range(0, 1e6, lo_open=True)),
        help="Stop after this many minutes (at the end of a batch; not reproducible).",
    ),
    threads: int = typer.Option(2, min=1, max=THREADS_MAX, help="CPU threads for torch."),
    full_graph: bool = typer.Option(
        False, help="Spatial edges between all agents instead of the class-pair radius (TP family)."
    ),
    scene_frame: bool = typer.Option(
        False, help="The paper's scene-frame inputs instead of each agent's own frame."
    ),
    paper_loss: bool = typer.Option(
        False, help="The paper's loss: Gaussian NLL on means and sigmas alike."
    ),
    shared_base: bool = typer.Option(
        True,
        help="TP family: per-class weights as a shared base plus class offsets "
        "(--no-shared-base: independent weights per class).",
    ),
    ema: float = typer.Option(
        None,
        callback=number(Range(0, 1, lo_open=True)),
        help="Keep an exponential moving average of the weights with this decay "
        "(e.g. 0.99) and validate and save the average.",
    ),
    swa_start: int = typer.Option(
        None,
        min=1,
        max=PATIENCE_MAX,
        help="Checkpoint averaging: from this epoch on, validate and save the mean of the "
        "weights at the end of every epoch (exclusive with --ema).",
    ),
    lr_schedule: str = typer.Option(
        "staircase",
        callback=one_of(LR_SCHEDULES),
        help="staircase (lr x 0.9 per epoch) or cosine (per batch, after --warmup "
        "batches, down to lr / 100 at the last batch).",
    ),
    warmup: int = typer.Option(
        0, min=0, max=WARMUP_MAX, help="With --lr-schedule cosine: batches of linear warm-up."
    ),
    patience: int = typer.Option(
        None,
        min=1,
        max=PATIENCE_MAX,
        help="Stop after this many epochs without a better validation ADE.",
    ),
    out: Path = typer.Option(None, help="Run folder [default: runs/<model>_o<obs>p<pred>]."),
    resume: bool = typer.Option(False, help="Continue from last.safetensors in --out."),
    overwrite: bool = typer.Option(
        False, help="Replace an existing run folder (one that tpsim train wrote)."
    ),
    progress: bool = typer.Option(True, help="Show a progress bar."),
) -> None:
    """Train a model; keeps best.safetensors (lowest validation ADE) and last.safetensors in
    --out."""
    import shutil

    import torch

    from tpsim.datasets.splits import load_split
    from tpsim.format.io import check_output_folder
    from tpsim.format.outputs import staged_folder
    from tpsim.models.networks.zoo import KINDS
    from tpsim.models.training.loop import TrainConfig
    from tpsim.models.training.loop import train as run_training

    if model not in KINDS:
        raise TpsimError(f"unknown model {model!r} (choose from {', '.join(KINDS)})")
    from tpsim.models.training.sources import parse_weights

    if observation is None:
        for flag, value in (("--max-level", max_level), ("--exact-share", exact_share)):
            if value is not None:
                raise typer.BadParameter(
                    f"{flag} applies to the observed files: give --observation too", param_hint=flag
                )
    paths = [require_data(d) for d in (data or [default_data()])]
    try:
        shares = parse_weights(weights, len(paths))
    except TpsimError as exc:
        raise typer.BadParameter(
            str(exc).removeprefix("--weights: "), param_hint="--weights"
        ) from None
    torch.set_num_threads(threads)
    out = out or Path("runs") / f"{model}_o{obs}p{pred}"
    hparams: dict = {"full_graph": True} if full_graph and KINDS[model][0] == "tp" else {}
    if scene_frame:
        hparams["agent_frame"] = False
    if inputs != "xy":
        hparams["inputs"] = inputs
    if not shared_base and KINDS[model][0] == "tp":
        hparams["shared_base"] = False
    loss: dict[str, Any] = {"nll_trains_mean": True, "ade_weight": 0.0} if paper_loss else {}
    cfg = TrainConfig(
        model=model,
        obs=obs,
        pred=pred,
        epochs=epochs,
        seed=seed,
        batch_size=batch_size,
        lr=lr,
        max_batches=max_batches,
        max_minutes=max_minutes,
        ema=ema,
        swa_start=swa_start,
        hparams=hparams,
        weights=shares,
        observation=observation,
        observation_max_level=2.0 if max_level is None else max_level,
        observation_exact_share=exact_share or 0.0,
        reflect=reflect,
        # one_of(LR_SCHEDULES) let only these through
        lr_schedule=cast(Literal["staircase", "cosine"], lr_schedule),
        warmup_batches=warmup,
        patience=patience,
        **loss,
    )
    if not resume:
        out = check_output_folder(out, overwrite=overwrite, marker="config.json")
    groups = [load_split(p, split) for p in paths]
    info = (
        {"source": str(paths[0]), "split": split}
        if len(paths) == 1
        else {"sources": [str(p) for p in paths], "split": split}
    )

    def run(folder: Path) -> dict:
        try:
            return run_training(
                cfg,
                groups[0] if len(groups) == 1 else groups,
                folder,
                resume=resume,
                progress=progress,
                log=typer.echo,
                data=info,
                sources=[{"path": str(p), "split": split} for p in paths],
            )
        except (
            TpsimError
        ) as exc:  # name the user's folder, never the hidden one the run is built in
            raise TpsimError(str(exc).replace(str(folder), str(out))) from None

    with private_torch_cache():
        if (
            out.exists() and not resume
        ):  # --overwrite of a run tpsim wrote (checked above): it stays until
            with staged_folder(out) as work:  # the new run is complete, then the two are swapped
                summary = run(work)
        else:
            created = not out.exists()
            try:
                summary = run(out)
            except BaseException:
                if created and out.is_dir() and not (out / "last.safetensors").exists():
                    shutil.rmtree(
                        out, ignore_errors=True
                    )  # nothing to resume: leave no folder behind
                raise
    typer.echo(
        f"best epoch {summary['best_epoch']} (validation ADE {summary['best_val_ade']}) -> "
        f"{out / 'best.safetensors'}"
    )


@contextlib.contextmanager
def private_torch_cache() -> Iterator[None]:
    """Point torch's compile cache at a scratch folder of this process, removed however the process
    ends.

    Building an optimizer imports ``torch._dynamo``, which creates ``$TMPDIR/torchinductor_<user>``
    (left behind for good) although tpsim compiles nothing. A ``TORCHINDUCTOR_CACHE_DIR`` the user
    set is left alone.
    """
    import os

    from tpsim.simulators.lifetime import GuardedScratch

    if "TORCHINDUCTOR_CACHE_DIR" in os.environ:
        yield
        return
    scratch = GuardedScratch("torch")  # gone even after a SIGKILL
    os.environ["TORCHINDUCTOR_CACHE_DIR"] = str(scratch.path)
    try:
        yield
    finally:
        os.environ.pop("TORCHINDUCTOR_CACHE_DIR", None)
        scratch.cleanup()


def register(app: typer.Typer) -> None:
    app.command("train")(train)
