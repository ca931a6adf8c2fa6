"""The shared numerical core of evaluation: the light's frame, the frame components and plane angles of samples,
and the colour source codes. Pure functions over float64 numpy arrays.

The rule of each light class is a module of :mod:`sedris_light.behaviours` (the pyramid's with its fused kernel in
:mod:`sedris_light.behaviours.pyramid`); they all take their frame and components from here.

* Two frames (r, u, f) of a light, in that order: :func:`exact_frame`, correctly rounded (evaluation: see there
  for why that matters), and :func:`fast_frame`, plain binary64 (placement of USD prims, where a few ulps do not
  matter and speed does).
* :func:`frame_components` and :func:`plane_angles` give (x, y, z) and (h, v) for observer positions, with
  double-double components near the poles of the angles (see POLE_ZONE).
* :func:`check_angle_pairs` validates plane-angle pairs given directly.
* :class:`KernelSet` compiles a module's numba kernels on first use, together with the shared kernels here.

Colour sources are small integer codes: :data:`SOURCE_NONE` (0), :data:`SOURCE_PRIMARY` (1),
:data:`SOURCE_SECONDARY` (2), :data:`SOURCE_BLEND` (3); :data:`SOURCE_NAMES` maps them to their names.

Accuracy: the frame is correctly rounded and w = P - L is formed before rotating, so each frame component carries
an absolute error of a few ulps of |w|, and each angle a few 1e-16 rad, except near the poles of the angles (the u
axis, where h = atan2(x, z) has both arguments small, and the r axis for v): there the components are formed again
in double-double arithmetic. The tests check this against a 50-digit evaluation (tests/mp_reference.py).
"""
from __future__ import annotations

import decimal
import functools
import math
import types
from typing import Sequence

import numpy as np

from .errors import EvaluationError
from .lights import Light

SOURCE_NONE = 0
SOURCE_PRIMARY = 1
SOURCE_SECONDARY = 2
SOURCE_BLEND = 3          # a Blend_Directional_Light's blend section: a mix of primary and secondary
SOURCE_NAMES = ("none", "primary", "secondary", "blend")

HALF_PI = math.pi / 2     # fl(pi/2), the value atan2 returns for a direction in the plane z = 0
PI = math.pi              # fl(pi), below pi: so is every valid half-width
_HALF_PI, _PI = HALF_PI, PI

#: numba's options for every kernel: fastmath off (IEEE comparisons, NaN, -0.0, no FMA), cached on disk.
JIT_OPTIONS = dict(cache=True, nogil=True, fastmath=False)


class KernelSet:
    """The numba kernels of one module, compiled on first use (importing numba and compiling at import time would
    cost every command a second).

    The kernels are plain Python functions in their module, registered with the set as a decorator. On first use
    the set compiles a copy of each whose globals are a separate namespace holding the compiled kernels (its own,
    and those of the sets it ``uses``), so that compiled callers call compiled callees while the module's own names
    stay plain Python (numpy code calls some of them on arrays).
    """

    def __init__(self, module_globals: dict, *, parallel: Sequence[str] = (), inlined: Sequence[str] = (),
                 uses: Sequence["KernelSet"] = ()):
        self.names: list[str] = []
        self._globals = module_globals
        self._parallel = frozenset(parallel)
        self._inlined = frozenset(inlined)
        self._uses = tuple(uses)
        self._jit: dict | None = None

    def __call__(self, fn):
        self.names.append(fn.__name__)
        return fn

    def compiled(self) -> dict:
        """The compiled kernels by name (this set's and those it uses), compiled or loaded from numba's cache."""
        if self._jit is None:
            import numba
            namespace = dict(self._globals)
            namespace["prange"] = numba.prange
            for other in self._uses:
                shared = other.compiled()
                namespace.update({name: shared[name] for name in other.names})
            for name in self.names:
                fn = self._globals[name]
                copy = types.FunctionType(fn.__code__, namespace, fn.__name__, fn.__defaults__, fn.__closure__)
                copy.__qualname__, copy.__module__, copy.__doc__ = fn.__qualname__, fn.__module__, fn.__doc__
                options = dict(JIT_OPTIONS)
                if name in self._parallel:
                    options["parallel"] = True
                elif name in self._inlined:
                    options["inline"] = "always"
                namespace[name] = numba.njit(**options)(copy)
            self._jit = namespace
        return self._jit


