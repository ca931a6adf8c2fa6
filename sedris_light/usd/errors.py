"""Errors of the USD export and import (all :class:`~sedris_light.errors.SedrisLightError`, so the CLI reports them),
and the cleaning of USD's own diagnostics into the product's words."""
from __future__ import annotations

import re

from ..errors import SedrisLightError

#: Longest piece of USD's text (which may quote the input) kept in a message.
MESSAGE_LIMIT = 200
#: Most issues listed by one error; the rest are counted.
LISTED_ISSUES = 20


class UsdExportError(SedrisLightError):
    """Lights that cannot go into one stage as asked: mixed SRFs, an unknown SRF, malformed samples."""


class UsdImportError(SedrisLightError):
    """A USD file that cannot be read back as lights: unreadable or damaged, beyond the reader's limits, not a stage
    that sedris-light wrote, or holding values that are no light's (``issues``: every such value, located by the
    prim path and attribute, as :class:`~sedris_light.issues.Issue` records whose pointer is the property's path)."""

    def __init__(self, message: str, *, issues: list | None = None, issue_count: int | None = None, **kwargs):
        super().__init__(message, **kwargs)
        self.issues = list(issues or [])
        #: How many issues there were (``issues`` keeps the first ones of a stage with very many).
        self.issue_count = len(self.issues) if issue_count is None else max(issue_count, len(self.issues))

    def located(self) -> str:
        if not self.issues:
            return super().located()
        from ..issues import format_issue
        errors = [i for i in self.issues if i.severity == "error"] or self.issues
        lines = [format_issue(self.path, issue) for issue in errors[:LISTED_ISSUES]]
        more = max(self.issue_count, len(errors)) - len(lines)
        if more > 0:
            lines.append(f"{self.path or '<input>'} — and {more:,} more errors")
        return "\n".join(lines)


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
