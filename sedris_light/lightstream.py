"""A transmittal's lights one at a time, as its stream is checked: what every command that reads lights reads.

:func:`stream_lights` checks a transmittal (:func:`~sedris_light.reading.check_source`) and resolves each valid
Point and light source into a :class:`~sedris_light.lights.Light` as soon as it has been checked, converting a
geographic SRF's lights to WGS 84 geocentric in batches (one vectorised call a batch). A light is handed to the
caller and forgotten: what stays is the colour tables and a few counters. A light whose colour table comes later in
the file cannot be resolved when it comes; then the lights are handed over in a second pass, once the tables are
known (the checker's second pass, :func:`~sedris_light.reading.check_source`'s ``on_node_again``; measured in
docs/PERFORMANCE.md), and ``on_restart`` tells the caller to forget what the first gave.

:class:`Spool` keeps what a command must hold until the whole input has been checked (a stage's lights, evaluated
samples) on disk, in pickled batches, not in memory.
"""
from __future__ import annotations

import heapq
import os
import pickle
import tempfile
from dataclasses import dataclass, field
from typing import Any, BinaryIO, Callable, Container, Iterator

from .build import MEMO_ENTRIES
from .lights import pickler
from .model import ColourIndex, ColourTableGroup, GEOGRAPHIC_SRFS, LIGHT_SOURCES
from .reading import Checked, check_source
from .resolve import _point_light, _source_light, frame_of, relocated, to_earth

#: Lights resolved and converted together (a geographic SRF's conversion is one call a batch).
BATCH = 1024
#: How many ids a message about a missing one lists.
LISTED_IDS = 10


@dataclass
class Streamed:
    """What :func:`stream_lights` found: the check's result, how many lights there were (all of them, also those
    not asked for), the first few ids in sorted order (for a message), the transmittal's frame, and passes made."""
    checked: Checked
    count: int = 0
    first_ids: list[str] = field(default_factory=list)
    frame: Any = None
    passes: int = 1


class _Lights:
    """The checker's consumer: resolves nodes into lights, batches them, hands them on."""

    def __init__(self, on_light: Callable, ids: Container[str] | None, groups: dict | None):
        self.on_light = on_light
        self.ids = ids
        self.groups: dict[str, ColourTableGroup] = dict(groups or {})
        self.known_groups = groups is not None
        self.batch: list = []
        self.count = 0
        self.smallest: list[str] = []      # a max-heap (negated) of the LISTED_IDS smallest ids
        self.deferred = False              # a light needed a table not seen yet
        self.builder = None
        #: The checker that makes the nodes this consumer is given: the builder, or a second pass's own.
        self.maker = None
        #: id of a memo node -> (that node, the light resolved from a Point made from it); with this pass's tables.
        #: One entry a node of the checker's memo, which keeps at most MEMO_ENTRIES.
        self.resolved: dict[int, tuple] = {}

    def node(self, node) -> None:
        cls = node.drm_class
        if cls == "Colour_Table_Group":
            if node.id is not None and not self.known_groups:
                self.groups.setdefault(node.id, node)
            return
        if cls != "Point" and cls not in LIGHT_SOURCES:
            return
        if cls == "Point" and node.light_rendering_properties is None:
            return
        self.count += 1
        key = node.id if node.id is not None else node.pointer
        self._remember(key)
        if self.deferred or (self.ids is not None and key not in self.ids):
            return
        if cls == "Point":
            for colour in node.colours:
                if isinstance(colour, ColourIndex):
                    group = self.groups.get(colour.associations[0])
                    if group is None:
                        self.deferred = True     # its table comes later: every light waits for a second pass
                        self.batch.clear()
                        return
                    if colour.fields.index > group.fields.table_size:
                        return   # the checker says colour-index-range: the file has no lights to give
            light = self._resolved(node)
        else:
            light = _source_light(node)
        self.batch.append(light)
        if len(self.batch) >= BATCH:
            self.flush()

    def _resolved(self, node):
        """The Point's light, resolved once per memo node of the checker (see ``_Builder.last_memoised``)."""
        memoised = getattr(self.maker, "last_memoised", None)   # (the whole-file reader's has none)
        if memoised is None or memoised[0] is not node:
            return _point_light(node, self.groups)
        source = memoised[1]
        held = self.resolved.get(id(source))
        if held is not None and held[0] is source:   # the source itself is held, so its id is not another's
            return relocated(held[1], node)
        light = _point_light(node, self.groups)
        if len(self.resolved) >= MEMO_ENTRIES:   # a guard: the memo's own bound keeps it from filling
            self.resolved.clear()
        self.resolved[id(source)] = (source, light)
        return light

    def _remember(self, key: str) -> None:
        smallest = self.smallest
        if len(smallest) < LISTED_IDS:
            heapq.heappush(smallest, _Reversed(key))
        elif key < smallest[0].key:
            heapq.heapreplace(smallest, _Reversed(key))

    def flush(self) -> None:
        if not self.batch:
            return
        builder = self.builder
        frame = None
        if builder.srf in GEOGRAPHIC_SRFS:
            frame = builder.frame   # None when its parameters have errors: then the file has no lights to give
            if frame is None:
                self.batch = []
                return
        lights = to_earth(self.batch, frame)
        self.batch = []
        for light in lights:
            self.on_light(light)


