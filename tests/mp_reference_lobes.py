"""An independent multi-precision evaluation of the Cone and Blend directional lights (mpmath, 50 digits).

Like tests/mp_reference.py (whose frame and conventions it reuses) it shares no code with sedris_light: it takes
the binary64 values of a light and of a sample exactly and evaluates the rules in real arithmetic, by textbook
formulas (the cone's normalised radius rho = theta * sqrt((cos(phi)/a)^2 + (sin(phi)/b)^2), the blend's weight),
and reports with each answer how far (radians) the sample is from the nearest place where the answer jumps, since
the 1e-12 accuracy bound does not hold within 1e-12 rad of one.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from mpmath import mp, mpf

from mp_reference import DIGITS, NONE, PRIMARY, SECONDARY, AtLight, NoDirection, _dot, _vec, exact_frame

BLEND = 3
__all__ = ["Exact", "AtLight", "NoDirection", "exact_cone_observer", "exact_cone_angles", "exact_blend_observer",
           "exact_blend_angles", "BLEND"]


@dataclass(frozen=True)
class Exact:
    intensity: float        # the exact value, rounded to a double only at the end
    source: int             # 0 none, 1 primary, 2 secondary, 3 blend
    weight: float           # the primary's weight; NaN where nothing is seen
    jump_distance: float    # radians (for the range limit, relative distance) to the nearest jump; inf if none


def _result(value, source, weight, jump) -> Exact:
    return Exact(float(value), source, float(weight), float(jump))


def _observer_frame(light, observer):
    """(x, y, z, distance, range jump distance or None when beyond the range); AtLight at the light's position."""
    w = [p - q for p, q in zip(_vec(observer), _vec(light.position))]
    distance = mp.sqrt(_dot(w, w))
    if distance == 0:
        raise AtLight(observer)
    jump = mp.inf
    rng = mpf(light.light_extinguishing_range)
    if rng > 0:
        jump = abs(distance - rng) / distance
        if distance > rng:
            return None, jump
    r, u, f = exact_frame(light.lobe.light_direction, light.lobe.vertical_axis)
    return (_dot(w, r), _dot(w, u), _dot(w, f)), jump


def _half_plane_distance(x, y, z, angle):
    """Angle from the direction (x, y, z) to the half-plane through the r axis at plane angle ``angle``."""
    normal = y * mp.cos(angle) - z * mp.sin(angle)
    along = y * mp.sin(angle) + z * mp.cos(angle)
    if along >= 0:
        return mp.atan2(abs(normal), mp.sqrt(x * x + along * along))
    return mp.atan2(mp.sqrt(normal * normal + along * along), abs(x))      # the nearest point is on +-r


def _plane_distance(x, y, z, angle):
    """Angle to the places where "v >= angle" changes: the half-plane at the angle, and v's cut at +-pi."""
    return min(_half_plane_distance(x, y, z, mpf(angle)), _half_plane_distance(x, y, z, mp.pi))


def _validate_pair(h, v):
    """(in front, behind, in the plane) of an angle pair, or NoDirection, as the spec's rules for angle samples."""
    if not (abs(h) <= math.pi and abs(v) <= math.pi):
        raise NoDirection((h, v))
    half_pi = math.pi / 2    # the double nearest pi/2: the spec's "exactly +-pi/2"
    in_plane = abs(h) == half_pi or abs(v) == half_pi
    front = abs(h) < half_pi and abs(v) < half_pi
    behind = abs(h) > half_pi and abs(v) > half_pi
    if not (in_plane or front or behind):
        raise NoDirection((h, v))
    return front, behind, in_plane


# --------------------------------------------------------------------------------------------------------- cone

def _cone_outside(light):
    minimum = mpf(light.minimum_colour_intensity)
    if light.secondary is not None:
        return (mpf(light.secondary.full_intensity) if minimum == 0 else minimum), SECONDARY, mpf(0)
    if minimum == 0:
        return mpf(0), NONE, mp.nan
    return minimum, PRIMARY, mpf(1)


