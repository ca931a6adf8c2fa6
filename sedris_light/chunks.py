"""Validating one large JSON transmittal in chunks of lights, in worker processes (``validate --jobs N``).

The file is cut, between two lights of its longest list of lights, into ``N`` byte ranges, without reading it: each
cut is the first place after an even share of the bytes where the text between two lights recurs (the separator and
the start of a light, learnt from the first lights of the list). Each worker checks a document of its own: the
file's bytes before the first light (the *prefix*: header, colour tables, the opened container), then its range,
then the file from the end of its last light on (what closes the list and what follows it: colour tables after the
lights, in their list or after their container; the last range runs to the end of the file anyway). The ids of
what follows the lights are counted once, as the last range's. Every worker's document is checked by the one
checker (:func:`~.reading.check_source`), so nothing here decides what is valid.

The result is taken only when it is the issue list the whole file would give, which is provable only for a file
whose lights are clean. So every worker must find no error and no issue of any light of its range, read in one
pass, and every worker the same issues (those of the prefix); no id may be used in two ranges. A cut that falls
inside a light or a string, or a last light wrongly found, leaves a document whose brackets do not balance, so its
worker finds a syntax error and the result is refused. When it is refused, for whatever reason, the file is checked
again in one process: a file with issues costs a parallel pass more; a worker stops at the first issue it must not
have, so an early issue costs little.

``convert --jobs N`` reads the lights of one large JSON file the same way (:func:`stream_lights_in_chunks`), in
more ranges than workers (at most ``LIGHT_RANGE_BYTES`` each), each range's lights resolved by the one reader
(:func:`~.lightstream.stream_lights`) and sent back as the bytes a spool keeps. A light's pointer names its place
in its range's document; the parent counts each range's items from the cuts (the text between two lights, one
light more than its occurrences), each worker moves its pointers on by the ranges before it and checks that count
against its own, and a light of the prefix or of what follows the list refuses the result. The same refusals as
above apply, with one difference: colour tables after the lights, in every range's document, make the reader
read its range's lights again once it knows them, as one process reads the file's again.
"""
from __future__ import annotations

import codecs
import heapq
import json
import os
import re
from dataclasses import dataclass
from typing import Any, BinaryIO, Callable

from .build import _Builder
from .errors import ReaderSignal, ReadFailure
from .formats.json_stream import _CLASS_FIRST, JsonStream
from .formats.text import TextStream
from .gc_pause import collector_paused
from .issues import Issue, IssueSink
from .reading import Checked, _discard, check_source

#: Files smaller than this are checked in one process: the workers' start and the prefix they each check again
#: are not worth it.
SPLIT_BYTES = 16 << 20
#: The lights read before the cuts are made: enough to tell the list of lights from a list of colour tables.
SURVEY_UNITS = 256
#: A prefix longer than this (every worker checks it) is not split.
PREFIX_BYTES = 8 << 20
#: Issues of the prefix a worker keeps; a prefix with more is not split.
PREFIX_ISSUES = 1000
_WINDOW = 1 << 20
#: How far from its end the file is searched for its last light, and the most text that light may take.
_TAIL_SEARCH = 64 << 20
_TAIL_LIGHT = 4 << 20


@dataclass(frozen=True)
class Plan:
    """How a file is cut: ``ranges`` of bytes (the last one's end None: to the end of the file), each checked
    after the file's first ``prefix`` bytes and followed (but the last) by the file from ``tail`` (or, when that is
    None, by ``closing``, the brackets that close what the prefix opened). The ranges' lights are
    items ``first_index``… of the list at ``list_pointer``; the prefix registers ``prefix_ids`` ids."""
    path: str
    prefix: int
    ranges: tuple[tuple[int, int | None], ...]
    closing: bytes
    list_pointer: str
    first_index: int
    prefix_ids: int
    #: Where the list's last light ends: the ranges but the last are followed by the file from there (what closes
    #: the list and follows it, colour tables after the lights included) instead of ``closing``. None: not found.
    tail: int | None = None
    #: Characters of the prefix (the checker's offsets count characters).
    prefix_chars: int = 0
    #: The text between two lights and the start of the next (what the cuts look for): a range holds one light more
    #: than the times it starts in it.
    cut: bytes = b""


@dataclass(frozen=True)
class Chunk:
    plan: Plan
    index: int