#: The kernels shared by every lobe's kernel: double-double components near the poles.
SHARED_KERNELS = KernelSet(globals(), inlined=("_near_pole", "_two_sum", "_two_product", "_accurate_dot"))
_kernel = SHARED_KERNELS


# ------------------------------------------------------------------------------------------------------- the frames

def exact_frame(direction: Sequence[float], vertical_axis: Sequence[float]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The light's frame (r, u, f), each a float64 array of 3, every component correctly rounded: the frame of
    evaluation.

    f = direction/|direction|, r = normalise(f x vertical_axis), u = r x f. Computed in 60-digit decimal arithmetic
    from the binary64 inputs and rounded once at the end: in binary64, f x V loses digits to cancellation as V nears
    f (relative error eps/sin(angle)), and r, u would be neither unit nor orthogonal to the last ulps. Costs about
    50 microseconds per light (cached).

    Raises :class:`EvaluationError` when no frame exists (a zero direction, or the two vectors exactly parallel).
    """
    high, _ = _frame_parts(tuple(map(float, direction)), tuple(map(float, vertical_axis)))
    return np.array(high[0:3]), np.array(high[3:6]), np.array(high[6:9])


def fast_frame(direction: Sequence[float], vertical_axis: Sequence[float]) -> tuple[tuple, tuple, tuple]:
    """The light's frame (r, u, f) in plain binary64 arithmetic, a few ulps from :func:`exact_frame`: the frame of
    USD placement, where millions of lights are placed and the orientation is stored in float32 anyway. The
    vectors must not be parallel (validation refuses such lobes)."""
    f = _normalise(direction)
    r = _normalise(_cross_f(f, vertical_axis))
    u = _cross_f(r, f)
    return r, u, f


def _normalise(v: Sequence[float]) -> tuple[float, float, float]:
    length = math.hypot(v[0], v[1], v[2])
    return (v[0] / length, v[1] / length, v[2] / length)


def _cross_f(a: Sequence[float], b: Sequence[float]) -> tuple[float, float, float]:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


@functools.lru_cache(maxsize=1024)
def _frame_parts(direction: tuple, vertical_axis: tuple) -> tuple[tuple, tuple]:
    """(high, low): r, u, f as nine correctly rounded doubles, and the nine rounding errors (frame = high + low)."""
    with decimal.localcontext() as ctx:
        ctx.prec = 60
        d = [decimal.Decimal(c) for c in direction]
        vert = [decimal.Decimal(c) for c in vertical_axis]
        if not all(c.is_finite() for c in d + vert):
            raise EvaluationError("the light direction and vertical axis must be finite")
        d_norm = sum(c * c for c in d).sqrt()
        if d_norm == 0:
            raise EvaluationError("the light direction is the zero vector: the light has no frame")
        # r is along d x V whatever |d| is, so use the inputs as they are and normalise once.
        right = _cross(d, vert)
        right_norm = sum(c * c for c in right).sqrt()
        if right_norm == 0:
            raise EvaluationError("the light direction and vertical axis are parallel: the light has no frame")
        up = _cross(right, d)              # (d x V) x d, of length |d x V| * |d| since the two are orthogonal
        up_norm = right_norm * d_norm
        exact = [c / right_norm for c in right] + [c / up_norm for c in up] + [c / d_norm for c in d]
        high = tuple(float(c) for c in exact)
        low = tuple(float(c - decimal.Decimal(h)) for c, h in zip(exact, high))
    return high, low


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


# ------------------------------------------------------------------------------------------------ input handling

def _as_xyz(x, y=None, z=None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Observer positions as three float64 arrays: given as x, y, z arrays or as one N x 3 array."""
    if y is None and z is None:
        positions = np.asarray(x, dtype=np.float64)
        if positions.ndim != 2 or positions.shape[1] != 3:
            raise EvaluationError(f"observer positions must be an N x 3 array, not of shape {positions.shape}")
        return positions[:, 0], positions[:, 1], positions[:, 2]
    if y is None or z is None:
        raise EvaluationError("give observer positions as x, y and z arrays, or as one N x 3 array")
    xs, ys, zs = (np.asarray(c, dtype=np.float64) for c in (x, y, z))
    if xs.ndim != 1 or xs.shape != ys.shape or xs.shape != zs.shape:
        raise EvaluationError(f"x, y and z must be 1-D arrays of one length, not of shapes "
                              f"{xs.shape}, {ys.shape}, {zs.shape}")
    return xs, ys, zs


def _raise_at_light(light: Light, index: int) -> None:
    raise EvaluationError(f"observer sample {index} (counting from 0) is at the light's position "
                          f"{tuple(light.position)}: it sees the light from no direction", sample_index=index)


def _first_at_light(light: Light, xs, ys, zs) -> int:
    lx, ly, lz = light.position
    hits = np.flatnonzero((xs == lx) & (ys == ly) & (zs == lz))
    return int(hits[0]) if hits.size else -1



def range_squared(light: Light) -> float:
    # +inf disables the test without a branch in the kernel: no squared distance exceeds it.
    rng = light.light_extinguishing_range
    return rng * rng if rng > 0 else math.inf


_range_squared = range_squared


# ------------------------------------------------------------------------------------------- frame and angles

def frame_components(light: Light, x, y=None, z=None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(x, y, z) of docs/EVALUATION.md for observer positions: w = P - L on r, u and f, a -0.0 made +0.0.

    For an omnidirectional light (no lobe) there is no frame: raises :class:`EvaluationError`.
    """
    if light.lobe is None:
        raise EvaluationError(f"light {light.source_id} is omnidirectional: it has no frame")
    xs, ys, zs = _as_xyz(x, y, z)
    return _components(light, xs, ys, zs)


def _frame_of(light: Light) -> tuple[tuple, tuple]:
    return _frame_parts(tuple(map(float, light.lobe.light_direction)), tuple(map(float, light.lobe.vertical_axis)))


def _components(light: Light, xs, ys, zs):
    high, low = _frame_of(light)
    lx, ly, lz = light.position
    dx, dy, dz = xs - lx, ys - ly, zs - lz
    # The sums in this order are the kernel's, so both round alike; "+ 0.0" turns -0.0 into +0.0 (docs/EVALUATION.md), which
    # keeps atan2(0, -0.0) = pi away from a sample in the plane.
    fx = dx * high[0] + dy * high[1] + dz * high[2] + 0.0
    fy = dx * high[3] + dy * high[4] + dz * high[5] + 0.0
    fz = dx * high[6] + dy * high[7] + dz * high[8] + 0.0
    near = _near_pole(fx, fy, fz)
    if near.any():
        fx[near], fy[near], fz[near] = _accurate_components(xs[near], ys[near], zs[near], lx, ly, lz, high + low, 0, 9)
    return fx, fy, fz


def plane_angles(light: Light, x, y=None, z=None) -> tuple[np.ndarray, np.ndarray]:
    """Plane angles h = atan2(x, z), v = atan2(y, z) of observer positions, radians in [-pi, pi].

    NaN for an omnidirectional light, which has no frame (docs/EVALUATION.md: its h and v are null). Raises
    :class:`EvaluationError` for an observer at the light's position.
    """
    xs, ys, zs = _as_xyz(x, y, z)
    bad = _first_at_light(light, xs, ys, zs)
    if bad >= 0:
        _raise_at_light(light, bad)
    if light.lobe is None:
        return np.full(xs.shape, np.nan), np.full(xs.shape, np.nan)
    fx, fy, fz = frame_components(light, xs, ys, zs)
    return np.arctan2(fx, fz), np.arctan2(fy, fz)


# ------------------------------------------------------------------------ accurate components near the poles

#: A sample is near a pole of the plane angles when it is within about this angle (radians) of the u axis (where
#: x = z = 0 and h = atan2(x, z) is undefined) or of the r axis (v undefined). Rounding leaves x, y, z a few ulps
#: of |w| off, which moves an angle by a few ulps, except near a pole, where that error is large against x and z:
#: there h would lose digits (about eps/distance-to-pole rad). Such samples get their components again in
#: double-double arithmetic, from the frame's rounding errors too, to about one ulp of each component.
#: (Coordinates must stay below about 1e290 for Dekker's splitting; docs/FORMAT.md's are metres.)
POLE_ZONE = 0.1


@_kernel
def _near_pole(x, y, z):
    ax, ay, az = abs(x), abs(y), abs(z)
    return (ax + az < POLE_ZONE * ay) | (ay + az < POLE_ZONE * ax)


@_kernel
def _two_sum(a, b):
    # Knuth: s + e == a + b exactly.
    s = a + b
    t = s - a
    return s, (a - (s - t)) + (b - t)


@_kernel
def _two_product(a, b):
    # Dekker: p + e == a * b exactly, by splitting each factor into two 26-bit halves (no FMA needed).
    p = a * b
    c = 134217729.0 * a
    a_high = c - (c - a)
    a_low = a - a_high
    c = 134217729.0 * b
    b_high = c - (c - b)
    b_low = b - b_high
    return p, ((a_high * b_high - p) + a_high * b_low + a_low * b_high) + a_low * b_low


@_kernel
def _accurate_dot(wx, ex, wy, ey, wz, ez, hx, lx, hy, ly, hz, lz):
    """(w + e) . (h + l) to about an ulp of the result: the products of the high parts exactly, the rest as tails."""
    p0, e0 = _two_product(wx, hx)
    p1, e1 = _two_product(wy, hy)
    p2, e2 = _two_product(wz, hz)
    s, t0 = _two_sum(p0, p1)
    s, t1 = _two_sum(s, p2)
    tail = (t0 + t1) + (e0 + e1 + e2) + (wx * lx + wy * ly + wz * lz) + (ex * hx + ey * hy + ez * hz)
    return s + tail


@_kernel
def _accurate_components(px, py, pz, lx, ly, lz, frame, high_at, low_at):
    """x, y, z of P - L on the exact frame, each to about an ulp of itself; -0.0 made +0.0.

    ``frame[high_at:high_at + 9]`` holds r, u, f rounded and ``frame[low_at:low_at + 9]`` their rounding errors.
    """
    wx, ex = _two_sum(px, -lx)
    wy, ey = _two_sum(py, -ly)
    wz, ez = _two_sum(pz, -lz)
    h, lo = high_at, low_at
    x = _accurate_dot(wx, ex, wy, ey, wz, ez, frame[h], frame[lo], frame[h + 1], frame[lo + 1], frame[h + 2],
                      frame[lo + 2])
    y = _accurate_dot(wx, ex, wy, ey, wz, ez, frame[h + 3], frame[lo + 3], frame[h + 4], frame[lo + 4], frame[h + 5],
                      frame[lo + 5])
    z = _accurate_dot(wx, ex, wy, ey, wz, ez, frame[h + 6], frame[lo + 6], frame[h + 7], frame[lo + 7], frame[h + 8],
                      frame[lo + 8])
    return x + 0.0, y + 0.0, z + 0.0


# --------------------------------------------------------------------------------------- angle pairs (h, v)

def check_angle_pairs(h, v) -> np.ndarray:
    """Validate plane-angle pairs per docs/EVALUATION.md; return the mask of pairs that lie behind the light's plane.

    Each angle must be within [-pi, pi] (fl(pi), the double nearest pi, included). Both |h|, |v| < pi/2 is in front;
    both > pi/2 is behind; a pair with an angle of exactly +-fl(pi/2) lies in the plane z = 0 (the limit of a
    direction whose z goes to 0 with the other angle's tangent fixed), so the other angle may be anything in range.
    Any other pair (one angle in front, the other behind) is no direction: :class:`EvaluationError` naming the first
    such pair's index.
    """
    h = np.asarray(h, dtype=np.float64)
    v = np.asarray(v, dtype=np.float64)
    if h.shape != v.shape or h.ndim != 1:
        raise EvaluationError(f"h and v must be 1-D arrays of one length, not of shapes {h.shape}, {v.shape}")
    ah, av = np.abs(h), np.abs(v)
    in_range = (ah <= _PI) & (av <= _PI)          # NaN fails both comparisons
    if not in_range.all():
        k = int(np.flatnonzero(~in_range)[0])
        raise EvaluationError(f"angle sample {k} (counting from 0) ({float(h[k])!r}, {float(v[k])!r}) is outside [-pi, pi]", sample_index=k)
    in_plane = (ah == _HALF_PI) | (av == _HALF_PI)
    front = (ah < _HALF_PI) & (av < _HALF_PI)
    behind = (ah > _HALF_PI) & (av > _HALF_PI)
    ok = front | behind | in_plane
    if not ok.all():
        k = int(np.flatnonzero(~ok)[0])
        raise EvaluationError(f"angle sample {k} (counting from 0) ({float(h[k])!r}, {float(v[k])!r}) is no direction: one angle "
                              f"is in front of the light's plane (|angle| < pi/2), the other behind it (> pi/2)", sample_index=k)
    return behind
