"""DRM 4.1 class names: which ones sedris-light models, which it looks through, and near-miss suggestions."""
from __future__ import annotations

from functools import lru_cache
from importlib import resources

#: The classes of SPEC 3, in the order the spec lists them. The two concrete Location_3D classes are read as
#: Location_3D, each only in a transmittal of its SRF.
MODELLED = (
    "Point", "Location_3D", "LSR_3D_Location", "CC_3D_Location", "Light_Rendering_Properties",
    "Pyramid_Directional_Light", "Lobe_Data", "Reference_Vector", "Colour_Index", "Inline_Colour",
    "Primitive_Colour", "Ambient_Colour", "Diffuse_Colour", "Emissive_Colour", "Specular_Colour",
    "Colour_Table_Group", "Colour_Table",
)
LOCATION_CLASSES = ("Location_3D", "LSR_3D_Location", "CC_3D_Location")
LOCATION_SRF = {"LSR_3D_Location": "LOCAL_SPACE_RECTANGULAR_3D", "CC_3D_Location": "GEOCENTRIC_3D"}
#: Directional behaviours that skipping would turn into a wrong light (SPEC 3): errors, not warnings.
NOT_SUPPORTED = ("Cone_Directional_Light", "Blend_Directional_Light")
DIRECTIONAL = ("Pyramid_Directional_Light",) + NOT_SUPPORTED


@lru_cache(maxsize=1)
def drm_class_names() -> frozenset[str]:
    """All DRM 4.1 class names, from the packaged copy of drm-classes.txt."""
    text = resources.files("sedris_light").joinpath("data/drm-classes.txt").read_text(encoding="utf-8")
    names = set()
    for line in text.splitlines():
        line = line.strip()
        if line and not line.startswith("#"):
            names.add(line.split()[0])
    return frozenset(names)


@lru_cache(maxsize=1)
def not_modelled_names() -> tuple[str, ...]:
    """DRM class names that sedris-light passes over (sorted, for the schemas)."""
    return tuple(sorted(drm_class_names() - set(MODELLED)))


def classify(name: str) -> str:
    """``modelled``, ``not-supported``, ``not-modelled`` (a DRM name) or ``unknown``."""
    if name in _MODELLED_SET:
        return "modelled"
    if name in NOT_SUPPORTED:
        return "not-supported"
    if name in drm_class_names():
        return "not-modelled"
    return "unknown"


_MODELLED_SET = frozenset(MODELLED)


def suggest(name: str) -> str | None:
    """The modelled class within two edits of ``name`` (case-insensitively), the nearest first; else None."""
    best: tuple[int, str] | None = None
    lowered = name.lower()
    for candidate in MODELLED:
        distance = _edit_distance(lowered, candidate.lower(), limit=2)
        if distance <= 2 and (best is None or distance < best[0]):
            best = (distance, candidate)
    return best[1] if best else None


def _edit_distance(a: str, b: str, limit: int) -> int:
    """Levenshtein distance, giving up (returning limit + 1) once it must exceed ``limit``."""
    if abs(len(a) - len(b)) > limit:
        return limit + 1
    previous = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        current = [i]
        for j, cb in enumerate(b, 1):
            current.append(min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (ca != cb)))
        if min(current) > limit:
            return limit + 1
        previous = current
    return previous[-1]
