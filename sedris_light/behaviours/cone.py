"""Cone_Directional_Light: what an observer sees of a light whose lobe is an (elliptical) cone.

Same frame and plane angles as the pyramid (:mod:`sedris_light.numerics`). The angle from the light direction is
theta = atan2(s, z) with s = sqrt(x^2 + y^2). The cone is elliptical in the azimuthal-equidistant sense: the
normalised radius is rho = theta * sqrt((x / (s a))^2 + (y / (s b))^2) for half-widths a, b (rho = theta / a for a
circular cone: the DRM's formula), 0 on the axis; a sample is inside iff rho < 1, and a half-width of 0 makes the
lobe empty. Straight behind the apex (s = 0, z < 0) the direction of (x, y) is undefined; rho there is its
smallest limit, pi / max(a, b), above 1 for every valid width: outside.

* Inside: ``full`` if use_full_intensity, else min + (1 - rho) (full - min) (evaluated as full - rho (full - min),
  which is exactly ``full`` on the axis). With has_plane, the plane through the
  apex and r, tilted by plane_angular_offset o from f towards u, splits the lobe: v = atan2(y, z) >= o is the upper
  section (the primary colour), below it the lower section (the secondary colour when there is one, else the
  primary), ``full`` being that colour's full intensity.
* Outside, behind (invisible_behind: z < 0) and beyond the extinguishing range: as the pyramid.
* The primary weight is 1 where the primary colour is seen, 0 where the secondary is, NaN where nothing is.

Three entry points, each returning (intensity float64, colour source uint8 codes of numerics, primary weight):
:func:`from_angles` for plane-angle pairs, :func:`observers_reference` (numpy, literal, the cross-check) and
:func:`observers_fast` (the fused compiled kernel of :mod:`._lobes`) for observer positions.

Accuracy: theta / s and hypot(x / a, y / b) each keep their relative precision however close to the axis the
sample is, so rho does too; the error of the intensity is a few ulps of rho times (full - min), plus what the
frame components carry (a few ulps of |w|, which moves rho by about 1e-16 / min(a, b)). Straight behind an
elliptical cone the radius depends on the direction of (x, y), which rounded components lose; near there the
components are formed again in double-double.
"""
from __future__ import annotations

import math

import numpy as np

from .. import numerics
from ..lights import Light
from . import _lobes as lb


def _sections(light: Light):
    """(full, source, weight) of the upper and of the lower section."""
    upper = (light.primary.full_intensity, lb.SOURCE_PRIMARY, 1.0)
    if light.has_plane and light.secondary is not None:
        return upper, (light.secondary.full_intensity, lb.SOURCE_SECONDARY, 0.0)
    return upper, upper


def _rules(light: Light, x, y, z, v, theta=None):
    """Inside / outside and the sections from the direction (x, y, z) and the plane angle v (no hiding).

    ``theta``: the angle from the light direction where known better than atan2(hypot(x, y), z).
    """
    a = light.lobe.horizontal_width / 2
    b = light.lobe.vertical_width / 2
    (full_up, code_up, weight_up), (full_low, code_low, weight_low) = _sections(light)
    out_value, out_code, out_weight = lb.outside_of(light)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        s = np.hypot(x, y)
        if theta is None:
            theta = np.arctan2(s, z)
        on_axis = s == 0
        s = np.where(on_axis, 1.0, s)
        rho = np.where(on_axis, theta / max(a, b), np.hypot(theta * (x / s) / a, theta * (y / s) / b))
    inside = rho < 1 if min(a, b) > 0 else np.zeros(x.shape, bool)
    upper = v >= light.plane_angular_offset if light.has_plane else np.ones(x.shape, bool)
    full = np.where(upper, full_up, full_low)
    if light.use_full_intensity:
        value = full
    else:
        # min + (1 - rho)(full - min), in a form exact on the axis (an infinite rho outside is masked below).
        with np.errstate(invalid="ignore"):
            value = full - rho * (full - light.minimum_colour_intensity)
    intensity = np.where(inside, value, out_value)
    source = np.where(inside, np.where(upper, code_up, code_low), out_code).astype(np.uint8)
    weight = np.where(inside, np.where(upper, weight_up, weight_low), out_weight)
    return intensity, source, weight


