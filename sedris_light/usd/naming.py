"""Prim names for the exported stage: valid, unique among siblings, and the same on every run.

A light's name comes from its Point's id (or, without one, its JSON pointer); a group's from its transmittal's name.
:func:`make_identifier` keeps ASCII letters, digits and ``_`` and turns everything else into ``_`` (so a name can
never hold ``/``, ``.`` or ``..`` and never escapes its parent); :class:`UniqueNames` resolves collisions in input
order with a ``_<n>`` suffix, so the same input always gives the same names. The original id travels unchanged in
``sedris:sourceId``.
"""
from __future__ import annotations

import re

_NOT_IDENTIFIER = re.compile(r"[^A-Za-z0-9_]")
# The same mapping for ASCII text as a translate table (str.translate is several times faster than re.sub, and
# naming runs once per light).
_ASCII_TO_IDENTIFIER = {c: ("_" if _NOT_IDENTIFIER.match(chr(c)) else chr(c)) for c in range(128)}

#: The fan-out of the light hierarchy: no prim holds more than this many lights ("about 1,000").
LIGHTS_PER_CHUNK = 1000

#: The root-level class prim that holds a compact stage's light types (outside /World, so nothing draws them).
TYPES_ROOT = "_sedris_types"


def make_identifier(text: str) -> str:
    """``text`` as a USD identifier: ``[A-Za-z_][A-Za-z0-9_]*``.

    Non-ASCII characters become ``_`` one for one (not byte for byte, unlike ``Tf.MakeValidIdentifier``), a leading
    digit gets a ``_`` in front (kept, not replaced, so ids ``1`` and ``2`` stay distinct), and an empty text is ``_``.
    """
    name = text.translate(_ASCII_TO_IDENTIFIER) if text.isascii() else _NOT_IDENTIFIER.sub("_", text)
    if not name:
        return "_"
    if name[0].isdigit():
        name = "_" + name
    return name


class UniqueNames:
    """Hands out identifiers that are unique within one parent, in the order asked for.

    The first text to claim an identifier gets it bare; later ones get the first free ``<identifier>_<n>``,
    n = 1, 2, ... Deterministic: the same sequence of texts gives the same names.
    """

    def __init__(self, reserved: tuple[str, ...] = ()):
        self._taken: set[str] = set(reserved)
        self._next_suffix: dict[str, int] = {}

    def claim(self, text: str) -> str:
        base = make_identifier(text)
        if base not in self._taken:
            self._taken.add(base)
            return base
        n = self._next_suffix.get(base, 1)
        while f"{base}_{n}" in self._taken:
            n += 1
        self._next_suffix[base] = n + 1
        name = f"{base}_{n}"
        self._taken.add(name)
        return name


def chunk_name(index: int, chunk_count: int) -> str:
    """The name of a group's ``index``-th chunk of lights: ``Lights_0000``, ``Lights_0001``, ...

    At least four digits, more when a group needs more than 10,000 chunks, so names sort in order.
    """
    width = max(4, len(str(max(chunk_count - 1, 0))))
    return f"Lights_{index:0{width}d}"


def type_name(light_class: str, index: int) -> str:
    """The name of the ``index``-th type of lights of ``light_class`` (a ``sedris:class`` value) in a compact stage:
    ``Pyramid_Directional_Light_0000``, ... (at least four digits; numbered in the order lights first need them)."""
    return f"{make_identifier(light_class)}_{index:04d}"
