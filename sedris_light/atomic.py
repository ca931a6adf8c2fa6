"""Atomic output: write to a temporary file in the target folder, then rename it into place.

A failed or interrupted write never leaves a partial output and never clobbers an existing one; on an ordinary
error the temporary file is removed. A target that exists and is not a regular file (a folder, a device) is refused
before anything is written, since renaming over it would replace the device node or fail half-way. So is one that is
read-only (no write permission for the one running, by its mode), as ``cp`` refuses it, unless ``force`` is given.

The temporary file is ``.<target name>.<random><suffix>``, with the target's name cut short so that the whole
stays within the file system's limit for one name (255 bytes): a target of a legal name always has a legal
temporary file. Its name, and when needed its folder's, are spelt in UTF-8 for the writer, since USD takes paths
as UTF-8 text and a Linux name need not be.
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
from .paths import shown, utf8_clean

#: The length of mkstemp's random part.
_RANDOM = 8
#: Bytes left over in a temporary name for a writer that makes a temporary file of its own beside the one it is
#: given (USD writes ``.<name>.XXXXXX`` and renames it onto ``<name>``).
_WRITER_ROOM = 16


def check_target(target: str | os.PathLike, *, force: bool = False) -> Path:
    """Refuse a target that exists and is not a regular file, or is read-only (unless ``force``), or whose folder
    is missing."""
    path = Path(os.fsdecode(target))
    name = shown(path)
    try:
        st = os.stat(path)
    except FileNotFoundError:
        pass
    except NotADirectoryError:
        blocking = next((p for p in path.parents if p.exists() and not p.is_dir()), path.parent)
        raise OutputError(f"cannot write {name}: {shown(blocking)} is not a folder", path=name) from None
    except OSError as exc:
        raise OutputError(f"cannot write {name}: {exc.strerror}", path=name) from None
    else:
        if not stat.S_ISREG(st.st_mode):
            raise OutputError(f"cannot write {name}: it exists and is not a regular file", path=name)
        if not force and is_read_only(st):
            raise OutputError(f"cannot write {name}: it exists and is read-only (force replaces it)", path=name)
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        reason = f"{shown(folder)} is not a folder" if folder.exists() else f"folder {shown(folder)} does not exist"
        raise OutputError(f"cannot write {name}: {reason}", path=name)
    return path


def is_read_only(st: os.stat_result) -> bool:
    """No write permission by the file's mode for the one running: the owner's bit for its owner, the group's
    for its group, else the others'; root (who may write anything) is held to having any write bit at all, as
    ``rm`` holds it before removing a write-protected file.

    By mode, not ``os.access``: access also says no on a read-only file system, where the write itself then fails
    with the system's own reason.
    """
    euid = os.geteuid()
    if euid == 0:
        return not st.st_mode & 0o222
    if st.st_uid == euid:
        return not st.st_mode & stat.S_IWUSR
    if st.st_gid == os.getegid() or st.st_gid in os.getgroups():
        return not st.st_mode & stat.S_IWGRP
    return not st.st_mode & stat.S_IWOTH


def name_max(folder: str | os.PathLike) -> int:
    """The longest name, in bytes, the file system of ``folder`` allows."""
    try:
        return os.pathconf(folder, "PC_NAME_MAX")
    except (OSError, ValueError):
        return 255


def temporary_affixes(name: str, suffix: str, folder: str | os.PathLike) -> tuple[str, str]:
    """(prefix, suffix) for mkstemp/mkdtemp: ``.<name>.`` and ``suffix``, the name cut short (by whole
    characters) so that prefix, random part and suffix fit in one name with room to spare (see _WRITER_ROOM),
    and spelt in UTF-8."""
    limit = name_max(folder) - _WRITER_ROOM
    if len(os.fsencode(suffix)) + _RANDOM + 2 > limit:
        suffix = ""
    tag = os.fsencode(name).decode("utf-8", "replace").replace("\ufffd", "_")
    budget = limit - len(os.fsencode(suffix)) - _RANDOM - 2
    while len(tag.encode("utf-8")) > budget:
        tag = tag[:-1]
    return f".{tag}.", suffix


@contextlib.contextmanager
def _utf8_folder(folder: Path) -> Iterator[Path]:
    """``folder`` as a path that is valid UTF-8: itself, or (a name that is not) ``/proc/self/fd/N`` of it."""
    if utf8_clean(folder) or not os.path.isdir("/proc/self/fd"):
        yield folder
        return
    fd = os.open(folder, os.O_RDONLY | os.O_DIRECTORY)
    try:
        yield Path(f"/proc/self/fd/{fd}")
    finally:
        os.close(fd)


@contextlib.contextmanager
def atomic_path(target: str | os.PathLike, suffix: str | None = None, *, force: bool = False,
                before_replace: Callable[[], None] | None = None) -> Iterator[Path]:
    """Yield a temporary path beside ``target``; on success it is renamed onto ``target``.

    The temporary name keeps the target's suffix (USD picks its file format by suffix). ``force``: replace a
    read-only target. ``before_replace``: called once the file is complete, just before it is renamed into
    place (to put what it refers to in place first); if it raises, the target is left as it was.
    """
    path = check_target(target, force=force)
    folder = path.parent if str(path.parent) else Path(".")
    prefix, tmp_suffix = temporary_affixes(path.name, suffix if suffix is not None else path.suffix, folder)
    tmp_path = None
    try:
        # Signals held from the file's creation until its name is known here: a Ctrl-C landing in between (the
        # moment a watcher sees the file appear) would otherwise leave a temporary file nobody knows to remove.
        with signals_held():
            fd, tmp = tempfile.mkstemp(prefix=prefix, suffix=tmp_suffix, dir=folder)
            tmp_path = Path(tmp)
        os.close(fd)
        with _utf8_folder(folder) as spelt:
            yield spelt / tmp_path.name
        if before_replace is not None:
            before_replace()
        _keep_mode(path, tmp_path)
        os.replace(tmp_path, path)
    except BaseException as exc:
        if tmp_path is not None:
            with signals_held(), contextlib.suppress(OSError):  # a second Ctrl-C must not skip the removal
                tmp_path.unlink()
        if isinstance(exc, OSError) and tmp_path is None:
            raise OutputError(f"cannot write {shown(path)}: {exc.strerror}", path=shown(path)) from None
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


def write_bytes(target: str | os.PathLike, data: bytes, *, force: bool = False) -> None:
    write_with(target, lambda tmp: _write_all(tmp, data), force=force)


def write_text(target: str | os.PathLike, text: str, *, force: bool = False) -> None:
    write_bytes(target, text.encode("utf-8"), force=force)


def write_with(target: str | os.PathLike, writer: Callable[[Path], None], suffix: str | None = None, *,
               force: bool = False, before_replace: Callable[[], None] | None = None) -> None:
    """Run ``writer(tmp_path)`` and rename the result into place; OS errors become :class:`OutputError`.

    ``force`` and ``before_replace``: see :func:`atomic_path`.
    """
    try:
        with atomic_path(target, suffix, force=force, before_replace=before_replace) as tmp:
            writer(tmp)
    except OutputError:
        raise
    except OSError as exc:
        raise OutputError(f"cannot write {shown(target)}: {os_reason(exc)}", path=shown(target)) from None


def os_reason(exc: OSError) -> str:
    """An OS error's reason in a user's words."""
    if exc.errno in (errno.ENOSPC, errno.EFBIG):
        return "the disk is full or the file is too large"
    return exc.strerror or str(exc)


def _write_all(tmp: Path, data: bytes) -> None:
    with open(tmp, "wb") as fh:
        fh.write(data)
        fh.flush()
        os.fsync(fh.fileno())
