"""The prediction-quality ladder in closed loop, at scale: cells of seeded episodes split into
chunks that any executor can run (``tpsim.sweep.executors``: a process pool or Ray), cached on
disk.

A cell is (env, scenario family, perception, density, predictor) over seeds ``0 .. N-1``; its
chunks are ``LadderTask`` s of ``chunk`` seeds each. ``run_chunk`` runs one and writes its full
episode logs (per-step lists included) under ``chunks/`` (scratch, not for commits);
``assemble`` turns a cell's chunks into the cell file: the summary over all its episodes
(``tpsim.planning.summary``) and the per-episode outcomes (``closed_loop.episode_dicts``),
which is what the report reads. A cell file (``cell_json``) lists the episodes as a column list and
one row per line, so that a 300-episode cell stays a few hundred lines; ``read_cell`` gives the
rows back as dicts. Rerunning a cell reuses the chunks already there, unless
told to overwrite them (a re-shipped checkpoint: the TP cells).
"""

from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from tpsim.planning.closed_loop import EpisodeLog, episode_dicts, summarize

LADDER = ("oracle", "trafficpredict", "kalman", "cv", "cv+noise0.5", "cv+noise1", "none")


@dataclass(frozen=True)
class LadderTask:
    """One chunk of one cell: seeds ``first .. first + count - 1``; ``root`` is the cells folder."""

    env: str
    family: str
    observation: str
    density: float
    predictor: str
    first: int
    count: int
    root: str

    @property
    def cell(self) -> str:
        """The cell's file stem: ``<Env>_<family>_<observation>_d<density>_<predictor>``."""
        return cell_name(self.env, self.family, self.observation, self.density, self.predictor)

    @property
    def path(self) -> Path:
        """This chunk's log file."""
        return (
            Path(self.root)
            / "chunks"
            / self.cell
            / f"seeds_{self.first:05d}_{self.first + self.count - 1:05d}.json"
        )


def cell_name(env: str, family: str, observation: str, density: float, predictor: str) -> str:
    """A file stem for a cell (``+``, ``*`` and ``/`` spelled out)."""
    obs = observation.replace("*", "x").replace("/", "_")
    return f"{env.split('/')[-1]}_{family}_{obs}_d{density:g}_{predictor.replace('+', '_')}"


def chunks(
    env: str,
    family: str,
    observation: str,
    density: float,
    predictor: str,
    episodes: int,
    chunk: int,
    root: Path,
) -> list[LadderTask]:
    """The chunks of a cell of ``episodes`` seeds (0 .. episodes-1)."""
    return [
        LadderTask(
            env, family, observation, density, predictor, a, min(chunk, episodes - a), str(root)
        )
        for a in range(0, episodes, chunk)
    ]


def _cpu() -> float:
    """[s] CPU time of this process and of its finished children (the SUMO oracle's forked
    lookaheads)."""
    t = os.times()
    return t.user + t.system + t.children_user + t.children_system


def run_chunk(task: LadderTask) -> dict[str, Any]:
    """Run one chunk (one CPU thread for torch) and write its logs; returns ``{"path",
    "wall_s"}``."""
    import torch

    from tpsim.format.io import write_atomic
    from tpsim.format.jsonio import to_json
    from tpsim.planning.closed_loop import evaluate

    torch.set_num_threads(
        1
    )  # TP in the loop on one thread: extra threads only spin on a shared machine
    c0 = _cpu()
    summary, logs = evaluate(
        task.env,
        task.predictor,
        task.count,
        seed=task.first,
        density=task.density,
        observation=task.observation,
        scenario_family=task.family,
    )
    cpu = _cpu() - c0
    task.path.parent.mkdir(parents=True, exist_ok=True)
    payload = {
        "task": asdict(task),
        "wall_s": summary["wall_s"],
        "cpu_s": cpu,
        "logs": [asdict(lg) for lg in logs],
    }
    write_atomic(task.path, to_json(payload).encode())
    return {"path": str(task.path), "wall_s": summary["wall_s"], "cpu_s": cpu}


