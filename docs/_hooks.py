"""MkDocs hooks: the pages made from the code and the results themselves, so that they cannot drift.

- ``commands/<name>.md``: one page per command that ``tpsim --help`` lists, holding that
  command's own ``--help`` text (plain, 100 columns), filled into the nav's "Commands" section;
- ``<!-- tpsim:command-list -->`` in a page: the list of those commands with their summaries;
- ``<!-- tpsim:include NAME.md -->``: the body of ``results/NAME.md`` (its tables), headings one
  level down, so a page quotes the numbers as the code last wrote them;
- ``<!-- tpsim:results-table -->``: every file under ``results/`` grouped by result, with its
  title and envelope (command, commit, date; backfilled or measured with versions and CPU);
- ``<!-- tpsim:predictor-table -->`` / ``<!-- tpsim:metric-table -->``: the registered predictors
  (``tpsim.models.predictors.kinds.PREDICTORS``) and metrics (``tpsim.metrics.registry.METRICS``)
  with their help text and columns, so the docs list what ``--model`` and the report really take;
- ``results/files/<path>``: the result files themselves (Markdown rendered with its envelope shown
  on top, figures, tables and pages as they are), so the site links to what the code wrote.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

from mkdocs.structure.files import File, Files

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))  # tpsim and benchmarks of this checkout

FILES_URL = "results/files"
# command -> the concept page that explains it (a command missing here still gets its page)
SEE_ALSO = {
    "validate": ("concepts/format.md", "The trajectory format"),
    "stats": ("concepts/scenarios.md", "Scenarios"),
    "calibrate": ("concepts/observation.md", "The observation model"),
    "realism": ("concepts/realism.md", "Realism"),
    "generate": ("concepts/scenarios.md", "Scenarios"),
    "evaluate": ("concepts/metrics.md", "Metrics"),
    "predict": ("concepts/predictors.md", "Predictors"),
    "train": ("concepts/training.md", "Training"),
    "sweep": ("concepts/sweeps.md", "Sweeps"),
    "plot": ("concepts/figures.md", "Figures, failure mining and clips"),
    "inspect": ("concepts/figures.md", "Figures, failure mining and clips"),
    "render": ("concepts/figures.md", "Figures, failure mining and clips"),
    "plan-eval": ("concepts/envs.md", "Envs and planners"),
}
_COMMANDS: list[tuple[str, str]] = []
_HELP: dict[str, str] = {}  # command -> its --help text, read once per build


def _help(*args: str) -> str:
    """``tpsim ARGS --help`` as a user's terminal would print it without colours."""
    env = {
        **os.environ,
        "TYPER_USE_RICH": "0",
        "COLUMNS": "100",
        "TERM": "dumb",
        "PYTHONPATH": os.pathsep.join([str(ROOT), *filter(None, [os.environ.get("PYTHONPATH")])]),
    }
    done = subprocess.run(
        [sys.executable, "-m", "tpsim.cli.main", *args, "--help"],
        capture_output=True,
        text=True,
        env=env,
        cwd=ROOT,
        timeout=120,
    )
    if done.returncode != 0:
        raise RuntimeError(f"tpsim {' '.join(args)} --help failed: {done.stderr.strip()}")
    return done.stdout.rstrip() + "\n"


def commands(text: str) -> list[tuple[str, str]]:
    """(name, summary) of every command in the ``Commands:`` section of ``tpsim --help``."""
    out: list[tuple[str, str]] = []
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if line.strip() == "Commands:") + 1
    for line in lines[start:]:
        if not line.strip():
            break
        m = re.match(r"^  (\S+)\s+(.*)$", line)
        if m:
            out.append((m.group(1), m.group(2).strip()))
        elif out:  # a wrapped summary
            out[-1] = (out[-1][0], f"{out[-1][1]} {line.strip()}")
    return out


