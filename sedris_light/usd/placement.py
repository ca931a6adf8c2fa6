"""The geometry of an exported light: its frame, its orientation quaternion, its ShapingAPI cone, its group origin.

Pure Python (``math`` only, no ``pxr``), so the fast Sdf writer, the IES writer, the benchmark's bare script and the
Usd-API reference in the tests share one definition.

Conventions (docs/EVALUATION.md and 5):

- frame: f = LIGHT_DIRECTION normalised; r = normalise(f x VERTICAL_AXIS); u = r x f.
- orientation: the light's local axes map as +X -> r, +Y -> u, -Z -> f (a UsdLux light shines along its local -Z).
  The rotation with columns (r, u, -f) is proper (r x u = -f), so it is one unit quaternion.
"""
from __future__ import annotations

import math
from typing import Iterable, Sequence

from ..numerics import fast_frame

Vec3 = tuple[float, float, float]
Quat = tuple[float, float, float, float]   # (w, x, y, z), real part first, as Gf.Quatd takes it

_HALF_PI = math.pi / 2


def orientation_quaternion(light_direction: Sequence[float], vertical_axis: Sequence[float]) -> Quat:
    """The unit quaternion (w, x, y, z) that turns local -Z onto f and local +Y onto u; the sign is fixed to w >= 0
    so equal frames always give identical quaternions."""
    r, u, f = fast_frame(light_direction, vertical_axis)
    # The rotation whose columns are the images of local X, Y, Z.
    return matrix_quaternion(((r[0], u[0], -f[0]), (r[1], u[1], -f[1]), (r[2], u[2], -f[2])))


def matrix_quaternion(m: Sequence[Sequence[float]]) -> Quat:
    """The unit quaternion (w, x, y, z), w >= 0, of the rotation matrix ``m`` (m[i][j]: row i, column j; it maps a
    column vector v to m v). Shepperd's method (the largest of the four candidate divisors) keeps full precision
    for every rotation, including those of half a turn."""
    (m00, m01, m02), (m10, m11, m12), (m20, m21, m22) = m
    trace = m00 + m11 + m22
    if trace > 0.0:
        s = 2.0 * math.sqrt(trace + 1.0)
        w, x, y, z = 0.25 * s, (m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s
    elif m00 > m11 and m00 > m22:
        s = 2.0 * math.sqrt(1.0 + m00 - m11 - m22)
        w, x, y, z = (m21 - m12) / s, 0.25 * s, (m01 + m10) / s, (m02 + m20) / s
    elif m11 > m22:
        s = 2.0 * math.sqrt(1.0 + m11 - m00 - m22)
        w, x, y, z = (m02 - m20) / s, (m01 + m10) / s, 0.25 * s, (m12 + m21) / s
    else:
        s = 2.0 * math.sqrt(1.0 + m22 - m00 - m11)
        w, x, y, z = (m10 - m01) / s, (m02 + m20) / s, (m12 + m21) / s, 0.25 * s
    norm = math.sqrt(w * w + x * x + y * y + z * z)
    if w < 0.0:
        norm = -norm
    return (w / norm, x / norm, y / norm, z / norm)


IDENTITY_QUATERNION: Quat = (1.0, 0.0, 0.0, 0.0)


def quaternion_product(a: Quat, b: Quat) -> Quat:
    """The Hamilton product a b of two quaternions (w, x, y, z): the rotation b, then a."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw)


def cone_angle_degrees(horizontal_width: float, vertical_width: float) -> float:
    """``inputs:shaping:cone:angle``: the smallest cone about f that holds the lobe, in degrees, within [0, 180].

    With half-widths a, b (docs/EVALUATION.md: inside iff |h| < a and |v| < b):

    - a width of 0: the lobe is empty (DRM 4.1), so the cone is 0;
    - both a, b < pi/2: the pyramid's corner ray, atan(sqrt(tan^2 a + tan^2 b));
    - one of them >= pi/2 (and not both > pi/2): the lobe reaches the plane z = 0 but never goes behind it (behind,
      the other angle's magnitude exceeds pi/2), so 90;
    - both > pi/2: the lobe wraps behind the light; what it leaves out is a pyramid about -f with half-widths
      pi - a and pi - b, so the cone is 180 minus that pyramid's corner angle (180 for two widths of 2 pi).
    """
    if horizontal_width <= 0.0 or vertical_width <= 0.0:
        return 0.0
    a, b = horizontal_width / 2, vertical_width / 2
    if a > _HALF_PI and b > _HALF_PI:
        angle = 180.0 - math.degrees(math.atan(math.hypot(math.tan(math.pi - a), math.tan(math.pi - b))))
    elif a >= _HALF_PI or b >= _HALF_PI:
        angle = 90.0
    else:
        angle = math.degrees(math.atan(math.hypot(math.tan(a), math.tan(b))))
    return min(max(angle, 0.0), 180.0)


def cone_softness(use_full_intensity: bool, minimum_colour_intensity: float, full_intensity: float) -> float:
    """``inputs:shaping:cone:softness``: 1 when the intensity falls off across the lobe, else 0.

    SEDRIS's falloff (docs/EVALUATION.md) runs linearly from the axis all the way to the lobe's edge, so the nearest ShapingAPI
    picture is a cone whose softness spans it entirely (1). A light at full intensity over the whole lobe, or one whose
    intensity does not fall (minimum >= full), has a hard edge (0). The exact falloff is in the ``sedris:`` attributes
    and, when asked for, in an IES profile.
    """
    if use_full_intensity or minimum_colour_intensity >= full_intensity:
        return 0.0
    return 1.0


def geocentric_origin(positions: Iterable[Sequence[float]]) -> Vec3:
    """The double-precision origin of a GEOCENTRIC_3D group: per axis, the centre of its lights' extent.

    Per axis the centre c is used only when every coordinate p lies within [c/2, 2c] (Sterbenz's lemma: then
    p - c is exact in binary64, and so c + (p - c) == p restores every position bit for bit on import). Otherwise the
    lights straddle that axis's zero plane or lie near it, within twice their extent; then the origin is 0 on that
    axis and the local coordinate is the position itself, still no larger than about three times the half-extent,
    so float32 consumers keep about half a millimetre for a scene 8 km across either way.
    """
    lows = [math.inf, math.inf, math.inf]
    highs = [-math.inf, -math.inf, -math.inf]
    count = 0
    for p in positions:
        count += 1
        for axis in range(3):
            value = p[axis]
            if value < lows[axis]:
                lows[axis] = value
            if value > highs[axis]:
                highs[axis] = value
    if count == 0:
        return (0.0, 0.0, 0.0)
    origin = []
    for lo, hi in zip(lows, highs):
        centre = lo + (hi - lo) / 2
        if centre > 0.0 and lo >= centre / 2 and hi <= 2 * centre:
            origin.append(centre)
        elif centre < 0.0 and hi <= centre / 2 and lo >= 2 * centre:
            origin.append(centre)
        else:
            origin.append(0.0)
    return (origin[0], origin[1], origin[2])
