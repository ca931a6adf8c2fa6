"""What the Cone and Blend evaluations share: the frame components, the candidate filter, the fused kernels.

The kernels follow the pyramid's two-pass plan (see :mod:`sedris_light.numerics`): pass 1 runs over a block of
samples branch-free (so that it vectorises) and settles every sample that is hidden, or outside the lobe by a
comparison of tangents; the few that may be inside are marked pending. Pass 2 revisits the pending samples while
the block is still in cache and decides them by the rules themselves: an arctangent of the frame components, or,
where a comparison of tangents settles a rule by far more than rounding (a plane, the blend's pyramid), that
comparison. So pass 1 is only a filter: it must keep every sample that pass 2 could find inside, which is why its
tangents are widened by a margin of about 1e-12 of the angle (far more than the rounding of atan2 or tan, far less
than makes a difference to the speed). What pass 2 costs is its libm calls (atan, atan2 and hypot take 20 to 40 ns
each, the time to stream about ten samples), so it avoids them where it can, and the cone's filter is an ellipse
rather than the box around its larger half-width, which lets through twice as many samples for a 40 x 20 lobe.

The kernels are compiled as the pyramid's are (:class:`sedris_light.numerics.KernelSet`), with the double-double
helpers of numerics (``_two_sum``, ``_two_product``, ``_accurate_dot``, ``_accurate_components``) inlined into
them. numba's on-disk cache checks only the file of the function it compiled: after editing those helpers in
development, clear ``sedris_light/behaviours/__pycache__`` (an install is never edited).
"""
from __future__ import annotations

import math

import numpy as np

from .. import numerics
from ..errors import EvaluationError
from ..lights import Light
from ..numerics import _accurate_components  # noqa: F401  (the numpy path's, and a shared kernel)

SOURCE_NONE = numerics.SOURCE_NONE
SOURCE_PRIMARY = numerics.SOURCE_PRIMARY
SOURCE_SECONDARY = numerics.SOURCE_SECONDARY
SOURCE_BLEND = numerics.SOURCE_BLEND

# The pyramid's block sizes (measured there; see behaviours/pyramid.py), and for the same reasons.
from .pyramid import DEFAULT_CHUNK, NUMPY_CHUNK, PARALLEL_MIN_SAMPLES  # noqa: E402,F401  (also the lobes')

HALF_PI = math.pi / 2     # fl(pi/2): what atan2 returns in the plane z = 0
PI = math.pi              # fl(pi), below pi: every valid half-width is at most this
PI_LOW = 1.2246467991473532e-16   # pi - fl(pi)

# Per-axis (or, for the cone, per-lobe) filter modes.
EMPTY, NARROW, WIDE, FULL = 0, 1, 2, 3
# Pass 1 marks the samples pass 2 must decide with this code. Colour codes are 0..3, so only a pending sample has
# bit 2 set, which lets pass 2 test eight codes at a time.
PENDING = 4
CONE, BLEND = 0, 1

#: A sample near a direction where the rounded frame components lose the digits a rule needs is decided again
#: from components formed in double-double arithmetic (to about an ulp of each). Same zone width as the pyramid's.
ZONE = numerics.POLE_ZONE
#: Relative and absolute widening (radians) of the filter's angles: the rounding of atan2, tan and of the cone's
#: normalised radius is a few 1e-16 of the angle.
FILTER_RELATIVE, FILTER_ABSOLUTE = 1e-12, 1e-15
#: Behind the cone's apex pass 2 decides from double-double components, pass 1 from rounded ones, which are off
#: by a few ulps of |w|: the filter's "certainly outside" cone straight behind is narrowed by this (tangent).
BEHIND_SLACK = 1e-13

#: The cone's elliptical filter is used up to this larger half-width (its constant tan(c)/c stays below 10) and
#: is widened by this relative margin (its own rounding is a few ulps).
ELLIPSE_FILTER_MAX_HALF = 1.5
ELLIPSE_FILTER_MARGIN = 1e-9

NAN = math.nan

