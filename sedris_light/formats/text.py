"""The text of an input read as a stream: UTF-8 decoded chunk by chunk into a window that the readers move along.

A reader sees a window of the decoded text (``window``, starting at character ``base`` of the whole text) and asks
for more when it reaches its end; what it has finished with is dropped, so memory holds one window however large the
input. Offsets are characters of the whole text (the byte-order mark removed), which is what lines and columns count.

Two things need the past: a position (line and column) of an offset, which is kept by counting the newlines of
what is dropped, and the text of a span read earlier, to locate an issue found later (an association that does not
resolve, checked once every id is known). The second re-reads the span from the source, which is why a source must
be seekable (a pipe is spooled to a temporary file first: :func:`seekable`); a table of where each chunk starts, in
characters and in bytes, takes the read to the right place.

Invalid UTF-8 is found as the window reaches it: :meth:`TextStream.more` raises the ``encoding-invalid``
:class:`~sedris_light.errors.ReadFailure` with the byte offset and the line and column of the place. Because a file
that is not UTF-8 must report only that, whatever else is wrong earlier in it, a reader that meets a fatal error
calls :meth:`TextStream.check_rest`, which decodes the remaining bytes and raises the same if any of them is not.
"""
from __future__ import annotations

import bisect
import codecs
import io
import os
import shutil
import tempfile
from typing import BinaryIO

from ..errors import ReadFailure
from ..issues import make_issue

#: Bytes read from the source at a time.
CHUNK = 1 << 20
_BOM = "\ufeff"


def seekable(stream: BinaryIO, limit: int | None = None) -> BinaryIO:
    """``stream`` itself when it can seek, else a temporary copy of it (in memory up to 8 MB, on disk beyond),
    positioned at its start. ``limit``: copy at most this many bytes plus one, so the caller can tell it was over."""
    try:
        if stream.seekable():
            stream.tell()
            return stream
    except (OSError, AttributeError, ValueError):
        pass
    copy = tempfile.SpooledTemporaryFile(max_size=8 << 20)
    if limit is None:
        shutil.copyfileobj(stream, copy, CHUNK)
    else:
        remaining = limit + 1
        while remaining > 0:
            chunk = stream.read(min(CHUNK, remaining))
            if not chunk:
                break
            copy.write(chunk)
            remaining -= len(chunk)
    copy.seek(0)
    return copy


