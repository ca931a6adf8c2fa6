"""Pyramid_Directional_Light: the seed's lobe, four planar faces through the light; its rule and its kernel.

* :func:`angle_intensity` for plane-angle pairs given directly.
* :func:`observer_intensity` for observer positions: the fast path, a fused compiled kernel (numba) that never
  computes an angle where a comparison of tangents decides, see "How the kernel decides" below.
  :func:`observer_intensity_numpy` is the same semantics written literally in numpy (atan2 of every sample, then the
  rules); it is the cross-check in the tests and the "plain numpy" method of the benchmarks.
* ``from_angles``, ``observers_reference``, ``observers_fast``: the registry's interface (:mod:`sedris_light.behaviours`).

How the kernel decides" below. :func:`observer_intensity_numpy` is the same semantics written literally in numpy
  (atan2 of every sample, then the rules); it is the cross-check in the tests and the "plain numpy" method of the
  benchmarks.
* :func:`angle_intensity` gives the same for plane-angle pairs (h, v) given directly.

Colour sources are small integer codes: :data:`SOURCE_NONE` (0), :data:`SOURCE_PRIMARY` (1),
:data:`SOURCE_SECONDARY` (2); :data:`SOURCE_NAMES` maps them to their names.

How the kernel decides (per axis, c = |x| or |y|, half-width a, T = tan(a)), with h = atan2(c, z) in [0, pi]:

* a == 0: never inside (|h| < 0 is false): DRM 4.1 reads a width of 0 as an empty lobe.
* 0 < a < pi/2 (every double up to fl(pi/2), which is below pi/2): inside iff c < T*z, or c == 0 and z == 0
  (atan2(0, 0) is 0). No z <= 0 sample with c > 0 is inside, as |h| >= pi/2 there.
* pi/2 < a < pi (up to fl(pi), which is below pi, so a width of 2*pi lands here): |h| <= pi/2 < a when z >= 0;
  behind, |h| = pi - atan(c/|z|) < a iff c > tan(pi - a)*|z| = T*z (T < 0 and z < 0). For a = fl(pi) only a
  sliver c < 1.2e-16*|z| straight behind stays outside, exactly as |h| < fl(pi) says.
* a > pi (not a valid width, kept total): always inside.

Since atan2 angles lie in [-pi, pi], "|h| < a" is the whole test at every width; the cases above only say which
comparison of tangents computes it. The rounding of T*z moves the decision by a few ulps of the angle, far inside
the 1e-12 rad that docs/EVALUATION.md allows around a lobe edge. Inside the lobe the intensity needs max(|h|/a, |v|/b), which
needs angles; with use_full_intensity it needs none. For a true pyramid (both half-widths below pi/2) the kernel
computes only the angle that gives the maximum (one atan instead of two): equal half-widths compare c directly;
otherwise a cheap arctangent with a proven error bound picks the axis, and only where the two ratios are too close
to call are both computed.

Accuracy (docs/EVALUATION.md): the frame is correctly rounded and w = P - L is formed before rotating, so each frame component
carries an absolute error of a few ulps of |w|, and each angle a few 1e-16 rad, except near the poles of the angles
(the u axis, where h = atan2(x, z) has both arguments small, and the r axis for v): there the components are formed
again in double-double arithmetic (see POLE_ZONE). The intensity inside a lobe has slope (full - min)/a per radian,
so its error is about 2e-16*(full - min)/a: within 1e-12 for every half-width above about 2e-4 rad. Narrower lobes
are narrower than the rounding of the observer's direction itself. The tests check all this against a 50-digit
evaluation (tests/mp_reference.py).

Threads: the kernel splits large inputs into a few contiguous blocks per thread (numba prange; numba's thread
count, or ``threads=``). It is memory- and vector-bound, so threads help only where there are cores with their own
bandwidth; on the 2-vCPU development machine two threads measured no faster than one.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import numerics
from ..errors import EvaluationError
from ..lights import Light
from ..numerics import (_HALF_PI, _PI, SOURCE_NONE, SOURCE_PRIMARY, SOURCE_SECONDARY, _accurate_components,
                        _as_xyz, _components, _first_at_light, _frame_of, _near_pole, _raise_at_light,
                        _range_squared, check_angle_pairs)


#: Samples per block that the kernel classifies in one vectorised pass before it revisits the block's inside
#: samples; the block's inputs and outputs (33 bytes a sample) then are still in L2 cache for the second pass.
#: Measured with benchmarks/eval_bench.py --chunks (10M observers, 40 x 20 degree lobe, ratio to the streaming
#: baseline): 256: 0.57, 1024: 0.67, 2048 to 16384: 0.71 to 0.73, 65536: 0.60, 262144: 0.49 (the block outgrows
#: the 2 MB L2). 4096 sits on the plateau with room for a smaller L2.
DEFAULT_CHUNK = 4096
#: Chunk of the plain-numpy reference: its temporaries (about a dozen float64 arrays) stay in L2 at this size;
#: 16384 and 65536 measured alike, 4096 and 262144 each 1.7 times slower.
NUMPY_CHUNK = 16384
#: Below this many samples the serial kernel is used: starting threads costs more than it saves.
PARALLEL_MIN_SAMPLES = 1 << 18


# Per-axis decision modes (see the module docstring).
_EMPTY, _NARROW, _WIDE, _FULL = 0, 1, 2, 3
# The kernel marks inside samples whose intensity still needs the falloff with this code, then replaces it.
_PENDING = 3



@dataclass(frozen=True, slots=True)
class _Outside:
    """What a sample outside the lobe (and not hidden) shows: one value and one colour source for the light."""
    intensity: float
    source: int


def _outside(light: Light) -> _Outside:
    minimum = light.minimum_colour_intensity
    if light.secondary is not None:
        # The seed: "If a secondary colour exists, it is seen outside the lobe", at min, or at its own full
        # intensity when min is 0.
        return _Outside(light.secondary.full_intensity if minimum == 0 else minimum, SOURCE_SECONDARY)
    if minimum == 0:
        return _Outside(0.0, SOURCE_NONE)
    return _Outside(minimum, SOURCE_PRIMARY)


def _axis_mode(half_width: float) -> int:
    if half_width <= 0:
        return _EMPTY
    if half_width <= _HALF_PI:
        return _NARROW
    if half_width <= _PI:
        return _WIDE
    return _FULL


def angle_intensity(light: Light, h, v) -> tuple[np.ndarray, np.ndarray]:
    """Intensity and colour source (uint8 codes) for plane-angle pairs given directly (no distance, no range)."""
    behind = check_angle_pairs(h, v)
    h = np.asarray(h, dtype=np.float64)
    v = np.asarray(v, dtype=np.float64)
    if light.lobe is None:
        return np.full(h.shape, light.primary.full_intensity), np.full(h.shape, SOURCE_PRIMARY, np.uint8)
    intensity, source = _rules_from_angles(light, np.abs(h), np.abs(v))
    if light.invisible_behind:
        intensity[behind] = 0.0
        source[behind] = SOURCE_NONE
    return intensity, source


def _rules_from_angles(light: Light, ah: np.ndarray, av: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """docs/EVALUATION.md's inside / outside rules from |h| and |v|, literally (no hiding)."""
    lobe = light.lobe
    a = lobe.horizontal_width / 2
    b = lobe.vertical_width / 2
    full = light.primary.full_intensity
    minimum = light.minimum_colour_intensity
    outside = _outside(light)
    inside = (ah < a) & (av < b)
    if light.use_full_intensity:
        inside_value = np.full(ah.shape, full)
    else:
        # a or b of 0 has no inside sample to divide; a subnormal one overflows outside it (masked off below)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            inside_value = minimum + (1.0 - np.maximum(ah / a, av / b)) * (full - minimum)
    intensity = np.where(inside, inside_value, outside.intensity)
    source = np.where(inside, np.uint8(SOURCE_PRIMARY), np.uint8(outside.source)).astype(np.uint8)
    return intensity, source