# The numba kernels of this file, compiled on first use with the shared ones of numerics (see the bottom).
_PARALLEL = {"_evaluate_parallel"}
# Small helpers inlined at numba's level (the shared double-double ones are inlined by their own set).
_INLINED = {"cone_zone", "blend_zone", "_axis_candidate", "_cone_candidate", "blend_weight_rule", "_norm", "_angle",
            "_compare_angle"}
KERNELS = numerics.KernelSet(globals(), parallel=_PARALLEL, inlined=_INLINED, uses=(numerics.SHARED_KERNELS,))
_kernel = KERNELS


# ------------------------------------------------------------------------------------------------- plain Python

def require_lobe(light: Light) -> None:
    if light.lobe is None:
        raise EvaluationError(f"light {light.source_id} ({light.directional_class}) has no lobe to evaluate")


def outside_of(light: Light) -> tuple[float, int, float]:
    """(intensity, source, primary weight) of a sample outside a pyramid or cone lobe and not hidden."""
    minimum = light.minimum_colour_intensity
    if light.secondary is not None:
        return (light.secondary.full_intensity if minimum == 0 else minimum), SOURCE_SECONDARY, 0.0
    if minimum == 0:
        return 0.0, SOURCE_NONE, NAN
    return minimum, SOURCE_PRIMARY, 1.0


def range_squared(light: Light) -> float:
    rng = light.light_extinguishing_range
    return rng * rng if rng > 0 else math.inf


def filter_mode(half_width: float) -> int:
    if not half_width > 0:
        return EMPTY
    if half_width <= HALF_PI:
        return NARROW
    if half_width <= PI:
        return WIDE
    return FULL


def front_tangent(half_width: float) -> float:
    """tan of the widened half-width (NARROW): every sample that atan2 may put inside has c < this * z."""
    widened = half_width * (1 + FILTER_RELATIVE) + FILTER_ABSOLUTE
    return math.inf if widened >= HALF_PI else math.tan(widened)


def behind_tangent(half_width: float) -> float:
    """tan of (pi - the widened half-width) (WIDE): a sample behind with c < this * |z| is certainly outside."""
    rest = (PI - half_width) + PI_LOW - (half_width * FILTER_RELATIVE + FILTER_ABSOLUTE)
    return math.tan(rest) if rest > 0 else 0.0


def common_parameters(light: Light, kind: int) -> list[float]:
    high, low = numerics._frame_parts(tuple(map(float, light.lobe.light_direction)),
                                      tuple(map(float, light.lobe.vertical_axis)))
    return [*light.position, *high, *low, range_squared(light), float(light.invisible_behind),
            light.lobe.horizontal_width / 2, light.lobe.vertical_width / 2, float(kind)]


# Layout of the kernels' parameter array: the common part, then one of two class-specific parts.
(P_LX, P_LY, P_LZ) = range(3)
P_FRAME = 3                # r, u, f rounded: nine doubles
P_FRAME_LOW = 12           # their rounding errors: nine doubles
P_RANGE_SQ, P_INVISIBLE_BEHIND, P_A, P_B, P_KIND = range(21, 26)
P_CLASS = 26
(C_MODE, C_T_FRONT, C_T_BEHIND, C_MAX_HALF, C_USE_FULL, C_MIN, C_FULL_UPPER, C_FULL_LOWER, C_CODE_LOWER,
 C_WEIGHT_LOWER, C_HAS_PLANE, C_OFFSET, C_TAN_OFFSET, C_OUT_VALUE, C_OUT_CODE, C_OUT_WEIGHT, C_ELLIPSE, C_INV_A,
 C_INV_B, C_ELLIPSE_SQ, C_END) = range(P_CLASS, P_CLASS + 21)
(B_MODE_H, B_FRONT_H, B_BEHIND_H, B_MODE_V, B_FRONT_V, B_BEHIND_V, B_POLES, B_UPPER, B_LOWER, B_FULL_P, B_FULL_S,
 B_CODE_LOWER, B_CODE_BLEND, B_TANGENTS, B_TAN_A, B_TAN_B, B_TAN_UPPER, B_TAN_LOWER,
 B_END) = range(P_CLASS, P_CLASS + 19)


