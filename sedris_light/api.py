"""Loading a transmittal: file → bytes → tree (an adapter) → model (the checker) → lights.

:func:`check_file` never raises for bad input: every problem is an issue of the result. :func:`load` is for
commands that need a usable model (convert, evaluate): it raises :class:`InvalidTransmittal` when there are errors.
"""
from __future__ import annotations

import contextlib
import gc
import os
import stat
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

from . import formats
from .build import build
from .errors import InvalidTransmittal
from .formats import ReadFailure
from .issues import Issue, make_issue
from .lights import Light
from .model import Transmittal

#: Inputs larger than this are refused before they are read (``--max-bytes``); 100,000 lights take ~120 MB.
DEFAULT_MAX_BYTES = 1 << 30


@dataclass
class Loaded:
    path: str
    transmittal: Transmittal | None
    issues: list[Issue] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return self.transmittal is not None and not any(i.severity == "error" for i in self.issues)

    @cached_property
    def lights(self) -> list[Light]:
        from .resolve import resolve_lights
        return resolve_lights(self.transmittal) if self.transmittal is not None else []


def read_input(path: str | os.PathLike, max_bytes: int = DEFAULT_MAX_BYTES) -> bytes:
    """The bytes of an input file, or ReadFailure (missing, unreadable, empty, too large) — checked before reading."""
    name = str(path)
    try:
        st = os.stat(path)
    except FileNotFoundError:
        raise ReadFailure(make_issue("file-not-found", f"no such file: {name}", "")) from None
    except OSError as exc:
        raise ReadFailure(make_issue("file-unreadable", f"cannot read {name}: {exc.strerror}", "")) from None
    if stat.S_ISDIR(st.st_mode):
        raise ReadFailure(make_issue("file-unreadable", f"{name} is a folder, not a file", ""))
    if stat.S_ISREG(st.st_mode) and st.st_size > max_bytes:
        raise ReadFailure(make_issue("file-too-large", f"{name} is {st.st_size} bytes, over the limit of "
                                     f"{max_bytes} bytes (raise it with --max-bytes)", ""))
    try:
        with open(path, "rb") as fh:
            data = _read_limited(fh, st.st_size + 1 if stat.S_ISREG(st.st_mode) else _CHUNK, max_bytes)
    except OSError as exc:
        raise ReadFailure(make_issue("file-unreadable", f"cannot read {name}: {exc.strerror}", "")) from None
    if data is None:
        raise ReadFailure(make_issue("file-too-large", f"{name} is over the limit of {max_bytes} bytes", ""))
    if not data.strip(b" \t\r\n\xef\xbb\xbf"):
        raise ReadFailure(make_issue("file-empty", f"{name} is empty", ""))
    return data


_CHUNK = 1 << 20


def _read_limited(fh, first: int, max_bytes: int) -> bytes | None:
    """The whole content, or None as soon as it passes ``max_bytes``.

    Never ``read(max_bytes + 1)`` in one call: Python allocates the whole buffer up front, so every input would
    reserve a gibibyte of address space (a MemoryError under ``ulimit -v`` or strict overcommit, even for a 1 kB
    file). A regular file is read in one call of its size (plus one byte, to see it grew since it was measured);
    a FIFO or device, which has no size to check up front, in chunks.
    """
    chunks: list[bytes] = []
    total = 0
    want = first
    while True:
        chunk = fh.read(min(want, max_bytes + 1 - total))
        if not chunk:
            break
        total += len(chunk)
        if total > max_bytes:
            return None
        chunks.append(chunk)
        want = _CHUNK
    return chunks[0] if len(chunks) == 1 else b"".join(chunks)


def check_bytes(data: bytes, name: str = "<input>", encoding: str | None = None) -> Loaded:
    """Check a transmittal given as bytes; ``encoding`` is ``json`` or ``xml`` (else judged from name and data)."""
    adapter = formats.by_name(encoding) if encoding else formats.adapter_for(name, data)
    if adapter is None:
        return Loaded(name, None, [make_issue("format-unknown", "not a .json or .xml file, and its first character "
                                              "is neither '{' nor '<'", "")])
    with _collector_paused():
        try:
            raw = adapter.read(data)
        except ReadFailure as failure:
            return Loaded(name, None, [failure.issue])
        result = build(raw.tree)
    issues = raw.issues + result.issues
    if raw.verify is not None:
        issues += raw.verify(result.members_seen)
    issues = [_located(issue, raw.locate) for issue in issues]
    errors = any(i.severity == "error" for i in issues)
    return Loaded(name, None if errors else result.transmittal, issues)


@contextlib.contextmanager
def _collector_paused():
    """Pause the cyclic garbage collector while a tree is built.

    A transmittal becomes millions of small acyclic objects; CPython's collector would scan the growing heap again
    and again (it makes ``json.loads`` itself several times slower on a large file), and finds nothing to free.

    Afterwards they are handed to the oldest generation at once (``gc.freeze`` moves every tracked object to the
    permanent generation, ``gc.unfreeze`` back into the oldest), rather than left in the youngest, whose next
    collection would scan them all (on 100,000 lights, as long again as the whole build). Skipped when the
    program has frozen objects of its own, which unfreezing would release.
    """
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if gc.get_freeze_count() == 0:
            gc.freeze()
            gc.unfreeze()
        if was_enabled:
            gc.enable()


def _located(issue: Issue, locate) -> Issue:
    if issue.line is not None:
        return issue
    position = locate(issue.pointer)  # (line, column), or (line, column, xpath) from an XML input
    if position[0] is None:
        return issue
    return Issue(issue.code, issue.severity, issue.message, issue.pointer, *position)


def check_file(path: str | os.PathLike, max_bytes: int = DEFAULT_MAX_BYTES) -> Loaded:
    """Every issue of one input file; never raises for bad input."""
    name = str(path)
    try:
        data = read_input(path, max_bytes)
    except ReadFailure as failure:
        return Loaded(name, None, [failure.issue])
    return check_bytes(data, name)


def load(path: str | os.PathLike, max_bytes: int = DEFAULT_MAX_BYTES) -> Loaded:
    """A usable transmittal, or InvalidTransmittal carrying every issue."""
    loaded = check_file(path, max_bytes)
    if not loaded.ok:
        raise InvalidTransmittal(str(path), loaded.issues)
    return loaded


def write_tree(tree: dict, target: str | os.PathLike) -> None:
    """Write a JSON-form tree as .json or .xml (by suffix), atomically."""
    from .atomic import write_bytes
    from .errors import OutputError
    adapter = formats.by_suffix(target)
    if adapter is None:
        raise OutputError(f"cannot write {target}: the output must end in {' or '.join(formats.SUFFIXES)}",
                          path=str(target))
    write_bytes(target, adapter.write(tree))
