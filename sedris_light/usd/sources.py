"""Light sources (Infinite_Light, Positional_Light, Spot_Light) as UsdLux prims: pure functions over Sdf.

The writer calls these for a light record whose ``source`` is set; the reader calls :func:`source_from_attributes`.

Mapping:

- Infinite_Light → ``DistantLight`` with ``inputs:angle`` 0 (the DRM's sun is a direction, not a disc); its local
  −Z is the LIGHT_DIRECTION. A DistantLight's roll about its direction shows nothing, but the orientation must still
  be one rotation: its local +Y is the world's +Z made orthogonal to the direction (the stage is Z-up, so the
  light's "up" is the scene's), or the world's +Y when the direction is within about 2.6° of vertical (|f_z| >
  0.999), where Z would leave the roll ill-conditioned. ``xformOp:translate`` is the Location of its vector (a
  DistantLight ignores it; it keeps the file's value for import).
- Positional_Light → ``SphereLight`` with ``inputs:radius`` 0 and ``treatAsPoint`` (a point emitter); identity
  orientation.
- Spot_Light → ``SphereLight`` (the same) with ``ShapingAPI``: local −Z the LIGHT_DIRECTION and local +Y the lobe's
  vertical axis made orthogonal to it (as for every light), ``inputs:shaping:cone:angle`` = max(a, b) in degrees
  with a, b the half-widths (exact for a circular cone: the elliptical cone's wider half-width; 0 for an empty lobe,
  a width of 0), ``inputs:shaping:cone:softness`` 0 (the DRM's drop-off is linear in the plane angles, which
  ShapingAPI cannot express; the exact rates travel in ``sedris:spot:*``).
- Every source: ``inputs:color`` the diffuse RGB, ``inputs:intensity`` 1 (the factor at unit attenuation), and the
  custom ``sedris:`` attributes of :data:`SOURCE_ATTRIBUTES`. UsdLux has no attenuation or radius of influence:
  those too are only in ``sedris:``.

Attributes come as :data:`Attribute` tuples (name, Sdf value type, value, variability), split into the UsdLux ones
(:func:`lux_attributes`, not custom), the placement (:func:`placement_attributes`) and the ``sedris:`` ones
(:func:`sedris_attributes`, custom), so that a writer that shares values between prims can table them;
:func:`author_source` authors one whole prim.
"""
from __future__ import annotations

import math
from typing import Any, Callable, Sequence

from pxr import Sdf, Vt

from ..lights import Light
from . import placement
from .errors import UsdImportError
from .schema import LIGHT_API, SOURCE_ATTRIBUTES  # noqa: F401  (the table lives with the others)
from .values import quatd, vec3d

INFINITE, POSITIONAL, SPOT = "Infinite_Light", "Positional_Light", "Spot_Light"
SOURCE_CLASSES = (INFINITE, POSITIONAL, SPOT)

#: (name, Sdf value type, value, variability)
Attribute = tuple[str, Sdf.ValueTypeName, Any, Sdf.Variability]

_T = Sdf.ValueTypeNames
_VARYING = Sdf.VariabilityVarying
_UNIFORM = Sdf.VariabilityUniform
_TRANSLATE = "xformOp:translate"
_ORIENT = "xformOp:orient"

#: Above this |f_z| an Infinite_Light's orientation takes the world's +Y, not +Z, as its vertical axis.
_NEAR_VERTICAL = 0.999

_BOOLEANS = (("apply_to_children", "sedris:source:applyToChildren"),
             ("override_positional_lights", "sedris:source:overridePositionalLights"),
             ("override_infinite_lights", "sedris:source:overrideInfiniteLights"))
_COLOURS = (("Ambient_Colour", "ambient", "sedris:source:ambient"),
            ("Diffuse_Colour", "diffuse", "sedris:source:diffuse"),
            ("Specular_Colour", "specular", "sedris:source:specular"))



def is_source(light: Light) -> bool:
    return light.source is not None and light.directional_class in SOURCE_CLASSES


def prim_type(light: Light) -> str:
    """``DistantLight`` for an Infinite_Light, else ``SphereLight``."""
    _check(light)
    return "DistantLight" if light.directional_class == INFINITE else "SphereLight"


def api_schemas(light: Light) -> list[str]:
    """The applied API schemas, in order: ShapingAPI for a Spot_Light, and the sedris light schema."""
    _check(light)
    return ["ShapingAPI", LIGHT_API] if light.directional_class == SPOT else [LIGHT_API]


def infinite_vertical_axis(direction: Sequence[float]) -> tuple[float, float, float]:
    """The vertical axis an Infinite_Light's orientation is built with: world +Z, or +Y near the vertical."""
    length = math.hypot(direction[0], direction[1], direction[2])
    return (0.0, 1.0, 0.0) if abs(direction[2] / length) > _NEAR_VERTICAL else (0.0, 0.0, 1.0)


