"""Output paths: checked before work, unique temporary names within NAME_MAX, published whole,
errors that name the user's path."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from tpsim.errors import FormatError, TpsimError
from tpsim.format.outputs import (
    NAME_MAX,
    atomic_output,
    check_output_file,
    check_output_folder,
    exclusive,
    remove_stale_temporaries,
    staged_folder,
    temp_prefix,
    write_atomic,
)


def test_temporary_names_of_a_long_name_stay_within_name_max(tmp_path: Path) -> None:
    name = "n" * 250 + ".txt"  # a legal name; ".<name>.<random>.tmp" would not be
    write_atomic(tmp_path / name, b"data")
    assert (tmp_path / name).read_bytes() == b"data"
    with atomic_output(tmp_path / name, suffix=".png") as tmp:
        assert len(os.fsencode(tmp.name)) <= NAME_MAX and tmp.name.startswith(temp_prefix(name))
        tmp.write_bytes(b"png")
    with staged_folder(tmp_path / ("d" * 254)) as folder:
        assert len(folder.name) <= NAME_MAX
        (folder / "f").write_text("x")
    assert sorted(len(p.name) for p in tmp_path.iterdir()) == [254, 254]


def test_temporary_names_carry_the_pid_and_differ(tmp_path: Path) -> None:
    with atomic_output(tmp_path / "a.gif") as one, atomic_output(tmp_path / "a.gif") as two:
        assert one != two and f".{os.getpid()}." in one.name
        one.write_bytes(b"one")
        two.write_bytes(b"two")
    assert (
        tmp_path / "a.gif"
    ).read_bytes() == b"one"  # the last to finish (the outer block) wins, whole
    assert [p.name for p in tmp_path.iterdir()] == ["a.gif"]


def test_a_race_for_a_new_name_has_one_winner(tmp_path: Path) -> None:
    """Two writers that both found the name free: the first to finish publishes, the other is told
    it exists."""
    out = tmp_path / "clip.gif"
    first = atomic_output(out, overwrite=False)
    second = atomic_output(out, overwrite=False)
    a, b = first.__enter__(), second.__enter__()
    a.write_bytes(b"first")
    b.write_bytes(b"second")
    first.__exit__(None, None, None)
    with pytest.raises(FormatError, match="exists .pass --overwrite"):
        second.__exit__(None, None, None)
    assert out.read_bytes() == b"first" and [p.name for p in tmp_path.iterdir()] == ["clip.gif"]


def test_errors_name_the_users_path_not_a_temporary_one() -> None:
    with pytest.raises(FormatError) as info:
        write_atomic(Path("/proc/tpsim-test.txt"), b"x")  # /proc refuses new files even to root
    assert str(info.value).startswith("/proc/tpsim-test.txt: cannot write") and ".tmp" not in str(
        info.value
    )


def test_output_file_checks(tmp_path: Path) -> None:
    data = tmp_path / "data.txt"
    data.write_text("precious")
    (tmp_path / "folder").mkdir()
    cases = {
        "the input": (data, True, "is the input file"),
        "an existing file": (data, False, "exists (pass --overwrite"),
        "a folder": (tmp_path / "folder", True, "is a folder"),
        "a device": (Path("/dev/null"), True, "not a regular file"),
        "under a file": (data / "x.txt", True, "is not a folder"),
        "a name too long": (tmp_path / ("x" * 256), True, "name too long (256 bytes"),
        "a folder name too long": (
            tmp_path / ("y" * 300) / "r.txt",
            True,
            "name too long (300 bytes",
        ),
    }
    for case, (out, overwrite, message) in cases.items():
        with pytest.raises(FormatError, match=message.replace("(", r"\(")):
            check_output_file(
                out, overwrite=overwrite, inputs=[data] if case == "the input" else []
            )
        assert data.read_text() == "precious", case
    assert (
        check_output_file(tmp_path / "new" / "r.txt", overwrite=False) == tmp_path / "new" / "r.txt"
    )
    assert check_output_file(data, overwrite=True) == data
    assert sorted(p.name for p in tmp_path.iterdir()) == ["data.txt", "folder"]  # no probe left


def test_a_symlinked_output_is_written_through(tmp_path: Path) -> None:
    target, link = tmp_path / "target.txt", tmp_path / "link.txt"
    target.write_text("old")
    link.symlink_to(target.name)
    with pytest.raises(FormatError, match="is the input file"):
        check_output_file(link, overwrite=True, inputs=[target])
    assert check_output_file(link, overwrite=True) == target
    write_atomic(link, b"new")
    assert link.is_symlink() and target.read_text() == "new"
    run, run_link = tmp_path / "run", tmp_path / "latest"
    run.mkdir()
    (run / "metadata.json").write_text("{}")
    run_link.symlink_to(run.name)
    assert check_output_folder(run_link, overwrite=True, marker="metadata.json") == run
    with staged_folder(run_link) as tmp:
        (tmp / "metadata.json").write_text('{"new": 1}')
    assert run_link.is_symlink() and (run / "metadata.json").read_text() == '{"new": 1}'


def test_stale_temporaries_of_dead_writers_go(tmp_path: Path) -> None:
    dead = subprocess.run(
        [sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True
    )
    pid = int(dead.stdout)
    out = tmp_path / "r.txt"
    (tmp_path / f".r.txt.{pid}.abc123.tmp").write_text("half")
    (tmp_path / f".r.txt.{pid}.abc124.tmp.png").write_text("half")
    (tmp_path / f".r.txt.{pid}.abc125.tmp").mkdir()
    (tmp_path / f".r.txt.{os.getpid()}.abc126.tmp").write_text("being written")
    assert remove_stale_temporaries(out) == 3
    assert [p.name for p in tmp_path.iterdir()] == [f".r.txt.{os.getpid()}.abc126.tmp"]


def test_a_folder_is_written_by_one_process_at_a_time(tmp_path: Path) -> None:
    with exclusive(tmp_path, "sweep"):
        probe = subprocess.run(
            [
                sys.executable,
                "-c",
                "import sys; from pathlib import Path; from tpsim.format.outputs import exclusive\n"
                "try:\n    with exclusive(Path(sys.argv[1]), 'sweep'): pass\nexcept Exception as "
                "e: print(e)",
                str(tmp_path),
            ],
            capture_output=True,
            text=True,
            env={**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[2])},
        )
        assert "another tpsim sweep is writing into this folder" in probe.stdout, probe
    with exclusive(tmp_path, "sweep"):  # released
        pass
    with (
        pytest.raises(TpsimError, match="another tpsim sweep"),
        exclusive(tmp_path, "sweep"),
        exclusive(tmp_path, "sweep"),
    ):
        pass
