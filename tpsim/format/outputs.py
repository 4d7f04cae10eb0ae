"""Output paths: checked before any work, written through unique temporary names, published whole.

Every command's outputs follow these rules (the README's "How a command ends"):

- ``check_output_file`` / ``check_output_folder`` run before any work. They refuse a path that
  cannot be written (under a file, an unwritable place, a name longer than the file system's
  ``NAME_MAX``), an existing file without ``overwrite``, a file that is one of the command's
  inputs, a folder tpsim did not write, and anything that is not a regular file or folder
  (``/dev/null``, a FIFO).
- A symbolic link given as an output is written through: its target is replaced, the link stays.
- Temporary names are ``.<name>.<pid>.<random>.tmp`` beside the output (``<name>`` cut so that the
  whole stays within ``NAME_MAX``): unique per process, so concurrent writers never share one,
  and a writer that was SIGKILLed is recognised by its pid (``remove_stale_temporaries``).
- A file is published by ``rename`` when it may replace an existing one, else by ``link``, which
  fails when the name exists: of two writers racing for a new name, exactly one wins and the
  other reports that the file exists.
- Errors name the user's path, never a temporary one.
"""

from __future__ import annotations

import contextlib
import errno
import glob
import os
import re
import shutil
import tempfile
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path

from tpsim.errors import FormatError, TpsimError

NAME_MAX = (
    255  # [bytes] of one path component (Linux, macOS); os.pathconf gives the file system's own
)
_TEMP_RESERVE = (
    48  # [bytes] a temporary name adds: dots, pid, mkstemp's 8 random characters, ".tmp", a suffix
)

Marker = str | Callable[[Path], bool]


def umask_mode(folder: bool = False) -> int:
    """The mode a plain ``open``/``mkdir`` would give under the current umask (0o644 / 0o755 for
    022).

    ``mkstemp``/``mkdtemp`` create 0o600 / 0o700 whatever the umask; outputs renamed into place
    get this mode instead, like any other file the user creates.
    """
    mask = os.umask(0)
    os.umask(mask)
    return (0o777 if folder else 0o666) & ~mask


def _cut(name: str, limit: int) -> str:
    """``name`` cut to at most ``limit`` bytes (file system encoding), never inside a character."""
    raw = os.fsencode(name)
    if len(raw) <= limit:
        return name
    return raw[:limit].decode("utf-8", errors="ignore")


def temp_stem(name: str) -> str:
    """``name`` as temporary names beside it spell it (cut to leave room for the rest within
    ``NAME_MAX``)."""
    return _cut(name, NAME_MAX - _TEMP_RESERVE)


def temp_prefix(name: str) -> str:
    """``.<name>.<pid>.``: the start of this process's temporary names for output ``name``."""
    return f".{temp_stem(name)}.{os.getpid()}."


def name_max(folder: Path) -> int:
    """The longest file name [bytes] the file system of ``folder`` (or its nearest existing
    ancestor) takes."""
    try:
        return int(os.pathconf(_nearest_existing(folder), "PC_NAME_MAX"))
    except (OSError, ValueError, AttributeError):
        return NAME_MAX


def write_through(path: str | os.PathLike[str]) -> Path:
    """``path``, or the target of ``path`` when it is a symbolic link (outputs replace the
    target)."""
    path = Path(path)
    return Path(os.path.realpath(path)) if path.is_symlink() else path


def _nearest_existing(path: Path) -> Path:
    return _nearest_existing_safe(path)


def _check_names(out: Path, shown: Path, option: str) -> None:
    """Every component of ``out`` still to be made fits the file system (before anything asks it
    about ``out``)."""
    parent = _nearest_existing_safe(out)
    limit = name_max(parent)
    for part in (out, *out.parents):
        if part == parent:
            break
        size = len(os.fsencode(part.name))
        if size > limit:
            raise FormatError(
                str(shown),
                0,
                f"{option}: name too long ({size} bytes; the file system takes at most {limit})",
            )


def _nearest_existing_safe(path: Path) -> Path:
    """The nearest existing ancestor of ``path`` (``path`` itself if it exists), even where a name
    is too long."""
    for part in (path, *path.parents):
        try:
            if part.exists():
                return part
        except OSError:  # ENAMETOOLONG
            continue
    return Path(path.anchor or ".")


def _check_place(out: Path, shown: Path, option: str) -> None:
    """``out``'s nearest existing ancestor is a writable folder."""
    parent = _nearest_existing(out.parent)
    if not parent.is_dir():
        raise FormatError(str(shown), 0, f"cannot create {option}: {parent} is not a folder")
    try:  # a real write: a read-only mount or ACLs are not visible to os.access (nor to root)
        os.rmdir(tempfile.mkdtemp(dir=parent, prefix=".tpsim-probe-"))
    except OSError as exc:
        raise FormatError(
            str(shown), 0, f"cannot write {option} into {parent}: {exc.strerror or exc}"
        ) from None


def same_path(a: str | os.PathLike[str], b: str | os.PathLike[str]) -> bool:
    """Whether ``a`` and ``b`` name the same file (through links), or would once created."""
    try:
        return os.path.samefile(a, b)
    except OSError:
        return os.path.realpath(a) == os.path.realpath(b)