@dataclass
class ChunkResult:
    """What a worker found in its range: ``clean`` (nothing the prefix does not have), the issues (the prefix's),
    and the ids its range registered."""
    clean: bool
    issues: list[Issue]
    ids: list[str]


class _NotClean(Exception):
    """A worker found what its range must not have: the result will be refused, so it stops."""


# -- the plan --------------------------------------------------------------------------------------------------------

class _Survey(_Builder):
    """The checker over the first units of the file, noting where each is and how many ids came before it."""

    def __init__(self, limit: int):
        super().__init__(on_node=_discard, nodes_wanted=False)
        self.limit = limit
        self.seen: list[tuple[str, tuple[int, int], int]] = []

    def unit(self, raw: Any, pointer: str, depth: int, at_top: bool, span: tuple[int, int] | None = None) -> None:
        if len(self.seen) >= self.limit:
            raise _Enough
        self.seen.append((pointer, span, len(self.ids)))
        super().unit(raw, pointer, depth, at_top, span)


class _Enough(Exception):
    pass


def plan(path: str | os.PathLike, parts: int, *, min_bytes: int | None = None,
         survey_units: int | None = None) -> Plan | None:
    """How to cut the JSON transmittal at ``path`` into ``parts`` ranges of lights, or None when it is not worth
    it or cannot be done (a small file, few lights, an unusual layout: it is then checked in one process)."""
    path = os.fspath(path)
    size = os.path.getsize(path)
    if parts < 2 or size < (SPLIT_BYTES if min_bytes is None else min_bytes):
        return None
    with open(path, "rb") as fh:
        survey = _Survey(SURVEY_UNITS if survey_units is None else survey_units)
        text = TextStream(fh)
        reader = JsonStream(text, survey, None)
        survey.locate, survey.locate_later = reader.locate, reader.locate_later
        try:
            with collector_paused():
                reader.run()
            return None   # the whole file was fewer units than the survey
        except _Enough:
            pass
        except (ReadFailure, ReaderSignal):
            return None
        list_pointer = survey.seen[-1][0].rpartition("/")[0]
        units = [(p, span, ids) for p, span, ids in survey.seen if p.rpartition("/")[0] == list_pointer]
        if len(units) < 2 or not all(p.rpartition("/")[2].isdigit() for p, _, _ in units):
            return None
        # The cuts look for the text between the last two lights surveyed; the ranges start at the first light of
        # the run of lights before it with that text between them and the same opening (a colour table before the
        # lights, and its own separator, stays in the prefix).
        def between(a, b) -> str:
            return text.text(a[1][1], b[1][0])

        def opening_of(unit) -> str:
            start, end = unit[1]
            found = _CLASS_FIRST.match(text.text(start, min(end, start + 200)))
            return found.group(0) if found else "{"
        separator_text, opening = between(units[-2], units[-1]), opening_of(units[-1])
        run = len(units) - 1
        while run > 0 and between(units[run - 1], units[run]) == separator_text \
                and opening_of(units[run - 1]) == opening:
            run -= 1
        first_pointer, (start, _), prefix_ids = units[run]
        head = text.text(0, start) if start <= PREFIX_BYTES else None
        if head is None:
            return None
        fh.seek(0)
        prefix = len(head.encode("utf-8")) + (3 if fh.read(3) == b"\xef\xbb\xbf" else 0)
        if prefix > PREFIX_BYTES:
            return None
        separator = separator_text.encode("utf-8")
        pattern = re.compile(re.escape(separator + opening.encode("utf-8")))
        starts = [prefix]
        for k in range(1, parts):
            found = _next_match(fh, pattern, max(starts[-1] + 1, prefix + (size - prefix) * k // parts))
            if found is None:
                break
            starts.append(found + len(separator))
        tail = _tail_start(fh, pattern, separator, size, starts[-1])
    if len(starts) < 2:
        return None
    ranges = tuple((s, starts[i + 1] - len(separator)) if i + 1 < len(starts) else (s, None)
                   for i, s in enumerate(starts))
    levels = len(list_pointer.split("/")) - 1  # "/objects": one list in one object; each container two more
    return Plan(path, prefix, ranges, b"]}" * ((levels + 1) // 2), list_pointer,
                int(first_pointer.rpartition("/")[2]), prefix_ids, tail, len(head),
                separator + opening.encode("utf-8"))


def _next_match(fh: BinaryIO, pattern: re.Pattern, offset: int) -> int | None:
    """Where ``pattern`` is first found at or after ``offset``, or None."""
    overlap = len(pattern.pattern)
    while True:
        fh.seek(offset)
        window = fh.read(_WINDOW)
        found = pattern.search(window)
        if found is not None:
            return offset + found.start()
        if len(window) < _WINDOW:
            return None
        offset += len(window) - overlap


def _tail_start(fh: BinaryIO, pattern: re.Pattern, separator: bytes, size: int, lowest: int) -> int | None:
    """Where the last light of the list ends (the bytes after it close the list and hold what follows it: colour
    tables after the lights), found from the end of the file: the last place ``pattern`` matches, the light that
    starts there decoded, then blanks and the list's ``]`` or the ``,`` of its next item. None when that is not what
    is found."""
    overlap = len(pattern.pattern)
    end = size
    found = None
    while found is None and end > max(lowest, size - _TAIL_SEARCH):
        begin = max(lowest, end - _WINDOW)
        fh.seek(begin)
        window = fh.read(end - begin)
        matches = list(pattern.finditer(window))
        if matches:
            found = begin + matches[-1].start() + len(separator)
        end = begin + overlap if begin > lowest else lowest
    if found is None:
        return None
    fh.seek(found)
    decoder = codecs.getincrementaldecoder("utf-8")()
    try:
        text = decoder.decode(fh.read(_TAIL_LIGHT), final=False)
        _, stop = json.JSONDecoder().raw_decode(text)
    except ValueError:   # not JSON there, not UTF-8, or a light larger than the window
        return None
    if text[stop:].lstrip(" \t\r\n")[:1] not in ("]", ","):
        return None
    return found + len(text[:stop].encode("utf-8"))


# -- the workers -----------------------------------------------------------------------------------------------------

class _Spliced:
    """Byte ranges of ``fh`` (a stop of None: to its end), then ``tail``, read as one seekable file."""

    def __init__(self, fh: BinaryIO, ranges, tail: bytes = b""):
        self.fh = fh
        end = os.fstat(fh.fileno()).st_size
        self.parts: list[tuple[int, int, int | None]] = []   # (offset here, length, offset in fh or None: tail)
        here = 0
        for start, stop in ranges:
            length = max(0, (end if stop is None else min(stop, end)) - start)
            self.parts.append((here, length, start))
            here += length
        self.parts.append((here, len(tail), None))
        self.tail = tail
        self.size = here + len(tail)
        self.position = 0

    def read(self, size: int = -1) -> bytes:
        want = self.size - self.position if size is None or size < 0 else min(size, self.size - self.position)
        out = []
        while want > 0:
            here, length, origin = next(p for p in self.parts if p[0] <= self.position < p[0] + p[1])
            take = min(want, here + length - self.position)
            if origin is None:
                data = self.tail[self.position - here:self.position - here + take]
            else:
                self.fh.seek(origin + self.position - here)
                data = self.fh.read(take)
                if len(data) < take:   # the file shrank under us: end here
                    want = 0
            out.append(data)
            self.position += len(data)
            want -= len(data)
        return b"".join(out)

    def tell(self) -> int:
        return self.position

    def seek(self, position: int, whence: int = 0) -> int:
        base = {0: 0, 1: self.position, 2: self.size}[whence]
        self.position = max(0, base + position)
        return self.position

    def seekable(self) -> bool:
        return True


class _PrefixOnly(IssueSink):
    """A worker's issues: it stops at the first one that refuses the result (:func:`_refusing`)."""

    def __init__(self, refuses):
        super().__init__(PREFIX_ISSUES + 1)
        self.refuses = refuses

    def append(self, issue: Issue) -> None:
        if self.refuses(issue) or len(self) >= PREFIX_ISSUES:
            raise _NotClean
        super().append(issue)


def _refusing(plan_: Plan):
    """Whether an issue refuses the result: an error, or an issue of the list itself or of a light of the ranges
    (at or below item ``first_index`` or later)."""
    list_pointer, first_index = plan_.list_pointer, plan_.first_index
    below = list_pointer + "/"

    def refuses(issue: Issue) -> bool:
        pointer = issue.pointer
        if issue.severity == "error" or pointer == list_pointer:
            return True
        if not pointer.startswith(below):
            return False
        index = pointer[len(below):].partition("/")[0]
        return not index.isdigit() or int(index) >= first_index
    return refuses


class _RangeWatch:
    """What a worker notes of its range as its checker reads: the checkers of each pass, the list's items before the
    tail (the range's own), and how many ids the checker had when it reached the tail (what follows the lights is
    every range's: its ids are the last range's to count)."""

    def __init__(self, plan_: Plan, index: int):
        self.plan = plan_
        self.start, self.stop = plan_.ranges[index]
        self.last = self.stop is None
        self.checkers: list = []
        self.tail_ids: list[int] = []
        self.items = 0

    def source(self, fh: BinaryIO) -> "_Spliced":
        """The range's document: the prefix, the range, then what follows the list (or the closing brackets)."""
        plan_, start, stop = self.plan, self.start, self.stop
        if self.last:
            return _Spliced(fh, [(0, plan_.prefix), (start, None)])
        if plan_.tail is not None:
            return _Spliced(fh, [(0, plan_.prefix), (start, stop), (plan_.tail, None)])
        return _Spliced(fh, [(0, plan_.prefix), (start, stop)], plan_.closing)

    def on_start(self, checker) -> None:
        self.checkers.append(checker)
        if len(self.checkers) > 1:
            return
        plan_ = self.plan
        tail_at = None if self.last or plan_.tail is None else \
            plan_.prefix_chars + _characters(plan_.path, self.start, self.stop)
        below = plan_.list_pointer + "/"
        cut, first = len(below), plan_.first_index
        unit, tail_ids = checker.unit, self.tail_ids

        def watching(raw, pointer, depth, at_top, span=None):
            if tail_at is not None and not tail_ids and span is not None and span[0] >= tail_at:
                tail_ids.append(len(checker.ids))
            if not tail_ids and pointer.startswith(below):
                index = pointer[cut:]
                if index.isdigit() and int(index) >= first:
                    self.items += 1
            unit(raw, pointer, depth, at_top, span)
        checker.unit = watching

    def range_ids(self) -> list[str]:
        """The ids of this range's lights; the last range's also those after them (the others read them too)."""
        ids = list(self.checkers[-1].ids)
        tail_ids = self.tail_ids
        return ids[self.plan.prefix_ids:tail_ids[0] if tail_ids else len(ids)]


def _restart() -> None:
    raise _NotClean   # a second pass: the ranges' documents are not the file's


def check_chunk(chunk: Chunk) -> ChunkResult:
    """Check one range of a plan (in a worker; never raises: anything unexpected refuses the result)."""
    plan_ = chunk.plan
    refuses = _refusing(plan_)
    watch = _RangeWatch(plan_, chunk.index)
    try:
        with open(plan_.path, "rb") as fh:
            checked = check_source(watch.source(fh), "json", on_node=_discard, keep_nodes=False, on_restart=_restart,
                                   issues_factory=lambda: _PrefixOnly(refuses), on_start=watch.on_start)
    except _NotClean:
        return ChunkResult(False, [], [])
    except Exception:   # a bug must not be this file's result: it is checked again in one process
        return ChunkResult(False, [], [])
    # The reader's own issues (before and after the checker's) did not go through the sink.
    if checked.passes != 1 or checked.sink is None or not watch.checkers or any(map(refuses, checked.issues)):
        return ChunkResult(False, [], [])
    return ChunkResult(True, checked.issues, watch.range_ids())


_CONTINUATION_BYTES = bytes(range(0x80, 0xC0))


def _characters(path: str, start: int, stop: int) -> int:
    """The characters of a range of a UTF-8 file (its bytes but those that continue a character)."""
    count = 0
    with open(path, "rb") as fh:
        fh.seek(start)
        left = stop - start
        while left > 0:
            block = fh.read(min(left, 4 * _WINDOW))
            if not block:
                break
            left -= len(block)
            count += len(block.translate(None, _CONTINUATION_BYTES))
    return count


def _died(chunk: Chunk, exitcode: int | None) -> ChunkResult:
    return ChunkResult(False, [], [])


def check_in_chunks(plan_: Plan, jobs: int) -> list[Issue] | None:
    """Every issue of the planned file, checked range by range in ``jobs`` worker processes, or None when the
    result is refused (see the module's docstring): the file must then be checked in one process."""
    from .workers import run_pool
    chunks = [Chunk(plan_, k) for k in range(len(plan_.ranges))]
    results = run_pool(chunks, check_chunk, _died, size=jobs)
    found: list[ChunkResult] = []
    try:
        for result in results:
            if not result.clean or (found and result.issues != found[0].issues):
                return None   # the workers still running are stopped
            found.append(result)
    finally:
        results.close()
    # An id used in two ranges is an issue the whole file has and no worker saw.
    registered = sum(len(r.ids) for r in found)
    ids: set[str] = set()
    for result in found:
        ids.update(result.ids)
        result.ids = []
    if len(ids) != registered:
        return None
    return found[0].issues


def validate_file_in_chunks(path: str | os.PathLike, max_bytes: int, *, jobs: int, limit: int | None = None,
                            accept=None, min_bytes: int | None = None, survey_units: int | None = None):
    """:func:`~.api.validate_file` of one large JSON file in ``jobs`` worker processes: its
    :class:`~.api.Validated`, or None when it must be checked in one process (not JSON, too small to be worth
    it, an unusual layout, a result refused: see the module's docstring)."""
    from .api import Validated, _encoding_of
    from .reading import open_input
    try:
        with open_input(path, max_bytes) as source:
            if _encoding_of(os.fspath(path), source) != "json":
                return None
    except ReadFailure:
        return None
    planned = plan(path, jobs, min_bytes=min_bytes, survey_units=survey_units)
    issues = check_in_chunks(planned, jobs) if planned is not None else None
    if issues is None:
        return None
    sink = IssueSink(limit, accept)
    sink.extend(issues)
    return Validated(list(sink), sink.counts["error"], sink.counts["warning"], sink.total)


# -- reading the lights of one large file in worker processes (convert --jobs N) -------------------------------------

#: The most bytes of the file a range of lights read in a worker holds (more ranges than workers, so that each
#: result a worker sends back stays small and the workers finish together).
LIGHT_RANGE_BYTES = 32 << 20


@dataclass(frozen=True)
class LightsChunk:
    """One range of a plan whose lights a worker reads into a part (``collector()``: its ``append`` takes each
    light). ``shift``: the list's items in the ranges before this one, and ``items`` this range's, both counted in
    the parent from the cuts (None for the last range): the worker checks its own count against ``items``."""
    plan: Plan
    index: int
    shift: int
    items: int | None
    collector: Callable[[], Any]


@dataclass
class LightsChunkResult:
    """What a worker read of its range: ``clean`` as for :class:`ChunkResult`, the issues (the prefix's), the ids
    its range registered, its lights (``part``), how many and the smallest ids, and the transmittal's header."""
    clean: bool
    issues: list[Issue]
    ids: list[str]
    part: Any = None
    count: int = 0
    first_ids: list[str] | None = None
    name: str = ""
    srf: str = ""
    parameters: dict | None = None


def stream_chunk(chunk: LightsChunk) -> LightsChunkResult:
    """Read the lights of one range of a plan (in a worker; never raises: anything unexpected refuses the result).

    The range's document numbers the list's items from the plan's ``first_index``; each light's pointer is moved
    on by ``shift`` items, to the file's own. A light that is not an item of the range (one of the prefix or of
    what follows the list, which other ranges read too) refuses the result. Colour tables after the lights are in
    every range's document: its lights are read again once they are known, as one process reads them again."""
    from .lightstream import LISTED_IDS, stream_lights
    from .resolve import moved_light
    plan_ = chunk.plan
    refuses = _refusing(plan_)
    watch = _RangeWatch(plan_, chunk.index)
    part = chunk.collector()
    below = plan_.list_pointer + "/"
    cut, first, shift = len(below), plan_.first_index, chunk.shift
    limit = None if chunk.items is None else first + chunk.items
    keys: list[str] = []   # each light's id, or its pointer in the file

    def on_light(light) -> None:
        pointer = light.pointer
        index, slash, rest = pointer[cut:].partition("/")
        if not pointer.startswith(below) or not index.isdigit():
            raise _NotClean
        at = int(index)
        if at < first or (limit is not None and at >= limit):
            raise _NotClean
        if shift:
            light = moved_light(light, f"{below}{at + shift}{slash}{rest}")
        keys.append(light.source_id)
        part.append(light)

    def forget() -> None:
        # The lights are read again: once the tables after them are known (the range's document holds them), or
        # in a pass of the reader's own, which the number of checkers tells and which refuses the result.
        keys.clear()
        part.clear()

    try:
        with open(plan_.path, "rb") as fh:
            streamed = stream_lights(watch.source(fh), "json", on_light, on_restart=forget,
                                     issues_factory=lambda: _PrefixOnly(refuses), on_start=watch.on_start)
    except _NotClean:
        return LightsChunkResult(False, [], [])
    except Exception:   # a bug must not be this file's result: it is read again in one process
        return LightsChunkResult(False, [], [])
    checked = streamed.checked
    if not checked.ok or checked.passes > 2 or checked.sink is None or len(watch.checkers) != 1 \
            or any(map(refuses, checked.issues)) or (chunk.items is not None and watch.items != chunk.items):
        return LightsChunkResult(False, [], [])
    return LightsChunkResult(True, checked.issues, watch.range_ids(), part, streamed.count,
                             heapq.nsmallest(LISTED_IDS, keys), checked.name, checked.srf, dict(checked.parameters))


def range_items(plan_: Plan) -> list[int]:
    """How many items of the list each range but the last holds, by the cuts: one more than the times the text
    between two lights and the start of the next starts in it."""
    counts = []
    with open(plan_.path, "rb") as fh:
        for start, stop in plan_.ranges[:-1]:
            counts.append(1 + _occurrences(fh, plan_.cut, start, stop))
    return counts


def _occurrences(fh: BinaryIO, text: bytes, start: int, stop: int) -> int:
    """How many times ``text`` starts in bytes ``start``..``stop`` of ``fh`` (it cannot overlap itself: it starts
    with the separator's comma)."""
    count, carry, offset = 0, b"", start
    keep = len(text) - 1
    fh.seek(start)
    while offset < stop:
        block = fh.read(min(4 * _WINDOW, stop - offset))
        if not block:
            break
        offset += len(block)
        data = carry + block
        count += data.count(text)
        carry = data[-keep:] if keep else b""
    return count


def _lights_died(chunk: LightsChunk, exitcode: int | None) -> LightsChunkResult:
    return LightsChunkResult(False, [], [])


def stream_lights_in_chunks(path: str | os.PathLike, jobs: int, collector: Callable[[], Any],
                            on_part: Callable[[Any], None], on_restart: Callable[[], None] | None = None, *,
                            min_bytes: int | None = None, survey_units: int | None = None,
                            range_bytes: int = LIGHT_RANGE_BYTES):
    """:func:`~.lightstream.stream_lights` of one large JSON file in ``jobs`` worker processes: each range's lights
    are collected in a part (``collector()``, whose ``append`` takes a light) and handed, in file order, to
    ``on_part``. Returns the :class:`~.lightstream.Streamed`, or None when the file must be read in one process
    (too small, an unusual layout, a result refused as :func:`check_in_chunks` refuses one: then ``on_restart``
    was told to forget the parts it was given, if any)."""
    from .lightstream import LISTED_IDS, Streamed
    from .resolve import frame_of
    from .workers import run_pool
    if jobs < 2:
        return None
    size = os.path.getsize(path)
    parts = max(jobs, -(-size // max(1, range_bytes)))
    planned = plan(path, parts, min_bytes=min_bytes, survey_units=survey_units)
    if planned is None or not planned.cut:
        return None
    counts = range_items(planned)
    shifts = [0]
    for count in counts:
        shifts.append(shifts[-1] + count)
    chunks = [LightsChunk(planned, k, shifts[k], counts[k] if k < len(counts) else None, collector)
              for k in range(len(planned.ranges))]
    results = run_pool(chunks, stream_chunk, _lights_died, size=jobs)
    first: LightsChunkResult | None = None
    given = False
    registered = 0
    ids: set[str] = set()
    count = 0
    smallest: list[str] = []
    try:
        for result in results:
            if not result.clean or (first is not None and result.issues != first.issues):
                return _refused(given, on_restart)
            first = first or result
            registered += len(result.ids)
            ids.update(result.ids)
            count += result.count
            smallest = sorted(smallest + list(result.first_ids or ()))[:LISTED_IDS]
            given = True
            on_part(result.part)
    finally:
        results.close()
    # An id used in two ranges is an error the whole file has and no worker saw.
    if first is None or len(ids) != registered:
        return _refused(given, on_restart)
    parameters = dict(first.parameters or {})
    checked = Checked(first.issues, first.name, first.srf, True, passes=1, parameters=parameters)
    return Streamed(checked, count, smallest, frame_of(first.srf, parameters), 1)


def _refused(given: bool, on_restart) -> None:
    if given and on_restart is not None:
        on_restart()
    return None