def rounded_components(light: Light, xs, ys, zs):
    """x, y, z of w = P - L on the rounded frame, summed in the kernels' order; -0.0 made +0.0."""
    high, _ = numerics._frame_parts(tuple(map(float, light.lobe.light_direction)),
                                    tuple(map(float, light.lobe.vertical_axis)))
    lx, ly, lz = light.position
    dx, dy, dz = xs - lx, ys - ly, zs - lz
    fx = dx * high[0] + dy * high[1] + dz * high[2] + 0.0
    fy = dx * high[3] + dy * high[4] + dz * high[5] + 0.0
    fz = dx * high[6] + dy * high[7] + dz * high[8] + 0.0
    return fx, fy, fz


def redo_components(light: Light, xs, ys, zs, fx, fy, fz, redo) -> None:
    """Replace the components where ``redo`` by double-double ones, in place."""
    if redo.any():
        high, low = numerics._frame_parts(tuple(map(float, light.lobe.light_direction)),
                                          tuple(map(float, light.lobe.vertical_axis)))
        lx, ly, lz = light.position
        fx[redo], fy[redo], fz[redo] = _accurate_components(xs[redo], ys[redo], zs[redo], lx, ly, lz,
                                                            high + low, 0, 9)


def check_observers(light: Light, x, y, z):
    xs, ys, zs = numerics._as_xyz(x, y, z)
    require_lobe(light)
    return xs, ys, zs


def observers_in_blocks(light: Light, xs, ys, zs, chunk: int, zone, rules, hidden):
    """The numpy path of a lobe for observer positions, block by block: the rounded frame components, what is
    ``hidden(px, py, pz, z)`` decided on them (as the kernel decides it), the components formed again in
    double-double where ``zone(x, y, z)``, then ``rules(x, y, z)`` -> (intensity, source, weight) on those.

    Raises numerics' EvaluationError (with ``sample_index``) for an observer at the light's position.
    """
    xs, ys, zs = check_observers(light, xs, ys, zs)
    bad = numerics._first_at_light(light, xs, ys, zs)
    if bad >= 0:
        numerics._raise_at_light(light, bad)
    n = xs.shape[0]
    intensity, source, weight = np.empty(n), np.empty(n, np.uint8), np.empty(n)
    for lo in range(0, n, chunk):
        hi = min(lo + chunk, n)
        px, py, pz = xs[lo:hi], ys[lo:hi], zs[lo:hi]
        x, y, z = rounded_components(light, px, py, pz)
        hide = hidden(px, py, pz, z)
        redo_components(light, px, py, pz, x, y, z, zone(x, y, z))
        value, code, w = rules(x, y, z)
        value[hide] = 0.0
        code[hide] = SOURCE_NONE
        w[hide] = np.nan
        intensity[lo:hi], source[lo:hi], weight[lo:hi] = value, code, w
    return intensity, source, weight


def far_mask(light: Light, xs, ys, zs):
    lx, ly, lz = light.position
    dx, dy, dz = xs - lx, ys - ly, zs - lz
    with np.errstate(over="ignore"):          # a squared distance of inf is simply far
        return dx * dx + dy * dy + dz * dz > range_squared(light)


def output_arrays(n: int, out):
    if out is None:
        return np.empty(n), np.empty(n, np.uint8), np.empty(n)
    intensity, source, weight = out
    for array, dtype in ((intensity, np.float64), (source, np.uint8), (weight, np.float64)):
        if array.shape != (n,) or array.dtype != dtype or not array.flags.c_contiguous:
            raise EvaluationError("out must be three contiguous arrays of the observers' length: float64 "
                                  "intensity, uint8 source, float64 primary weight")
    return intensity, source, weight


