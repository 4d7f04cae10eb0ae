"""``tpsim inspect``: the windows and agents where predictions fail most, as a table, figures and a
page."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import typer

from tpsim.cli.common import default_data, require_data
from tpsim.cli.options import HORIZON_MAX, THREADS_MAX
from tpsim.errors import TpsimError

CASES_CSV = "cases.csv"
BATCH = (
    1024  # scenes per predict_batch call (a learned model packs them into forward calls by size)
)


def inspect(
    model: list[str] = typer.Option(
        ...,
        "--model",
        "-m",
        help="Predictor name or checkpoint path (repeat for several; the first is ranked).",
    ),
    data: Path = typer.Option(
        None,
        "--data",
        "-d",
        help="Trajectory file or folder (default: $TPSIM_APOLLO_DIR/prediction_train).",
    ),
    split: str = typer.Option(
        "all", help="Files to use: train, test (sorted index % 5 == 4) or all."
    ),
    category: str = typer.Option(
        None, "--class", help="Only agents of this class: vehicle, pedestrian or bicycle."
    ),
    stratum: str = typer.Option(
        None,
        "--stratum",
        help="Only agents of this error stratum: moving, stopped, straight, turning, interacting "
        "or free.",
    ),
    worst: int = typer.Option(
        None, min=1, help="Keep the N largest errors (default: 20, or every match of --where)."
    ),
    where: str = typer.Option(
        None,
        help='Keep cases where this holds, e.g. "ade > 3 and speed < 1" (FIELD OP NUMBER joined '
        "by \"and\"; fields: the table's numeric columns, ade/fde = the first model's).",
    ),
    versus: str = typer.Option(
        None, help="Rank by how much worse the first model is than this one (delta_ade)."
    ),
    obs: int = typer.Option(4, min=1, max=HORIZON_MAX, help="Observed frames (2 per second)."),
    pred: int = typer.Option(6, min=1, max=HORIZON_MAX, help="Predicted frames."),
    max_figures: int = typer.Option(50, min=0, help="Draw at most this many case figures."),
    out: Path = typer.Option(
        Path("runs/inspect"), help="Output folder: cases.csv, cases.md, index.html, figures/."
    ),
    threads: int = typer.Option(
        1, min=1, max=THREADS_MAX, help="CPU threads for torch (learned models)."
    ),
) -> None:
    """Find the cases with the largest errors (or the largest gap to --versus) and write a table and
    one figure per case."""
    from tpsim.datasets.splits import load_split
    from tpsim.datasets.windows import cut_windows
    from tpsim.format.tracks import CATEGORY_NAMES
    from tpsim.metrics.cases import SITUATION_FIELDS, error_fields, mine_cases, select_cases
    from tpsim.metrics.query import parse_where
    from tpsim.models.predictors.registry import make_predictor

    if category is not None and category not in CATEGORY_NAMES[:3]:
        raise TpsimError(
            f"--class: unknown class {category!r} (choose from {', '.join(CATEGORY_NAMES[:3])})"
        )
    from tpsim.metrics.strata import STRATA

    if stratum is not None and stratum not in STRATA:
        raise TpsimError(
            f"--stratum: unknown stratum {stratum!r} (choose from {', '.join(STRATA[1:])})"
        )
    predictors = {
        m: make_predictor(m, obs, pred)
        for m in dict.fromkeys([*model, *([versus] if versus else [])])
    }
    names = list(predictors)
    fields = ["frame", "agent", *error_fields(names, versus), *SITUATION_FIELDS]
    clauses = parse_where(where, fields) if where is not None else ()
    if out.exists() and not (out / CASES_CSV).is_file():
        raise TpsimError(
            f"{out}: exists and is not an inspect output folder (no {CASES_CSV}); choose another "
            "--out"
        )
    from tpsim.format.io import check_output_folder

    check_output_folder(
        out, overwrite=True, marker=CASES_CSV
    )  # a path under a file, an unwritable place
    data = require_data(data or default_data())
    windows = [w for t in load_split(data, split) for w in cut_windows(t, obs, pred)]
    if not windows:
        raise TpsimError(
            f"{data}: no window of {obs}+{pred} frames with a scored agent in split {split!r}"
        )
    if "torch" in sys.modules:  # only a learned model loads torch
        sys.modules["torch"].set_num_threads(threads)
    scenes = [w.scene() for w in windows]
    preds = {
        m: [
            q
            for lo in range(0, len(scenes), BATCH)
            for q in p.predict_batch(scenes[lo : lo + BATCH], pred)
        ]
        for m, p in predictors.items()
    }
    cases = mine_cases(windows, preds, versus=versus)
    limit = worst if worst is not None else (None if where is not None else 20)
    chosen = select_cases(
        cases,
        category=category,
        stratum=stratum,
        where=clauses,
        worst=limit,
        key="delta_ade" if versus else "ade",
    )
    what = f"{names[0]} minus {versus}" if versus else names[0]
    command = " ".join(
        [
            "tpsim inspect",
            *[f"--model {m}" for m in model],
            *([f"--versus {versus}"] if versus else []),
            f"--data {data}",
            f"--split {split}",
            *([f"--class {category}"] if category else []),
            *([f"--stratum {stratum}"] if stratum else []),
            *([f"--worst {worst}"] if worst else []),
            *([f"--where '{where}'"] if where else []),
            f"--obs {obs} --pred {pred}",
            f"--out {out}",
        ]
    )
    notes = [
        f"Produced by: {command}",
        f"{len(chosen)} of {len(cases)} scored agents in {len(windows)} windows (obs {obs} / pred "
        f"{pred}) of "
        f"{data} (split {split}); ranked by {'delta_ade' if versus else 'ade'} ({what}), largest "
        "first."
        + (f" Class: {category}." if category else "")
        + (f" Stratum: {stratum}." if stratum else "")
        + (f" Where: {where}." if where else ""),
        "ade/fde [m]: per model; stratum, speed [m/s] (mean over the window) and heading_change "
        "[deg] "
        "(observed vs future chord, 0 when either is under 0.5 m) as the error strata define them "
        "(tpsim.metrics.strata); travel [m]: distance from the last observed to the last true "
        "point, "
        "travel_<model> the same for the model's forecast; nn [m]: nearest other agent at the "
        "last observed frame.",
    ]
    _write(out, chosen, windows, preds, names, versus, notes, max_figures)
    typer.echo(
        f"{len(chosen)} cases; wrote {out / CASES_CSV}, {out / 'cases.md'}, {out / 'index.html'}"
    )


def _columns(names: list[str], versus: str | None) -> list[str]:
    cols = ["file", "frame", "agent", "class", "stratum"]
    for m in names:
        cols += [f"ade_{m}", f"fde_{m}"]
    if versus:
        cols += ["delta_ade", "delta_fde"]
    return [*cols, "travel", *(f"travel_{m}" for m in names), "speed", "heading_change", "nn"]


def _write(
    out: Path,
    chosen: list,
    windows: list,
    preds: dict,
    names: list[str],
    versus: str | None,
    notes: list[str],
    max_figures: int,
) -> None:
    """Everything into a hidden sibling folder, renamed into place when complete."""
    import csv
    import io

    from tpsim.format.io import write_atomic
    from tpsim.format.outputs import staged_folder
    from tpsim.simulators.recording import FRAMES_PER_FILE
    from tpsim.viz.case import case_figure
    from tpsim.viz.maps import map_for_run, minute_of, signal_colours, signal_states
    from tpsim.viz.page import cases_page, format_value

    cols = _columns(names, versus)
    rows = [c.row for c in chosen]
    with staged_folder(out) as tmp:
        buf = io.StringIO()
        wr = csv.writer(buf, lineterminator="\n")
        wr.writerow(["rank", *cols, "figure"])
        figures: list[str | None] = []
        roads: dict[
            str, tuple[Any, dict[str, list[str]] | None]
        ] = {}  # source -> (RoadMap or None, signal states)
        for i, c in enumerate(chosen, start=1):
            fig = None
            if i <= max_figures:
                w = windows[c.window]
                if w.source not in roads:
                    road = map_for_run(Path(w.source)) if w.source else None
                    roads[w.source] = (
                        road,
                        signal_states(Path(w.source)) if road is not None else None,
                    )
                road, states = roads[w.source]
                lights = (
                    signal_colours(
                        road,
                        states,
                        minute_of(w.source) * FRAMES_PER_FILE + w.start_frame + w.obs - 1,
                    )
                    if road is not None
                    else None
                )
                r = c.row
                errs = ", ".join(
                    f"{m} ADE {r[f'ade_{m}']:.2f} / FDE {r[f'fde_{m}']:.2f} m" for m in names
                )
                title = (
                    f"#{i} {r['file']} frame {r['frame']} agent {r['agent']} ({r['class']})\n{errs}"
                )
                fig = f"figures/case_{i:03d}.png"
                case_figure(
                    w,
                    c.agent,
                    {m: preds[m][c.window] for m in names},
                    road,
                    title,
                    tmp / fig,
                    signals=lights,
                )
            figures.append(fig)
            wr.writerow([i, *(format_value(c.row.get(k)) for k in cols), fig or ""])
        write_atomic(tmp / CASES_CSV, buf.getvalue().encode())
        md = [
            "# Worst cases",
            "",
            *[f"{n}\n" for n in notes],
            "| # | " + " | ".join(cols) + " | figure |",
            "|" + "---|" * (len(cols) + 2),
        ]
        md += [
            f"| {i} | "
            + " | ".join(format_value(r.get(k)) for k in cols)
            + f" | {f'![]({f})' if f else ''} |"
            for i, (r, f) in enumerate(zip(rows, figures, strict=True), start=1)
        ]
        write_atomic(tmp / "cases.md", ("\n".join(md) + "\n").encode())
        page = cases_page(f"tpsim inspect: {', '.join(names)}", notes, cols, rows, figures)
        write_atomic(tmp / "index.html", page.encode())


def register(app: typer.Typer) -> None:
    app.command("inspect")(inspect)
