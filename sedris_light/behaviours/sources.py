"""Light sources (Infinite_Light, Positional_Light, Spot_Light): the factor by which a source lights a point.

These are real emitters, not light points: what evaluation gives is the factor by which the source lights a point P,
in its diffuse colour (the record's primary colour, at full intensity 1).

* Positional_Light: with d = |P − L| and the attenuation factors (a, b, c), the factor is 1 / (a + b·d + c·d²); when
  ``radius`` > 0 it is 0 for d ≥ radius (a point on the sphere of influence is outside it).
* Spot_Light: the same, times the elliptical cone of a Cone_Directional_Light (the same frame, θ = atan2(s, z) with
  s = √(x² + y²) and the normalised radius ρ = θ·√((x/(s·a))² + (y/(s·b))²), a, b the half-widths): 0 outside
  (ρ ≥ 1), and inside the DRM's drop-off max(0, 1 − |h|·h_rate)·max(0, 1 − |v|·v_rate) with h = atan2(x, z) and
  v = atan2(y, z) the plane angles (a rate of 0 drops nothing). ρ is 0 on the axis in front of the light (s = 0,
  z > 0). Straight behind it (s = 0, z < 0) the direction in the x-y plane is undefined, but ρ's limit from every
  direction is π·√(cos²φ/a² + sin²φ/b²) ≥ 1 for the valid half-widths (at most π), so that sample is outside, as
  every sample near it is. A half-width of 0 makes the cone empty.
* Infinite_Light: factor 1 at every point (its direction is exported, not evaluated); it has no position an observer
  could stand at.

The colour source is primary where the factor is above 0, else none. An observer at a Positional_ or Spot_Light's
position raises :class:`~sedris_light.errors.EvaluationError` (the attenuation there has no distance to speak of and
the cone no direction), naming the sample.

Plane-angle samples (:func:`from_angles`) have a direction but no distance, so neither the attenuation nor the
radius applies (as a light point's extinguishing range does not apply to them): they give the source's angular
profile, the factor a point at unit attenuation would get. That is 1 in every direction for a Positional_Light and
an Infinite_Light, and the cone times the drop-off for a Spot_Light. The pairs are checked as for every light (each
angle within [−π, π]; both in front, both behind, or one exactly ±π/2 in the light's plane).

Accuracy: the frame and its components are :mod:`sedris_light.numerics`' (correctly rounded frame, double-double
components near the poles of the plane angles), so θ, h and v carry a few 1e-16 rad; ρ is formed from θ and the
direction's cosines x/s, y/s, which keeps it stable near the axis (θ is small exactly where x/s loses digits). d is
a square root of a sum of squares of differences, a few ulps relative; the factor is within a few ulps of the exact
value relative to itself. The tests hold both paths to a 50-digit evaluation within 1e-12.
"""
from __future__ import annotations

import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from .. import numerics
from ..errors import EvaluationError

INFINITE = "Infinite_Light"
POSITIONAL = "Positional_Light"
SPOT = "Spot_Light"
CLASSES = (INFINITE, POSITIONAL, SPOT)

#: Samples per block of :func:`observers_fast`: the dozen float64 temporaries of a block stay in L2 cache.
FAST_CHUNK = 16384


# ------------------------------------------------------------------------------------------- registry interface

def from_angles(light, h, v):
    """The angular profile at plane-angle pairs (no distance: no attenuation, no radius; see the module doc)."""
    _check_class(light)
    behind = numerics.check_angle_pairs(h, v)
    h = np.asarray(h, dtype=np.float64)
    v = np.asarray(v, dtype=np.float64)
    if light.directional_class != SPOT:
        factor = np.ones(h.shape)
    else:
        x, y, z = direction_from_angles(h, v, behind)
        inside = cone_rho(light, x, y, z) < 1.0
        factor = np.where(inside, drop_off(light, h, v), 0.0)
    return factor, colour_sources(factor), None


def observers_reference(light, xs, ys, zs):
    """The factor at observer positions, each rule written literally over whole arrays (the cross-check)."""
    _check_class(light)
    xs, ys, zs = _as_arrays(xs, ys, zs)
    if light.directional_class == INFINITE:
        factor = np.ones(xs.shape)
        return factor, colour_sources(factor), None
    _check_not_at_light(light, xs, ys, zs)
    factor = attenuation(light, xs, ys, zs)
    if light.directional_class == SPOT:
        x, y, z = numerics.frame_components(light, xs, ys, zs)
        inside = cone_rho(light, x, y, z) < 1.0
        h, v = np.arctan2(x, z), np.arctan2(y, z)
        factor = factor * np.where(inside, drop_off(light, h, v), 0.0)
    return factor, colour_sources(factor), None


