"""USD's own diagnostics in the product's words (the exceptions the USD code raises are in
:mod:`sedris_light.errors`)."""
from __future__ import annotations

import re

from ..errors import LISTED_ISSUES, UsdExportError, UsdImportError  # noqa: F401  (used by the writer and the reader)

#: Longest piece of USD's text (which may quote the input) kept in a message.
MESSAGE_LIMIT = 200


def shorten(text: str, limit: int = MESSAGE_LIMIT) -> str:
    """``text`` on one line, cut to ``limit`` characters (an ellipsis marks the cut)."""
    text = " ".join(text.split())
    return text if len(text) <= limit else text[: limit - 1].rstrip() + "\u2026"


# USD's build names and locations: a C++ namespace on every symbol, the path of a source file of USD's build.
_NAMESPACE = re.compile(r"pxrInternal_v\d+_\d+(?:_\d+)?__pxrReserved__(?:::|_)?")
_SOURCE_FILE = re.compile(r"(?:/[\w.+-]+)+\.(?:cpp|h|hpp|cc|c)\b")
# "Error in '<function>' at line N in file <source> : '<commentary>'" (from a Tf.ErrorException);
# "Warning: in <function> at line N of <source> -- <commentary>" (printed on stderr).
_ERROR_COMMENTARY = re.compile(r" in file \S+ : '(.*)", re.S)
_DIAGNOSTIC = re.compile(r"^(?:(?:Coding |Runtime |Fatal )?(?:Error|Warning|Status))(?: in|:)", re.M)
_DIAGNOSTIC_COMMENTARY = re.compile(r" at line \d+ of \S+ -- (.*)", re.S)
# Where a stage was instantiated, with a pointer value: "(instantiating stage on stage @x@ <0x5555>)"
# The stage's own layer, opened anonymously: "@anon:0x55ec7a93efe0@" or "@anon:0x55ec7a93efe0:name.usda@"
_ANONYMOUS_LAYER = re.compile(r"@anon:0x[0-9a-fA-F]+(?::[^@]*)?@")
_CORRUPT = re.compile(r"^Corrupt asset <[^>]*>:\s*")
_INSTANTIATING = re.compile(r"\s*\(instantiating stage on stage .*?\)\s*$", re.S)


def clean_usd_text(text: str, limit: int = MESSAGE_LIMIT) -> str:
    """One diagnostic of USD in the product's words: its commentary, no C++ names or USD source paths, one line,
    at most ``limit`` characters."""
    text = text.strip()
    commentary = _ERROR_COMMENTARY.search(text) or _DIAGNOSTIC_COMMENTARY.search(text)
    if commentary:
        text = commentary.group(1).strip().removesuffix("'")
    text = _INSTANTIATING.sub("", text)
    text = _CORRUPT.sub("the file is damaged: ", text)
    text = _ANONYMOUS_LAYER.sub("", text)
    text = _NAMESPACE.sub("", text)
    text = _SOURCE_FILE.sub("<USD source>", text)
    return shorten(text, limit)


def split_diagnostics(text: str) -> list[str]:
    """The diagnostics of USD's stderr, one string each (a diagnostic can span several lines)."""
    starts = [m.start() for m in _DIAGNOSTIC.finditer(text)]
    if not starts:
        return [line for line in text.splitlines() if line.strip()]
    pieces = [text[:starts[0]]] if text[:starts[0]].strip() else []
    pieces += [text[a:b] for a, b in zip(starts, starts[1:] + [len(text)])]
    return [p for p in pieces if p.strip()]


def usd_reason(exc: Exception, default: str = "the USD library failed") -> str:
    """The first of the errors a ``Tf.ErrorException`` carries, in the product's words (see :func:`clean_usd_text`).

    A full disk posts one error per buffer flushed (70,000 lines for a small stage), each naming a source file of
    USD's build; a file that is not UTF-8 makes ``str()`` of the exception itself raise UnicodeDecodeError.
    """
    try:
        text = str(exc).strip()
    except UnicodeError:
        return "the file holds text that is not UTF-8"
    if not text:
        return default
    first = re.split(r"\n\s*(?=Error in ')", text)[0]
    reason = clean_usd_text(first)
    if "too large" in reason.lower() or "no space" in reason.lower():
        return "the disk is full or the file is too large"
    return reason or default
