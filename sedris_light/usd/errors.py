"""USD's own errors in the product's words (the exceptions themselves are in :mod:`sedris_light.errors`)."""
from __future__ import annotations

import re

from ..errors import UsdExportError, UsdImportError  # noqa: F401  (raised by the writer and the reader)


def usd_reason(exc: Exception, default: str = "the USD library failed") -> str:
    """The first of the errors a ``Tf.ErrorException`` carries, without USD's C++ location.

    A full disk posts one error per buffer flushed (70,000 lines for a small stage), each naming a source file of
    USD's build; a file that is not UTF-8 makes ``str()`` of the exception itself raise UnicodeDecodeError.
    """
    try:
        text = str(exc).strip()
    except UnicodeError:
        return "the file holds text that is not UTF-8"
    if not text:
        return default
    first = text.splitlines()[0]
    # "Error in '<function>' at line N in file <source> : '<commentary>'" (the quote may close on a later line)
    commentary = re.search(r" in file \S+ : '(.*)", first)
    reason = commentary.group(1).rstrip().removesuffix("'") if commentary else first
    if "too large" in reason.lower() or "no space" in reason.lower():
        return "the disk is full or the file is too large"
    return reason