def from_angles(light: Light, h, v) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Intensity, colour source and primary weight for plane-angle pairs (h, v) given directly (radians).

    The pairs are validated as numerics.check_angle_pairs does; angle samples have no distance, so the range does
    not apply. The direction of a pair is the one whose plane angles they are (see _lobes.direction_from_angles);
    the plane of has_plane is tested on v as given.
    """
    behind = numerics.check_angle_pairs(h, v)
    lb.require_lobe(light)
    h = np.asarray(h, dtype=np.float64)
    v = np.asarray(v, dtype=np.float64)
    x, y, z = lb.direction_from_angles(h, v, behind)
    # On the lobe's planes of symmetry the angle from the light direction is the other plane angle itself.
    with np.errstate(invalid="ignore"):
        theta = np.where(v == 0, np.abs(h), np.where(h == 0, np.abs(v), np.arctan2(np.hypot(x, y), z)))
    intensity, source, weight = _rules(light, x, y, z, v, theta)
    if light.invisible_behind:
        intensity[behind] = 0.0
        source[behind] = lb.SOURCE_NONE
        weight[behind] = np.nan
    return intensity, source, weight


def observers_reference(light: Light, xs, ys=None, zs=None, *, chunk: int = lb.NUMPY_CHUNK
                        ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The cone for observer positions, written literally in numpy (atan2 of every sample), chunked.

    Positions as three float64 arrays or one N x 3 array. Raises numerics' EvaluationError (with
    ``sample_index``) for an observer at the light's position.
    """
    def hidden(px, py, pz, z):   # on the rounded components, as the kernel decides it
        return lb.far_mask(light, px, py, pz) | (light.invisible_behind & (z < 0))

    return lb.observers_in_blocks(light, xs, ys, zs, chunk, lb.cone_zone,
                                  lambda x, y, z: _rules(light, x, y, z, np.arctan2(y, z)), hidden)


def kernel_parameters(light: Light) -> np.ndarray:
    """Everything the fused kernel needs of one cone light, as one float64 array (see _lobes' layout)."""
    lb.require_lobe(light)
    a = light.lobe.horizontal_width / 2
    b = light.lobe.vertical_width / 2
    larger = max(a, b)
    mode = lb.EMPTY if not min(a, b) > 0 else lb.filter_mode(larger)
    t_front = lb.front_tangent(larger) if mode == lb.NARROW else 0.0
    t_behind = max(0.0, lb.behind_tangent(larger) - lb.BEHIND_SLACK) if mode == lb.WIDE else 0.0
    # The elliptical filter of _lobes._cone_candidate, where its squares stay finite (K below 10).
    ellipse = mode == lb.NARROW and larger <= lb.ELLIPSE_FILTER_MAX_HALF and min(a, b) >= 1e-100
    ellipse_sq = (math.tan(larger) / larger) ** 2 * (1 + lb.ELLIPSE_FILTER_MARGIN) if ellipse else 0.0
    offset = light.plane_angular_offset
    (full_up, _, _), (full_low, code_low, weight_low) = _sections(light)
    out_value, out_code, out_weight = lb.outside_of(light)
    values = lb.common_parameters(light, lb.CONE) + [
        mode, t_front, t_behind, larger, float(light.use_full_intensity), light.minimum_colour_intensity,
        full_up, full_low, code_low, weight_low, float(light.has_plane), offset,
        math.tan(offset) if abs(offset) < 1.5 else 0.0, out_value, out_code, out_weight,
        float(ellipse), 1 / a if ellipse else 0.0, 1 / b if ellipse else 0.0, ellipse_sq]
    assert len(values) == lb.C_END
    return np.array(values, dtype=np.float64)


def observers_fast(light: Light, xs, ys=None, zs=None, *, chunk: int = lb.DEFAULT_CHUNK, threads: int | None = None,
                   out: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The same as :func:`observers_reference`, by the fused compiled kernel.

    ``threads``: as pyramid.observer_intensity (None: numba's thread count for large inputs; 1: never a
    thread). ``out``: optional (intensity, source, weight) buffers to reuse. The first call in a process compiles
    the kernel or loads it from numba's cache (a second or two).
    """
    xs, ys, zs = lb.check_observers(light, xs, ys, zs)
    return lb.run_kernel(light, kernel_parameters(light), xs, ys, zs, out, chunk, threads)
