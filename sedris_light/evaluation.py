"""Evaluate one light at samples: observer positions or plane angles, optionally at a time.

The rule of each light class is its module in :mod:`sedris_light.behaviours`; this module picks the module, the
fast or the plain path, and applies the time behaviours (:mod:`sedris_light.behaviours.timing`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import numerics
from .behaviours import rule_for, timing
from .errors import EvaluationError
from .lights import Light, Vec3

#: Fewer observer samples than this are evaluated by the plain-numpy path: importing numba and loading its compiled
#: kernel costs a second or two per process, more than numpy spends on tens of thousands of samples. Both paths give
#: the same answers (the tests hold them to each other; they may differ in the last ulp of an intensity).
COMPILED_MIN_SAMPLES = 50_000


@dataclass(frozen=True)
class Samples:
    """What one light shows at each sample: arrays of one length, plus the light's colours for the RGB lookups.

    ``h``, ``v``: radians (NaN where there is no angle: an omnidirectional light's observer samples);
    ``intensity``: float64; ``source``: uint8 codes of :mod:`sedris_light.numerics` (0 none, 1 primary,
    2 secondary, 3 blend); ``weight``: the primary's weight (NaN where nothing is seen); ``t``: the time in seconds
    the samples were taken at, or None.
    """
    h: np.ndarray
    v: np.ndarray
    intensity: np.ndarray
    source: np.ndarray
    primary_rgb: Vec3
    secondary_rgb: Vec3 | None
    weight: np.ndarray | None = None
    t: float | None = None
    primary_full: float = 1.0
    secondary_full: float | None = None

    def __len__(self) -> int:
        return int(self.intensity.shape[0])

    @property
    def visible(self) -> np.ndarray:
        """True where the sample shows a colour (``visible`` iff the colour is not none)."""
        return self.source != numerics.SOURCE_NONE

    @property
    def primary_weight(self) -> np.ndarray:
        """1 where primary, 0 where secondary, the blend weight in a blend, NaN where nothing is seen."""
        if self.weight is not None:
            return self.weight
        return _default_weight(self.source)

    def colour(self, k: int) -> str:
        """``"primary"``, ``"secondary"``, ``"blend"`` or ``"none"`` for sample k."""
        return numerics.SOURCE_NAMES[int(self.source[k])]

    def rgb(self, k: int) -> Vec3 | None:
        """The RGB of sample k's colour before any intensity, or None when it shows no colour. For a blend, the
        colour that multiplied by the intensity gives w·I_P·c_P + (1 − w)·I_S·c_S."""
        code = int(self.source[k])
        if code == numerics.SOURCE_BLEND:
            return blend_rgb(float(self.primary_weight[k]), float(self.intensity[k]), self.primary_rgb,
                             self.primary_full, self.secondary_rgb or self.primary_rgb,
                             self.secondary_full if self.secondary_full is not None else self.primary_full)
        return (None, self.primary_rgb, self.secondary_rgb)[code]


def blend_rgb(w: float, intensity: float, c_p: Vec3, i_p: float, c_s: Vec3, i_s: float) -> Vec3:
    if intensity == 0.0:
        return tuple(w * p + (1.0 - w) * s for p, s in zip(c_p, c_s))
    return tuple((w * i_p * p + (1.0 - w) * i_s * s) / intensity for p, s in zip(c_p, c_s))


def _default_weight(source: np.ndarray) -> np.ndarray:
    return np.where(source == numerics.SOURCE_PRIMARY, 1.0,
                    np.where(source == numerics.SOURCE_SECONDARY, 0.0, math.nan))


def evaluate_light(light: Light, *, positions=None, angles=None, t: float | None = None) -> Samples:
    """Evaluate one light at observer positions (N x 3) or at plane-angle pairs (N x 2): give exactly one. With
    ``t`` (seconds), the light as its time behaviours make it at that time.

    Raises :class:`EvaluationError` for a sample with no answer (an observer at the light, a non-finite coordinate,
    an angle pair that is no direction), naming the sample (``sample_index``, counting from 0).
    """
    if (positions is None) == (angles is None):
        raise EvaluationError("give either observer positions or plane-angle pairs")
    if t is not None:
        if not math.isfinite(t):
            raise EvaluationError(f"the time {t!r} is not a finite number of seconds")
        steady, light = light, timing.light_at(light, t)
    rule = rule_for(light.directional_class)
    if positions is not None:
        points = _as_matrix(positions, 3, "observer positions")
        if t is not None and light.moving is not None:
            # Offsets from the moving light taken in double-double, the light placed at the origin.
            light, xs, ys, zs = timing.relative_observers(steady, t, points)
        else:
            xs, ys, zs = (np.ascontiguousarray(points[:, i]) for i in range(3))
        if light.directional_class == "Infinite_Light":
            # It lights every point alike and has no position to stand at (the Location is its vector's).
            h, v = np.full(len(points), np.nan), np.full(len(points), np.nan)
        else:
            h, v = numerics.plane_angles(light, xs, ys, zs)
        if len(points) >= COMPILED_MIN_SAMPLES:
            intensity, source, weight = rule.observers_fast(light, xs, ys, zs)
        else:
            intensity, source, weight = rule.observers_reference(light, xs, ys, zs)
    else:
        pairs = _as_matrix(angles, 2, "plane-angle pairs")
        h, v = pairs[:, 0].copy(), pairs[:, 1].copy()
        intensity, source, weight = rule.from_angles(light, h, v)
    if t is not None and not timing.is_on(light, t):
        intensity = np.zeros_like(intensity)
        source = np.zeros_like(source)
        weight = None
    secondary = light.secondary
    return Samples(h=h, v=v, intensity=intensity, source=source, primary_rgb=light.primary.rgb,
                   secondary_rgb=secondary.rgb if secondary is not None else None, weight=weight, t=t,
                   primary_full=light.primary.full_intensity,
                   secondary_full=secondary.full_intensity if secondary is not None else None)


def _as_matrix(values, columns: int, what: str) -> np.ndarray:
    matrix = np.asarray(values, dtype=np.float64)
    if matrix.ndim == 1 and matrix.size == 0:
        matrix = matrix.reshape(0, columns)
    if matrix.ndim != 2 or matrix.shape[1] != columns:
        raise EvaluationError(f"{what} must be an N x {columns} array, not of shape {matrix.shape}")
    finite = np.isfinite(matrix).all(axis=1)
    if not finite.all():
        k = int(np.flatnonzero(~finite)[0])
        raise EvaluationError(f"sample {k} (counting from 0) has a value that is not a finite number", sample_index=k)
    return matrix
