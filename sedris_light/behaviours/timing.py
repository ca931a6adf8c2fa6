"""Behaviours in time: what a light is at a time t (seconds).

Without a time a light is steady (every time behaviour absent). At a time t:

* Flashing: on iff t >= delay and (t - delay) mod period < duration. Strobing: the same with duration = period / 2;
  a period of 0 is always on. Before its delay a flashing or strobing light is off. Several behaviours all apply.
* Rotating: the lobe turns about the VERTICAL_AXIS vector (normalised), through the light, by 2π·fmod(t, P)/P,
  right-handed. fmod is exact in binary64, so a large t keeps its digits (2π·frac(t/P) would lose them in t/P).
* Moving: the light stands at its location plus speed · max(0, t − delay) along the movement direction.
* Twinkling: random in the DRM; steady here (exported as a flag).
"""
from __future__ import annotations

import dataclasses
import math

from ..lights import Light, Lobe

TAU = 2.0 * math.pi


def is_on(light: Light, t: float) -> bool:
    """Whether the flashing and strobing behaviours let the light show at time t."""
    flashing = light.flashing
    if flashing is not None and not _on(t, flashing.delay, flashing.period, flashing.duration):
        return False
    strobing = light.strobing
    if strobing is not None and strobing.period > 0.0 and \
            not _on(t, strobing.delay, strobing.period, strobing.period / 2.0):
        return False
    if strobing is not None and strobing.period == 0.0 and t < strobing.delay:
        return False
    return True


def _on(t: float, delay: float, period: float, duration: float) -> bool:
    if t < delay:
        return False
    return math.fmod(t - delay, period) < duration


def rotation_angle(period: float, t: float) -> float:
    """2π·fmod(t, period)/period for t ≥ 0; a negative t turns backwards the same way."""
    return TAU * math.fmod(t, period) / period


def rotate(vector, axis, angle: float) -> tuple[float, float, float]:
    """``vector`` turned right-handedly about the unit ``axis`` by ``angle`` (Rodrigues' formula)."""
    c, s = math.cos(angle), math.sin(angle)
    kx, ky, kz = axis
    vx, vy, vz = vector
    dot = kx * vx + ky * vy + kz * vz
    cx, cy, cz = ky * vz - kz * vy, kz * vx - kx * vz, kx * vy - ky * vx
    return (vx * c + cx * s + kx * dot * (1.0 - c),
            vy * c + cy * s + ky * dot * (1.0 - c),
            vz * c + cz * s + kz * dot * (1.0 - c))


def _unit(v) -> tuple[float, float, float]:
    n = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    return (v[0] / n, v[1] / n, v[2] / n)


def turned_lobe(lobe: Lobe, angle: float) -> Lobe:
    axis = _unit(lobe.vertical_axis)
    return dataclasses.replace(lobe, light_direction=rotate(lobe.light_direction, axis, angle),
                               vertical_axis=rotate(lobe.vertical_axis, axis, angle))


def position_at(light: Light, t: float) -> tuple[float, float, float]:
    moving = light.moving
    if moving is None:
        return light.position
    distance = moving.speed * max(0.0, t - moving.delay)
    d = moving.direction
    x, y, z = light.position
    return (x + distance * d[0], y + distance * d[1], z + distance * d[2])


def light_at(light: Light, t: float) -> Light:
    """The light as it stands at time t: moved and turned (on/off is :func:`is_on`'s)."""
    changes = {}
    if light.moving is not None:
        changes["position"] = position_at(light, t)
    if light.rotating_period is not None and light.lobe is not None:
        changes["lobe"] = turned_lobe(light.lobe, rotation_angle(light.rotating_period, t))
    return dataclasses.replace(light, **changes) if changes else light
