"""Blend_Directional_Light: a pyramid lobe split by two planes into a primary, a blend and a secondary section.

Same frame, plane angles h = atan2(x, z), v = atan2(y, z) and half-widths a, b as the pyramid
(:mod:`sedris_light.numerics`). The lobe is the pyramid's: inside iff |h| < a and |v| < b; outside it nothing is
seen (intensity 0, no colour). A blend light has no invisible_behind: a lobe wider than pi is seen from behind.
Inside, with U and L the upper and lower planes' offsets, the primary's weight is w = 1 when v >= U, 0 when
v <= L, else (v - L) / (U - L); with the full intensities I_P, I_S (the secondary taken as the primary when there is
none) the intensity is w I_P + (1 - w) I_S. The colour source is primary where w = 1, secondary where w = 0, blend
between (primary everywhere without a secondary colour, whose weight is still reported); :func:`blend_rgb` gives
the colour to show with that intensity.

Three entry points, each returning (intensity float64, colour source uint8 codes of numerics, primary weight w with
NaN where nothing is seen): :func:`from_angles`, :func:`observers_reference` (numpy, literal, the cross-check) and
:func:`observers_fast` (the fused compiled kernel of :mod:`._lobes`).

Accuracy: the intensity carries the error of v (a few 1e-16 rad, from the rounded frame components; near +-u and
+-r, where an angle has both arguments small, the components are formed again in double-double) times
|I_P - I_S| / (U - L): within 1e-12 for planes at least about 2e-4 rad apart, and for U = L exactly.
"""
from __future__ import annotations

import math

import numpy as np

from .. import numerics
from ..lights import Light
from . import _lobes as lb

#: Above this half-width the lobe may reach +-u or +-r (where |v| or |h| is at least pi/2 - atan(0.1) = 1.4711),
#: so the kernel decides samples near those poles from double-double components; below it they are outside
#: whatever their rounding.
POLE_HALF_WIDTH = 1.4
#: Half-widths and plane offsets up to this are compared by their tangents in front of the light.
TANGENT_LIMIT = 1.5


def _colours(light: Light):
    secondary = light.secondary if light.secondary is not None else light.primary
    return light.primary, secondary


def _weights(light: Light, v):
    upper, lower = light.upper_plane_angular_offset, light.lower_plane_angular_offset
    with np.errstate(divide="ignore", invalid="ignore"):
        between = (v - lower) / (upper - lower)
    return np.where(v >= upper, 1.0, np.where(v <= lower, 0.0, between))


def _rules(light: Light, h, v):
    """the blend rules from plane angles h, v (no hiding)."""
    a = light.lobe.horizontal_width / 2
    b = light.lobe.vertical_width / 2
    primary, secondary = _colours(light)
    inside = (np.abs(h) < a) & (np.abs(v) < b)
    w = _weights(light, v)
    # w I_P + (1 - w) I_S, in a form exact at w = 1, at w = 0 and for equal intensities.
    full_p, full_s = primary.full_intensity, secondary.full_intensity
    value = np.where(w == 1.0, full_p, full_s + w * (full_p - full_s))
    lower_code, blend_code = _codes(light)
    code = np.where(w == 1.0, lb.SOURCE_PRIMARY, np.where(w == 0.0, lower_code, blend_code))
    intensity = np.where(inside, value, 0.0)
    source = np.where(inside, code, lb.SOURCE_NONE).astype(np.uint8)
    weight = np.where(inside, w, np.nan)
    return intensity, source, weight


def _codes(light: Light) -> tuple[int, int]:
    """Colour sources of the lower and the blend section."""
    if light.secondary is None:
        return lb.SOURCE_PRIMARY, lb.SOURCE_PRIMARY
    return lb.SOURCE_SECONDARY, lb.SOURCE_BLEND