def run_kernel(light: Light, params: np.ndarray, xs, ys, zs, out, chunk: int, threads: int | None):
    """Run the fused kernel over the observers; raise for one at the light's position."""
    n = xs.shape[0]
    intensity, source, weight = output_arrays(n, out)
    if chunk < 1:
        raise EvaluationError(f"chunk must be positive, not {chunk}")
    # The kernel reads its inputs as contiguous float64 arrays (columns of an N x 3 array are strided).
    xs, ys, zs = (np.ascontiguousarray(c) for c in (xs, ys, zs))
    kernels = compiled()
    if threads != 1 and n >= PARALLEL_MIN_SAMPLES:
        import numba
        previous = numba.get_num_threads()
        wanted = previous if threads is None else max(1, min(threads, numba.config.NUMBA_NUM_THREADS))
        numba.set_num_threads(wanted)
        try:
            bad = kernels["_evaluate_parallel"](xs, ys, zs, params, intensity, source, weight, chunk, 4 * wanted)
        finally:
            numba.set_num_threads(previous)
    else:
        bad = kernels["_evaluate_serial"](xs, ys, zs, params, intensity, source, weight, chunk)
    if bad >= 0:
        numerics._raise_at_light(light, int(bad))
    return intensity, source, weight


def direction_from_angles(h: np.ndarray, v: np.ndarray, behind: np.ndarray):
    """A direction (x, y, z), not normalised, whose plane angles are h, v: tan h = x/z, tan v = y/z.

    In front and behind it is +-(sin h |cos v|, |cos h| sin v, |cos h| |cos v|), signs chosen so that atan2(x, z)
    = h and atan2(y, z) = v; written with sines and cosines, not tangents, so that it keeps its digits near the axis
    and near the plane. A pair with an angle of exactly +-fl(pi/2) (read as exactly pi/2) lies in the plane z = 0:
    with h = +-pi/2 the direction is +-r, with v = +-pi/2 it is +-u, and with both the diagonal between them.
    """
    h_plane = np.abs(h) == HALF_PI
    v_plane = np.abs(v) == HALF_PI
    ch = np.where(h_plane, 0.0, np.abs(np.cos(h)))
    sh = np.where(h_plane, np.sign(h), np.sin(h))
    cv = np.where(v_plane, 0.0, np.abs(np.cos(v)))
    sv = np.where(v_plane, np.sign(v), np.sin(v))
    x = sh * cv
    y = ch * sv
    z = np.where(behind, -1.0, 1.0) * ch * cv + 0.0
    both = h_plane & v_plane
    x = np.where(both, np.sign(h), x)
    y = np.where(both, np.sign(v), y)
    return x, y, z


# ---------------------------------------------------------------------------------------- kernels: helpers

@_kernel
def cone_zone(x, y, z):
    """Where the cone needs double-double components: straight behind the apex, where the direction of (x, y)
    decides an elliptical cone's radius and |x|, |y| are tiny against the rounding of the components.

    (Near +-r the plane angle v = atan2(y, z) loses digits too, but every plane v = o passes through +-r: a sample
    d rad from r whose rounded v is off by eps/d is within about eps rad of the plane when that flips its section.)
    """
    ax, ay, az = abs(x), abs(y), abs(z)
    return (z < 0.0) & (ax + ay < ZONE * az)


@_kernel
def blend_zone(x, y, z):
    """Where the blend needs double-double components: near +-u (h undefined) and +-r (v undefined)."""
    ax, ay, az = abs(x), abs(y), abs(z)
    return (ax + az < ZONE * ay) | (ay + az < ZONE * ax)


@_kernel
def _axis_candidate(c, z, mode, t_front, t_behind):
    # A superset of |atan2(c, z)| < half-width, branch-free (see front_tangent, behind_tangent).
    narrow = (c < t_front * z) | ((c == 0.0) & (z == 0.0))
    wide = (z >= 0.0) | (c > t_behind * -z)
    return ((mode == NARROW) & narrow) | ((mode == WIDE) & wide) | (mode == FULL)