class TextStream:
    """A window onto the decoded text of a seekable binary ``source``, from where it stands now."""

    def __init__(self, source: BinaryIO, chunk_size: int = CHUNK):
        if chunk_size < 16:
            raise ValueError("chunks of at least 16 bytes (a byte-order mark is read whole)")
        self.source = source
        self.chunk_size = chunk_size
        self._start = source.tell()           # byte offset of the text in the source
        self._decoder = codecs.getincrementaldecoder("utf-8")()
        self._bytes_read = 0                  # bytes of the source decoded so far (from _start)
        self.window = ""
        self.base = 0                         # character offset of window[0] in the whole text
        self.eof = False
        self._lines_before = 0                # newlines before ``base``
        self._last_newline = -1               # offset of the last newline before ``base`` (-1: none)
        #: (character offset, byte offset) where each decoded chunk starts, for re-reading a span.
        self._chunk_chars: list[int] = []
        self._chunk_bytes: list[int] = []
        self._first = True
        self._memo: tuple[int, int, int, int] | None = None   # (base, offset, its line, its line's start)
        self._cut_at = max(chunk_size // 4, 16)

    # -- moving the window

    def more(self, chunks: int = 1) -> bool:
        """Append the next ``chunks`` chunks of text to the window (one copy of it, however many); False at the end
        of the input."""
        while not self.eof:
            data = self.source.read(self.chunk_size * chunks)
            final = not data
            self._chunk_chars.append(self.base + len(self.window))
            self._chunk_bytes.append(self._bytes_read - len(self._decoder.getstate()[0]))
            try:
                text = self._decoder.decode(data, final)
            except UnicodeDecodeError as exc:
                raise self._invalid(data, exc) from None
            self._bytes_read += len(data)
            if final:
                self.eof = True
            if self._first and text:
                self._first = False
                if text.startswith(_BOM):
                    text = text[1:]
                    self._chunk_bytes[-1] += 3
            if text:
                self.window += text
                return True
        return False

    def read_raw(self, size: int) -> bytes:
        """The next bytes of the input (the byte-order mark left out) for a parser that reads them itself, decoded
        too (so that invalid UTF-8 is found, and a span can be read again) but kept in no window: ``base`` moves past
        them. The ``encoding-invalid`` ReadFailure when they are not UTF-8."""
        if self.eof:
            return b""
        data = self.source.read(size)
        final = not data
        self._chunk_chars.append(self.base)
        self._chunk_bytes.append(self._bytes_read - len(self._decoder.getstate()[0]))
        try:
            text = self._decoder.decode(data, final)
        except UnicodeDecodeError as exc:
            raise self._invalid(data, exc) from None
        self._bytes_read += len(data)
        if final:
            self.eof = True
        if self._first and data:
            self._first = False
            if data.startswith(b"\xef\xbb\xbf"):
                data = data[3:]
                text = text[1:]
                self._chunk_bytes[-1] += 3
        newlines = text.count("\n")
        if newlines:
            self._lines_before += newlines
            self._last_newline = self.base + text.rfind("\n")
        self.base += len(text)
        return data

    def drop(self, upto: int) -> None:
        """Forget the text before character ``upto`` (an absolute offset within the window). The window is cut only
        once the part to forget is large (a quarter of a chunk and half the window): cutting copies the rest."""
        cut = upto - self.base
        if cut < self._cut_at or cut < len(self.window) // 2:
            return
        window = self.window
        newlines = window.count("\n", 0, cut)
        if newlines:
            self._lines_before += newlines
            self._last_newline = self.base + window.rfind("\n", 0, cut)
        self.window = window[cut:]
        self.base = upto
        self._memo = None

    # -- positions

    def line_column(self, offset: int) -> tuple[int, int]:
        """1-based line and column (in characters) of an absolute character ``offset`` not yet dropped. Counted from
        the last offset asked for when it is behind this one, so many issues in one window cost linear time."""
        window, base = self.window, self.base
        memo = self._memo
        if memo is not None and memo[0] == base and base <= memo[1] <= offset:
            _, at, line, line_start = memo
            newlines = window.count("\n", at - base, offset - base)
            if newlines:
                line += newlines
                line_start = base + window.rfind("\n", at - base, offset - base) + 1
        else:
            local = offset - base
            line = self._lines_before + window.count("\n", 0, local) + 1
            newline = window.rfind("\n", 0, local)
            line_start = base + newline + 1 if newline >= 0 else self._last_newline + 1
        self._memo = (base, offset, line, line_start)
        return line, offset - line_start + 1

    def position_of(self, offset: int) -> tuple[int, int]:
        """:meth:`line_column` of any offset up to the end of the window, dropped or not (re-reading if need be)."""
        if offset >= self.base:
            return self.line_column(offset)
        before = self.text(0, offset) if offset < (1 << 24) else None
        if before is not None:
            line = before.count("\n") + 1
            return line, offset - (before.rfind("\n") + 1) + 1
        return self._count_to(offset)

    def _count_to(self, offset: int) -> tuple[int, int]:
        lines, last = 0, -1
        for piece_start, piece in self.pieces(0, offset):
            lines += piece.count("\n")
            newline = piece.rfind("\n")
            if newline >= 0:
                last = piece_start + newline
        return lines + 1, offset - (last + 1) + 1

    # -- the past

    def text(self, start: int, end: int) -> str:
        """The text of characters ``start`` to ``end`` (absolute), from the window or read again."""
        if start >= self.base and end <= self.base + len(self.window):
            return self.window[start - self.base:end - self.base]
        return "".join(piece for _, piece in self.pieces(start, end))

    def pieces(self, start: int, end: int | None = None):
        """(offset, text) pieces covering [start, end) (to the end of the text when ``end`` is None), read again
        from the source."""
        if end is None:
            end = 1 << 62
        k = max(0, bisect.bisect_right(self._chunk_chars, start) - 1)
        char_at, byte_at = self._chunk_chars[k], self._chunk_bytes[k]
        here = self.source.tell()
        try:
            self.source.seek(self._start + byte_at)
            decoder = codecs.getincrementaldecoder("utf-8")()
            while char_at < end:
                data = self.source.read(self.chunk_size)
                text = decoder.decode(data, not data)
                if not text and not data:
                    break
                lo, hi = max(start - char_at, 0), min(end - char_at, len(text))
                if lo < hi:
                    yield char_at + lo, text[lo:hi]
                char_at += len(text)
        finally:
            self.source.seek(here)

    # -- invalid UTF-8

    def check_rest(self) -> None:
        """Decode whatever the window has not reached yet: the ``encoding-invalid`` ReadFailure if any of it is not
        UTF-8."""
        while not self.eof:
            data = self.source.read(self.chunk_size)
            try:
                self._decoder.decode(data, not data)
            except UnicodeDecodeError as exc:
                self.window = ""  # positions past the window are counted from the source
                raise self._invalid(data, exc, counted=False) from None
            self._bytes_read += len(data)
            if not data:
                self.eof = True

    def _invalid(self, data: bytes, exc: UnicodeDecodeError, counted: bool = True) -> ReadFailure:
        pending = len(exc.object) - len(data)      # bytes the decoder held from the chunk before
        at = self._bytes_read - pending + exc.start  # in the source, from the text's start
        # Offsets, lines and columns count the text after a byte-order mark, as a whole-file decode would. The text
        # before the place is read again from the source: a rare, final path.
        here = self.source.tell()
        try:
            self.source.seek(self._start)
            head = _read_exactly(self.source, at)
        finally:
            self.source.seek(here)
        bom = 3 if head.startswith(b"\xef\xbb\xbf") else 0
        prefix = head[bom:].decode("utf-8", errors="replace")
        line = prefix.count("\n") + 1
        column = len(prefix) - (prefix.rfind("\n") + 1) + 1
        return ReadFailure(make_issue("encoding-invalid", f"invalid UTF-8 at byte {at - bom}", "", line, column))


def _read_exactly(source: BinaryIO, size: int) -> bytes:
    out = io.BytesIO()
    while out.tell() < size:
        data = source.read(min(CHUNK, size - out.tell()))
        if not data:
            break
        out.write(data)
    return out.getvalue()


def open_source(path: str | os.PathLike) -> BinaryIO:
    return open(path, "rb")


class Cursor:
    """A reading position of its own in a seekable ``source`` that others read too: each read seeks to it and puts
    the source back where it was, so a second :class:`TextStream` (a locator's) can read ahead or behind a parser."""

    def __init__(self, source: BinaryIO, position: int):
        self.source = source
        self.position = position

    def read(self, size: int = -1) -> bytes:
        here = self.source.tell()
        try:
            self.source.seek(self.position)
            data = self.source.read(size)
        finally:
            self.source.seek(here)
        self.position += len(data)
        return data

    def tell(self) -> int:
        return self.position

    def seek(self, position: int, whence: int = 0) -> int:
        if whence == 0:
            self.position = position
        elif whence == 1:
            self.position += position
        else:
            here = self.source.tell()
            self.position = self.source.seek(0, 2) + position
            self.source.seek(here)
        return self.position
