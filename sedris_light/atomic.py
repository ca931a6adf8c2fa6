"""Atomic output: write to a temporary file in the target folder, then rename it into place.

A failed or interrupted write never leaves a partial output and never clobbers an existing one; on an ordinary
error the temporary file is removed. A target that exists and is not a regular file (a folder, a device) is refused
before anything is written, since renaming over it would replace the device node or fail half-way.
"""
from __future__ import annotations

import contextlib
import errno
import os
import signal
import stat
import tempfile
import threading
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
    except NotADirectoryError:
        blocking = next((p for p in path.parents if p.exists() and not p.is_dir()), path.parent)
        raise OutputError(f"cannot write {path}: {blocking} is not a folder", path=str(path)) from None
    except OSError as exc:
        raise OutputError(f"cannot write {path}: {exc.strerror}", path=str(path)) from None
    else:
        if not stat.S_ISREG(st.st_mode):
            raise OutputError(f"cannot write {path}: it exists and is not a regular file", path=str(path))
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        reason = f"{folder} is not a folder" if folder.exists() else f"folder {folder} does not exist"
        raise OutputError(f"cannot write {path}: {reason}", path=str(path))
    return path


@contextlib.contextmanager
def atomic_path(target: str | os.PathLike, suffix: str | None = None) -> Iterator[Path]:
    """Yield a temporary path beside ``target``; on success it is renamed onto ``target``.

    The temporary name keeps the target's suffix (USD picks its file format by suffix).
    """
    path = check_target(target)
    folder = path.parent if str(path.parent) else Path(".")
    tmp_path = None
    try:
        # Signals held from the file's creation until its name is known here: a Ctrl-C landing in between (the
        # moment a watcher sees the file appear) would otherwise leave a temporary file nobody knows to remove.
        with signals_held():
            fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.",
                                       suffix=suffix if suffix is not None else path.suffix, dir=folder)
            tmp_path = Path(tmp)
        os.close(fd)
        yield tmp_path
        _keep_mode(path, tmp_path)
        os.replace(tmp_path, path)
    except BaseException as exc:
        if tmp_path is not None:
            with signals_held(), contextlib.suppress(OSError):  # a second Ctrl-C must not skip the removal
                tmp_path.unlink()
        if isinstance(exc, OSError) and tmp_path is None:
            raise OutputError(f"cannot write {path}: {exc.strerror}", path=str(path)) from None
        raise


@contextlib.contextmanager
def signals_held():
    """Hold off SIGINT and SIGTERM where being cut short would do harm: between making a temporary file and
    knowing its name, while removing it, while pxr loads (its C++ module loader swallows a KeyboardInterrupt
    raised inside it, printing a traceback and carrying on as if Ctrl-C had not been pressed). A signal that
    arrives meanwhile is acted on, with the handler it would have met, as the block ends.

    The Python-level handlers are swapped, not the thread's signal mask: once USD has started its thread pool the
    kernel hands a blocked signal to another thread, and Python then runs the handler in the main thread anyway.
    Only the main thread can set handlers; elsewhere (a library caller's worker thread) nothing is held.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    pending: list[int] = []
    previous = {}
    for signum in (signal.SIGINT, signal.SIGTERM):
        handler = signal.getsignal(signum)
        if handler is None or handler == signal.SIG_IGN:  # not set from Python (cannot be put back), or ignored
            continue
        previous[signum] = handler
        signal.signal(signum, lambda number, frame: pending.append(number))
    try:
        yield
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)
        for signum in dict.fromkeys(pending):
            handler = previous[signum]
            if callable(handler):
                handler(signum, None)      # Python's default_int_handler raises KeyboardInterrupt, and so on
            else:
                signal.raise_signal(signum)  # SIG_DFL: what the signal would have done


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