def orientation(light: Light) -> placement.Quat:
    """The quaternion (w, x, y, z) of ``xformOp:orient``: local −Z onto the light's direction (identity for a
    Positional_Light)."""
    _check(light)
    if light.directional_class == INFINITE:
        direction = light.source.direction
        return placement.orientation_quaternion(direction, infinite_vertical_axis(direction))
    if light.directional_class == SPOT:
        return placement.orientation_quaternion(light.lobe.light_direction, light.lobe.vertical_axis)
    return placement.IDENTITY_QUATERNION


def spot_cone_angle_degrees(horizontal_width: float, vertical_width: float) -> float:
    """``inputs:shaping:cone:angle`` of a Spot_Light: the larger half-width in degrees (0 for an empty lobe)."""
    if horizontal_width <= 0.0 or vertical_width <= 0.0:
        return 0.0
    return min(math.degrees(max(horizontal_width, vertical_width) / 2), 180.0)


def lux_attributes(light: Light) -> list[Attribute]:
    """The UsdLux inputs (not custom): colour, intensity, and the type's own (angle; radius and treatAsPoint;
    the ShapingAPI cone)."""
    _check(light)
    attributes: list[Attribute] = [
        ("inputs:color", _T.Color3f, tuple(light.source.diffuse), _VARYING),
        ("inputs:intensity", _T.Float, 1.0, _VARYING),
    ]
    if light.directional_class == INFINITE:
        attributes.append(("inputs:angle", _T.Float, 0.0, _VARYING))
        return attributes
    attributes += [("inputs:radius", _T.Float, 0.0, _VARYING), ("treatAsPoint", _T.Bool, True, _VARYING)]
    if light.directional_class == SPOT:
        lobe = light.lobe
        attributes += [
            ("inputs:shaping:cone:angle", _T.Float, spot_cone_angle_degrees(lobe.horizontal_width,
                                                                           lobe.vertical_width), _VARYING),
            ("inputs:shaping:cone:softness", _T.Float, 0.0, _VARYING),
        ]
    return attributes


def placement_attributes(light: Light, translate: Sequence[float]) -> list[Attribute]:
    """``xformOp:translate`` (double3; the writer passes the position relative to its group's origin),
    ``xformOp:orient`` (quatd) and ``xformOpOrder``."""
    w, x, y, z = orientation(light)
    return [
        (_TRANSLATE, _T.Double3, vec3d(translate), _VARYING),
        (_ORIENT, _T.Quatd, quatd((w, x, y, z)), _VARYING),
        ("xformOpOrder", _T.TokenArray, Vt.TokenArray([_TRANSLATE, _ORIENT]), _UNIFORM),
    ]


def sedris_attributes(light: Light) -> list[Attribute]:
    """The custom ``sedris:`` attributes: class, sourceId, the three colours, the four booleans, and by class the
    direction (Infinite), radius and attenuation (Positional, Spot), drop-off rates and lobe (Spot)."""
    _check(light)
    source = light.source
    attributes: list[Attribute] = [
        ("sedris:class", _T.Token, light.directional_class, _VARYING),
        ("sedris:sourceId", _T.String, light.source_id, _VARYING),
    ]
    for _, member, name in _COLOURS:
        attributes.append((name, _T.Color3d, tuple(getattr(source, member)), _VARYING))
    for member, name in _BOOLEANS:
        attributes.append((name, _T.Bool, bool(getattr(source, member)), _VARYING))
    attributes.append(("sedris:source:activeLightValue", _T.Bool, bool(light.active_light_value), _VARYING))
    if light.directional_class == INFINITE:
        attributes.append(("sedris:source:lightDirection", _T.Vector3d, tuple(source.read_direction), _VARYING))
        return attributes
    attributes += [
        ("sedris:source:radius", _T.Double, float(source.radius), _VARYING),
        ("sedris:source:attenuation", _T.Double3, tuple(float(f) for f in source.attenuation), _VARYING),
    ]
    if light.directional_class == SPOT:
        lobe = light.lobe
        attributes += [
            ("sedris:spot:horizontalDropOffRate", _T.Double, float(source.horizontal_drop_off_rate), _VARYING),
            ("sedris:spot:verticalDropOffRate", _T.Double, float(source.vertical_drop_off_rate), _VARYING),
            ("sedris:lobe:horizontalWidth", _T.Double, float(lobe.horizontal_width), _VARYING),
            ("sedris:lobe:verticalWidth", _T.Double, float(lobe.vertical_width), _VARYING),
            ("sedris:lobe:lightDirection", _T.Vector3d, _as_read(light, lobe.light_direction,
                                                                 lobe.read_light_direction), _VARYING),
            ("sedris:lobe:verticalAxis", _T.Vector3d, _as_read(light, lobe.vertical_axis,
                                                               lobe.read_vertical_axis), _VARYING),
        ]
    return attributes


