"""The library side of ``sedris-light evaluate`` (SPEC 6): samples in, what each light shows out.

* :func:`parse_angle`, :func:`parse_pair`, :func:`parse_triple` read ``--at H,V`` and ``--observer X,Y,Z`` values;
  a malformed one raises a :class:`SampleSyntaxError` (also named ``AngleSyntaxError``; the CLI's exit 2: the
  command line itself is wrong).
* :func:`read_samples_csv` reads ``--samples FILE.csv``; a bad file raises :class:`SamplesFileError` naming the file
  and line (exit 1: a named input is wrong).
* :func:`evaluate_light` evaluates one light (SPEC 4, :mod:`sedris_light.numerics`) into :class:`Samples`.
* :func:`samples_to_json` and :func:`samples_to_csv` write the SPEC 6 shapes.

Numbers on the command line and in sample files follow one grammar: an optional sign, digits with an optional
fraction, an optional exponent (``1``, ``-0.5``, ``.25``, ``1e-3``); no ``inf``, ``nan``, ``1_000``, hex, or a value
that overflows. An angle may carry a ``deg`` suffix directly after the number (``10deg``, converted with
math.radians); sample files hold radians only, as SPEC 6 says. Spaces around a value are allowed.

CSV output: a value that does not exist (h and v of an omnidirectional light's observer samples, the RGB of a
sample that shows no colour) is an empty cell, the CSV form of JSON's null. Floats are printed with ``repr``, the
shortest text that reads back as the same double, so no digits are lost.
"""
from __future__ import annotations

import csv
import io
import json
import math
import os
import re
from dataclasses import dataclass

import numpy as np

from . import numerics
from .errors import EvaluationError, SampleSyntaxError, SamplesFileError, SedrisLightError  # noqa: F401
from .lights import Light, Vec3

#: The same class, under the name the CLI catches for both ``--at`` and ``--observer``.
AngleSyntaxError = SampleSyntaxError