def description(text: str) -> str:
    """The paragraph between a command's usage line and its options: its full summary (the
    ``Commands:`` list of ``tpsim --help`` cuts summaries short)."""
    body = text.split("Options:", 1)[0].split("\n", 1)[1] if "\n" in text else ""
    return " ".join(line.strip() for line in body.strip().splitlines())


def command_page(name: str) -> str:
    """The page of one command: its summary, then its ``--help`` text."""
    text = _HELP.get(name) or _help(name)
    lines = [
        f"# tpsim {name}",
        "",
        description(text),
        "",
        "```text",
        f"$ tpsim {name} --help",
        text.rstrip(),
        "```",
        "",
    ]
    if name in SEE_ALSO:
        page, title = SEE_ALSO[name]
        lines += [f"See also: [{title}](../{page}).", ""]
    lines += [
        "Generated from the CLI's own help text when the site is built (`docs/_hooks.py`).",
        "",
    ]
    return "\n".join(lines)


def on_config(config: Any) -> Any:
    """Find the commands, and fill the nav's "Commands" section with their pages."""
    _HELP.update({name: _help(name) for name, _ in commands(_help())})
    _COMMANDS[:] = [(name, description(text)) for name, text in _HELP.items()]
    pages = [{f"tpsim {n}": f"commands/{n}.md"} for n, _ in _COMMANDS]
    for entry in config["nav"] or []:
        if isinstance(entry, dict) and "Commands" in entry:
            entry["Commands"] = ["commands/index.md", *pages]
    return config


def _result_files() -> list[Path]:
    from benchmarks.envelopes import result_files

    return result_files(ROOT / "results")


def on_files(files: Files, config: Any) -> Files:
    """Add the command pages and the result files."""
    for name, _ in _COMMANDS:
        files.append(File.generated(config, f"commands/{name}.md", content=command_page(name)))
    results = ROOT / "results"
    for path in _result_files():
        rel = path.relative_to(results).as_posix()
        files.append(File.generated(config, f"{FILES_URL}/{rel}", abs_src_path=str(path)))
    return files


def _short(env: dict[str, Any]) -> tuple[str, str]:
    commit = str(env.get("commit", ""))[:10]
    date = str(env.get("date", ""))[:10]
    if env.get("backfilled"):
        kind = "backfilled (versions, CPU: not recorded)"
    else:
        versions = env.get("versions") or {}
        libs = ", ".join(
            f"{k} {versions[k]}"
            for k in ("torch", "numpy", "eclipse-sumo", "highway-env")
            if k in versions
        )
        kind = (
            f"{env.get('cpu', '?')}, {env.get('threads', '?')} thread(s), load "
            f"{env.get('load_1min', '?')}; {libs}"
        )
        if env.get("dirty") is True:
            kind += "; uncommitted changes"
    return f"`{commit}` {date}", kind


def results_table() -> str:
    """One row per result (the .md/.json of one stem, or one folder), with its envelope."""
    from tpsim.format import provenance

    results = ROOT / "results"
    groups: dict[str, list[Path]] = {}
    for path in _result_files():
        rel = path.relative_to(results)
        key = rel.parts[0] if len(rel.parts) > 1 else rel.with_suffix("").as_posix()
        if len(rel.parts) > 2 and rel.parts[0] in ("sweeps", "inspect", "closed_loop"):
            key = "/".join(rel.parts[:2])
        groups.setdefault(key, []).append(path)
    rows = ["| result | title | command | commit, date | measured on |", "|---|---|---|---|---|"]
    for key in sorted(groups):
        paths = groups[key]
        mds = [p for p in paths if p.suffix == ".md"]
        head = (mds or [p for p in paths if p.suffix == ".json"] or paths)[0]
        env = provenance.covering_envelope(head, results) or {}
        title = ""
        if head.suffix == ".md":
            title = next(
                (
                    ln[2:].strip()
                    for ln in head.read_text(encoding="utf-8").splitlines()
                    if ln.startswith("# ")
                ),
                "",
            )
        shown = [p for p in paths if p.suffix in (".md", ".json")] or paths
        links = ", ".join(
            f"[{p.relative_to(results).as_posix()}](files/{p.relative_to(results).as_posix()})"
            for p in shown
        )
        if len(paths) > 4:
            rel = head.relative_to(results).as_posix()
            links = f"[{rel}](files/{rel}) and {len(paths) - 1} more files"
        when, kind = _short(env) if env else ("", "**no envelope**")
        command = str(env.get("command", "")).replace("|", "\\|")
        rows.append(
            f"| {links} | {title.replace('|', chr(92) + '|')} | `{command}` | {when} | {kind} |"
        )
    return "\n".join(rows) + "\n"