# ---------------------------------------------------------------------------------- observers: plain numpy

def observer_intensity_numpy(light: Light, x, y=None, z=None, *, chunk: int = NUMPY_CHUNK
                             ) -> tuple[np.ndarray, np.ndarray]:
    """docs/EVALUATION.md for observer positions, written literally in numpy (atan2 of every sample), chunked.

    Same results as :func:`observer_intensity` (within an ulp or two of the angles); the reference it is tested
    against and the "plain numpy" method of the benchmarks.
    """
    xs, ys, zs = _as_xyz(x, y, z)
    n = xs.shape[0]
    intensity = np.empty(n)
    source = np.empty(n, np.uint8)
    bad = _first_at_light(light, xs, ys, zs)
    if bad >= 0:
        _raise_at_light(light, bad)
    lx, ly, lz = light.position
    range_sq = _range_squared(light)
    for lo in range(0, n, chunk):
        hi = min(lo + chunk, n)
        dx, dy, dz = xs[lo:hi] - lx, ys[lo:hi] - ly, zs[lo:hi] - lz
        with np.errstate(over="ignore"):          # a squared distance of inf is simply far
            far = dx * dx + dy * dy + dz * dz > range_sq
        if light.lobe is None:
            value = np.full(hi - lo, light.primary.full_intensity)
            code = np.full(hi - lo, SOURCE_PRIMARY, np.uint8)
            hidden = far
        else:
            fx, fy, fz = _components(light, xs[lo:hi], ys[lo:hi], zs[lo:hi])
            value, code = _rules_from_angles(light, np.abs(np.arctan2(fx, fz)), np.abs(np.arctan2(fy, fz)))
            hidden = far | (light.invisible_behind & (fz < 0))
        value[hidden] = 0.0
        code[hidden] = SOURCE_NONE
        intensity[lo:hi] = value
        source[lo:hi] = code
    return intensity, source


