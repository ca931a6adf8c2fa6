"""Checking a transmittal as a stream: source → text window → reader (the encoding's) → checker, one unit at a time.

:func:`check_source` is what every command reads through. Nothing of a light outlives its turn but what the checker
keeps across objects (ids, colour tables, pending associations) and what a consumer (``on_node``) keeps of it, so
memory does not grow with the number of lights beyond that. The issues come out in the order the whole-file reader
gave them: the reader's own first (JSON: characters XML cannot hold, sorted by pointer; XML: what the encoding does
not use), then the checker's in document order, then its associations', then (JSON) duplicate keys by position.

When a first pass learns something a stream needed at its start (:class:`~.formats.json_stream.AnotherPass`), the
source is read again from where it started and ``on_restart`` tells the consumer to forget what it was given.

When very many associations name objects that come later (a database whose colour tables follow its lights), the
checker keeps none of them (:data:`~.build.FORWARD_KEPT`) and the source is read a second time, by a checker that
resolves each association against the first pass's ids as it reads it: the association issues come from there, in
the same order; nothing else of that pass counts. A consumer that needs the lights again (their tables came after
them) is given that pass's nodes too (``on_node_again``).
"""
from __future__ import annotations

import os
import stat
from dataclasses import dataclass, field
from typing import Any, BinaryIO, Callable, Container

from .build import _Builder
from .errors import AnotherPass, InputReadError, ReadFailure, WholeFile
from .formats.text import CHUNK, TextStream, seekable
from .gc_pause import collector_paused
from .issues import Issue, IssueSink, make_issue
from .paths import shown


@dataclass
class Checked:
    """What checking one input gave: every issue (in order), the transmittal's name and srf, and whether it has
    no error. ``builder`` is the checker (its ``top`` holds the nodes when no consumer took them)."""
    issues: list[Issue]
    name: str = ""
    srf: str = "LOCAL_SPACE_RECTANGULAR_3D"
    ok: bool = False
    builder: Any = None
    passes: int = 1
    #: The nodes the checker kept (when no ``on_node`` consumer took them).
    nodes: list = field(default_factory=list)
    #: The checker's issue sink (its counts include what a capped one left out).
    sink: Any = None
    #: The reader's own issues, before and after the checker's (all of them are in ``issues`` too).
    first: list = field(default_factory=list)
    last: list = field(default_factory=list)
    #: The SRF's parameters, as validated (defaults filled in).
    parameters: dict = field(default_factory=dict)


@dataclass
class Header:
    """What ``on_start`` is told when the whole-file reader read the transmittal (no streaming checker): its srf,
    parameters and frame (as the checker's)."""
    srf: str
    parameters: dict
    frame: Any = None


def check_source(source: BinaryIO, encoding: str, *, on_node: Callable[[Any], None] | None = None,
                 on_restart: Callable[[], None] | None = None, chunk_size: int = CHUNK,
                 issues_factory: Callable[[], list] | None = None,
                 on_start: Callable[[Any], None] | None = None,
                 on_node_again: Callable[[Any], Callable[[Any], None] | None] | None = None,
                 keep_nodes: bool = True, wanted_again: Container[str] | None = None,
                 on_start_again: Callable[[Any], None] | None = None) -> Checked:
    """Check the transmittal in the seekable binary ``source`` (read from where it stands), in ``encoding``
    (``json`` or ``xml``). ``on_node`` takes each valid top-level node as it is made (else they are kept in
    ``Checked.nodes``); ``issues_factory`` makes the :class:`~.issues.IssueSink` the checker's issues go to (a
    capped one, say: then ``Checked.sink`` has the counts of what it left out). ``on_start`` is told of each pass's
    checker before it reads (a consumer reads the transmittal's srf from it). ``on_node_again``, called with the
    checker once the source has been read, may ask for every node once more: it returns their consumer (then the
    source is read again, if the associations did not need it already), or None. ``keep_nodes`` False: the nodes
    ``on_node`` is given are not used (validate), so that a Point the checker has seen before need not be built.
    ``wanted_again``: the ids (or pointers) of the only lights ``on_node_again``'s consumer wants; a second pass
    whose issues count for nothing then passes over the others unchecked. ``on_start_again`` is told of that
    second pass's checker before it reads."""
    start = source.tell()
    facts = None
    passes = 0
    while True:
        passes += 1
        text = TextStream(source, chunk_size)
        builder = _Builder(on_node=on_node, nodes_wanted=keep_nodes or on_node is None)
        if issues_factory is not None:
            builder.issues = issues_factory()
        reader = _reader(encoding, text, builder, facts)
        builder.locate = reader.locate
        builder.locate_later = reader.locate_later
        if on_start is not None:
            on_start(builder)
        try:
            with collector_paused():
                reader.run()
                builder.resolve_associations()
        except AnotherPass as again:
            facts = again.facts
            source.seek(start)
            if on_restart is not None:
                on_restart()
            continue
        except ReadFailure as failure:
            return Checked([failure.issue], passes=passes)
        except WholeFile:
            source.seek(start)
            if on_restart is not None:
                on_restart()
            return _whole(source, encoding, on_node, passes, on_start, on_node_again)
        again = on_node_again(builder) if on_node_again is not None else None
        if builder.forward or again is not None:
            passes += 1
            source.seek(start)
            _read_again(source, encoding, builder, facts, again, chunk_size, wanted_again, on_start_again)
        first, last = reader.first_issues(), reader.last_issues()
        ok = not (builder.issues.any_error or any(i.severity == "error" for i in first + last))
        issues = reader.finish_positions(first + list(builder.issues) + last)
        name = builder.name if type(builder.name) is str else ""
        return Checked(issues, name, builder.srf, ok, builder, passes, builder.top, builder.issues, first, last,
                       builder.parameters)