_NUMBER = re.compile(r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?")
_ANGLE = re.compile(rf"({_NUMBER.pattern})(deg)?")


def _parse_number(text: str) -> float | None:
    """The value of ``text`` in the number grammar, or None when it is not one (or overflows)."""
    text = text.strip()
    if not _NUMBER.fullmatch(text):
        return None
    value = float(text)
    return value if math.isfinite(value) else None


def parse_angle(text: str) -> float:
    """An angle in radians from ``0.177`` (radians) or ``10deg`` (degrees, through math.radians)."""
    match = _ANGLE.fullmatch(text.strip())
    value = float(match.group(1)) if match else math.nan
    if not math.isfinite(value):
        raise AngleSyntaxError(f"{text!r} is not an angle: give a number in radians (0.177) or a number directly "
                               f"followed by deg (10deg)")
    return math.radians(value) if match.group(2) else value


def parse_pair(text: str) -> tuple[float, float]:
    """``H,V``: two angles (see :func:`parse_angle`) separated by a comma."""
    parts = text.split(",")
    if len(parts) != 2:
        raise AngleSyntaxError(f"{text!r} is not two angles H,V (radians, or a number directly followed by deg)")
    return parse_angle(parts[0]), parse_angle(parts[1])


def parse_triple(text: str) -> tuple[float, float, float]:
    """``X,Y,Z``: an observer position, three numbers separated by commas (in the transmittal's SRF, metres)."""
    parts = text.split(",")
    values = [_parse_number(part) for part in parts]
    if len(parts) != 3 or any(v is None for v in values):
        raise SampleSyntaxError(f"{text!r} is not an observer position X,Y,Z (three numbers)")
    return values[0], values[1], values[2]


_HEADERS = {("x", "y", "z"): "positions", ("h", "v"): "angles"}


def read_samples_csv(path: str | os.PathLike) -> tuple[str, np.ndarray]:
    """Read a samples file: ``("positions", N x 3)`` under a header ``x,y,z``, or ``("angles", N x 2)`` under ``h,v``.

    One sample a row; spaces around values allowed; blank lines skipped; a UTF-8 byte-order mark accepted. A header
    with no rows gives zero samples. Raises :class:`SamplesFileError` naming the file and the 1-based line.
    """
    name = os.fspath(path)
    try:
        with open(path, encoding="utf-8-sig", newline="") as fh:
            text = fh.read()
    except UnicodeDecodeError:
        raise SamplesFileError(f"{name}: not UTF-8 text", path=name) from None
    except OSError as exc:
        raise SamplesFileError(f"cannot read {name}: {exc.strerror or exc}", path=name) from None
    kind = None
    columns = 0
    rows: list[list[float]] = []
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            continue
        cells = [cell.strip() for cell in line.split(",")]
        if kind is None:
            kind = _HEADERS.get(tuple(cells))
            if kind is None:
                raise SamplesFileError(f"{name}:{number}: the header must be exactly x,y,z (observer positions) or "
                                       f"h,v (plane angles in radians), not {line.strip()!r}", path=name, line=number)
            columns = len(cells)
            continue
        if len(cells) != columns:
            raise SamplesFileError(f"{name}:{number}: expected {columns} values, found {len(cells)}",
                                   path=name, line=number)
        values = [_parse_number(cell) for cell in cells]
        for cell, value in zip(cells, values):
            if value is None:
                raise SamplesFileError(f"{name}:{number}: {cell!r} is not a finite number", path=name, line=number)
        rows.append(values)
    if kind is None:
        raise SamplesFileError(f"{name}: empty: expected a header x,y,z or h,v", path=name, line=1)
    return kind, np.array(rows, dtype=np.float64).reshape(len(rows), columns)


# The evaluation itself lives in sedris_light.evaluation; re-exported for the I/O below and its callers.
from .evaluation import COMPILED_MIN_SAMPLES, Samples, evaluate_light  # noqa: E402,F401


def _float_or_none(value) -> float | None:
    value = float(value)
    return None if math.isnan(value) else value


def _sample_record(samples: Samples, k: int) -> dict:
    rgb = samples.rgb(k)
    return {"h": _float_or_none(samples.h[k]), "v": _float_or_none(samples.v[k]),
            "intensity": float(samples.intensity[k]), "colour": samples.colour(k),
            "rgb": None if rgb is None else [float(c) for c in rgb], "visible": bool(samples.source[k] != 0)}


def samples_to_json(results: list[tuple[str, Samples]]) -> str:
    """SPEC 6 JSON: ``{"lights": [{"id", "samples": [{"h", "v", "intensity", "colour", "rgb", "visible"}]}]}``.

    One sample a line, so that a large result stays readable and greppable; ends with a newline.
    """
    out = ['{"lights": [']
    for i, (light_id, samples) in enumerate(results):
        out.append(f'  {{"id": {json.dumps(light_id)}, "samples": [')
        lines = [f"    {json.dumps(_sample_record(samples, k), allow_nan=False)}" for k in range(len(samples))]
        out.append(",\n".join(lines))
        out.append("  ]}" + ("," if i < len(results) - 1 else ""))
    out.append("]}")
    return "\n".join(line for line in out if line) + "\n"


CSV_COLUMNS = ("light", "h", "v", "intensity", "colour", "r", "g", "b", "visible")


def samples_to_csv(results: list[tuple[str, Samples]]) -> str:
    """SPEC 6 CSV: a header row, then ``light,h,v,intensity,colour,r,g,b,visible`` per sample.

    Floats by ``repr`` (every digit); a missing value (null in JSON) is an empty cell; visible is true/false.
    """
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(CSV_COLUMNS)

    def cell(value) -> str:
        return "" if value is None else repr(value)

    for light_id, samples in results:
        for k in range(len(samples)):
            record = _sample_record(samples, k)
            rgb = record["rgb"] or (None, None, None)
            writer.writerow([light_id, cell(record["h"]), cell(record["v"]), cell(record["intensity"]),
                             record["colour"], *(cell(c) for c in rgb), "true" if record["visible"] else "false"])
    return buffer.getvalue()
