"""Pausing Python's cycle collector while a large tree of plain objects is built or read.

A transmittal of 50,000 lights is millions of small acyclic dicts and lists. CPython's cycle collector runs after
every 700 new containers and, as the heap grows, rescans the survivors again and again, finding nothing to free:
in the import of such a transmittal, ``json.loads`` of its 64 MB took 4.4 s with the collector and 0.6 s without,
and reading the stage 7.1 s against 5.2 s.
"""
from __future__ import annotations

import contextlib
import gc
from typing import Iterator


@contextlib.contextmanager
def collector_paused() -> Iterator[None]:
    """Run the block with the cycle collector off (as it was before, after it; nesting is harmless).

    Afterwards what the block made is handed to the oldest generation at once (``gc.freeze`` moves every tracked
    object to the permanent generation, ``gc.unfreeze`` back into the oldest), rather than left in the youngest,
    whose next collection would scan it all (on 100,000 lights, as long again as the whole build). Skipped when the
    program has frozen objects of its own, which unfreezing would release.
    """
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if gc.get_freeze_count() == 0:
            gc.freeze()
            gc.unfreeze()
        if was_enabled:
            gc.enable()
