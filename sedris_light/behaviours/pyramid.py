"""Pyramid_Directional_Light: the seed's lobe, four planar faces through the light.

The rule and its fused kernel live in :mod:`sedris_light.numerics` (with the frame they share with the other lobes);
this module is the pyramid's entry in the registry.
"""
from __future__ import annotations

from .. import numerics


def from_angles(light, h, v):
    intensity, source = numerics.angle_intensity(light, h, v)
    return intensity, source, None


def observers_reference(light, xs, ys, zs):
    intensity, source = numerics.observer_intensity_numpy(light, xs, ys, zs)
    return intensity, source, None


def observers_fast(light, xs, ys, zs, *, chunk: int = numerics.DEFAULT_CHUNK, threads: int | None = None,
                   out_intensity=None, out_source=None):
    intensity, source = numerics.observer_intensity(light, xs, ys, zs, chunk=chunk, threads=threads,
                                                    out_intensity=out_intensity, out_source=out_source)
    return intensity, source, None