@_kernel
def _cone_candidate(ax, ay, z, mode, t_front, t_behind, ellipse, inv_a, inv_b, ellipse_sq):
    # A superset of "the cone's angle theta is below its larger half-width". In front max(|x|, |y|) <= s, behind
    # |x| + |y| >= s: neither needs the square root.
    narrow = (max(ax, ay) < t_front * z) | ((ax + ay == 0.0) & (z == 0.0))
    # In front, an elliptical cone is much smaller than that: rho < 1 implies (x/a)^2 + (y/b)^2 < (K z)^2 with
    # K = tan(c)/c for the larger half-width c (tan(theta)/theta grows with theta and theta * H = rho < 1, where
    # H = hypot(x/a, y/b)/s). Squares overflow only for z beyond 1e150, where the box above decides alone.
    tx = ax * inv_a
    ty = ay * inv_b
    narrow &= (not ellipse) | (tx * tx + ty * ty <= ellipse_sq * (z * z)) | (z > 1e150)
    wide = (z >= 0.0) | (ax + ay >= t_behind * -z)
    return ((mode == NARROW) & narrow) | ((mode == WIDE) & wide) | (mode == FULL)


# ---------------------------------------------------------------------------------------- kernels: pass 1

@_kernel
def _cone_classify(px, py, pz, p, out_i, out_s, out_w):
    """Pass 1 for a cone over one block; returns (pending samples, samples at the light's position)."""
    lx, ly, lz = p[P_LX], p[P_LY], p[P_LZ]
    r0, r1, r2 = p[P_FRAME], p[P_FRAME + 1], p[P_FRAME + 2]
    u0, u1, u2 = p[P_FRAME + 3], p[P_FRAME + 4], p[P_FRAME + 5]
    f0, f1, f2 = p[P_FRAME + 6], p[P_FRAME + 7], p[P_FRAME + 8]
    mode, t_front, t_behind = np.int64(p[C_MODE]), p[C_T_FRONT], p[C_T_BEHIND]
    ellipse, inv_a, inv_b, ellipse_sq = p[C_ELLIPSE] != 0.0, p[C_INV_A], p[C_INV_B], p[C_ELLIPSE_SQ]
    outside_value, outside_code, outside_weight = p[C_OUT_VALUE], np.uint8(p[C_OUT_CODE]), p[C_OUT_WEIGHT]
    pending_code, none_code = np.uint8(PENDING), np.uint8(SOURCE_NONE)
    invisible_behind = p[P_INVISIBLE_BEHIND] != 0.0
    range_sq = p[P_RANGE_SQ]
    pending = 0
    at_light = 0
    for k in range(px.shape[0]):
        dx = px[k] - lx
        dy = py[k] - ly
        dz = pz[k] - lz
        apex = (dx == 0.0) & (dy == 0.0) & (dz == 0.0)
        far = dx * dx + dy * dy + dz * dz > range_sq
        x = dx * r0 + dy * r1 + dz * r2
        y = dx * u0 + dy * u1 + dz * u2
        z = dx * f0 + dy * f1 + dz * f2 + 0.0
        hidden = apex | far | (invisible_behind & (z < 0.0))
        candidate = _cone_candidate(abs(x), abs(y), z, mode, t_front, t_behind, ellipse, inv_a, inv_b, ellipse_sq)
        code = pending_code if candidate else outside_code
        code = none_code if hidden else code
        out_i[k] = 0.0 if hidden else outside_value
        out_w[k] = NAN if hidden else outside_weight
        out_s[k] = code
        pending += code == pending_code
        at_light += apex
    return pending, at_light