@dataclass
class _Reversed:
    """A string that sorts the other way round (heapq keeps the smallest; the largest of the kept goes first)."""
    key: str

    def __lt__(self, other):
        return self.key > other.key


def stream_lights(source: BinaryIO, encoding: str, on_light: Callable[[Any], None], *,
                  ids: Container[str] | None = None, on_restart: Callable[[], None] | None = None,
                  issues_factory=None, on_start: Callable[[Any], None] | None = None) -> Streamed:
    """Check the transmittal in ``source`` and give ``on_light`` each of its lights (those whose id, or pointer when
    it has none, is in ``ids``, when given), in document order. The caller must discard what it was given when the
    result's ``checked.ok`` is False (lights of a file with errors are no lights). ``on_start`` is told of each
    pass's checker before it reads (:func:`~sedris_light.reading.check_source`)."""
    consumer = _Lights(on_light, ids, None)
    second: list[_Lights] = []

    def again(builder) -> Callable | None:
        consumer.flush()
        if not consumer.deferred:
            return None
        # Tables after the lights that use them: every table is known now, so the lights are read again.
        if on_restart is not None:
            on_restart()
        second.append(_Lights(on_light, ids, consumer.groups))
        second[0].builder = builder if builder is not None else consumer.builder
        return second[0].node

    def told(builder) -> None:   # the second pass's checker, which makes the nodes the second consumer is given
        for later in second:
            later.maker = builder

    checked = check_source(source, encoding, on_node=consumer.node, on_restart=lambda: _restart(consumer, on_restart),
                           issues_factory=issues_factory, on_start=_attach(consumer, on_start), on_node_again=again,
                           wanted_again=ids, on_start_again=told)
    consumer.flush()
    if second:
        second[0].flush()
    first = sorted(item.key for item in consumer.smallest)
    frame = frame_of(checked.srf, checked.parameters) if checked.ok else None
    return Streamed(checked, consumer.count, first, frame, checked.passes)


def _attach(consumer: _Lights, also=None):
    def start(builder) -> None:
        consumer.builder = consumer.maker = builder
        if also is not None:
            also(builder)
    return start


def _restart(consumer: _Lights, on_restart) -> None:
    """The checker reads the file again (a second pass of the reader): what was given counts for nothing."""
    consumer.batch.clear()
    consumer.count = 0
    consumer.smallest.clear()
    consumer.deferred = False
    consumer.groups.clear()
    consumer.resolved.clear()
    if on_restart is not None:
        on_restart()


class Spool:
    """Objects kept on disk in pickled batches, in order: appended one at a time, read back in order or by index
    (a batch at a time), in a temporary file deleted when the spool is closed or collected."""

    def __init__(self, batch: int = BATCH, folder: str | os.PathLike | None = None):
        self._file = tempfile.TemporaryFile(dir=folder)
        self._batch_size = batch
        self._pending: list = []
        self._offsets: list[int] = []    # where each written batch starts
        self._count = 0
        self._cached: tuple[int, list] | None = None

    def append(self, item: Any) -> None:
        self._pending.append(item)
        self._count += 1
        if len(self._pending) >= self._batch_size:
            self._write()

    def _write(self) -> None:
        if not self._pending:
            return
        self._file.seek(0, os.SEEK_END)
        self._offsets.append(self._file.tell())
        pickler(self._file).dump(self._pending)
        self._pending = []

    def __len__(self) -> int:
        return self._count

    def _batch(self, k: int) -> list:
        if self._cached is not None and self._cached[0] == k:
            return self._cached[1]
        if k == len(self._offsets):
            return self._pending
        self._file.seek(self._offsets[k])
        batch = pickle.load(self._file)
        self._cached = (k, batch)
        return batch

    def __getitem__(self, index: int) -> Any:
        if index < 0:
            index += self._count
        if not 0 <= index < self._count:
            raise IndexError(index)
        return self._batch(index // self._batch_size)[index % self._batch_size]

    def __iter__(self) -> Iterator[Any]:
        for k in range(len(self._offsets) + 1):
            yield from self._batch(k)

    def clear(self) -> None:
        self._file.seek(0)
        self._file.truncate()
        self._pending, self._offsets, self._count, self._cached = [], [], 0, None

    def close(self) -> None:
        self._file.close()

    def __enter__(self) -> "Spool":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