# -------------------------------------------------------------------------------- observers: fused kernel

def _kernel_parameters(light: Light) -> np.ndarray:
    """Everything the kernel needs of one light, as one float64 array (one compiled signature for every light)."""
    outside = _outside(light)
    lx, ly, lz = light.position
    if light.lobe is None:
        # An omnidirectional light: both axes FULL, so every visible sample is "inside" at full intensity.
        r, u, f = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)
        low = (0.0,) * 9
        a = b = math.inf
        use_full = True
        invisible_behind = False
    else:
        high, low = _frame_of(light)
        r, u, f = high[0:3], high[3:6], high[6:9]
        a = light.lobe.horizontal_width / 2
        b = light.lobe.vertical_width / 2
        use_full = light.use_full_intensity
        invisible_behind = light.invisible_behind
    return np.array([
        lx, ly, lz, *r, *u, *f,
        _axis_mode(a), math.tan(a) if _axis_mode(a) in (_NARROW, _WIDE) else 0.0, a,
        _axis_mode(b), math.tan(b) if _axis_mode(b) in (_NARROW, _WIDE) else 0.0, b,
        float(use_full), light.minimum_colour_intensity, light.primary.full_intensity,
        outside.intensity, float(outside.source), float(invisible_behind), _range_squared(light),
        # The estimate's error on |h|/a and |v|/b together, plus room for the rounding of the comparison.
        _ATAN_ESTIMATE_MARGIN * (1 / a + 1 / b) if a > 0 and b > 0 else 0.0,
        *low,
    ], dtype=np.float64)


# The kernels are plain Python functions here, compiled by numba on first use (see _compiled): importing numba and
# compiling at import time would cost every command a second. Each is registered by @_kernel; _compiled() compiles
# a copy of each whose globals are a separate namespace holding the compiled kernels, so that compiled callers call
# compiled callees while the module's own names stay plain Python (the numpy code calls some of them on arrays).
# The kernels are compiled by numba on first use (numerics.KernelSet), with the shared pole helpers of numerics.
_PARALLEL = {"_evaluate_parallel"}
# Small helpers inlined at numba's level: a call that passes arrays costs more than the helper's work.
_INLINED = {"_axis_inside", "_atan_estimate", "_max_ratio", "_falloff_sample", "_write_falloff"}
KERNELS = numerics.KernelSet(globals(), parallel=_PARALLEL, inlined=_INLINED, uses=(numerics.SHARED_KERNELS,))
_kernel = KERNELS
prange = range                                                # numba.prange in the compiled namespace


#: Error bound of :func:`_atan_estimate` on [0, inf) (measured maximum 0.001509 rad near t = 0.477; the tests
#: check it on a dense grid), and the margin the kernel uses on top of it.
ATAN_ESTIMATE_BOUND = 0.00151
_ATAN_ESTIMATE_MARGIN = 0.002