def _cone_sections(light):
    upper = (mpf(light.primary.full_intensity), PRIMARY, mpf(1))
    if light.has_plane and light.secondary is not None:
        return upper, (mpf(light.secondary.full_intensity), SECONDARY, mpf(0))
    return upper, upper


def _cone_rules(light, x, y, z, v, plane_distance):
    """(value, source, weight, jump distance) of a sample in direction (x, y, z) with plane angle v, not hidden.

    ``plane_distance``: how far the sample is from where its section changes (a callable, used only when the
    sections differ).
    """
    a = mpf(light.lobe.horizontal_width) / 2
    b = mpf(light.lobe.vertical_width) / 2
    minimum = mpf(light.minimum_colour_intensity)
    out = _cone_outside(light)
    sections = _cone_sections(light)
    upper = (not light.has_plane) or v >= mpf(light.plane_angular_offset)
    full, source, weight = sections[0] if upper else sections[1]
    # The edge jumps unless what the inside tends to there (full with use_full, else min) is what outside shows.
    edge_jumps = any((sec[0] if light.use_full_intensity else minimum, sec[1]) != (out[0], out[1])
                     for sec in sections)
    jump = mp.inf
    if light.has_plane and sections[0][1] != sections[1][1]:
        jump = plane_distance()
    if not (a > 0 and b > 0):
        return out[0], out[1], out[2], mp.inf            # an empty lobe: outside everywhere, no edge
    norm = mp.sqrt(x * x + y * y + z * z)
    s = mp.sqrt(x * x + y * y)
    theta = mp.atan2(s, z)
    if s == 0:
        rho = theta / max(a, b)
        # On the axis the edge is at least min(a, b) away; straight behind, rho has no limit: a jump itself.
        edge = min(a, b) if z > 0 else mpf(0)
    else:
        c, d = x / s, y / s
        big_h = mp.sqrt((c / a) ** 2 + (d / b) ** 2)
        rho = theta * big_h
        # rho's gradient on the unit sphere: d(rho)/d(theta) = H and d(rho)/d(phi) / sin(theta) with
        # dH/dphi = cos(phi) sin(phi) (1/b^2 - 1/a^2) / H: the distance to rho = 1 is about |rho - 1| / gradient.
        d_phi = abs(c * d * (1 / b ** 2 - 1 / a ** 2)) / big_h
        gradient = big_h + theta * d_phi / (s / norm)
        edge = abs(rho - 1) / gradient
    if edge_jumps:
        jump = min(jump, edge)
    if not rho < 1:
        return out[0], out[1], out[2], jump
    if light.use_full_intensity:
        return full, source, weight, jump
    return minimum + (1 - rho) * (full - minimum), source, weight, jump


def exact_cone_observer(light, observer) -> Exact:
    """The Cone_Directional_Light for one observer position (x, y, z)."""
    with mp.workdps(DIGITS):
        xyz, jump = _observer_frame(light, observer)
        if xyz is None:
            return _result(0, NONE, mp.nan, jump)
        x, y, z = xyz
        if light.invisible_behind:
            jump = min(jump, mp.atan2(abs(z), mp.sqrt(x * x + y * y)))     # the angle to the plane z = 0
            if z < 0:
                return _result(0, NONE, mp.nan, jump)
        v = mp.atan2(y, z)
        value, source, weight, rule_jump = _cone_rules(
            light, x, y, z, v, lambda: _plane_distance(x, y, z, light.plane_angular_offset))
        return _result(value, source, weight, min(jump, rule_jump))


