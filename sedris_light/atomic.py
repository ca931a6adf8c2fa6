"""Atomic output: write to a temporary file in the target folder, then rename it into place.

A failed or interrupted write never leaves a partial output and never clobbers an existing one; on an ordinary
error the temporary file is removed. A target that exists and is not a regular file (a folder, a device) is refused
before anything is written, since renaming over it would replace the device node or fail half-way.
"""
from __future__ import annotations

import contextlib
import errno
import os
import stat
import tempfile
from pathlib import Path
from typing import Callable, Iterator

from .errors import OutputError


def check_target(target: str | os.PathLike) -> Path:
    """Refuse a target that exists and is not a regular file, or whose folder is missing."""
    path = Path(target)
    try:
        st = os.stat(path)
    except FileNotFoundError:
        pass
    except OSError as exc:
        raise OutputError(f"cannot write {path}: {exc.strerror}", path=str(path)) from None
    else:
        if not stat.S_ISREG(st.st_mode):
            raise OutputError(f"cannot write {path}: it exists and is not a regular file", path=str(path))
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        raise OutputError(f"cannot write {path}: folder {folder} does not exist", path=str(path))
    return path


@contextlib.contextmanager
def atomic_path(target: str | os.PathLike, suffix: str | None = None) -> Iterator[Path]:
    """Yield a temporary path beside ``target``; on success it is renamed onto ``target``.

    The temporary name keeps the target's suffix (USD picks its file format by suffix).
    """
    path = check_target(target)
    folder = path.parent if str(path.parent) else Path(".")
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=suffix if suffix is not None else path.suffix,
                                   dir=folder)
    except OSError as exc:
        raise OutputError(f"cannot write {path}: {exc.strerror}", path=str(path)) from None
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        yield tmp_path
        _keep_mode(path, tmp_path)
        os.replace(tmp_path, path)
    except BaseException:
        with contextlib.suppress(OSError):
            tmp_path.unlink()
        raise


def _keep_mode(path: Path, tmp_path: Path) -> None:
    # mkstemp makes the file 0600; a user expects an ordinary file (or the mode the old output had).
    try:
        mode = stat.S_IMODE(os.stat(path).st_mode)
    except FileNotFoundError:
        umask = os.umask(0)
        os.umask(umask)
        mode = 0o666 & ~umask
    os.chmod(tmp_path, mode)


def write_bytes(target: str | os.PathLike, data: bytes) -> None:
    write_with(target, lambda tmp: _write_all(tmp, data))


def write_text(target: str | os.PathLike, text: str) -> None:
    write_bytes(target, text.encode("utf-8"))


def write_with(target: str | os.PathLike, writer: Callable[[Path], None], suffix: str | None = None) -> None:
    """Run ``writer(tmp_path)`` and rename the result into place; OS errors become :class:`OutputError`."""
    try:
        with atomic_path(target, suffix) as tmp:
            writer(tmp)
    except OutputError:
        raise
    except OSError as exc:
        reason = "the disk is full or the file is too large" if exc.errno in (errno.ENOSPC, errno.EFBIG) \
            else (exc.strerror or str(exc))
        raise OutputError(f"cannot write {target}: {reason}", path=str(target)) from None


def _write_all(tmp: Path, data: bytes) -> None:
    with open(tmp, "wb") as fh:
        fh.write(data)
        fh.flush()
        os.fsync(fh.fileno())
