"""Every file under results/ says where it came from: an envelope (tpsim.format.provenance) whose
command names a committed script or command; and the benchmarks' shared timer and writer."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from benchmarks import _result
from benchmarks.envelopes import check, command_problems, result_files, tracked_files
from tpsim.format import provenance

TRACKED = {"benchmarks/io_speed.py", "examples/ppo_crossroad.py"}


def test_every_result_file_has_an_envelope_naming_a_committed_command() -> None:
    assert result_files(), "no result files found"
    assert check() == []


def _write_results(root: Path, command: str) -> None:
    env = provenance.envelope(command, threads=1)
    (root / "figs").mkdir()
    (root / "figs" / "a.png").write_bytes(b"png")
    (root / "r.md").write_text(provenance.md_header({**env, "files": ["figs/*.png"]}) + "\n# r\n")
    (root / "r.json").write_text(json.dumps({"x": 1, "envelope": env}))


def test_the_check_passes_on_results_with_envelopes(tmp_path: Path) -> None:
    _write_results(tmp_path, "nice -n 10 python -m benchmarks.io_speed")
    assert check(tmp_path, tracked=TRACKED) == []


def test_the_check_fails_on_a_file_without_an_envelope(tmp_path: Path) -> None:
    _write_results(tmp_path, "python -m benchmarks.io_speed")
    (tmp_path / "bare.md").write_text("# a result without its envelope\n")
    (tmp_path / "bare.json").write_text('{"x": 1}')
    (tmp_path / "figs" / "b.gif").write_bytes(b"gif")  # not named by r.md's files
    problems = check(tmp_path, tracked=TRACKED)
    assert [p.split(":")[0] for p in problems] == ["bare.json", "bare.md", "figs/b.gif"]


def test_the_check_fails_on_an_envelope_lacking_a_field(tmp_path: Path) -> None:
    env = provenance.envelope("python -m benchmarks.io_speed")
    del env["cpu"]
    (tmp_path / "r.json").write_text(json.dumps({"envelope": env}))
    assert check(tmp_path, tracked=TRACKED) == ["r.json: the envelope lacks cpu"]


@pytest.mark.parametrize(
    "command",
    [
        "python -m benchmarks.io_speed",
        "nice -n 10 .venv/bin/python -m benchmarks.io_speed --x 1",
        "python examples/ppo_crossroad.py --out results/p",
        "tpsim sweep --config sweeps/density.toml",
        "make demo",
        "python -m benchmarks.io_speed & python -m benchmarks.io_speed; wait",
        "TPSIM_APOLLO_DIR=/data python -m benchmarks.io_speed (a remark)",
        "python -m tpsim.cli.main evaluate --model cv",
    ],
)
def test_a_command_naming_committed_code_passes(command: str) -> None:
    assert command_problems(command, TRACKED) == []


@pytest.mark.parametrize(
    "command",
    [
        "python -m benchmarks.not_committed",
        "python scratch.py",
        "tpsim frobnicate",
        "make nothing",
        "./run.sh",
        "python -m benchmarks.io_speed; rm -rf results",
        "",
    ],
)
def test_a_command_naming_anything_else_fails(command: str, tmp_path: Path) -> None:
    if not command:  # an empty command is caught by the check, not by the parser
        (tmp_path / "r.json").write_text(json.dumps({"envelope": provenance.envelope("")}))
        assert check(tmp_path, tracked=TRACKED) == ["r.json: the envelope has no command"]
        return
    assert command_problems(command, TRACKED)


def test_the_benchmarks_named_by_results_are_committed() -> None:
    assert {
        "benchmarks/_result.py",
        "benchmarks/envelopes.py",
        "benchmarks/io_speed.py",
    } <= tracked_files()


def test_write_result_writes_both_files_with_one_envelope_relative_to_the_repository(
    tmp_path, monkeypatch
) -> None:
    monkeypatch.chdir(tmp_path)  # the working folder must not matter
    assert _result.resolve("results") == _result.ROOT / "results"
    out = tmp_path / "out"
    path = _result.write_result(
        "speed", {"s": 1.5}, "# Speed\n", out=out, threads=1, files=["speed/*.png"]
    )
    data = json.loads(path.read_text())
    md = (out / "speed.md").read_text().splitlines()
    assert data["s"] == 1.5 and md[1] == "# Speed"
    assert provenance.parse_md_header(md[0]) == data["envelope"]
    assert data["envelope"]["files"] == ["speed/*.png"] and data["envelope"]["threads"] == 1
    assert _result.read_result(path) == {"s": 1.5}
    with pytest.raises(ValueError, match="envelope"):
        _result.write_result("speed", {"envelope": 1}, out=out)


def test_timed_times_each_repeat_and_keeps_the_value() -> None:
    calls = []
    t = _result.timed(lambda x: calls.append(x) or x * 2, 21, repeats=3, warmup=2)
    assert (
        len(calls) == 5
        and t.value == 42
        and len(t.wall_s) == len(t.cpu_s) == len(t.thread_cpu_s) == 3
    )
    assert t.best == min(t.wall_s) <= t.median and t.best_cpu >= 0


def test_the_command_line_of_a_benchmark_is_its_module() -> None:
    script = str(_result.ROOT / "benchmarks" / "io_speed.py")
    assert (
        _result.command_line([script, "--out", "a b"])
        == "python -m benchmarks.io_speed --out 'a b'"
    )
