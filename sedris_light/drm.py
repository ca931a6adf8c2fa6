"""DRM 4.1 class names (the packaged copy of drm-classes.txt) and near-miss suggestions among names.

Which of these names sedris-light models is the class description's (:mod:`sedris_light.model`), not this module's.
"""
from __future__ import annotations

from functools import lru_cache
from importlib import resources
from typing import Iterable


@lru_cache(maxsize=1)
def drm_class_names() -> frozenset[str]:
    """All DRM 4.1 class names, from the packaged copy of drm-classes.txt."""
    text = resources.files("sedris_light").joinpath("data/drm-classes.txt").read_text(encoding="utf-8")
    names = set()
    for line in text.splitlines():
        line = line.strip()
        if line and not line.startswith("#"):
            names.add(line.split()[0])
    return frozenset(names)


def nearest(name: str, candidates: Iterable[str], limit: int = 2) -> str | None:
    """The candidate within ``limit`` edits of ``name`` (case-insensitively), the nearest first; else None."""
    best: tuple[int, str] | None = None
    lowered = name.lower()
    for candidate in candidates:
        distance = _edit_distance(lowered, candidate.lower(), limit=limit)
        if distance <= limit and (best is None or distance < best[0]):
            best = (distance, candidate)
    return best[1] if best else None


def _edit_distance(a: str, b: str, limit: int) -> int:
    """Levenshtein distance, giving up (returning limit + 1) once it must exceed ``limit``."""
    if abs(len(a) - len(b)) > limit:
        return limit + 1
    previous = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        current = [i]
        for j, cb in enumerate(b, 1):
            current.append(min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (ca != cb)))
        if min(current) > limit:
            return limit + 1
        previous = current
    return previous[-1]