@_kernel
def _blend_classify(px, py, pz, p, out_i, out_s, out_w):
    """Pass 1 for a blend over one block; returns (pending samples, samples at the light's position)."""
    lx, ly, lz = p[P_LX], p[P_LY], p[P_LZ]
    r0, r1, r2 = p[P_FRAME], p[P_FRAME + 1], p[P_FRAME + 2]
    u0, u1, u2 = p[P_FRAME + 3], p[P_FRAME + 4], p[P_FRAME + 5]
    f0, f1, f2 = p[P_FRAME + 6], p[P_FRAME + 7], p[P_FRAME + 8]
    mode_h, front_h, behind_h = np.int64(p[B_MODE_H]), p[B_FRONT_H], p[B_BEHIND_H]
    mode_v, front_v, behind_v = np.int64(p[B_MODE_V]), p[B_FRONT_V], p[B_BEHIND_V]
    poles = p[B_POLES] != 0.0
    pending_code, none_code = np.uint8(PENDING), np.uint8(SOURCE_NONE)
    range_sq = p[P_RANGE_SQ]
    pending = 0
    at_light = 0
    for k in range(px.shape[0]):
        dx = px[k] - lx
        dy = py[k] - ly
        dz = pz[k] - lz
        apex = (dx == 0.0) & (dy == 0.0) & (dz == 0.0)
        far = dx * dx + dy * dy + dz * dz > range_sq
        x = dx * r0 + dy * r1 + dz * r2
        y = dx * u0 + dy * u1 + dz * u2
        z = dx * f0 + dy * f1 + dz * f2 + 0.0
        candidate = (_axis_candidate(abs(x), z, mode_h, front_h, behind_h)
                     & _axis_candidate(abs(y), z, mode_v, front_v, behind_v)) | (poles & blend_zone(x, y, z))
        code = none_code if apex | far else (pending_code if candidate else none_code)
        out_i[k] = 0.0
        out_w[k] = NAN
        out_s[k] = code
        pending += code == pending_code
        at_light += apex
    return pending, at_light


# ---------------------------------------------------------------------------------------- kernels: pass 2

@_kernel
def _norm(x, y):
    # hypot(x, y), by a square root where the squares neither overflow nor lose digits to underflow (libm's
    # hypot costs as much as an arctangent).
    q = x * x + y * y
    if 1e-290 < q < 1e290:
        return math.sqrt(q)
    return math.hypot(x, y)


@_kernel
def _angle(c, z):
    # atan2(c, z); in front as atan(c / z), which is cheaper and as accurate (the quotient's rounding moves the
    # angle by an ulp of itself at most).
    return math.atan(c / z) if z > 0.0 else math.atan2(c, z)


@_kernel
def cone_decide(p, x, y, z):
    """(intensity, source, primary weight) of a cone sample that is not hidden, from its frame components."""
    a, b = p[P_A], p[P_B]
    s = _norm(x, y)
    # rho = hypot(theta cos(phi) / a, theta sin(phi) / b) with (cos(phi), sin(phi)) = (x, y) / s: theta and the
    # direction each keep their relative precision however small s is (atan2 and hypot are accurate to an ulp or
    # so of their result), so rho needs no special form near the axis; and on the lobe's two planes of symmetry
    # (y = 0 or x = 0) it is theta / a or theta / b correctly rounded. With s = 0 the direction is undefined: on
    # the axis (theta = 0) rho is 0; straight behind, the smallest limit theta / max(a, b), which is above 1 for
    # every valid width.
    theta = _angle(s, z)
    rho = _norm(theta * (x / s) / a, theta * (y / s) / b) if s > 0.0 else theta / p[C_MAX_HALF]
    if not rho < 1.0:
        return p[C_OUT_VALUE], np.uint8(p[C_OUT_CODE]), p[C_OUT_WEIGHT]
    upper = True
    if p[C_HAS_PLANE] != 0.0:
        offset = p[C_OFFSET]
        decided = False
        if z > 0.0 and abs(offset) < 1.5:
            # v >= o as y >= tan(o) z, where that is clear by far more than the rounding of either side.
            tz = p[C_TAN_OFFSET] * z
            d = y - tz
            if abs(d) > 1e-10 * (abs(y) + abs(tz)):
                upper = d > 0.0
                decided = True
        if not decided:
            upper = _angle(y, z) >= offset
    if upper:
        full, code, weight = p[C_FULL_UPPER], np.uint8(SOURCE_PRIMARY), 1.0
    else:
        full, code, weight = p[C_FULL_LOWER], np.uint8(p[C_CODE_LOWER]), p[C_WEIGHT_LOWER]
    if p[C_USE_FULL] != 0.0:
        return full, code, weight
    return full - rho * (full - p[C_MIN]), code, weight      # min + (1 - rho)(full - min), exact on the axis


