"""Transmittals read from a stream (stdin in a pipeline), within the same byte limit as files.

A stream has no size to check up front and no name to judge its encoding by: it is read in chunks and refused as
soon as it passes the limit, and its encoding (``json`` or ``xml``) is given by the caller.
"""
from __future__ import annotations

from typing import BinaryIO

from .api import DEFAULT_MAX_BYTES, Loaded, check_bytes
from .issues import make_issue

_CHUNK = 1 << 20


def read_stream(fh: BinaryIO, max_bytes: int = DEFAULT_MAX_BYTES) -> bytes | None:
    """Everything ``fh`` holds, or None as soon as it passes ``max_bytes`` (read in chunks, never in one call of
    ``max_bytes``, which would reserve that much memory for any input)."""
    chunks: list[bytes] = []
    total = 0
    while True:
        chunk = fh.read(min(_CHUNK, max_bytes + 1 - total))
        if not chunk:
            return b"".join(chunks)
        total += len(chunk)
        if total > max_bytes:
            return None
        chunks.append(chunk)


def check_stream(fh: BinaryIO, name: str, encoding: str, max_bytes: int = DEFAULT_MAX_BYTES) -> Loaded:
    """Every issue of the transmittal ``fh`` holds, in ``encoding`` (json or xml), reported under ``name``."""
    try:
        data = read_stream(fh, max_bytes)
    except OSError as exc:
        return Loaded(name, None, [make_issue("file-unreadable", f"cannot read {name}: {exc.strerror or exc}", "")])
    if data is None:
        return Loaded(name, None, [make_issue("file-too-large", f"{name} is over the limit of {max_bytes} bytes "
                                              "(raise it with --max-bytes)", "")])
    if not data.strip(b" \t\r\n\xef\xbb\xbf"):
        return Loaded(name, None, [make_issue("file-empty", f"{name} is empty", "")])
    return check_bytes(data, name, encoding)
