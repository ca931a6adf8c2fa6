"""Pausing Python's cycle collector while a large tree of plain objects is built or read.

A transmittal of 50,000 lights is millions of dicts and lists. CPython's cycle collector runs after every 700 new
containers and, as the heap grows, rescans the survivors again and again: in the import of such a transmittal,
``json.loads`` of its 64 MB took 4.4 s with the collector and 0.6 s without, and reading the stage 7.1 s against
5.2 s. These trees hold no reference cycles, so pausing the collector frees nothing late; reference counting frees
them as before.
"""
from __future__ import annotations

import contextlib
import gc
from typing import Iterator


@contextlib.contextmanager
def collector_paused() -> Iterator[None]:
    """Run the block with the cycle collector off (as it was before, after it; nesting is harmless)."""
    if not gc.isenabled():
        yield
        return
    gc.disable()
    try:
        yield
    finally:
        gc.enable()