def _compiled() -> dict:
    """The compiled kernels by name; compiled (or loaded from numba's on-disk cache) on first use."""
    return KERNELS.compiled()


# Layout of the kernel's parameter array (see _kernel_parameters).
(_P_LX, _P_LY, _P_LZ, _P_R0, _P_R1, _P_R2, _P_U0, _P_U1, _P_U2, _P_F0, _P_F1, _P_F2,
 _P_MODE_H, _P_TAN_A, _P_A, _P_MODE_V, _P_TAN_B, _P_B, _P_USE_FULL, _P_MIN, _P_FULL,
 _P_OUT_VALUE, _P_OUT_SOURCE, _P_INVISIBLE_BEHIND, _P_RANGE_SQ, _P_MARGIN, _P_FRAME_LOW, _P_COUNT) = range(28)
_P_FRAME = _P_R0       # r, u, f: nine doubles from here; their rounding errors: nine from _P_FRAME_LOW


@_kernel
def _axis_inside(c, z, mode, tan_half):
    # |atan2(c, z)| < half-width by a comparison of tangents (module docstring). Branch-free, so that the
    # classifying loop vectorises.
    narrow = (c < tan_half * z) | ((c == 0.0) & (z == 0.0))
    wide = (z >= 0.0) | (c > tan_half * z)
    return ((mode == _NARROW) & narrow) | ((mode == _WIDE) & wide) | (mode == _FULL)


@_kernel
def _atan_estimate(t):
    # atan(t) for t >= 0 within ATAN_ESTIMATE_BOUND: a cubic on [0, 1] (Rajan, Wang, Inkol and Joyal, 2006) and
    # atan(t) = pi/2 - atan(1/t) above. Used only to choose which of two exact angles to compute.
    s = t if t <= 1.0 else 1.0 / t
    e = s * 0.7853981633974483 - s * (s - 1.0) * (0.2447 + 0.0663 * s)
    return e if t <= 1.0 else 1.5707963267948966 - e


@_kernel
def _max_ratio(cx, cy, z, a, b, margin, both_narrow):
    """max(|h|/a, |v|/b) for an inside sample, with one arctangent where that decides."""
    if both_narrow and z > 0.0:
        # A true pyramid: z > 0, and c/z is below tan(half-width), so no overflow.
        tx = cx / z
        ty = cy / z
        if a == b:
            return math.atan(max(tx, ty)) / a
        estimate_h = _atan_estimate(tx) / a
        estimate_v = _atan_estimate(ty) / b
        # Which axis wins is as good as random from sample to sample: select, do not branch.
        horizontal = estimate_h >= estimate_v
        t = tx if horizontal else ty
        half = a if horizontal else b
        if abs(estimate_h - estimate_v) > margin:
            return math.atan(t) / half
        return max(math.atan(tx) / a, math.atan(ty) / b)
    return max(math.atan2(cx, z) / a, math.atan2(cy, z) / b)


@_kernel
def _classify_block(px, py, pz, p, out_i, out_s):
    """Pass 1 over one block: every rule but the falloff; inside samples that need it are marked _PENDING.

    Returns (number of pending samples, number of samples at the light's position).
    """
    lx, ly, lz = p[_P_LX], p[_P_LY], p[_P_LZ]
    r0, r1, r2 = p[_P_R0], p[_P_R1], p[_P_R2]
    u0, u1, u2 = p[_P_U0], p[_P_U1], p[_P_U2]
    f0, f1, f2 = p[_P_F0], p[_P_F1], p[_P_F2]
    mode_h, tan_a = np.int64(p[_P_MODE_H]), p[_P_TAN_A]
    mode_v, tan_b = np.int64(p[_P_MODE_V]), p[_P_TAN_B]
    use_full = p[_P_USE_FULL] != 0.0
    inside_value = p[_P_FULL]
    inside_code = np.uint8(SOURCE_PRIMARY) if use_full else np.uint8(_PENDING)
    outside_value = p[_P_OUT_VALUE]
    outside_code = np.uint8(p[_P_OUT_SOURCE])
    none_code = np.uint8(SOURCE_NONE)
    invisible_behind = p[_P_INVISIBLE_BEHIND] != 0.0
    range_sq = p[_P_RANGE_SQ]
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
        inside = _axis_inside(abs(x), z, mode_h, tan_a) & _axis_inside(abs(y), z, mode_v, tan_b)
        value = inside_value if inside else outside_value
        code = inside_code if inside else outside_code
        out_i[k] = 0.0 if hidden else value
        code = none_code if hidden else code
        out_s[k] = code
        pending += code == _PENDING
        at_light += apex
    return pending, at_light


