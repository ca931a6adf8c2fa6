"""Behaviours in time: what a light is at a time t (seconds).

Without a time a light is steady (every time behaviour absent). At a time t:

* Flashing: on iff t >= delay and (t - delay) mod period < duration. Strobing: the same with duration = period / 2;
  a period of 0 is always on from its delay. Before its delay a flashing or strobing light is off. Several
  behaviours all apply: the light is on only when each of them is on.
* Rotating: the lobe turns about the VERTICAL_AXIS vector (normalised), through the light, by 2π·fmod(t, P)/P,
  right-handed: counter-clockwise seen from the axis's tip, so a LIGHT_DIRECTION of +X about +Z turns towards +Y.
  fmod is exact in binary64, so a large t keeps its digits (2π·frac(t/P) would lose them in t/P). Both reference
  vectors turn; the vertical axis, turned about itself, stays exactly as it is.
* Moving: the light stands at its location plus speed · max(0, t − delay) along the movement direction. That
  position is computed in double-double arithmetic; :func:`relative_observers` gives observers' offsets from it to
  about an ulp of the offset, so an observer close to a light that has travelled far (t above 1e5 s) keeps its
  digits.
* Twinkling: random in the DRM; steady here (exported as a flag).

Plane-angle samples (h, v) are in the light's own frame, which turns with the lobe: a rotation does not change
what an angle sample sees (nor does a motion, as angles have no distance). Observer positions are in the
transmittal's fixed frame, so they see the lobe sweep past.
"""
from __future__ import annotations

import dataclasses
import math

import numpy as np

from ..errors import EvaluationError
from ..lights import Light, Lobe, Moving

TAU = 2.0 * math.pi

Vec3 = tuple[float, float, float]


# ------------------------------------------------------------------------------------------------ on and off

def is_on(light: Light, t: float) -> bool:
    """Whether the flashing and strobing behaviours let the light show at time t."""
    flashing = light.flashing
    if flashing is not None and not _on(t, flashing.delay, flashing.period, flashing.duration):
        return False
    strobing = light.strobing
    if strobing is not None:
        if t < strobing.delay:
            return False
        if strobing.period > 0.0 and not _on(t, strobing.delay, strobing.period, strobing.period / 2.0):
            return False
    return True


def _on(t: float, delay: float, period: float, duration: float) -> bool:
    if t < delay:
        return False
    # t - delay is rounded once (within half an ulp of t: far inside the 1e-9 s allowed about a switch); fmod of
    # that is exact.
    return math.fmod(t - delay, period) < duration


def _cycles(light: Light) -> list[tuple[float, float, float]]:
    """(delay, period, on-duration) of each behaviour that switches the light; period 0 for a steady strobe."""
    cycles = []
    if light.flashing is not None:
        f = light.flashing
        cycles.append((f.delay, f.period, f.duration))
    if light.strobing is not None:
        s = light.strobing
        cycles.append((s.delay, s.period, s.period / 2.0))
    return cycles


def switch_count(light: Light, start: float, end: float) -> int:
    """An upper bound on the number of times in (start, end] where the light may switch on or off."""
    count = 0
    for delay, period, _ in _cycles(light):
        count += 1
        if period > 0.0 and end > delay:
            count += 2 * (math.ceil((end - max(start, delay)) / period) + 1)
    return count


#: Switches closer together than this (seconds) are one switch: they differ by rounding (two behaviours that switch
#: at the same instant), and evaluation is exempt this close to a switch anyway.
SWITCH_RESOLUTION = 1e-9


def on_off_steps(light: Light, start: float, end: float) -> list[tuple[float, bool]]:
    """The light's on/off state over [start, end] as steps ``[(start, on), (s1, on1), (s2, on2), ...]``: the state
    from each time until the next; consecutive steps differ. Without flashing or strobing, one step (on).

    The switch times are the behaviours' own (delay + n·period, delay + n·period + duration); each step's state is
    :func:`is_on` at the middle of the step, so a switch time rounded either way never flips a step's state.
    """
    times = [start]
    for delay, period, duration in _cycles(light):
        candidates = [delay] if start < delay <= end else []
        if period > 0.0 and end > delay:
            first = max(0, math.floor((start - delay) / period))
            last = math.ceil((end - delay) / period)
            n = np.arange(first, last + 1, dtype=np.float64)
            starts = delay + n * period
            both = np.concatenate([starts, starts + duration])
            candidates.extend(both[(both > start) & (both <= end)].tolist())
        times.extend(candidates)
    times = sorted(set(times))
    kept = [times[0]]
    for s in times[1:]:
        if s - kept[-1] > SWITCH_RESOLUTION:
            kept.append(s)
    steps: list[tuple[float, bool]] = []
    for k, s in enumerate(kept):
        following = kept[k + 1] if k + 1 < len(kept) else end
        middle = s + (following - s) / 2.0 if following > s else s
        on = is_on(light, middle)
        if not steps or steps[-1][1] != on:
            steps.append((s, on))
    return steps


# ------------------------------------------------------------------------------------------------ rotation

def rotation_angle(period: float, t: float) -> float:
    """2π·fmod(t, period)/period for t ≥ 0; a negative t turns backwards the same way."""
    return TAU * math.fmod(t, period) / period


