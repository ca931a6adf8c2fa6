"""File names as messages and reports show them.

A Linux file name is any bytes but ``/`` and NUL; Python hands names that are not UTF-8 over as ``str`` with each
stray byte as a lone surrogate (``surrogateescape``), which opens the right file but cannot be written to a UTF-8
stream or a JSON report. Messages show such a byte as ``\\xNN`` instead, the way ``ls -b`` does.
"""
from __future__ import annotations

import os


def shown(path: str | bytes | os.PathLike) -> str:
    """``path`` as text for a person or a report: bytes that are not UTF-8 as ``\\xNN`` escapes."""
    raw = os.fspath(path)
    if isinstance(raw, str):
        try:
            raw = os.fsencode(raw)
        except UnicodeEncodeError:  # a lone surrogate surrogateescape does not make (U+D800-U+DC7F)
            return raw.encode("utf-8", "backslashreplace").decode("ascii", "backslashreplace")
    return raw.decode("utf-8", "backslashreplace")


def utf8_clean(path: str | os.PathLike) -> bool:
    """True when ``path`` encodes to UTF-8 as it is (libraries that take ``str`` paths, like USD, need that)."""
    raw = os.fspath(path)
    try:
        raw.decode("utf-8") if isinstance(raw, bytes) else raw.encode("utf-8")
    except UnicodeError:
        return False
    return True