@_kernel
def _falloff_block(px, py, pz, p, out_i, out_s):
    """Pass 2 over one block (still in cache): the linear falloff for the samples pass 1 marked _PENDING."""
    # Scanning the codes a byte at a time costs more than the falloff itself when few samples are inside, so scan
    # eight at a time: the codes are 0..3 and only _PENDING (3) has both low bits set.
    words = out_s[: out_s.shape[0] // 8 * 8].view(np.uint64)
    near_pole = 0
    for w in range(words.shape[0]):
        if words[w] & (words[w] >> np.uint64(1)) & np.uint64(0x0101010101010101):
            for k in range(8 * w, 8 * w + 8):
                if out_s[k] == _PENDING:
                    near_pole += _falloff_sample(px, py, pz, p, out_i, out_s, k)
    for k in range(words.shape[0] * 8, out_s.shape[0]):
        if out_s[k] == _PENDING:
            near_pole += _falloff_sample(px, py, pz, p, out_i, out_s, k)
    if near_pole:
        _falloff_near_poles(px, py, pz, p, out_i, out_s)


@_kernel
def _falloff_sample(px, py, pz, p, out_i, out_s, k):
    """The falloff for sample k; returns True, leaving it _PENDING, when it lies near a pole of the angles."""
    dx = px[k] - p[_P_LX]
    dy = py[k] - p[_P_LY]
    dz = pz[k] - p[_P_LZ]
    x = dx * p[_P_R0] + dy * p[_P_R1] + dz * p[_P_R2]
    y = dx * p[_P_U0] + dy * p[_P_U1] + dz * p[_P_U2]
    z = dx * p[_P_F0] + dy * p[_P_F1] + dz * p[_P_F2] + 0.0
    _write_falloff(p, out_i, k, x, y, z)
    # Decided after the falloff, not before: an early exit here made LLVM turn the falloff's selects into branches
    # (which axis wins is random from sample to sample), a third slower.
    redo = _near_pole(x, y, z)
    out_s[k] = _PENDING if redo else SOURCE_PRIMARY
    return redo


@_kernel
def _falloff_near_poles(px, py, pz, p, out_i, out_s):
    # Samples near a pole (wide lobes only) get their components in double-double. Kept out of the loop above:
    # the mere presence of this call there made every inside sample three times slower.
    for k in range(out_s.shape[0]):
        if out_s[k] == _PENDING:
            x, y, z = _accurate_components(px[k], py[k], pz[k], p[_P_LX], p[_P_LY], p[_P_LZ], p, _P_FRAME,
                                           _P_FRAME_LOW)
            _write_falloff(p, out_i, k, x, y, z)
            out_s[k] = SOURCE_PRIMARY


@_kernel
def _write_falloff(p, out_i, k, x, y, z):
    both_narrow = (p[_P_MODE_H] == _NARROW) & (p[_P_MODE_V] == _NARROW)
    m = _max_ratio(abs(x), abs(y), z, p[_P_A], p[_P_B], p[_P_MARGIN], both_narrow)
    minimum, full = p[_P_MIN], p[_P_FULL]
    out_i[k] = minimum + (1.0 - m) * (full - minimum)


@_kernel
def _evaluate_serial(px, py, pz, p, out_i, out_s, chunk):
    """Both passes, block by block; returns the index of the first sample at the light's position, or -1."""
    n = px.shape[0]
    for lo in range(0, n, chunk):
        hi = min(lo + chunk, n)
        # Slices, not index ranges: numba then knows every index is in bounds and non-negative, which is what
        # lets the classifying loop vectorise (an index from lo..hi halves its speed).
        pending, at_light = _classify_block(px[lo:hi], py[lo:hi], pz[lo:hi], p, out_i[lo:hi], out_s[lo:hi])
        if at_light > 0:
            for k in range(lo, hi):
                if px[k] == p[_P_LX] and py[k] == p[_P_LY] and pz[k] == p[_P_LZ]:
                    return k
        if pending > 0:
            _falloff_block(px[lo:hi], py[lo:hi], pz[lo:hi], p, out_i[lo:hi], out_s[lo:hi])
    return -1


@_kernel
def _evaluate_parallel(px, py, pz, p, out_i, out_s, chunk, blocks):
    """_evaluate_serial over ``blocks`` contiguous runs of whole chunks, spread over numba's threads."""
    n = px.shape[0]
    chunks = (n + chunk - 1) // chunk
    per_block = (chunks + blocks - 1) // blocks * chunk
    first_bad = np.full(blocks, -1, np.int64)
    for i in prange(blocks):
        lo = min(i * per_block, n)
        hi = min(lo + per_block, n)
        bad = _evaluate_serial(px[lo:hi], py[lo:hi], pz[lo:hi], p, out_i[lo:hi], out_s[lo:hi], chunk)
        if bad >= 0:
            first_bad[i] = lo + bad
    for i in range(blocks):
        if first_bad[i] >= 0:
            return first_bad[i]
    return -1


def observer_intensity(light: Light, x, y=None, z=None, *, out_intensity: np.ndarray | None = None,
                       out_source: np.ndarray | None = None, chunk: int = DEFAULT_CHUNK,
                       threads: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Intensity (float64) and colour source (uint8 codes) that observers at positions see: the fast path.

    Positions as three float64 arrays x, y, z or one N x 3 array. ``out_intensity`` / ``out_source`` may be given
    to reuse buffers. ``threads``: None uses numba's thread count (``NUMBA_NUM_THREADS`` or
    ``numba.set_num_threads``) for N >= :data:`PARALLEL_MIN_SAMPLES`; 1 never starts a thread (numba's OpenMP
    layer is thread-safe but not fork-safe: a process that forks workers after a parallel call should pass 1).
    Raises :class:`EvaluationError` (with ``sample_index``) for an observer at the light's position.

    The first call in a process imports numba and compiles the kernel, or loads it from numba's cache beside this
    file (a second or two either way); for a handful of samples :func:`observer_intensity_numpy` is cheaper.
    """
    xs, ys, zs = _as_xyz(x, y, z)
    n = xs.shape[0]
    intensity = np.empty(n) if out_intensity is None else out_intensity
    source = np.empty(n, np.uint8) if out_source is None else out_source
    if (intensity.shape != (n,) or intensity.dtype != np.float64 or source.shape != (n,) or source.dtype != np.uint8
            or not (intensity.flags.c_contiguous and source.flags.c_contiguous)):
        raise EvaluationError("out_intensity and out_source must be contiguous float64 and uint8 arrays of the "
                              "observers' length")
    if chunk < 1:
        raise EvaluationError(f"chunk must be positive, not {chunk}")
    params = _kernel_parameters(light)
    kernels = _compiled()
    if threads != 1 and n >= PARALLEL_MIN_SAMPLES:
        import numba
        previous = numba.get_num_threads()
        wanted = previous if threads is None else max(1, min(threads, numba.config.NUMBA_NUM_THREADS))
        numba.set_num_threads(wanted)
        try:
            # A few blocks per thread, so that a thread whose block is mostly inside the lobe (slower) is not
            # the one the others wait for.
            bad = kernels["_evaluate_parallel"](xs, ys, zs, params, intensity, source, chunk, 4 * wanted)
        finally:
            numba.set_num_threads(previous)
    else:
        bad = kernels["_evaluate_serial"](xs, ys, zs, params, intensity, source, chunk)
    if bad >= 0:
        _raise_at_light(light, int(bad))
    return intensity, source


# ------------------------------------------------------------------------------------------- the registry's interface

def from_angles(light, h, v):
    intensity, source = angle_intensity(light, h, v)
    return intensity, source, None


def observers_reference(light, xs, ys, zs):
    intensity, source = observer_intensity_numpy(light, xs, ys, zs)
    return intensity, source, None


def observers_fast(light, xs, ys, zs, *, chunk: int = DEFAULT_CHUNK, threads: int | None = None,
                   out_intensity=None, out_source=None):
    intensity, source = observer_intensity(light, xs, ys, zs, chunk=chunk, threads=threads,
                                           out_intensity=out_intensity, out_source=out_source)
    return intensity, source, None