def _read_again(source: BinaryIO, encoding: str, first: _Builder, facts, on_node, chunk_size: int,
                wanted: Container[str] | None = None, on_start=None) -> None:
    """The second pass: a checker that resolves each association against ``first``'s tables as it reads, its
    issues going to ``first``'s (when ``first`` left them to it); nothing else of it counts. Its valid top-level
    nodes go to ``on_node``, when given."""
    builder = _Builder(on_node=on_node if on_node is not None else _discard, second_pass=True)
    builder.issues = IssueSink(0, _nothing)
    if first.forward:
        builder.resolver = first
    else:
        builder.forward = True   # the first pass resolved them all: none is looked at again
        builder.wanted = wanted  # and nothing of this pass counts but its nodes
    # The reader's own checks (duplicate keys, characters) were made by the first pass and would be lost here.
    reader = _reader(encoding, TextStream(source, chunk_size), builder, facts, reader_checks=False)
    builder.locate = reader.locate
    builder.locate_later = reader.locate_later
    if on_start is not None:
        on_start(builder)
    with collector_paused():
        reader.run()


def _discard(node) -> None:
    pass


def _nothing(code: str) -> bool:
    return False


def _whole(source: BinaryIO, encoding: str, on_node, passes: int, on_start=None, on_node_again=None) -> Checked:
    """The whole-file reader, for the rare document a stream cannot read as it did (see formats.xml_stream)."""
    from . import formats
    from .api import _check_tree
    loaded = _check_tree(source.read(), "<input>", formats.by_name(encoding))
    transmittal = loaded.transmittal
    nodes = list(transmittal.objects) if transmittal is not None else []
    parameters = dict(transmittal.srf_parameters) if transmittal is not None else {}
    if on_start is not None and transmittal is not None:
        from .resolve import frame_of
        on_start(Header(transmittal.srf, parameters, frame_of(transmittal.srf, parameters)))
    if on_node is not None:
        for node in nodes:
            on_node(node)
        again = on_node_again(None) if on_node_again is not None else None
        for node in nodes if again is not None else ():
            again(node)
        nodes = []
    return Checked(loaded.issues, transmittal.name if transmittal is not None else "",
                   transmittal.srf if transmittal is not None else "LOCAL_SPACE_RECTANGULAR_3D",
                   transmittal is not None, None, passes + 1, nodes, parameters=parameters)


def _reader(encoding: str, text: TextStream, builder, facts, reader_checks: bool = True):
    if encoding == "json":
        from .formats.json_stream import JsonStream
        return JsonStream(text, builder, facts, reader_checks=reader_checks)
    from .formats.xml_stream import XmlStream
    return XmlStream(text, builder, facts)


# -- opening inputs -------------------------------------------------------------------------------------------------

_BLANK = b" \t\r\n\xef\xbb\xbf"