def _envelope_box(markdown: str) -> str:
    from tpsim.format import provenance

    first, _, rest = markdown.partition("\n")
    env = provenance.parse_md_header(first)
    if env is None:
        return markdown
    when, kind = _short(env)
    box = (
        f'!!! info "Envelope"\n    Written by `{env.get("command", "")}` at {when}; {kind}.'
        + (f" {env['note']}." if env.get("note") else "")
        + "\n\n"
    )
    return first + "\n" + box + rest


def include(name: str) -> str:
    """``results/<name>`` without its envelope line and title, headings one level down, and a
    line saying which run wrote it."""
    from tpsim.format import provenance

    path = ROOT / "results" / name
    lines = path.read_text(encoding="utf-8").splitlines()
    env = provenance.parse_md_header(lines[0]) if lines else None
    body = [ln for ln in lines[1 if env else 0 :] if not ln.startswith("# ")]
    body = ["#" + ln if ln.startswith("#") else ln for ln in body]
    when, kind = _short(env) if env else ("", "no envelope")
    source = (
        f"*From [{name}](files/{name}), written by `{(env or {}).get('command', '?')}` at "
        f"{when}; {kind}.*"
    )
    return "\n".join([source, "", *body]).strip() + "\n"


def predictor_table() -> str:
    """The registered predictors: name, kind, what it does."""
    from tpsim.models.predictors.kinds import PREDICTORS

    rows = [
        f"| `{n}` | {'learned' if s.learned else 'physics'} | {s.help} |"
        for n, s in PREDICTORS.items()
    ]
    return "\n".join(["| name | kind | what it does |", "|---|---|---|", *rows])


def metric_table() -> str:
    """The registered metrics: name, section, needs, columns (as ``tpsim evaluate`` with K samples
    shows them)."""
    from tpsim.metrics.registry import METRICS

    rows = []
    for name, factory in METRICS.items():
        m = factory(6, 20)
        cols = ", ".join(c.header for c in m.columns())
        rows.append(f"| `{name}` | `{m.section}` | {', '.join(sorted(m.needs))} | {cols} |")
    return "\n".join(
        ["| name | JSON section | needs | table columns (K = 20) |", "|---|---|---|---|", *rows]
    )


def on_page_markdown(markdown: str, page: Any, config: Any, files: Files) -> str:
    """Fill the markers; show a result page's envelope."""
    markdown = re.sub(r"<!-- tpsim:include (\S+) -->", lambda m: include(m.group(1)), markdown)
    if "<!-- tpsim:command-list -->" in markdown:
        listing = "\n".join(f"- [`tpsim {n}`]({n}.md): {s}" for n, s in _COMMANDS)
        markdown = markdown.replace("<!-- tpsim:command-list -->", listing)
    if "<!-- tpsim:results-table -->" in markdown:
        markdown = markdown.replace("<!-- tpsim:results-table -->", results_table())
    if "<!-- tpsim:predictor-table -->" in markdown:
        markdown = markdown.replace("<!-- tpsim:predictor-table -->", predictor_table())
    if "<!-- tpsim:metric-table -->" in markdown:
        markdown = markdown.replace("<!-- tpsim:metric-table -->", metric_table())
    if page.file.src_uri.startswith(FILES_URL + "/"):
        markdown = _envelope_box(markdown)
    return markdown
