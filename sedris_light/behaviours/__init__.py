"""Evaluation by class: one module per light class, registered by the class name it evaluates.

Each module has the same three functions, so that the evaluator, the plot and the IES writer call one rule:

* ``from_angles(light, h, v)``: plane-angle pairs given directly (no distance, no range);
* ``observers_reference(light, xs, ys, zs)``: observer positions, the rule written literally in numpy (atan2 of
  every sample) — the cross-check of the tests and the "plain numpy" method of the benchmarks;
* ``observers_fast(light, xs, ys, zs, *, chunk=..., threads=None)``: the same by a fused compiled kernel.

Each returns ``(intensity float64[n], colour source uint8[n], primary_weight float64[n] or None)``, the colour
source codes of :mod:`sedris_light.numerics`; a weight of None means "1 where primary, 0 where secondary, NaN where
nothing is seen" (only a Blend_Directional_Light mixes its colours).
"""
from __future__ import annotations

from types import ModuleType

from . import blend, cone, omnidirectional, pyramid, sources

_RULES: dict[str, ModuleType] = {
    "Light_Rendering_Properties": omnidirectional,
    "Pyramid_Directional_Light": pyramid,
    "Cone_Directional_Light": cone,
    "Blend_Directional_Light": blend,
    "Infinite_Light": sources,
    "Positional_Light": sources,
    "Spot_Light": sources,
}


def rule_for(class_name: str) -> ModuleType:
    """The evaluation module of a light class (KeyError for a class without one: a bug)."""
    return _RULES[class_name]


def registered() -> tuple[str, ...]:
    return tuple(_RULES)