@_kernel
def blend_weight_rule(v, upper, lower):
    """The primary's weight at plane angle v, for the blend planes' offsets."""
    if v >= upper:
        return 1.0
    if v <= lower:
        return 0.0
    return (v - lower) / (upper - lower)


@_kernel
def _compare_angle(c, z, tan_angle):
    """For z > 0: +1 if atan(c / z) is above the angle whose tangent is given, -1 if below, 0 if too close to call
    (within far more than the rounding of either side)."""
    t = tan_angle * z
    d = c - t
    margin = 1e-10 * (abs(c) + abs(t))
    return 1 if d > margin else (-1 if d < -margin else 0)


@_kernel
def blend_decide(p, x, y, z):
    """(intensity, source, primary weight) of a blend sample that is not hidden, from its frame components."""
    a, b, upper, lower = p[P_A], p[P_B], p[B_UPPER], p[B_LOWER]
    if z > 0.0 and p[B_TANGENTS] != 0.0:
        # In front of a lobe below pi/2 (and planes within it), every rule is a comparison of angles in
        # (-pi/2, pi/2), which a comparison of tangents settles unless it is too close to call; v is needed only
        # for a weight between 0 and 1.
        ax, ay = abs(x), abs(y)
        side = _compare_angle(ax, z, p[B_TAN_A])
        inside = side < 0 if side != 0 else math.atan(ax / z) < a
        side = _compare_angle(ay, z, p[B_TAN_B])
        inside &= side < 0 if side != 0 else math.atan(ay / z) < b
        if not inside:
            return 0.0, np.uint8(SOURCE_NONE), NAN
        if _compare_angle(y, z, p[B_TAN_UPPER]) > 0:
            w = 1.0
        elif _compare_angle(y, z, p[B_TAN_LOWER]) < 0:
            w = 0.0
        else:
            w = blend_weight_rule(math.atan(y / z), upper, lower)
    else:
        h = _angle(x, z)
        v = _angle(y, z)
        if not (abs(h) < a and abs(v) < b):
            return 0.0, np.uint8(SOURCE_NONE), NAN
        w = blend_weight_rule(v, upper, lower)
    # w I_P + (1 - w) I_S, in a form exact at w = 1, at w = 0 and for equal intensities.
    full_p, full_s = p[B_FULL_P], p[B_FULL_S]
    value = full_p if w == 1.0 else full_s + w * (full_p - full_s)
    if w == 1.0:
        code = np.uint8(SOURCE_PRIMARY)
    elif w == 0.0:
        code = np.uint8(p[B_CODE_LOWER])
    else:
        code = np.uint8(p[B_CODE_BLEND])
    return value, code, w


@_kernel
def _decide_sample(px, py, pz, p, out_i, out_s, out_w, k, accurate):
    """Pass 2 for sample k; returns True, leaving it pending, when it needs double-double components."""
    if accurate:
        x, y, z = _accurate_components(px[k], py[k], pz[k], p[P_LX], p[P_LY], p[P_LZ], p, P_FRAME, P_FRAME_LOW)
    else:
        dx = px[k] - p[P_LX]
        dy = py[k] - p[P_LY]
        dz = pz[k] - p[P_LZ]
        x = dx * p[P_FRAME] + dy * p[P_FRAME + 1] + dz * p[P_FRAME + 2] + 0.0
        y = dx * p[P_FRAME + 3] + dy * p[P_FRAME + 4] + dz * p[P_FRAME + 5] + 0.0
        z = dx * p[P_FRAME + 6] + dy * p[P_FRAME + 7] + dz * p[P_FRAME + 8] + 0.0
    if p[P_KIND] == CONE:
        if not accurate and cone_zone(x, y, z):
            return True
        value, code, weight = cone_decide(p, x, y, z)
    else:
        if not accurate and p[B_POLES] != 0.0 and blend_zone(x, y, z):
            return True
        value, code, weight = blend_decide(p, x, y, z)
    out_i[k] = value
    out_s[k] = code
    out_w[k] = weight
    return False