def rotate(vector, axis, angle: float) -> Vec3:
    """``vector`` turned right-handedly about the unit ``axis`` by ``angle`` (Rodrigues' formula)."""
    c, s = math.cos(angle), math.sin(angle)
    kx, ky, kz = axis
    vx, vy, vz = vector
    dot = kx * vx + ky * vy + kz * vz
    cx, cy, cz = ky * vz - kz * vy, kz * vx - kx * vz, kx * vy - ky * vx
    return (vx * c + cx * s + kx * dot * (1.0 - c),
            vy * c + cy * s + ky * dot * (1.0 - c),
            vz * c + cz * s + kz * dot * (1.0 - c))


def unit(v) -> Vec3:
    n = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    return (v[0] / n, v[1] / n, v[2] / n)


def turned_lobe(lobe: Lobe, angle: float) -> Lobe:
    """The lobe turned by ``angle`` about its vertical axis; the axis itself is unchanged (a turn about a vector
    leaves it where it is, and keeping it bit for bit keeps the frame's rounding the steady light's)."""
    axis = unit(lobe.vertical_axis)
    return dataclasses.replace(lobe, light_direction=rotate(lobe.light_direction, axis, angle))


# ------------------------------------------------------------------------------------------------ motion

def two_sum(a: float, b: float) -> tuple[float, float]:
    """Knuth's error-free sum: s + e == a + b exactly, s the rounded sum."""
    s = a + b
    t = s - a
    return s, (a - (s - t)) + (b - t)


_SPLIT = 134217729.0   # 2**27 + 1: Dekker's splitter for binary64


def two_product(a: float, b: float) -> tuple[float, float]:
    """Dekker's error-free product (no FMA needed): p + e == a * b exactly, p the rounded product."""
    p = a * b
    c = _SPLIT * a
    ah = c - (c - a)
    al = a - ah
    c = _SPLIT * b
    bh = c - (c - b)
    bl = b - bh
    return p, ((ah * bh - p) + ah * bl + al * bh) + al * bl


def displacement(moving: Moving, t: float) -> tuple[Vec3, Vec3]:
    """speed · max(0, t − delay) · direction as a double-double per axis: (high parts, low parts), their sum within
    about 2^-100 of the exact displacement of the binary64 values."""
    tau, tau_low = two_sum(t, -moving.delay)
    if tau <= 0.0:
        # t - delay rounds to 0 only when it is 0 (Sterbenz), so tau <= 0 means t <= delay: not moving yet.
        return (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
    p, e = two_product(moving.speed, tau)
    e += moving.speed * tau_low
    distance, distance_low = two_sum(p, e)
    highs, lows = [], []
    for d in moving.direction:
        p, e = two_product(distance, d)
        e += distance_low * d
        high, low = two_sum(p, e)
        highs.append(high)
        lows.append(low)
    return (highs[0], highs[1], highs[2]), (lows[0], lows[1], lows[2])


def moved_position(light: Light, t: float) -> tuple[Vec3, Vec3]:
    """The light's position at time t as a double-double per axis (high parts rounded to nearest, low parts)."""
    moving = light.moving
    if moving is None:
        return tuple(light.position), (0.0, 0.0, 0.0)
    d_high, d_low = displacement(moving, t)
    highs, lows = [], []
    for x, dh, dl in zip(light.position, d_high, d_low):
        s, e = two_sum(x, dh)
        e += dl
        high, low = two_sum(s, e)
        highs.append(high)
        lows.append(low)
    return (highs[0], highs[1], highs[2]), (lows[0], lows[1], lows[2])


def position_at(light: Light, t: float) -> Vec3:
    """Where the light stands at time t (rounded once from the double-double position)."""
    return moved_position(light, t)[0]


def light_at(light: Light, t: float) -> Light:
    """The light as it stands at time t: moved and turned (on/off is :func:`is_on`'s)."""
    changes = {}
    if light.moving is not None:
        changes["position"] = position_at(light, t)
    if light.rotating_period is not None and light.lobe is not None:
        changes["lobe"] = turned_lobe(light.lobe, rotation_angle(light.rotating_period, t))
    return dataclasses.replace(light, **changes) if changes else light


def relative_observers(light: Light, t: float, points: np.ndarray) \
        -> tuple[Light, np.ndarray, np.ndarray, np.ndarray]:
    """For a moving light: (the light at t placed at the origin, x, y, z of the observers' offsets from its position
    at t, each a contiguous array).

    Evaluating the returned light at the returned offsets is evaluating the light at t at ``points`` (N x 3), but
    each offset P − L(t) is taken from the double-double L(t) as (P − high) − low: P − high is exact when the
    observer is near the light (Sterbenz), so the offset is within about an ulp of itself however far the light has
    moved. Rounding L(t) first would cost an ulp of |L(t)| instead. The columns are the copies evaluation makes
    anyway, so this costs one extra pass (the low parts) and the check below.

    Raises :class:`EvaluationError` (with ``sample_index``) for an observer at the light's position at t.
    """
    high, low = moved_position(light, t)
    columns = []
    for axis in range(3):
        column = np.subtract(points[:, axis], high[axis])
        if low[axis] != 0.0:
            column -= low[axis]
        columns.append(column)
    xs, ys, zs = columns
    at_light = np.flatnonzero((xs == 0.0) & (ys == 0.0) & (zs == 0.0))
    if at_light.size:
        index = int(at_light[0])
        err = EvaluationError(f"observer sample {index} (counting from 0) is at the light's position {high} "
                              f"at t = {t!r} s: it sees the light from no direction")
        err.sample_index = index
        raise err
    return dataclasses.replace(light_at(light, t), position=(0.0, 0.0, 0.0)), xs, ys, zs