def observers_fast(light, xs, ys, zs, *, chunk: int = FAST_CHUNK, threads: int | None = None,
                   out_intensity: np.ndarray | None = None, out_source: np.ndarray | None = None):
    """The same as :func:`observers_reference`, block by block (the temporaries stay in cache), computing the
    cone only for points within the radius and the plane angles only when a drop-off rate is set.

    A source is a handful of numpy passes per sample, with no compiled kernel: a scene has a few sources, not the
    millions of light points the fused kernel is for. ``threads`` > 1 spreads the blocks over that many threads
    (numpy releases the GIL inside its loops); None or 1 runs in the calling thread.
    """
    _check_class(light)
    if chunk < 1:
        raise EvaluationError(f"chunk must be positive, not {chunk}")
    xs, ys, zs = _as_arrays(xs, ys, zs)
    n = xs.shape[0]
    intensity = np.empty(n) if out_intensity is None else out_intensity
    source = np.empty(n, np.uint8) if out_source is None else out_source
    if intensity.shape != (n,) or intensity.dtype != np.float64 or source.shape != (n,) or source.dtype != np.uint8:
        raise EvaluationError("out_intensity and out_source must be float64 and uint8 arrays of the observers' "
                              "length")
    if light.directional_class == INFINITE:
        intensity[:] = 1.0
        source[:] = numerics.SOURCE_PRIMARY
        return intensity, source, None
    _check_not_at_light(light, xs, ys, zs)

    def block(lo: int) -> None:
        hi = min(lo + chunk, n)
        factor = _fast_factor(light, xs[lo:hi], ys[lo:hi], zs[lo:hi], lo)
        intensity[lo:hi] = factor
        source[lo:hi] = colour_sources(factor)

    starts = range(0, n, chunk)
    if threads is not None and threads > 1 and n > chunk:
        with ThreadPoolExecutor(max_workers=threads) as pool:
            list(pool.map(block, starts))
    else:
        for lo in starts:
            block(lo)
    return intensity, source, None


# ------------------------------------------------------------------------------------------------- the rules

def attenuation(light, xs, ys, zs, first: int = 0) -> np.ndarray:
    """1 / (a + b·d + c·d²) with d = |P − L|, and 0 at d ≥ radius when radius > 0.

    Where that exceeds the largest binary64 (factors so small, such as 5e-324, that the denominator underflows at
    the observer's distance) there is no number to give: :class:`EvaluationError` for the first such observer
    (``first``: the index of ``xs[0]`` among the samples as given), whatever the cone, rather than an infinite
    intensity that no output can hold."""
    src = light.source
    a, b, c = (float(f) for f in src.attenuation)
    if a == 0.0 and b == 0.0 and c == 0.0:
        # Validation refuses such a file (attenuation-zero); a record built by hand gets a clear error, not inf.
        raise EvaluationError(f"light {light.source_id}: its attenuation factors are all 0 (1/0 at every distance)")
    lx, ly, lz = light.position
    dx, dy, dz = xs - lx, ys - ly, zs - lz
    with np.errstate(over="ignore"):          # a distance that overflows is simply far: factor 0
        d = np.sqrt(dx * dx + dy * dy + dz * dz)
        # A factor of 0 contributes nothing at any distance, also where d overflows (0 * inf would be NaN).
        denominator = np.full(d.shape, a)
        if b != 0.0:
            denominator += b * d
        if c != 0.0:
            denominator += c * (d * d)
    with np.errstate(divide="ignore", over="ignore"):   # d = 0 never reaches here; an overflow is refused below
        factor = 1.0 / denominator
    radius = float(src.radius)
    if radius > 0.0:
        factor[d >= radius] = 0.0
    beyond = np.flatnonzero(np.isinf(factor))
    if beyond.size:
        k = int(beyond[0])
        raise EvaluationError(f"observer sample {first + k} (counting from 0), {float(d[k])!r} m from "
                              f"{light.directional_class} {light.source_id}, gets the attenuation "
                              f"1/{float(denominator[k])!r}, beyond the largest number: the attenuation factors "
                              f"{tuple(src.attenuation)} are too small for that distance", sample_index=first + k)
    return factor


def cone_rho(light, x, y, z) -> np.ndarray:
    """The Spot_Light cone's normalised radius ρ at frame components (x, y, z): inside iff ρ < 1.

    ρ = θ·√((x/(s·a))² + (y/(s·b))²), formed as θ·hypot((x/s)/a, (y/s)/b): x/s and y/s are cosines (at most 1), so
    nothing overflows and the small θ near the axis carries the digits. 0 on the axis in front (s = 0, z > 0),
    +inf straight behind (s = 0, z < 0: outside, see the module doc), and +inf everywhere for a half-width of 0.
    """
    lobe = light.lobe
    a = lobe.horizontal_width / 2
    b = lobe.vertical_width / 2
    x = np.asarray(x, dtype=np.float64)
    y = np.asarray(y, dtype=np.float64)
    z = np.asarray(z, dtype=np.float64)
    if not (a > 0.0 and b > 0.0):
        return np.full(x.shape, np.inf)
    s = np.hypot(x, y)
    theta = np.arctan2(s, z)
    on_axis = s == 0.0
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        rho = theta * np.hypot(x / s / a, y / s / b)
    return np.where(on_axis, np.where(z > 0.0, 0.0, np.inf), rho)