def _log(d: dict[str, Any]) -> EpisodeLog:
    """An ``EpisodeLog`` back from JSON, where an infinite TTC (no conflict) was written as null."""
    for key in ("ttc", "score_ttc"):
        d[key] = [float("inf") if v is None else v for v in d[key]]
    return EpisodeLog(**d)


def assemble(tasks: list[LadderTask]) -> dict[str, Any]:
    """The cell file of one cell's chunks (all present): summary plus ``episodes_detail``."""
    logs: list[EpisodeLog] = []
    wall = cpu = 0.0
    for t in sorted(tasks, key=lambda t: t.first):
        data = json.loads(t.path.read_text())
        logs += [_log(d) for d in data["logs"]]
        wall += float(data["wall_s"])
        cpu += float(data.get("cpu_s", data["wall_s"]))
    t0 = tasks[0]
    out = summarize(logs)
    out.update(
        {
            "env": t0.env,
            "scenario_family": t0.family,
            "observation": t0.observation,
            "density": t0.density,
            "predictor": t0.predictor,
            "wall_s": wall,
            "cpu_s": cpu,
            "episodes_detail": episode_dicts(logs),
        }
    )
    return out


def cell_json(cell: dict[str, Any], envelope: dict[str, Any] | None = None) -> str:
    """The text of a cell file: the summary keys (one per line), ``"envelope"`` if given, and
    ``episodes_detail`` as ``{"columns": [...], "rows": [[...], ...]}`` with one episode per
    line."""
    from tpsim.format.jsonio import to_json

    eps = cell["episodes_detail"]
    columns = sorted({k for e in eps for k in e})
    head = {k: v for k, v in cell.items() if k != "episodes_detail"}
    if envelope is not None:
        head["envelope"] = envelope
    mark = '"@episodes@"'  # a string no summary holds, replaced by the rows
    text = to_json({**head, "episodes_detail": mark[1:-1]}, indent=1)
    if text.count(mark) != 1:
        raise ValueError("cell_json: the summary holds the placeholder")
    rows = ",\n".join(to_json([e.get(k) for k in columns], indent=None).rstrip() for e in eps)
    return text.replace(
        mark,
        '{"columns": ' + to_json(columns, indent=None).rstrip() + ', "rows": [\n' + rows + "\n]}",
    )


def read_cell(path: str | os.PathLike[str]) -> dict[str, Any]:
    """A cell file (``cell_json``) with ``episodes_detail`` back as a list of dicts."""
    c = json.loads(Path(path).read_text(encoding="utf-8"))
    d = c["episodes_detail"]
    if isinstance(d, dict):
        c["episodes_detail"] = [dict(zip(d["columns"], r, strict=True)) for r in d["rows"]]
    return c


def ranks(x: Any) -> Any:
    """Ranks 1..n of ``x`` ``[n]``, ties given their mean rank."""
    import numpy as np

    x = np.asarray(x, dtype=np.float64)
    order = np.argsort(x, kind="stable")
    r = np.empty(len(x))
    r[order] = np.arange(1, len(x) + 1)
    for v in np.unique(x):
        same = x == v
        if same.sum() > 1:
            r[same] = r[same].mean()
    return r


def spearman(x: Any, y: Any) -> float:
    """Spearman's rank correlation of ``x`` and ``y`` ``[n]`` (NaN if either is constant or n <
    3)."""
    import numpy as np

    if len(x) < 3:
        return float("nan")
    rx, ry = ranks(x), ranks(y)
    if rx.std() == 0 or ry.std() == 0:
        return float("nan")
    return float(np.corrcoef(rx, ry)[0, 1])


def paired_difference(
    a: Any, b: Any, rng: Any, resamples: int = 2000
) -> tuple[float, float, float]:
    """Mean of ``a - b`` over paired episodes ``[n]`` and its 95 % percentile-bootstrap interval."""
    import numpy as np

    d = np.asarray(a, dtype=np.float64) - np.asarray(b, dtype=np.float64)
    if d.size == 0:
        return float("nan"), float("nan"), float("nan")
    idx = rng.integers(0, d.size, size=(resamples, d.size))
    means = d[idx].mean(axis=1)
    return float(d.mean()), float(np.quantile(means, 0.025)), float(np.quantile(means, 0.975))