def exact_cone_angles(light, h, v) -> Exact:
    """The Cone_Directional_Light for one plane-angle pair (doubles, radians) given directly.

    The pair's direction is the one whose plane angles they are: tan h = x/z, tan v = y/z, z > 0 in front and
    z < 0 behind; an angle of exactly fl(pi/2) is read as pi/2 (the plane z = 0), where h = +-pi/2 is the direction
    +-r, v = +-pi/2 is +-u, and both the diagonal between them.
    """
    with mp.workdps(DIGITS):
        front, behind, in_plane = _validate_pair(h, v)
        if behind and light.invisible_behind:
            return _result(0, NONE, mp.nan, mp.inf)
        half_pi = math.pi / 2
        hm, vm = mpf(h), mpf(v)
        ch, sh = (mpf(0), mp.sign(hm)) if abs(h) == half_pi else (abs(mp.cos(hm)), mp.sin(hm))
        cv, sv = (mpf(0), mp.sign(vm)) if abs(v) == half_pi else (abs(mp.cos(vm)), mp.sin(vm))
        if abs(h) == half_pi and abs(v) == half_pi:
            x, y, z = mp.sign(hm), mp.sign(vm), mpf(0)
        else:
            x, y, z = sh * cv, ch * sv, (-1 if behind else 1) * ch * cv
        value, source, weight, jump = _cone_rules(light, x, y, z, vm,
                                                  lambda: abs(vm - mpf(light.plane_angular_offset)))
        return _result(value, source, weight, jump)


# -------------------------------------------------------------------------------------------------------- blend

def _blend_rules(light, ah, av, v, plane_distance):
    """(value, source, weight, jump) from |h|, |v| and v; ``plane_distance(offset)`` to either plane."""
    a = mpf(light.lobe.horizontal_width) / 2
    b = mpf(light.lobe.vertical_width) / 2
    upper = mpf(light.upper_plane_angular_offset)
    lower = mpf(light.lower_plane_angular_offset)
    secondary = light.secondary if light.secondary is not None else light.primary
    full_p, full_s = mpf(light.primary.full_intensity), mpf(secondary.full_intensity)
    # Inside, the source changes at both planes (and w jumps where they coincide); at an edge, to none.
    jump = min(abs(ah - a), abs(av - b))
    if not (ah < a and av < b):
        return mpf(0), NONE, mp.nan, jump
    jump = min(jump, plane_distance(light.upper_plane_angular_offset),
               plane_distance(light.lower_plane_angular_offset))
    if v >= upper:
        w = mpf(1)
    elif v <= lower:
        w = mpf(0)
    else:
        w = (v - lower) / (upper - lower)
    if light.secondary is None:
        source = PRIMARY
    else:
        source = PRIMARY if w == 1 else SECONDARY if w == 0 else BLEND
    return w * full_p + (1 - w) * full_s, source, w, jump


def exact_blend_observer(light, observer) -> Exact:
    """The Blend_Directional_Light for one observer position (x, y, z)."""
    with mp.workdps(DIGITS):
        xyz, jump = _observer_frame(light, observer)
        if xyz is None:
            return _result(0, NONE, mp.nan, jump)
        x, y, z = xyz
        h, v = mp.atan2(x, z), mp.atan2(y, z)
        # h is undefined along +-u (x = z = 0) and v along +-r: near those poles either angle takes any value.
        pole = min(mp.atan2(mp.sqrt(x * x + z * z), abs(y)), mp.atan2(mp.sqrt(y * y + z * z), abs(x)))
        value, source, weight, rule_jump = _blend_rules(light, abs(h), abs(v), v,
                                                        lambda offset: _plane_distance(x, y, z, offset))
        return _result(value, source, weight, min(jump, pole, rule_jump))


def exact_blend_angles(light, h, v) -> Exact:
    """The Blend_Directional_Light for one plane-angle pair (doubles, radians) given directly."""
    with mp.workdps(DIGITS):
        _validate_pair(h, v)
        hm, vm = mpf(h), mpf(v)
        value, source, weight, jump = _blend_rules(light, abs(hm), abs(vm), vm,
                                                   lambda offset: abs(vm - mpf(offset)))
        return _result(value, source, weight, jump)