def check_output_file(
    out: str | os.PathLike[str],
    *,
    overwrite: bool,
    option: str = "--out",
    inputs: Iterable[str | os.PathLike[str]] = (),
) -> Path:
    """Refuse an output file that cannot or may not be written, before any work; returns the path to
    write.

    Refused: a folder, something that is not a regular file, an existing file without
    ``overwrite``, one of ``inputs``, a name too long, a place that cannot be written. A
    symbolic link is written through (the returned path is its target).
    """
    shown = Path(out)
    _check_names(shown, shown, option)
    target = write_through(shown)
    for src in inputs:
        if same_path(target, src):
            raise FormatError(
                str(shown), 0, f"{option} is the input file {src}; choose another output name"
            )
    if target.exists():
        if target.is_dir():
            raise FormatError(str(shown), 0, f"{option} is a folder; give a file name")
        if not target.is_file():
            raise FormatError(
                str(shown), 0, f"{option} exists and is not a regular file; refusing to replace it"
            )
        if not overwrite:
            raise FormatError(str(shown), 0, "exists (pass --overwrite to replace it)")
    _check_place(target, shown, option)
    return target


def check_output_folder(
    out: str | os.PathLike[str],
    *,
    overwrite: bool,
    marker: Marker,
    option: str = "--out",
    expect: str | None = None,
) -> Path:
    """Refuse an output folder that cannot be written, before any work is done; returns the folder
    to write.

    ``out`` may not exist (its nearest existing ancestor must be a writable folder), or be a folder
    that tpsim wrote (it holds the file ``marker``, or ``marker(folder)`` is true; ``expect`` says
    what that means in the error) when ``overwrite`` is set. A file, a foreign folder, a read-only
    place, a path under a regular file or a name too long are ``TpsimError``s naming ``option``. A
    symbolic link is written through.
    """
    shown = Path(out)
    _check_names(shown, shown, option)
    target = write_through(shown)
    if target.exists() or target.is_symlink():
        if not target.is_dir():
            raise FormatError(
                str(shown), 0, f"{option} exists and is not a folder; refusing to replace it"
            )
        if not overwrite:
            raise FormatError(
                str(shown), 0, "output folder exists (pass --overwrite to replace it)"
            )
        ours = marker(target) if callable(marker) else (target / marker).is_file()
        if not ours:
            what = (
                f"no {marker}" if isinstance(marker, str) else (expect or "not one of its outputs")
            )
            verb = "replace it" if isinstance(marker, str) else "write into it"
            raise FormatError(
                str(shown), 0, f"not an output folder tpsim wrote ({what}); refusing to {verb}"
            )
    _check_place(target, shown, option)
    return target


def _cannot_write(path: Path, exc: OSError) -> FormatError:
    return FormatError(str(path), 0, f"cannot write: {exc.strerror or exc}")


def _about(exc: OSError, tmp: str | Path) -> bool:
    """Whether ``exc`` concerns the temporary ``tmp`` (or names no file), not some input read
    meanwhile."""
    names = [n for n in (exc.filename, getattr(exc, "filename2", None)) if n]
    return not names or any(os.fsdecode(n).startswith(os.fspath(tmp)) for n in names)


def publish(tmp: str | os.PathLike[str], path: Path, *, overwrite: bool = True) -> None:
    """Move the finished file ``tmp`` to ``path``: a rename (``overwrite``), else a link that fails
    if ``path`` exists."""
    if overwrite:
        os.replace(tmp, path)
        return
    try:
        os.link(tmp, path)
    except FileExistsError:
        raise FormatError(str(path), 0, "exists (pass --overwrite to replace it)") from None
    except OSError as exc:  # a file system without hard links: check, then rename
        if exc.errno not in (
            errno.EPERM,
            errno.ENOTSUP,
            errno.EOPNOTSUPP,
            errno.EMLINK,
            errno.EXDEV,
        ):
            raise
        if path.exists():
            raise FormatError(str(path), 0, "exists (pass --overwrite to replace it)") from None
        os.replace(tmp, path)
        return
    os.unlink(tmp)


@contextlib.contextmanager
def atomic_output(
    path: str | os.PathLike[str], suffix: str = "", *, overwrite: bool = True
) -> Iterator[Path]:
    """A temporary path beside ``path`` to write to (for writers that take a file name); published
    on success.

    ``suffix`` ends the temporary name (``.png``: writers that pick the format by it). Any
    failure removes the temporary file; an ``OSError`` is reported naming ``path``.
    """
    path = write_through(path)
    try:
        fd, tmp = tempfile.mkstemp(
            dir=path.parent, prefix=temp_prefix(path.name), suffix=".tmp" + suffix
        )
        os.close(fd)
        os.chmod(tmp, umask_mode())
    except OSError as exc:
        raise _cannot_write(path, exc) from None
    try:
        yield Path(tmp)
        publish(tmp, path, overwrite=overwrite)
    except OSError as exc:
        Path(tmp).unlink(missing_ok=True)
        if not _about(exc, tmp) and exc.filename != str(path):
            raise
        raise _cannot_write(path, exc) from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_atomic(path: str | os.PathLike[str], data: bytes, *, overwrite: bool = True) -> None:
    """Write bytes to ``path`` through a temporary file in the same folder, then publish it (umask's
    mode).

    Without ``overwrite`` an existing ``path`` is an error (checked atomically, see ``publish``).
    """
    with atomic_output(path, overwrite=overwrite) as tmp, open(tmp, "wb") as fh:
        fh.write(data)


