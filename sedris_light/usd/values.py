"""USD values of vectors, quaternions, matrices and arrays, with their zeros unsigned.

USD's crate writer (``.usdc``) keeps one copy of equal values of these types, and -0.0 equals 0.0: a light whose
direction is (-0, 1, 0), written after one whose direction is (0, 1, 0), reads back as (0, 1, 0). The bits a light
gets would then hang on the lights written before it in its file: one layer or tiles, compact or flat, ``.usda`` or
``.usdc`` would differ in the sign of a zero. So every such value is authored with its zeros made 0.0 (``x + 0.0``
turns -0.0 into 0.0 and leaves every other float, NaN included, as it is). Scalars, which the crate keeps bit for
bit, keep their sign.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np
from pxr import Gf, Vt


def vec3d(value: Sequence[float]) -> Gf.Vec3d:
    return Gf.Vec3d(value[0] + 0.0, value[1] + 0.0, value[2] + 0.0)


def vec3f(value: Sequence[float]) -> Gf.Vec3f:
    # float32 keeps the sign of a zero as double does, so the sum may come before the rounding.
    return Gf.Vec3f(value[0] + 0.0, value[1] + 0.0, value[2] + 0.0)


def quatd(value: Sequence[float]) -> Gf.Quatd:
    """``value`` is (w, x, y, z), the real part first, as Gf.Quatd takes it."""
    return Gf.Quatd(value[0] + 0.0, value[1] + 0.0, value[2] + 0.0, value[3] + 0.0)


def quatf(value: Sequence[float]) -> Gf.Quatf:
    return Gf.Quatf(value[0] + 0.0, Gf.Vec3f(value[1] + 0.0, value[2] + 0.0, value[3] + 0.0))


def matrix3d(rows: Sequence[Sequence[float]]) -> Gf.Matrix3d:
    return Gf.Matrix3d(*(v + 0.0 for row in rows for v in row))


def double_array(values) -> Vt.DoubleArray:
    return Vt.DoubleArray.FromNumpy(np.asarray(values, dtype=np.float64) + 0.0)
