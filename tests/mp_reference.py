"""An independent multi-precision evaluation of docs/EVALUATION.md, for the tests only (mpmath, 50 digits).

It shares no code with sedris_light.numerics: it takes the binary64 values of a light and of a sample exactly as
given (an mpf of a double is exact) and evaluates docs/EVALUATION.md in real arithmetic, with acos-free, tangent-free textbook
formulas: the frame by exact cross products and square roots, the angles by atan2. Alongside each answer it reports
how far the sample is from the nearest place where the answer jumps, since docs/EVALUATION.md's 1e-12 bound does not hold within
1e-12 rad of one.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from mpmath import mp, mpf

DIGITS = 50

NONE, PRIMARY, SECONDARY = 0, 1, 2


@dataclass(frozen=True)
class Exact:
    intensity: float        # the exact value, rounded to a double only at the end
    source: int             # 0 none, 1 primary, 2 secondary
    jump_distance: float    # radians (or, for the range limit, relative distance) to the nearest jump; inf if none
    h: float | None = None  # exact plane angles, rounded at the end (None for an omnidirectional light)
    v: float | None = None


class AtLight(Exception):
    """The observer is at the light's position."""


class NoDirection(Exception):
    """An angle pair that is no direction, or an angle outside [-pi, pi]."""


def _vec(values):
    return [mpf(float(c)) for c in values]


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _unit(a):
    n = mp.sqrt(_dot(a, a))
    return [c / n for c in a]


def exact_frame(direction, vertical_axis):
    """(r, u, f) in real arithmetic from the binary64 inputs."""
    with mp.workdps(DIGITS):
        f = _unit(_vec(direction))
        r = _unit(_cross(f, _vec(vertical_axis)))
        u = _cross(r, f)
        return r, u, f


def _outside(light):
    """(intensity, source) outside the lobe, not hidden."""
    minimum = mpf(light.minimum_colour_intensity)
    if light.secondary is not None:
        return (mpf(light.secondary.full_intensity) if minimum == 0 else minimum), SECONDARY
    if minimum == 0:
        return mpf(0), NONE
    return minimum, PRIMARY


def _lobe_rules(light, ah, av):
    """(intensity, source, distance to a lobe edge where something jumps) from exact |h|, |v|."""
    a = mpf(light.lobe.horizontal_width) / 2
    b = mpf(light.lobe.vertical_width) / 2
    full = mpf(light.primary.full_intensity)
    minimum = mpf(light.minimum_colour_intensity)
    out_value, out_source = _outside(light)
    # What the inside tends to at an edge (the ratio there is 1), against what the outside shows.
    edge_value = full if light.use_full_intensity else minimum
    edge_jumps = not (edge_value == out_value and out_source == PRIMARY)
    edge_distance = min(abs(ah - a), abs(av - b)) if edge_jumps else mp.inf
    if ah < a and av < b:
        if light.use_full_intensity:
            return full, PRIMARY, edge_distance
        return minimum + (1 - max(ah / a, av / b)) * (full - minimum), PRIMARY, edge_distance
    return out_value, out_source, edge_distance


def exact_observer(light, observer) -> Exact:
    """docs/EVALUATION.md for one observer position (x, y, z)."""
    with mp.workdps(DIGITS):
        w = [p - q for p, q in zip(_vec(observer), _vec(light.position))]
        distance = mp.sqrt(_dot(w, w))
        if distance == 0:
            raise AtLight(observer)
        jump = mp.inf
        rng = mpf(light.light_extinguishing_range)
        if rng > 0:
            jump = abs(distance - rng) / distance
            if distance > rng:
                return Exact(0.0, NONE, float(jump))
        if light.lobe is None:
            return Exact(float(light.primary.full_intensity), PRIMARY, float(jump))
        r, u, f = exact_frame(light.lobe.light_direction, light.lobe.vertical_axis)
        x, y, z = _dot(w, r), _dot(w, u), _dot(w, f)
        h, v = mp.atan2(x, z), mp.atan2(y, z)
        # h is undefined along +-u (x = z = 0) and v along +-r: near those poles either angle takes any value.
        pole = min(mp.atan2(mp.sqrt(x * x + z * z), abs(y)), mp.atan2(mp.sqrt(y * y + z * z), abs(x)))
        jump = min(jump, pole)
        if light.invisible_behind:
            jump = min(jump, mp.atan2(abs(z), mp.sqrt(x * x + y * y)))     # the angle to the plane z = 0
            if z < 0:
                return Exact(0.0, NONE, float(jump), float(h), float(v))
        value, source, edge = _lobe_rules(light, abs(h), abs(v))
        return Exact(float(value), source, float(min(jump, edge)), float(h), float(v))


def exact_angles(light, h, v) -> Exact:
    """docs/EVALUATION.md for one plane-angle pair given directly (doubles, radians)."""
    with mp.workdps(DIGITS):
        if not (abs(h) <= math.pi and abs(v) <= math.pi):
            raise NoDirection((h, v))
        half_pi = math.pi / 2    # the double nearest pi/2: the spec's "exactly +-pi/2"
        in_plane = abs(h) == half_pi or abs(v) == half_pi
        front = abs(h) < half_pi and abs(v) < half_pi
        behind = abs(h) > half_pi and abs(v) > half_pi
        if not (in_plane or front or behind):
            raise NoDirection((h, v))
        if light.lobe is None:
            return Exact(float(light.primary.full_intensity), PRIMARY, math.inf, h, v)
        if behind and light.invisible_behind:
            return Exact(0.0, NONE, math.inf, h, v)
        value, source, edge = _lobe_rules(light, abs(mpf(h)), abs(mpf(v)))
        return Exact(float(value), source, float(edge), h, v)