@_kernel
def _finish_block(px, py, pz, p, out_i, out_s, out_w):
    """Pass 2 over one block (still in cache): decide the samples pass 1 marked pending."""
    # Scan eight codes at a time: few samples are pending, and only a pending code has bit 2 set.
    words = out_s[: out_s.shape[0] // 8 * 8].view(np.uint64)
    redo = 0
    for w in range(words.shape[0]):
        if words[w] & np.uint64(0x0404040404040404):
            for k in range(8 * w, 8 * w + 8):
                if out_s[k] == PENDING:
                    redo += _decide_sample(px, py, pz, p, out_i, out_s, out_w, k, False)
    for k in range(words.shape[0] * 8, out_s.shape[0]):
        if out_s[k] == PENDING:
            redo += _decide_sample(px, py, pz, p, out_i, out_s, out_w, k, False)
    if redo:
        # Kept out of the loop above, as in numerics: the double-double path there slowed every sample.
        _redo_block(px, py, pz, p, out_i, out_s, out_w)


@_kernel
def _redo_block(px, py, pz, p, out_i, out_s, out_w):
    for k in range(out_s.shape[0]):
        if out_s[k] == PENDING:
            _decide_sample(px, py, pz, p, out_i, out_s, out_w, k, True)


@_kernel
def _evaluate_serial(px, py, pz, p, out_i, out_s, out_w, chunk):
    """Both passes, block by block; returns the index of the first sample at the light's position, or -1."""
    n = px.shape[0]
    cone = p[P_KIND] == CONE
    for lo in range(0, n, chunk):
        hi = min(lo + chunk, n)
        # Slices, not index ranges, so that the classifying loop vectorises (as in numerics).
        if cone:
            pending, at_light = _cone_classify(px[lo:hi], py[lo:hi], pz[lo:hi], p, out_i[lo:hi], out_s[lo:hi],
                                               out_w[lo:hi])
        else:
            pending, at_light = _blend_classify(px[lo:hi], py[lo:hi], pz[lo:hi], p, out_i[lo:hi], out_s[lo:hi],
                                                out_w[lo:hi])
        if at_light > 0:
            for k in range(lo, hi):
                if px[k] == p[P_LX] and py[k] == p[P_LY] and pz[k] == p[P_LZ]:
                    return k
        if pending > 0:
            _finish_block(px[lo:hi], py[lo:hi], pz[lo:hi], p, out_i[lo:hi], out_s[lo:hi], out_w[lo:hi])
    return -1


@_kernel
def _evaluate_parallel(px, py, pz, p, out_i, out_s, out_w, chunk, blocks):
    """_evaluate_serial over ``blocks`` contiguous runs of whole chunks, spread over numba's threads."""
    n = px.shape[0]
    chunks = (n + chunk - 1) // chunk
    per_block = (chunks + blocks - 1) // blocks * chunk
    first_bad = np.full(blocks, -1, np.int64)
    for i in prange(blocks):
        lo = min(i * per_block, n)
        hi = min(lo + per_block, n)
        bad = _evaluate_serial(px[lo:hi], py[lo:hi], pz[lo:hi], p, out_i[lo:hi], out_s[lo:hi], out_w[lo:hi], chunk)
        if bad >= 0:
            first_bad[i] = lo + bad
    for i in range(blocks):
        if first_bad[i] >= 0:
            return first_bad[i]
    return -1


# ------------------------------------------------------------------------------------------------ compiling

prange = range                                                # numba.prange in the compiled namespace


def compiled() -> dict:
    """The compiled kernels by name; compiled (or loaded from numba's cache) on first use."""
    return KERNELS.compiled()