def _as_read(light: Light, vector, read) -> tuple[float, float, float]:
    """A source's vector as its attributes hold it: normalised, in the transmittal's own SRF (a geographic one's
    ``vector`` is geocentric; its axes as read are the SRF's)."""
    if light.location_as_read is None:
        return tuple(vector)
    from ..model import unit_of
    return unit_of(read)


def author_source(parent: Sdf.PrimSpec, name: str, light: Light, translate: Sequence[float]) -> Sdf.PrimSpec:
    """Author one light source as a ``def`` prim ``name`` under ``parent``; returns its spec."""
    prim = Sdf.PrimSpec(parent, name, Sdf.SpecifierDef, prim_type(light))
    prim.SetInfo("apiSchemas", Sdf.TokenListOp.Create(prependedItems=api_schemas(light)))
    author_attributes(prim, lux_attributes(light) + placement_attributes(light, translate), custom=False)
    author_attributes(prim, sedris_attributes(light), custom=True)
    return prim


def author_attributes(prim: Sdf.PrimSpec, attributes: Sequence[Attribute], *, custom: bool) -> None:
    for name, type_name, value, variability in attributes:
        Sdf.AttributeSpec(prim, name, type_name, variability, custom).default = value


# ------------------------------------------------------------------------------------------------------- import

def source_from_attributes(get: Callable[[str], Any], position: Sequence[float] | None = None) -> dict[str, Any]:
    """The light source object (docs/FORMAT.md's JSON form: class, id, fields, components) from its prim's attributes.

    ``get(name)`` returns an attribute's value, or None when the prim has none. ``position`` is the source's
    position in the transmittal's SRF (the reader adds its group's origin); by default ``xformOp:translate``.
    Colours come back as RGB (their values as exported, so the source evaluates the same). Raises
    :class:`UsdImportError` when an attribute the class needs is missing.
    """
    def required(name: str):
        value = get(name)
        if value is None:
            raise UsdImportError(f"a light source has no {name}")
        return value

    cls = str(required("sedris:class"))
    if cls not in SOURCE_CLASSES:
        raise UsdImportError(f"sedris:class {cls!r} is not a light source ({', '.join(SOURCE_CLASSES)})")
    if position is None:
        position = required(_TRANSLATE)
    location = {"class": "Location_3D", "fields": {"coordinates": _floats(position)}}
    fields: dict[str, Any] = {member: bool(required(name)) for member, name in _BOOLEANS}
    fields["active_light_value"] = bool(required("sedris:source:activeLightValue"))
    colours = []
    for drm_class, _, name in _COLOURS:
        red, green, blue = _floats(required(name))
        colours.append({"class": drm_class, "fields": {"colour_model": "SE_COLRMOD_RGB", "red": red,
                                                       "green": green, "blue": blue}})
    if cls == INFINITE:
        components = [{"class": "Reference_Vector",
                       "fields": {"vector_type": "SE_REFVEC_LIGHT_DIRECTION",
                                  "unit_vector": _floats(required("sedris:source:lightDirection"))},
                       "components": [location]}]
    else:
        a, b, c = _floats(required("sedris:source:attenuation"))
        fields.update(radius=float(required("sedris:source:radius")), constant_attenuation_factor=a,
                      linear_attenuation_factor=b, quadratic_attenuation_factor=c)
        components = [location]
        if cls == SPOT:
            fields.update(horizontal_drop_off_rate=float(required("sedris:spot:horizontalDropOffRate")),
                          vertical_drop_off_rate=float(required("sedris:spot:verticalDropOffRate")))
            components.append({
                "class": "Lobe_Data",
                "fields": {"horizontal_width": float(required("sedris:lobe:horizontalWidth")),
                           "vertical_width": float(required("sedris:lobe:verticalWidth"))},
                "components": [
                    {"class": "Reference_Vector", "fields": {
                        "vector_type": "SE_REFVEC_LIGHT_DIRECTION",
                        "unit_vector": _floats(required("sedris:lobe:lightDirection"))}},
                    {"class": "Reference_Vector", "fields": {
                        "vector_type": "SE_REFVEC_VERTICAL_AXIS",
                        "unit_vector": _floats(required("sedris:lobe:verticalAxis"))}}]})
    obj: dict[str, Any] = {"class": cls}
    source_id = get("sedris:sourceId")
    if source_id is not None:
        obj["id"] = str(source_id)
    obj["fields"] = fields
    obj["components"] = components + colours
    return obj


def _floats(value) -> list[float]:
    return [float(value[0]), float(value[1]), float(value[2])]


def _check(light: Light) -> None:
    if not is_source(light):
        raise ValueError(f"light {light.source_id} is a {light.directional_class}, not a light source")