def from_angles(light: Light, h, v) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Intensity, colour source and primary weight for plane-angle pairs (h, v) given directly (radians).

    Validated as numerics.check_angle_pairs does; no distance, so no range; pairs behind are evaluated (a blend
    light is never invisible behind).
    """
    numerics.check_angle_pairs(h, v)
    lb.require_lobe(light)
    return _rules(light, np.asarray(h, dtype=np.float64), np.asarray(v, dtype=np.float64))


def observers_reference(light: Light, xs, ys=None, zs=None, *, chunk: int = lb.NUMPY_CHUNK
                        ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The blend for observer positions, written literally in numpy (atan2 of every sample), chunked.

    Positions as three float64 arrays or one N x 3 array. Raises numerics' EvaluationError (with
    ``sample_index``) for an observer at the light's position.
    """
    return lb.observers_in_blocks(light, xs, ys, zs, chunk, lb.blend_zone,
                                  lambda x, y, z: _rules(light, np.arctan2(x, z), np.arctan2(y, z)),
                                  lambda px, py, pz, z: lb.far_mask(light, px, py, pz))


def kernel_parameters(light: Light) -> np.ndarray:
    """Everything the fused kernel needs of one blend light, as one float64 array (see _lobes' layout)."""
    lb.require_lobe(light)
    a = light.lobe.horizontal_width / 2
    b = light.lobe.vertical_width / 2
    axes = []
    for half in (a, b):
        mode = lb.filter_mode(half)
        axes += [mode, lb.front_tangent(half) if mode == lb.NARROW else 0.0,
                 lb.behind_tangent(half) if mode == lb.WIDE else 0.0]
    primary, secondary = _colours(light)
    lower_code, blend_code = _codes(light)
    values = lb.common_parameters(light, lb.BLEND) + axes + [
        float(max(a, b) > POLE_HALF_WIDTH), light.upper_plane_angular_offset, light.lower_plane_angular_offset,
        primary.full_intensity, secondary.full_intensity, lower_code, blend_code]
    # The comparisons of tangents of _lobes.blend_decide, for lobes and planes well inside (-pi/2, pi/2).
    upper, lower = light.upper_plane_angular_offset, light.lower_plane_angular_offset
    tangents = 0 < a <= TANGENT_LIMIT and 0 < b <= TANGENT_LIMIT and max(abs(upper), abs(lower)) <= TANGENT_LIMIT
    values += [float(tangents)] + ([math.tan(t) for t in (a, b, upper, lower)] if tangents else [0.0] * 4)
    assert len(values) == lb.B_END
    return np.array(values, dtype=np.float64)


def observers_fast(light: Light, xs, ys=None, zs=None, *, chunk: int = lb.DEFAULT_CHUNK, threads: int | None = None,
                   out: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The same as :func:`observers_reference`, by the fused compiled kernel.

    ``threads`` and ``out`` as in :func:`sedris_light.behaviours.cone.observers_fast`.
    """
    xs, ys, zs = lb.check_observers(light, xs, ys, zs)
    return lb.run_kernel(light, kernel_parameters(light), xs, ys, zs, out, chunk, threads)


def blend_rgb(light: Light, w, intensity) -> np.ndarray:
    """The RGB (n x 3) to show with ``intensity`` for primary weights ``w``: the colour that, times the intensity,
    gives w I_P c_P + (1 - w) I_S c_S; where the intensity is 0, w c_P + (1 - w) c_S. NaN rows where w is NaN
    (nothing seen).

    Written as c_S + alpha (c_P - c_S) with alpha = w I_P / intensity (w where the intensity is 0), so that it is
    exactly c_P where w = 1, c_S where w = 0, and the primary's colour for a light without a secondary.
    """
    w = np.asarray(w, dtype=np.float64)
    intensity = np.asarray(intensity, dtype=np.float64)
    primary, secondary = _colours(light)
    c_p = np.asarray(primary.rgb, dtype=np.float64)
    c_s = np.asarray(secondary.rgb, dtype=np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        alpha = np.where(intensity == 0, w, w * primary.full_intensity / intensity)
    alpha = np.where(w == 1.0, 1.0, np.where(w == 0.0, 0.0, np.clip(alpha, 0.0, 1.0)))
    rgb = c_s + alpha[:, None] * (c_p - c_s)
    rgb = np.where((alpha == 1.0)[:, None], c_p, rgb)
    return np.where(np.isnan(w)[:, None], np.nan, rgb)