def open_input(path: str | os.PathLike, max_bytes: int, *, name: str | None = None) -> BinaryIO:
    """A seekable binary file of the input at ``path``, checked as the whole-file reader checked it: missing,
    unreadable, a folder, over ``max_bytes`` (a regular file by its size, before anything is read; anything else as
    it is read, spooled to a temporary file), empty. :class:`InputReadError` otherwise."""
    label = name if name is not None else shown(path)
    try:
        st = os.stat(path)
    except FileNotFoundError:
        raise InputReadError(make_issue("file-not-found", f"no such file: {label}", ""), label) from None
    except OSError as exc:
        raise InputReadError(make_issue("file-unreadable", f"cannot read {label}: {exc.strerror}", ""),
                             label) from None
    if stat.S_ISDIR(st.st_mode):
        raise InputReadError(make_issue("file-unreadable", f"{label} is a folder, not a file", ""), label)
    if stat.S_ISREG(st.st_mode) and st.st_size > max_bytes:
        raise too_large(label, max_bytes, st.st_size)
    try:
        fh = open(path, "rb")
    except OSError as exc:
        raise InputReadError(make_issue("file-unreadable", f"cannot read {label}: {exc.strerror}", ""),
                             label) from None
    if not stat.S_ISREG(st.st_mode):
        try:
            with fh:   # a FIFO or a device (which may claim to seek, as /dev/zero does): copied up to the limit
                fh = _spooled(fh, label, max_bytes, copy=True)
        except OSError as exc:
            raise InputReadError(make_issue("file-unreadable", f"cannot read {label}: {exc.strerror}", ""),
                                 label) from None
    _check_not_empty(fh, label)
    return fh


def open_stream(stream: BinaryIO, label: str, max_bytes: int) -> BinaryIO:
    """A stream (stdin, a socket's file) as a seekable input within ``max_bytes``, as :func:`open_input`."""
    stream = getattr(stream, "buffer", stream)
    try:
        fh = _spooled(stream, label, max_bytes)
    except OSError as exc:
        raise InputReadError(make_issue("file-unreadable", f"cannot read {label}: {exc.strerror or exc}", ""),
                             label) from None
    _check_not_empty(fh, label)
    return fh


def _spooled(stream: BinaryIO, label: str, max_bytes: int, copy: bool = False) -> BinaryIO:
    """``stream`` when it is a seekable file (its remaining size checked), else a copy of it of at most
    ``max_bytes`` + 1 bytes (over that: too large, "is over" as nothing told its size)."""
    if not copy and _is_seekable(stream):
        size = _size(stream)
        if size > max_bytes:
            raise too_large(label, max_bytes, size)
        return stream
    spool = seekable(_Limited(stream), max_bytes)
    if _size(spool) > max_bytes:
        spool.close()
        raise too_large(label, max_bytes)
    return spool


class _Limited:
    """A stream that is never read more than a chunk at a time (a FIFO or /dev/zero read up to the limit)."""

    def __init__(self, stream):
        self.stream = stream

    def read(self, size: int = -1) -> bytes:
        return self.stream.read(min(size, CHUNK) if size is not None and size >= 0 else CHUNK)

    def seekable(self) -> bool:
        return False


def _is_seekable(stream) -> bool:
    try:
        return stream.seekable() and (stream.tell() is not None)
    except (OSError, AttributeError, ValueError):
        return False


def _size(fh: BinaryIO) -> int:
    here = fh.tell()
    fh.seek(0, os.SEEK_END)
    size = fh.tell() - here
    fh.seek(here)
    return size


def _check_not_empty(fh: BinaryIO, label: str) -> None:
    """An input of nothing but whitespace and byte-order-mark bytes is empty (as the whole-file reader judged)."""
    here = fh.tell()
    while True:
        piece = fh.read(1 << 16)
        if not piece:
            fh.seek(here)
            raise InputReadError(make_issue("file-empty", f"{label} is empty", ""), label)
        if piece.strip(_BLANK):
            fh.seek(here)
            return


def too_large(label: str, max_bytes: int, size: int | None = None) -> InputReadError:
    what = f"is {size} bytes, over" if size is not None else "is over"
    return InputReadError(make_issue("file-too-large", f"{label} {what} the limit of {max_bytes} bytes (raise it "
                                     "with --max-bytes)", ""), label)
