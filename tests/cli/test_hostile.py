"""The CLI's exception boundary: every hostile command line or input ends in a usage error (exit 2)
or one line ``tpsim: error: ...`` (exit 1), never a traceback, and leaves no partial output."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from tests.conftest import TINY
from tests.models.conftest import make_tracks
from tpsim.cli.main import main
from tpsim.errors import TpsimError
from tpsim.format.io import write_tracks

# before a fix these cases ended on this path (exit 1), not after a run
NOWHERE = "/nonexistent/tpsim-test"

USAGE_CASES = {
    "bare tpsim": [],
    "unknown command": ["nosuch"],
    "unknown option": ["evaluate", "--bogus"],
    "option without value": ["evaluate", "--obs"],
    "--obs abc": ["evaluate", "--obs", "abc"],
    "--obs 0": ["evaluate", "--obs", "0"],
    "--pred -3": ["evaluate", "--pred", "-3"],
    "--epochs 0": ["train", "--epochs", "0"],
    "--samples -1": ["evaluate", "--samples", "-1"],
    "--seed -1 (generate)": ["generate", "--scenario", "crossroad", "--seed", "-1"],
    "--seed -1 (train)": ["train", "--seed", "-1"],
    "--seed 2^40": ["evaluate", "--seed", str(2**40)],
    "--density 1e6": ["generate", "--scenario", "crossroad", "--density", "1e6"],
    "--density nan": ["generate", "--scenario", "crossroad", "--density", "nan"],
    "--density inf": ["generate", "--scenario", "crossroad", "--density", "inf"],
    "--density 0": ["generate", "--scenario", "crossroad", "--density", "0"],
    "--duration inf": ["generate", "--scenario", "crossroad", "--duration", "inf"],
    "--duration nan": ["generate", "--scenario", "crossroad", "--duration", "nan"],
    "--duration -5": ["generate", "--scenario", "crossroad", "--duration", "-5"],
    "sweep --duration nan": ["sweep", "--duration", "nan"],
    "--lr nan": ["train", "--lr", "nan"],
    "--lr 0": ["train", "--lr", "0"],
    "--ema 2": ["train", "--ema", "2"],
    "--max-minutes inf": ["train", "--max-minutes", "inf"],
    "plan-eval --density -1": ["plan-eval", "--density", "-1"],
    "stats --moving-speed inf": ["stats", "--moving-speed", "inf", "x"],
    "validate without path": ["validate"],
    "--workers 0": ["sweep", "--workers", "0"],
    "bool flag given a value": ["generate", "--overwrite=maybe"],
    # issue 23, 1: --obs / --pred bounded on every command before any array is sized (1e9 set off
    # the OOM killer)
    "predict --obs 1e9": ["predict", "--data", "x", "--out", "o.txt", "--obs", "1000000000"],
    "predict --pred 1e9": ["predict", "--data", "x", "--out", "o.txt", "--pred", "1000000000"],
    "predict --pred 1001": ["predict", "--data", "x", "--out", "o.txt", "--pred", "1001"],
    "render --obs 1001": ["render", "x", "--out", "a.gif", "--obs", "1001"],
    "render --pred 1e6": ["render", "x", "--out", "a.gif", "--pred", "1000000"],
    "evaluate --obs 1001": ["evaluate", "--data", NOWHERE, "--obs", "1001"],
    "train --pred 1001": ["train", "--data", NOWHERE, "--pred", "1001"],
    "inspect --obs 1001": ["inspect", "--model", "cv", "--data", NOWHERE, "--obs", "1001"],
    "plot --pred 1001": ["plot", "--data", "x", "--pred", "1001"],
    "sweep --obs 1001": ["sweep", "--config", f"{NOWHERE}.toml", "--obs", "1001"],
    "evaluate --samples 1e9": ["evaluate", "--data", NOWHERE, "--samples", "1000000000"],
    "predict --threads 1e9": [
        "predict",
        "--data",
        "x",
        "--out",
        "o.txt",
        "--threads",
        "1000000000",
    ],
    # 8: calibrate's seed in the same range as elsewhere, --iters a usage error
    "calibrate --seed -1": ["calibrate", "x", "--seed", "-1"],
    "calibrate --seed 1e23": ["calibrate", "x", "--seed", "99999999999999999999999"],
    "calibrate --iters 0": ["calibrate", "x", "--iters", "0"],
    # 17: weights bounded (1e308,1e308 recorded [0.0, 0.0]); observation knobs need --observation
    "train --exact-share without --observation": [
        "train",
        "--data",
        NOWHERE,
        "--exact-share",
        "0.3",
    ],
    "train --max-level without --observation": ["train", "--data", NOWHERE, "--max-level", "1"],
    "train --max-level 1e9": [
        "train",
        "--data",
        NOWHERE,
        "--observation",
        "apollo",
        "--max-level",
        "1e9",
    ],
    # 19: one range per knob, the same in every command
    "render --fps inf": ["render", "x", "--out", "a.gif", "--fps", "inf"],
    "render --fps 1e9": ["render", "x", "--out", "a.gif", "--fps", "1e9"],
    "plan-eval --density 0": ["plan-eval", "--env", "nosuch", "--density", "0"],
    "plan-eval --density 1e6": ["plan-eval", "--env", "nosuch", "--density", "1e6"],
    "sweep --density 0.5,,1": ["sweep", "--config", f"{NOWHERE}.toml", "--density", "0.5,,1"],
    "sweep --density 1e6": ["sweep", "--config", f"{NOWHERE}.toml", "--density", "1,1e6"],
    "sweep --density 1,1": ["sweep", "--config", f"{NOWHERE}.toml", "--density", "1,1"],
    "sweep --pedestrians -1": ["sweep", "--config", f"{NOWHERE}.toml", "--pedestrians", "-1"],
    "sweep --observation none,,apollo": [
        "sweep",
        "--config",
        f"{NOWHERE}.toml",
        "--observation",
        "none,,apollo",
    ],
    "sweep --seeds 1e9": ["sweep", "--config", f"{NOWHERE}.toml", "--seeds", "1000000000"],
    "sweep --workers 1e6": ["sweep", "--config", f"{NOWHERE}.toml", "--workers", "1000000"],
}


@pytest.mark.parametrize("case", list(USAGE_CASES))
def test_usage_errors_exit_2_with_a_usage_line(case: str, capsys: pytest.CaptureFixture) -> None:
    assert main(USAGE_CASES[case]) == 2
    captured = capsys.readouterr()
    assert "Traceback" not in captured.err + captured.out
    assert "Usage: tpsim" in (
        captured.out + captured.err if case == "bare tpsim" else captured.err
    )  # the help, for bare tpsim
    if case != "bare tpsim":
        assert captured.err.rstrip().splitlines()[-1].startswith("Error: ")


@pytest.mark.parametrize(
    ("weights", "message"),
    [
        (
            "1e308,1e308",
            r"--weights\[0\]: must be in \[0, 1000000\]",
        ),  # recorded as weights [0.0, 0.0]
        ("1,,1", "empty item"),
        ("1,nan", "finite"),
    ],
)
def test_train_weights_are_bounded_usage_errors(
    tmp_path: Path, weights: str, message: str, capsys: pytest.CaptureFixture
) -> None:
    empty = tmp_path / "empty"
    empty.mkdir()
    assert (
        main(
            [
                "train",
                "--data",
                str(empty),
                "--data",
                str(empty),
                "--weights",
                weights,
                "--out",
                str(tmp_path / "r"),
            ]
        )
        == 2
    )
    err = capsys.readouterr().err
    assert re.search(message, err.splitlines()[-1]) and "Traceback" not in err
    assert not (tmp_path / "r").exists()


def _one_line_error(capsys: pytest.CaptureFixture, *fragments: str) -> str:
    err = capsys.readouterr().err
    assert err.startswith("tpsim: error: ") and err.count("\n") == 1 and "Traceback" not in err, err
    for f in fragments:
        assert f in err, (f, err)
    return err


@pytest.fixture
def data(tmp_path: Path) -> Path:
    folder = tmp_path / "data"
    folder.mkdir()
    write_tracks(make_tracks(seed=0, source="t_0_frame.txt"), folder / "t_0_frame.txt")
    return folder


@pytest.mark.parametrize("name", ["../../escape", "/abs/escape", "sub/x", "..", ".hidden", "a\\b"])
def test_name_is_a_file_name_only(
    tmp_path: Path, data: Path, name: str, capsys: pytest.CaptureFixture
) -> None:
    out = tmp_path / "res"
    assert (
        main(["evaluate", "--data", str(data), "--out", str(out), "--name", name, "--no-progress"])
        == 1
    )
    _one_line_error(capsys, "must be a file name")
    assert not out.exists() and sorted(p.name for p in tmp_path.iterdir()) == ["data"]


def test_evaluate_json_is_strict(tmp_path: Path, data: Path) -> None:
    # one scored class only: the others' metrics have no value and must be null, not NaN
    assert (
        main(
            [
                "evaluate",
                "--data",
                str(data),
                "--out",
                str(tmp_path / "res"),
                "--name",
                "r",
                "--no-progress",
            ]
        )
        == 0
    )
    text = (tmp_path / "res" / "r.json").read_text()
    json.loads(text, parse_constant=lambda c: pytest.fail(f"JSON constant {c}"))


def test_export_never_writes_rows_validate_rejects(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    """An agent jumping across the bound is valid input, but its constant-velocity forecast is
    not."""
    rows = [
        f"{f} 1 1 {x} 0.0 0 4 2 1.5 0\n" for f, x in enumerate([-9e6, -9e6, -9e6, 9e6] + [9e6] * 6)
    ]
    (tmp_path / "in.txt").write_text("".join(rows))
    assert main(["validate", str(tmp_path / "in.txt")]) == 0
    capsys.readouterr()
    res, exp = tmp_path / "res", tmp_path / "pred.txt"
    assert (
        main(
            [
                "evaluate",
                "--data",
                str(tmp_path / "in.txt"),
                "--out",
                str(res),
                "--export",
                str(exp),
                "--no-progress",
            ]
        )
        == 1
    )
    _one_line_error(capsys, "pred.txt: not written", "beyond +-1e+07")
    assert not exp.exists() and not res.exists()  # refused before anything was written


def test_validate_refusals(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    empty = tmp_path / "empty"
    empty.mkdir()
    assert main(["validate", str(empty)]) == 1
    _one_line_error(capsys, "no trajectory files")
    (tmp_path / "big.txt").write_text(TINY.replace("10.000", "1e308", 1))
    assert main(["validate", str(tmp_path / "big.txt")]) == 1
    _one_line_error(capsys, "big.txt:1: position_x 1e+308 is beyond")


@pytest.mark.parametrize("command", ["evaluate", "stats", "plot"])
def test_corrupt_gzip_everywhere(
    tmp_path: Path, command: str, capsys: pytest.CaptureFixture
) -> None:
    import gzip

    data = gzip.compress(TINY.encode() * 50)
    (tmp_path / "bad.txt.gz").write_bytes(data[:15] + bytes(40) + data[55:])
    args = {
        "evaluate": [
            "evaluate",
            "--data",
            str(tmp_path),
            "--out",
            str(tmp_path / "r"),
            "--no-progress",
        ],
        "stats": ["stats", str(tmp_path)],
        "plot": ["plot", "--data", str(tmp_path), "--out", str(tmp_path / "p.png")],
    }[command]
    assert main(args) == 1
    _one_line_error(capsys, "bad.txt.gz: cannot read: ")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.txt.gz"]


def _no_simulation(*args: object, **kwargs: object) -> None:
    raise AssertionError("the simulation started although --out cannot be written")


@pytest.mark.parametrize(
    "where",
    [
        "under a file",
        "a file with --overwrite",
        "foreign folder with --overwrite",
        "unwritable place",
        "a name too long",
    ],
)
def test_generate_refuses_its_out_before_simulating(
    tmp_path: Path, where: str, capsys: pytest.CaptureFixture, monkeypatch: pytest.MonkeyPatch
) -> None:
    import tpsim.simulators.scenario

    monkeypatch.setattr(tpsim.simulators.scenario, "generate_scenario", _no_simulation)
    (tmp_path / "file").write_text("precious")
    (tmp_path / "foreign").mkdir()
    (tmp_path / "foreign" / "notes.txt").write_text("precious")
    out, extra, fragment = {
        "under a file": (tmp_path / "file" / "run", [], "is not a folder"),
        "a file with --overwrite": (
            tmp_path / "file",
            ["--overwrite"],
            "exists and is not a folder",
        ),
        "foreign folder with --overwrite": (
            tmp_path / "foreign",
            ["--overwrite"],
            "not an output folder tpsim wrote",
        ),
        "unwritable place": (Path("/proc/tpsim-test/run"), [], "cannot write --out"),
        "a name too long": (tmp_path / ("r" * 256), [], "--out: name too long (256 bytes"),
    }[where]
    assert (
        main(["generate", "--scenario", "crossroad", "--out", str(out), "--no-progress", *extra])
        == 1
    )
    _one_line_error(capsys, fragment)
    assert (tmp_path / "file").read_text() == "precious" and (
        tmp_path / "foreign" / "notes.txt"
    ).read_text() == "precious"


def test_empty_network_is_an_error(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    net = tmp_path / "empty.net.xml"
    net.write_text(
        '<?xml version="1.0" encoding="UTF-8"?>\n<net version="1.20">\n'
        '    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,0.00,0.00" '
        'origBoundary="0.00,0.00,0.00,0.00" projParameter="!"/>\n</net>\n'
    )
    assert (
        main(
            [
                "generate",
                "--net",
                str(net),
                "--duration",
                "5",
                "--out",
                str(tmp_path / "run"),
                "--no-progress",
            ]
        )
        == 1
    )
    _one_line_error(capsys, "has no route for any class")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["empty.net.xml"]


def _train(data: Path, out: Path, *extra: str) -> int:
    return main(
        [
            "train",
            "--model",
            "ed",
            "--data",
            str(data),
            "--split",
            "all",
            "--epochs",
            "1",
            "--max-batches",
            "1",
            "--threads",
            "1",
            "--out",
            str(out),
            "--no-progress",
            *extra,
        ]
    )


def test_train_refusals_leave_no_folder(
    tmp_path: Path, data: Path, capsys: pytest.CaptureFixture
) -> None:
    out = tmp_path / "run"
    assert _train(data, out) == 1  # one file: nothing to validate on
    _one_line_error(capsys, "too little data")
    assert not out.exists()
    short = tmp_path / "short"
    short.mkdir()
    write_tracks(make_tracks(n_frames=5, source="s_0"), short / "s_0_frame.txt")
    assert _train(short, out) == 1
    _one_line_error(capsys, "no training window")
    assert not out.exists()


def test_train_refuses_existing_folders(
    tmp_path: Path, data: Path, capsys: pytest.CaptureFixture
) -> None:
    write_tracks(make_tracks(seed=1, source="t_1_frame.txt"), data / "t_1_frame.txt")
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    (foreign / "keep.txt").write_text("precious")
    assert _train(data, foreign) == 1
    _one_line_error(capsys, "output folder exists (pass --overwrite")
    assert _train(data, foreign, "--overwrite") == 1
    _one_line_error(capsys, "not an output folder tpsim wrote (no config.json)")
    (tmp_path / "file").write_text("precious")
    assert _train(data, tmp_path / "file", "--overwrite") == 1
    _one_line_error(capsys, "exists and is not a folder")
    assert (foreign / "keep.txt").read_text() == "precious" and (
        tmp_path / "file"
    ).read_text() == "precious"
    run = tmp_path / "run"
    assert _train(data, run) == 0
    assert _train(data, run) == 1
    capsys.readouterr()
    assert _train(data, run, "--overwrite") == 0 and (run / "best.safetensors").exists()


def test_sweep_out_is_a_file(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    (tmp_path / "file").write_text("precious")
    assert (
        main(
            [
                "sweep",
                "--model",
                "cv",
                "--scenario",
                "crossroad",
                "--density",
                "1",
                "--seeds",
                "1",
                "--duration",
                "10",
                "--no-real",
                "--out",
                str(tmp_path / "file"),
                "--no-progress",
            ]
        )
        == 1
    )
    _one_line_error(capsys, "file")
    assert (tmp_path / "file").read_text() == "precious"


def test_a_bug_is_one_line_unless_debugging(
    tmp_path: Path, capsys: pytest.CaptureFixture, monkeypatch: pytest.MonkeyPatch
) -> None:
    import tpsim.format.io

    def broken(paths: object) -> None:
        raise ZeroDivisionError("oops\nsecond line")

    monkeypatch.setattr(tpsim.format.io, "validate_paths", broken)
    assert main(["validate", str(tmp_path)]) == 70
    err = capsys.readouterr().err
    assert (
        err == "tpsim: internal error: ZeroDivisionError: oops second line (a bug in tpsim; "
        "TPSIM_DEBUG=1 shows the traceback)\n"
    )
    monkeypatch.setenv("TPSIM_DEBUG", "1")
    with pytest.raises(ZeroDivisionError):
        main(["validate", str(tmp_path)])


def test_a_long_out_name_is_written_whole(tmp_path: Path) -> None:
    """A 250-character name is legal; the temporary sibling it is built in must be too
    (NAME_MAX)."""
    out = tmp_path / ("r" * 250)
    assert (
        main(
            [
                "generate",
                "--scenario",
                "hw-merge",
                "--duration",
                "2",
                "--seed",
                "1",
                "--out",
                str(out),
                "--no-progress",
            ]
        )
        == 0
    )
    assert (out / "metadata.json").is_file() and [p.name for p in tmp_path.iterdir()] == [out.name]


def test_sumos_own_error_lines_end_up_in_the_one_line_error(
    tmp_path: Path, capfd: pytest.CaptureFixture
) -> None:
    """SUMO writes ``Error: ...`` lines to file descriptor 2 of its worker; they must not reach the
    terminal."""
    from tpsim.resources import data_dir

    text = (data_dir("sumo_nets") / "crossroad.net.xml").read_text()
    start = text.index('<edge id="')
    end = text.index("</edge>", start) + len("</edge>")
    bad = tmp_path / "dup.net.xml"  # sumolib reads it; SUMO refuses the repeated edge
    bad.write_text(text[:end] + text[start:end] + text[end:])
    assert (
        main(
            [
                "generate",
                "--net",
                str(bad),
                "--duration",
                "5",
                "--out",
                str(tmp_path / "run"),
                "--no-progress",
            ]
        )
        == 1
    )
    err = capfd.readouterr().err
    assert err.count("\n") == 1 and err.startswith("tpsim: error: "), err
    assert "SUMO could not load the scenario: Another edge with the id" in err


def test_calibrate_checks_its_out_before_the_fit(
    tmp_path: Path, data: Path, capsys: pytest.CaptureFixture, monkeypatch: pytest.MonkeyPatch
) -> None:
    import tpsim.observation.calibrate

    def no_fit(*args: object, **kwargs: object) -> None:
        raise AssertionError("fitted although --out is refused")

    monkeypatch.setattr(tpsim.observation.calibrate, "calibrate", no_fit)
    src = data / "t_0_frame.txt"
    original = src.read_bytes()
    (tmp_path / "obs.toml").write_text("precious")
    for out, extra, fragment in (
        (src, ["--overwrite"], "is the input file"),
        (tmp_path / "obs.toml", [], "exists (pass --overwrite"),
        (Path("/proc/tpsim-test/obs.toml"), [], "cannot write --out"),
    ):
        assert main(["calibrate", str(data), "--out", str(out), *extra]) == 1
        assert ".tmp" not in _one_line_error(capsys, fragment)
    assert src.read_bytes() == original and (tmp_path / "obs.toml").read_text() == "precious"


def test_the_readme_states_the_ranges_the_code_checks() -> None:
    """Issue 23, 19: the README said density is in (0, 20] while the code allowed 100 (the ranges
    are stated in the docs' command index and observation page now)."""
    from tpsim.datasets.windows import HORIZON_RANGE
    from tpsim.observation import LEVEL_RANGE
    from tpsim.simulators.base import DENSITY_RANGE, DURATION_RANGE, SEED_RANGE
    from tpsim.viz.animation import FPS_RANGE

    docs = Path(__file__).resolve().parents[2] / "docs"
    pages = [docs / "commands" / "index.md", docs / "concepts" / "observation.md"]
    text = " ".join(" ".join(p.read_text(encoding="utf-8") for p in pages).split())
    for stated in (
        f"`--density` in {DENSITY_RANGE.describe()} on every command",
        f"`--duration` in {DURATION_RANGE.describe()} s",
        f"seeds 0 .. 2^{int(SEED_RANGE.hi).bit_length()}-1",
        f"`--obs` / `--pred` {int(HORIZON_RANGE.lo)} .. {int(HORIZON_RANGE.hi)} frames",
        f"`--fps` in {FPS_RANGE.describe()}",
        f"observation levels in {LEVEL_RANGE.describe()}",
        f"a level in {LEVEL_RANGE.describe()}",
    ):
        assert stated in text, stated


def test_the_horizon_bound_of_every_command_is_the_checkpoint_header_bound(
    capsys: pytest.CaptureFixture,
) -> None:
    """One constant: a checkpoint header at obs 1001 is refused like --obs 1001 on every command."""
    import typer.main

    from tpsim.cli.main import app
    from tpsim.datasets.windows import HORIZON_RANGE
    from tpsim.models.training.header import check_header

    group = typer.main.get_command(app)
    bounded = {}
    for name, command in group.commands.items():  # type: ignore[attr-defined]
        for param in command.params:
            if param.name in ("obs", "pred"):
                where = (
                    param if hasattr(param, "max") else param.type
                )  # typer's own option or click's IntRange
                bounded[f"{name} --{param.name}"] = (where.min, where.max)
    assert {
        "predict --obs",
        "render --pred",
        "evaluate --obs",
        "train --pred",
        "inspect --obs",
        "sweep --pred",
        "plot --obs",
    } <= set(bounded)
    assert set(bounded.values()) == {(HORIZON_RANGE.lo, HORIZON_RANGE.hi)}
    with pytest.raises(TpsimError, match=r"'obs' is 1001, not an integer in \[1, 1000\]"):
        check_header(
            "m", {"format": "tpsim-checkpoint/1", "kind": "ed", "obs": int(HORIZON_RANGE.hi) + 1}
        )
