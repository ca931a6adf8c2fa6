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
from .errors import EvaluationError, SedrisLightError
from .lights import Light, Vec3


class SampleSyntaxError(SedrisLightError):
    """A sample given on the command line that does not parse: an angle that is neither a number (radians) nor a
    number directly followed by ``deg``, an ``--at`` that is not two angles, an ``--observer`` that is not three
    numbers. The CLI maps it to exit 2 (the command line itself is malformed)."""


#: The same class, under the name the CLI catches for both ``--at`` and ``--observer``.
AngleSyntaxError = SampleSyntaxError


class SamplesFileError(SedrisLightError):
    """A samples CSV that cannot be read or has a malformed header or row (``path`` and ``line`` say where)."""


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


@dataclass(frozen=True)
class Samples:
    """What one light shows at each sample: arrays of one length, plus the light's colours for the RGB lookups.

    ``h``, ``v``: radians (NaN where there is no angle: an omnidirectional light's observer samples);
    ``intensity``: float64; ``source``: uint8 codes of :mod:`sedris_light.numerics` (0 none, 1 primary,
    2 secondary).
    """
    h: np.ndarray
    v: np.ndarray
    intensity: np.ndarray
    source: np.ndarray
    primary_rgb: Vec3
    secondary_rgb: Vec3 | None

    def __len__(self) -> int:
        return int(self.intensity.shape[0])

    @property
    def visible(self) -> np.ndarray:
        """True where the sample shows a colour (SPEC 6: ``visible`` iff the colour is not none)."""
        return self.source != numerics.SOURCE_NONE

    def colour(self, k: int) -> str:
        """``"primary"``, ``"secondary"`` or ``"none"`` for sample k."""
        return numerics.SOURCE_NAMES[int(self.source[k])]

    def rgb(self, k: int) -> Vec3 | None:
        """The RGB of sample k's colour before any intensity, or None when it shows no colour."""
        return (None, self.primary_rgb, self.secondary_rgb)[int(self.source[k])]


#: Fewer observer samples than this are evaluated by the plain-numpy path: importing numba and loading its compiled
#: kernel costs a second or two per process, more than numpy spends on tens of thousands of samples. Both paths give
#: the same answers (the tests hold them to each other; they may differ in the last ulp of an intensity).
COMPILED_MIN_SAMPLES = 50_000


def evaluate_light(light: Light, *, positions=None, angles=None) -> Samples:
    """Evaluate one light at observer positions (N x 3) or at plane-angle pairs (N x 2): give exactly one.

    Raises :class:`EvaluationError` for a sample with no answer (an observer at the light, a non-finite coordinate,
    an angle pair that is no direction), naming the sample (``sample_index``, counting from 0).
    """
    if (positions is None) == (angles is None):
        raise EvaluationError("give either observer positions or plane-angle pairs")
    if positions is not None:
        points = _as_matrix(positions, 3, "observer positions")
        h, v = numerics.plane_angles(light, points)
        if len(points) >= COMPILED_MIN_SAMPLES:
            intensity, source = numerics.observer_intensity(light, points)
        else:
            intensity, source = numerics.observer_intensity_numpy(light, points)
    else:
        pairs = _as_matrix(angles, 2, "plane-angle pairs")
        h, v = pairs[:, 0].copy(), pairs[:, 1].copy()
        intensity, source = numerics.angle_intensity(light, h, v)
    secondary = light.secondary.rgb if light.secondary is not None else None
    return Samples(h=h, v=v, intensity=intensity, source=source, primary_rgb=light.primary.rgb,
                   secondary_rgb=secondary)


def _as_matrix(values, columns: int, what: str) -> np.ndarray:
    matrix = np.asarray(values, dtype=np.float64)
    if matrix.ndim == 1 and matrix.size == 0:
        matrix = matrix.reshape(0, columns)
    if matrix.ndim != 2 or matrix.shape[1] != columns:
        raise EvaluationError(f"{what} must be an N x {columns} array, not of shape {matrix.shape}")
    finite = np.isfinite(matrix).all(axis=1)
    if not finite.all():
        k = int(np.flatnonzero(~finite)[0])
        err = EvaluationError(f"sample {k} (counting from 0) has a value that is not a finite number")
        err.sample_index = k
        raise err
    return matrix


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
