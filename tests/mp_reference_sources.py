"""An independent multi-precision evaluation of the light sources' factor, for the tests only (mpmath, 50 digits).

It shares no code with sedris_light: the binary64 values of a source and of a sample are taken exactly (an mpf of a
double is exact) and the rule is evaluated in real arithmetic with textbook formulas: d as a square root, the frame by
exact cross products (tests/mp_reference.py), θ and the plane angles by atan2, the angle pairs through their
tangents. Alongside each factor it reports how far the sample is from the nearest place where the answer jumps or
is ill-conditioned (the radius sphere, the cone's edge, a drop-off reaching 0, the poles of the plane angles), since
the 1e-12 bound does not hold within 1e-12 of one.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from mpmath import mp, mpf

from mp_reference import DIGITS, AtLight, NoDirection, _dot, _vec, exact_frame  # noqa: F401

NONE, PRIMARY = 0, 1


@dataclass(frozen=True)
class ExactSource:
    factor: float           # the exact factor, rounded to a double only at the end
    source: int             # 0 none, 1 primary
    jump_distance: float    # to the nearest jump (relative for the radius, radians for angles); inf if none


def _cone_and_drop(light, theta, cx, cy, h, v):
    """(angular factor, distance to a jump) from θ, the direction's cosines in the x-y plane (None on the axis
    line), and the plane angles, all exact."""
    a = mpf(light.lobe.horizontal_width) / 2
    b = mpf(light.lobe.vertical_width) / 2
    if a == 0 or b == 0:
        return mpf(0), mp.inf
    if cx is None:           # on the axis line: in front ρ = 0, behind every nearby ρ is at least 1
        rho = mpf(0) if theta == 0 else mp.inf
    else:
        rho = theta * mp.sqrt((cx / a) ** 2 + (cy / b) ** 2)
    jump = abs(rho - 1) * min(a, b) if rho != mp.inf else mp.inf
    if not rho < 1:
        return mpf(0), jump
    factor = mpf(1)
    for angle, rate in ((h, light.source.horizontal_drop_off_rate), (v, light.source.vertical_drop_off_rate)):
        rate = mpf(rate)
        if rate != 0:
            term = 1 - abs(angle) * rate
            jump = min(jump, abs(term) / rate)        # where this factor reaches 0, the colour turns to none
            factor *= max(mpf(0), term)
    return factor, jump


def exact_observer(light, observer) -> ExactSource:
    """The factor with which the source lights the point ``observer`` (x, y, z)."""
    with mp.workdps(DIGITS):
        if light.directional_class == "Infinite_Light":
            return ExactSource(1.0, PRIMARY, math.inf)
        w = [p - q for p, q in zip(_vec(observer), _vec(light.position))]
        d = mp.sqrt(_dot(w, w))
        if d == 0:
            raise AtLight(observer)
        a, b, c = (mpf(k) for k in light.source.attenuation)
        factor = 1 / (a + b * d + c * d * d)
        radius = mpf(light.source.radius)
        jump = mp.inf
        if radius > 0:
            jump = abs(d - radius) / radius
            if d >= radius:
                return ExactSource(0.0, NONE, float(jump))
        if light.directional_class == "Spot_Light":
            r, u, f = exact_frame(light.lobe.light_direction, light.lobe.vertical_axis)
            x, y, z = _dot(w, r), _dot(w, u), _dot(w, f)
            s = mp.sqrt(x * x + y * y)
            theta = mp.atan2(s, z)
            cx, cy = (None, None) if s == 0 else (x / s, y / s)
            h, v = mp.atan2(x, z), mp.atan2(y, z)
            angular, edge = _cone_and_drop(light, theta, cx, cy, h, v)
            jump = min(jump, edge)
            if light.source.horizontal_drop_off_rate or light.source.vertical_drop_off_rate:
                # h is undefined along +-u and v along +-r: near those poles the drop-off takes any value.
                pole = min(mp.atan2(mp.sqrt(x * x + z * z), abs(y)), mp.atan2(mp.sqrt(y * y + z * z), abs(x)))
                jump = min(jump, pole)
            factor *= angular
        return ExactSource(float(factor), PRIMARY if factor > 0 else NONE, float(jump))


def exact_angles(light, h, v) -> ExactSource:
    """The angular profile at one plane-angle pair (no distance, so no attenuation and no radius)."""
    with mp.workdps(DIGITS):
        if not (abs(h) <= math.pi and abs(v) <= math.pi):
            raise NoDirection((h, v))
        half_pi = math.pi / 2
        in_plane_h, in_plane_v = abs(h) == half_pi, abs(v) == half_pi
        front = abs(h) < half_pi and abs(v) < half_pi
        behind = abs(h) > half_pi and abs(v) > half_pi
        if not (in_plane_h or in_plane_v or front or behind):
            raise NoDirection((h, v))
        if light.directional_class != "Spot_Light":
            return ExactSource(1.0, PRIMARY, math.inf)
        mh, mv = mpf(h), mpf(v)
        if in_plane_h or in_plane_v:
            theta = mp.pi / 2
            cx = mpf(1 if h > 0 else -1) if in_plane_h else mpf(0)
            cy = mpf(1 if v > 0 else -1) if in_plane_v else mpf(0)
            n = mp.sqrt(cx * cx + cy * cy)
            cx, cy = cx / n, cy / n
        else:
            th, tv = mp.tan(mh), mp.tan(mv)
            t = mp.sqrt(th * th + tv * tv)          # s / |z|
            if t == 0:
                theta = mpf(0) if front else mp.pi
                cx = cy = None
            else:
                theta = mp.atan(t) if front else mp.pi - mp.atan(t)
                sign = 1 if front else -1           # behind, x = z·tan h with z < 0
                cx, cy = sign * th / t, sign * tv / t
        angular, jump = _cone_and_drop(light, theta, cx, cy, mh, mv)
        return ExactSource(float(angular), PRIMARY if angular > 0 else NONE, float(jump))