def drop_off(light, h, v) -> np.ndarray:
    """The DRM's drop-off max(0, 1 − |h|·h_rate)·max(0, 1 − |v|·v_rate); a rate of 0 drops nothing."""
    src = light.source
    h_rate = float(src.horizontal_drop_off_rate)
    v_rate = float(src.vertical_drop_off_rate)
    h = np.asarray(h, dtype=np.float64)
    result = np.ones(h.shape)
    with np.errstate(over="ignore", invalid="ignore"):
        if h_rate != 0.0:
            result = result * np.maximum(0.0, 1.0 - np.abs(h) * h_rate)
        if v_rate != 0.0:
            result = result * np.maximum(0.0, 1.0 - np.abs(np.asarray(v, dtype=np.float64)) * v_rate)
    return result


def direction_from_angles(h, v, behind) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A direction (x, y, z), not normalised, whose plane angles are (h, v).

    (sin h·|cos v|, |cos h|·sin v, ±|cos h|·|cos v|), + in front and − behind: then x/z = tan h and y/z = tan v,
    with no tangent to overflow near π/2. A pair with an angle of exactly ±fl(π/2) lies in the light's plane
    (z = 0): the limit of directions whose other tangent stays fixed, which is ±r (or ±u); with both at ±fl(π/2),
    the diagonal between them.
    """
    h = np.asarray(h, dtype=np.float64)
    v = np.asarray(v, dtype=np.float64)
    # cos(fl(pi/2)) is 6e-17, not 0, so the plane is told by the angle itself, not by a cosine.
    h_in_plane = np.abs(h) == math.pi / 2
    v_in_plane = np.abs(v) == math.pi / 2
    in_plane = h_in_plane | v_in_plane
    cos_h, cos_v = np.abs(np.cos(h)), np.abs(np.cos(v))
    x = np.where(in_plane, np.where(h_in_plane, np.sign(h), 0.0), np.sin(h) * cos_v)
    y = np.where(in_plane, np.where(v_in_plane, np.sign(v), 0.0), np.sin(v) * cos_h)
    z = np.where(in_plane, 0.0, np.where(behind, -cos_h * cos_v, cos_h * cos_v))
    return x, y, z


def colour_sources(factor: np.ndarray) -> np.ndarray:
    """Primary where the factor is above 0, else none."""
    return np.where(factor > 0.0, np.uint8(numerics.SOURCE_PRIMARY), np.uint8(numerics.SOURCE_NONE)).astype(np.uint8)


# ---------------------------------------------------------------------------------------------------- helpers

def _fast_factor(light, xs, ys, zs, first: int = 0) -> np.ndarray:
    factor = attenuation(light, xs, ys, zs, first)
    if light.directional_class != SPOT:
        return factor
    lit = np.flatnonzero(factor > 0.0)
    if lit.size == 0:
        return factor
    x, y, z = numerics.frame_components(light, xs[lit], ys[lit], zs[lit])
    inside = cone_rho(light, x, y, z) < 1.0
    src = light.source
    if src.horizontal_drop_off_rate != 0.0 or src.vertical_drop_off_rate != 0.0:
        angular = np.where(inside, drop_off(light, np.arctan2(x, z), np.arctan2(y, z)), 0.0)
    else:
        angular = inside.astype(np.float64)
    factor[lit] *= angular
    return factor


def _check_class(light) -> None:
    if light.directional_class not in CLASSES or light.source is None:
        raise EvaluationError(f"light {light.source_id} is a {light.directional_class}, not a light source")


def _as_arrays(xs, ys, zs):
    xs, ys, zs = (np.asarray(c, dtype=np.float64) for c in (xs, ys, zs))
    if xs.ndim != 1 or xs.shape != ys.shape or xs.shape != zs.shape:
        raise EvaluationError(f"x, y and z must be 1-D arrays of one length, not of shapes "
                              f"{xs.shape}, {ys.shape}, {zs.shape}")
    return xs, ys, zs


def _check_not_at_light(light, xs, ys, zs) -> None:
    lx, ly, lz = light.position
    hits = np.flatnonzero((xs == lx) & (ys == ly) & (zs == lz))
    if hits.size:
        k = int(hits[0])
        err = EvaluationError(f"observer sample {k} (counting from 0) is at the position {tuple(light.position)} of "
                              f"{light.directional_class} {light.source_id}: it has no distance or direction there")
        err.sample_index = k
        raise err
