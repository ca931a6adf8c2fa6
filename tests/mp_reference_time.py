"""An independent multi-precision evaluation of lights in time (mpmath, 50 digits), for the tests only.

It shares no code with sedris_light.behaviours.timing. From the binary64 values of a light, an observer and a time
t, taken exactly, it evaluates in real arithmetic:

- on/off: a flashing light is on iff t >= delay and (t - delay) mod period < duration; a strobing one the same with
  duration period/2, and a period of 0 on from its delay; both must be on;
- the turn: by 2π·frac(t/period) about the normalised vertical axis, right-handed, written as the textbook split of
  the direction into its part along the axis (kept) and across it (turned in the plane across the axis);
- the motion: location + speed·max(0, t − delay)·direction;
- then the steady rules of tests/mp_reference.py on the frame and position so obtained.

Besides the answer it reports how far t is from the nearest switch (seconds), for the 1e-9 s exemption there, and
the angular distance to the nearest jump in space (radians), for the 1e-12 rad one.
"""
from __future__ import annotations

from dataclasses import dataclass

from mpmath import mp, mpf

import mp_reference as steady
from mp_reference import _cross, _dot, _unit, _vec as _v

DIGITS = steady.DIGITS
NONE, PRIMARY, SECONDARY = steady.NONE, steady.PRIMARY, steady.SECONDARY


@dataclass(frozen=True)
class ExactAtTime:
    intensity: float
    source: int
    jump_distance: float      # radians (or relative distance at the range limit) to the nearest jump in space
    switch_distance: float    # seconds from t to the nearest switch on or off; inf if none


def _cycles(light):
    cycles = []
    if light.flashing is not None:
        f = light.flashing
        cycles.append((mpf(f.delay), mpf(f.period), mpf(f.duration)))
    if light.strobing is not None:
        s = light.strobing
        cycles.append((mpf(s.delay), mpf(s.period), mpf(s.period) / 2))
    return cycles


def exact_on(light, t) -> tuple[bool, float]:
    """(on at t, seconds to the nearest switch)."""
    with mp.workdps(DIGITS):
        t = mpf(float(t))
        on, distance = True, mp.inf
        for delay, period, duration in _cycles(light):
            if t < delay:
                on = False
                distance = min(distance, delay - t)
                continue
            distance = min(distance, t - delay)
            if period == 0:
                continue                      # on from its delay, for ever
            phase = t - delay - period * mp.floor((t - delay) / period)
            if not phase < duration:
                on = False
            distance = min(distance, phase, abs(phase - duration), period - phase)
        return on, float(distance)


def exact_angle(period, t):
    """2π·frac(t / period), in real arithmetic."""
    with mp.workdps(DIGITS):
        q = mpf(float(t)) / mpf(float(period))
        return 2 * mp.pi * (q - mp.floor(q))


def exact_turned(vector, axis, angle):
    """``vector`` turned right-handedly about ``axis`` (normalised here) by ``angle``."""
    with mp.workdps(DIGITS):
        k = _unit(_v(axis))
        v = _v(vector)
        along = _dot(k, v)
        parallel = [along * c for c in k]
        across = [a - p for a, p in zip(v, parallel)]
        side = _cross(k, across)              # ``across`` turned by a quarter, counter-clockwise about k
        c, s = mp.cos(angle), mp.sin(angle)
        return [p + c * a + s * b for p, a, b in zip(parallel, across, side)]


def exact_position(light, t):
    with mp.workdps(DIGITS):
        position = _v(light.position)
        moving = light.moving
        if moving is None:
            return position
        travelled = mpf(moving.speed) * max(mpf(0), mpf(float(t)) - mpf(moving.delay))
        return [p + travelled * mpf(d) for p, d in zip(position, moving.direction)]


def exact_observer_at(light, observer, t) -> ExactAtTime:
    """The light at time t seen from ``observer`` (x, y, z): pyramid or omnidirectional lights."""
    if light.directional_class not in ("Pyramid_Directional_Light", "Light_Rendering_Properties"):
        raise NotImplementedError(light.directional_class)
    with mp.workdps(DIGITS):
        on, switch = exact_on(light, t)
        w = [p - q for p, q in zip(_v(observer), exact_position(light, t))]
        distance = mp.sqrt(_dot(w, w))
        if distance == 0:
            raise steady.AtLight(observer)
        jump = mp.inf
        rng = mpf(light.light_extinguishing_range)
        if rng > 0:
            jump = abs(distance - rng) / distance
        if not on or (rng > 0 and distance > rng):
            return ExactAtTime(0.0, NONE, float(jump), switch)
        if light.lobe is None:
            return ExactAtTime(float(light.primary.full_intensity), PRIMARY, float(jump), switch)
        direction = _v(light.lobe.light_direction)
        if light.rotating_period is not None:
            direction = exact_turned(direction, light.lobe.vertical_axis,
                                     exact_angle(light.rotating_period, t))
        # The vertical axis turned about itself is itself.
        f = _unit(direction)
        r = _unit(_cross(f, _v(light.lobe.vertical_axis)))
        u = _cross(r, f)
        x, y, z = _dot(w, r), _dot(w, u), _dot(w, f)
        h, v = mp.atan2(x, z), mp.atan2(y, z)
        pole = min(mp.atan2(mp.sqrt(x * x + z * z), abs(y)), mp.atan2(mp.sqrt(y * y + z * z), abs(x)))
        jump = min(jump, pole)
        if light.invisible_behind:
            jump = min(jump, mp.atan2(abs(z), mp.sqrt(x * x + y * y)))
            if z < 0:
                return ExactAtTime(0.0, NONE, float(jump), switch)
        value, source, edge = steady._lobe_rules(light, abs(h), abs(v))
        return ExactAtTime(float(value), source, float(min(jump, edge)), switch)