def replace_folder(tmp: Path, out: Path, *, overwrite: bool = True) -> None:
    """Move the finished folder ``tmp`` to ``out``, replacing an existing ``out`` (same file
    system).

    The old folder is first renamed aside, so ``out`` is at every moment either the old or the new
    complete folder (or, for the instant between two renames, the old one under a hidden name).
    Without ``overwrite`` an ``out`` that appeared meanwhile (a concurrent writer) is an error.
    """
    if not overwrite:
        try:
            if out.exists():
                raise FileExistsError(errno.EEXIST, "exists", str(out))
            os.rename(tmp, out)  # fails on a non-empty folder that appeared since the check
        except OSError as exc:
            if exc.errno in (errno.EEXIST, errno.ENOTEMPTY):
                raise FormatError(
                    str(out), 0, "output folder exists (pass --overwrite to replace it)"
                ) from None
            raise
    elif out.exists():
        trash = Path(tempfile.mkdtemp(dir=out.parent, prefix=temp_prefix(out.name), suffix=".old"))
        os.replace(out, trash / "old")
        os.replace(tmp, out)
        shutil.rmtree(trash, ignore_errors=True)
    else:
        os.replace(tmp, out)


@contextlib.contextmanager
def staged_folder(out: str | os.PathLike[str], *, overwrite: bool = True) -> Iterator[Path]:
    """A hidden sibling folder of ``out`` to build the output in; it replaces ``out`` on success
    (without ``overwrite``: only if ``out`` still does not exist).

    On any failure the sibling is removed and ``out`` is left as it was; a SIGKILL leaves the
    sibling, which ``remove_stale_temporaries`` deletes on the next write.
    """
    out = write_through(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    remove_stale_temporaries(out)
    try:
        tmp = Path(tempfile.mkdtemp(dir=out.parent, prefix=temp_prefix(out.name), suffix=".tmp"))
        os.chmod(tmp, umask_mode(folder=True))  # mkdtemp's 0700 would survive the rename
    except OSError as exc:
        raise _cannot_write(out, exc) from None
    try:
        yield tmp
        replace_folder(tmp, out, overwrite=overwrite)
    except OSError as exc:
        shutil.rmtree(tmp, ignore_errors=True)
        if not _about(exc, tmp) and exc.filename != str(out):
            raise
        raise _cannot_write(out, exc) from None
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # someone else's process: alive
        return True
    return True


def remove_stale_temporaries(out: Path) -> int:
    """Delete temporary siblings of ``out`` (files or folders) left by a writer that was killed;
    returns how many.

    Only a SIGKILL in the middle of a write leaves one (every other ending removes it); the
    writer's pid is in the name, so what a running writer is building is left alone.
    """
    cut = temp_stem(out.name)
    pattern = re.compile(rf"\.{re.escape(cut)}\.(\d+)\.[A-Za-z0-9_]+\.(tmp|old)(\.[A-Za-z0-9]+)?")
    removed = 0
    for path in out.parent.glob(f".{glob.escape(cut)}.*"):
        m = pattern.fullmatch(path.name)
        if m is None or _alive(int(m.group(1))):
            continue
        if path.is_dir() and not path.is_symlink():
            shutil.rmtree(path, ignore_errors=True)
        else:
            path.unlink(missing_ok=True)
        removed += 1
    return removed


@contextlib.contextmanager
def exclusive(folder: Path, what: str) -> Iterator[None]:
    """Hold an advisory lock on ``folder`` (which must exist) while the block runs.

    A second tpsim process asking for the same folder fails at once with a one-line error
    instead of interleaving its files with ours. Where ``flock`` is missing, nothing is locked.
    """
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX
        yield
        return
    fd = os.open(folder, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise TpsimError(
                f"{folder}: another tpsim {what} is writing into this folder; wait for it to end "
                "or choose another --out"
            ) from None
        yield
    finally:
        os.close(fd)  # releases the lock


def link_tree(src: Path, dst: Path, skip: Callable[[Path], bool] = lambda p: False) -> None:
    """Recreate the folder ``src`` as ``dst`` with hard links to its files (copies where links
    fail).

    Entries for which ``skip(path)`` is true are left out (with everything below them).
    """
    dst.mkdir(exist_ok=True)
    os.chmod(dst, src.stat().st_mode & 0o7777)
    for entry in sorted(src.iterdir()):
        if skip(entry):
            continue
        target = dst / entry.name
        if entry.is_dir() and not entry.is_symlink():
            link_tree(entry, target, skip)
        elif entry.is_symlink():
            os.symlink(os.readlink(entry), target)
        else:
            try:
                os.link(entry, target)
            except OSError:
                shutil.copy2(entry, target)
