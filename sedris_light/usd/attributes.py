"""What a light prim says: its prim type, its applied schemas and every attribute with its value, in one table.

This module knows nothing of how a stage is laid out. :func:`light_attributes` splits a light's values in three
parts, and the layouts of :mod:`sedris_light.usd.writer` only decide where each part goes:

- ``shared``: every value a light has in common with lights of the same kind (colours, intensities, lobe widths,
  the DRM fields, the ShapingAPI cone, the IES file, ``xformOpOrder``). With the prim type and the applied schemas
  it is what makes two lights the same type: the compact layout writes it once, on a class prim that the lights
  inherit;
- ``own``: what every light has to itself: ``xformOp:translate``, ``xformOp:orient``, ``sedris:sourceId`` and
  the two lobe vectors;
- ``typical``: values that are usually a type's but may be a light's: the evaluated samples. Samples at plane
  angles depend only on the shared part (so every light of a type has the same), samples at observer positions
  depend on the light's placement too. The compact layout puts the first light's value on the type and lets a
  light author its own only where it differs, so it is right either way without being told which.

The flat layout writes all three parts on every light. The writers compute them through an
:class:`AttributeMemo`: the lights of a database differ mostly in what their own part holds, so a light whose
other values are those of one seen before (bit for bit) gets that one's shared and typical parts and computes only
its own (two fifths of the time of the whole table). So a shared or typical row must not read what the memo's key
leaves out: ``_OWN_FIELDS`` and the lobe's and the source's vectors (a test compares the memo with the table).

To export another kind of light (a Cone or Blend lobe, a time behaviour, a light source), add a section to
:data:`SECTIONS`: a test of the light that says when the section applies, and its rows. A row is an
:class:`Attribute` (name, type, which part) and a function of ``(light, where)`` that gives its value as plain
Python (floats, tuples, strings, numpy arrays); the conversion to USD values is the attribute's. ``sedris:``
attributes take their type from the schema table in :mod:`sedris_light.usd.schema`, so the schema plugin and
what is written cannot drift apart.
"""
from __future__ import annotations

import dataclasses
import io
import marshal
import pickle
from dataclasses import dataclass
from typing import Any, Callable, Sequence

from pxr import Sdf, Vt

from ..lights import LIGHT_FIELD_INDEX, Light, Lobe, Source, light_fields
from . import photometry, placement
from . import sources as source_prims
from .errors import UsdExportError
from .frames import LocalFrame
from .schema import ATTRIBUTE_TYPES, COLOUR_SOURCES, LIGHT_API
from .values import double_array, quatd, vec3d, vec3f

SHARED, OWN, TYPICAL = 0, 1, 2


#: How a plain Python value becomes what ``Sdf.AttributeSpec.default`` takes, per value type. Converting
#: explicitly is exact (the same rounding as USD's own conversion, with zeros unsigned: :mod:`.values`) and several
#: times faster than letting the bindings match a tuple against every overload. Types not listed take the Python value as it is.
_TO_USD: dict[str, Callable[[Any], Any]] = {
    "double3": vec3d, "vector3d": vec3d, "color3d": vec3d, "color3f": vec3f,
    "quatd": quatd, "asset": Sdf.AssetPath, "token[]": Vt.TokenArray, "double[]": double_array,
}


@dataclass(frozen=True, eq=False, slots=True)
class Attribute:
    """One attribute a light may author. Compared and hashed by identity: each is defined once, here."""
    name: str
    type_name: Sdf.ValueTypeName
    custom: bool
    part: int                                    # SHARED, OWN or TYPICAL
    variability: Sdf.Variability
    to_usd: Callable[[Any], Any] | None          # None: the value is authored as it is
    order: int = 0                               # its row's place in the table (set by _numbered)


def _attribute(name: str, type_name: str, part: int, *, custom: bool, uniform: bool = False) -> Attribute:
    return Attribute(name, Sdf.ValueTypeNames.Find(type_name), custom, part,
                     Sdf.VariabilityUniform if uniform else Sdf.VariabilityVarying, _TO_USD.get(type_name))


def _usd(name: str, type_name: str, part: int = SHARED, *, uniform: bool = False) -> Attribute:
    """An attribute of a UsdLux or UsdGeom schema (not custom)."""
    return _attribute(name, type_name, part, custom=False, uniform=uniform)


def _sedris(name: str, part: int = SHARED) -> Attribute:
    """A ``sedris:`` attribute: custom, its type from the schema table (a KeyError here means: add it there)."""
    return _attribute(name, ATTRIBUTE_TYPES[name], part, custom=True)


@dataclass(frozen=True, slots=True)
class Where:
    """What a light's values depend on besides the light: its group's origin and the stage's options."""
    origin: tuple[float, float, float] = (0.0, 0.0, 0.0)
    ies_asset: str | None = None                 # the asset path of the light's IES profile
    samples: tuple | None = None                 # the checked sample arrays (:func:`sample_arrays`)
    scale_intensity_by_candela: bool = False
    #: The local frame lights are placed in (:mod:`sedris_light.usd.frames`); None: relative to ``origin``, in the
    #: transmittal's own axes.
    frame: LocalFrame | None = None
    #: The intensity mapping (:mod:`sedris_light.usd.photometry`): True for photometric, False for relative.
    photometric: bool = False


def _photometric(light: Light, where: Where) -> bool:
    """A light the photometric mapping gives its candela (the others keep the relative mapping)."""
    return where.photometric and photometry.has_photometric_value(light)


def _intensity(light: Light, where: Where) -> float:
    if _photometric(light, where):
        return photometry.photometric_intensity(light)
    intensity = light.primary.full_intensity
    if where.scale_intensity_by_candela and light.candela_value > 0.0:
        intensity *= light.candela_value
    return intensity


def intensity_of(light: Light, where: Where) -> float:
    """``inputs:intensity`` as authored (the steady value an animation switches on and off)."""
    return _intensity(light, where)


def _radius(light: Light, where: Where) -> float:
    return photometry.AUTHORED_RADIUS if _photometric(light, where) else 0.0


def _translation(light: Light, where: Where) -> tuple[float, float, float]:
    if where.frame is not None:
        return where.frame.to_local(light.position)
    (x, y, z), (ox, oy, oz) = light.position, where.origin
    return (x - ox, y - oy, z - oz)


def _orientation(light: Light, where: Where) -> tuple[float, float, float, float]:
    frame = where.frame
    if light.source is not None:
        if frame is not None and light.directional_class == source_prims.INFINITE:
            # Built in the local axes, so that its +Y is the stage's up made orthogonal, as in every stage.
            direction = frame.rotate(light.source.direction)
            return placement.orientation_quaternion(direction, source_prims.infinite_vertical_axis(direction))
        quaternion = source_prims.orientation(light)
    else:
        lobe = light.lobe
        if lobe is None:
            return placement.IDENTITY_QUATERNION
        quaternion = placement.orientation_quaternion(lobe.light_direction, lobe.vertical_axis)
    # A Positional_Light, like an omnidirectional point, keeps the identity in any frame: it has nothing to turn.
    if frame is None or light.directional_class == source_prims.POSITIONAL:
        return quaternion
    return frame.rotate_orientation(quaternion)


def _cone_angle(light: Light, where: Where) -> float:
    """ShapingAPI's cone: the smallest about the axis that holds a pyramid's lobe; a cone's own (elliptical) half
    angle max(a, b), exact for a circular cone."""
    lobe = light.lobe
    if light.directional_class in ("Cone_Directional_Light", "Spot_Light"):
        return source_prims.spot_cone_angle_degrees(lobe.horizontal_width, lobe.vertical_width)
    return placement.cone_angle_degrees(lobe.horizontal_width, lobe.vertical_width)


def _cone_softness(light: Light, where: Where) -> float:
    """The falloff's picture in ShapingAPI, as the pyramid's and the cone's; none for a blend or a spot (their
    drop-off is not a falloff towards the edge)."""
    if light.directional_class in ("Blend_Directional_Light", "Spot_Light"):
        return 0.0
    return placement.cone_softness(light.use_full_intensity, light.minimum_colour_intensity,
                                   light.primary.full_intensity)


_PLACEMENT_ORDER = ("xformOp:translate", "xformOp:orient")


# When a section applies.
def _always(light: Light, where: Where) -> bool:
    return True


def _not_infinite(light: Light, where: Where) -> bool:
    return light.directional_class != "Infinite_Light"


def _point(light: Light, where: Where) -> bool:
    """A light point (not a light source)."""
    return light.source is None


def _source(light: Light, where: Where) -> bool:
    return light.source is not None


def _infinite(light: Light, where: Where) -> bool:
    return light.directional_class == "Infinite_Light"


def _bounded_source(light: Light, where: Where) -> bool:
    return light.directional_class in ("Positional_Light", "Spot_Light")


def _spot(light: Light, where: Where) -> bool:
    return light.directional_class == "Spot_Light"


def _cone(light: Light, where: Where) -> bool:
    return light.directional_class == "Cone_Directional_Light"


def _blend(light: Light, where: Where) -> bool:
    return light.directional_class == "Blend_Directional_Light"


def _blend_samples(light: Light, where: Where) -> bool:
    return where.samples is not None and light.directional_class == "Blend_Directional_Light"


def _flashing(light: Light, where: Where) -> bool:
    return light.flashing is not None


def _strobing(light: Light, where: Where) -> bool:
    return light.strobing is not None


def _rotating(light: Light, where: Where) -> bool:
    return light.rotating_period is not None


def _moving(light: Light, where: Where) -> bool:
    return light.moving is not None


def _twinkling(light: Light, where: Where) -> bool:
    return light.twinkling


def _directional(light: Light, where: Where) -> bool:
    return light.lobe is not None


def _field(name: str):
    """The value of a Light record's field."""
    return lambda light, where: getattr(light, name)


def _with_ies(light: Light, where: Where) -> bool:
    return light.lobe is not None and where.ies_asset is not None


def _photometric_ies(light: Light, where: Where) -> bool:
    return _with_ies(light, where) and _photometric(light, where)


def _pyramid(light: Light, where: Where) -> bool:
    return light.directional_class == "Pyramid_Directional_Light"


def _with_secondary(light: Light, where: Where) -> bool:
    return light.secondary is not None


def _with_samples(light: Light, where: Where) -> bool:
    return where.samples is not None

Row = tuple[Attribute, Callable[[Light, Where], Any]]
Section = tuple[Callable[[Light, Where], bool], tuple[Row, ...]]


def _numbered(sections: tuple[Section, ...]) -> tuple[Section, ...]:
    rows = [row for _, section_rows in sections for row in section_rows]
    names = [attribute.name for attribute, _ in rows]
    duplicates = sorted({name for name in names if names.count(name) > 1})
    if duplicates:  # a light would author one of them twice
        raise ValueError(f"attributes in more than one row: {duplicates}")
    number = {id(attribute): index for index, (attribute, _) in enumerate(rows)}
    return tuple((applies, tuple((dataclasses.replace(attribute, order=number[id(attribute)]), value_of)
                                 for attribute, value_of in section_rows))
                 for applies, section_rows in sections)


#: (when it applies, rows). The order of the rows is the order in which the flat layout authors them.
SECTIONS: tuple[Section, ...] = _numbered((
    # Every light, points and sources alike (a source's primary colour is its diffuse colour at 1.0).
    (_always, (
        (_usd("inputs:color", "color3f"), lambda light, where: light.primary.rgb),
        (_usd("inputs:intensity", "float"), _intensity),
    )),
    (_not_infinite, (
        (_usd("inputs:radius", "float"), _radius),
        (_usd("treatAsPoint", "bool"), lambda light, where: not _photometric(light, where)),
    )),
    # UsdLux's rule (nits over the sphere) holds only for a light that is not normalised: said, not left to the
    # fallback, since a client may default otherwise.
    (_photometric, (
        (_usd("inputs:normalize", "bool"), lambda light, where: False),
    )),
    (_infinite, (
        (_usd("inputs:angle", "float"), lambda light, where: 0.0),
    )),
    (_always, (
        (_usd("xformOp:translate", "double3", OWN), _translation),
        (_usd("xformOp:orient", "quatd", OWN), _orientation),
        (_usd("xformOpOrder", "token[]", uniform=True), lambda light, where: _PLACEMENT_ORDER),
        (_sedris("sedris:class"), lambda light, where: light.directional_class),
        (_sedris("sedris:sourceId", OWN), lambda light, where: light.source_id),
    )),
    # A directional behaviour: its lobe, and ShapingAPI's cone as the nearest UsdLux picture of it.
    (_directional, (
        (_usd("inputs:shaping:cone:angle", "float"), _cone_angle),
        (_usd("inputs:shaping:cone:softness", "float"), _cone_softness),
    )),
    (_with_ies, (
        (_usd("inputs:shaping:ies:file", "asset"), lambda light, where: where.ies_asset),
    )),
    # The profile is 1 where the light shows its primary at full intensity (the axis, for most lobes), so that the
    # renderer's sample, a factor on the luminance, keeps I there; normalising would divide it by the profile's
    # mean over the sphere instead.
    (_photometric_ies, (
        (_usd("inputs:shaping:ies:normalize", "bool"), lambda light, where: False),
    )),
    (_directional, (
        (_sedris("sedris:lobe:horizontalWidth"), lambda light, where: light.lobe.horizontal_width),
        (_sedris("sedris:lobe:verticalWidth"), lambda light, where: light.lobe.vertical_width),
        (_sedris("sedris:lobe:lightDirection", OWN), lambda light, where: light.lobe.read_light_direction),
        (_sedris("sedris:lobe:verticalAxis", OWN), lambda light, where: light.lobe.read_vertical_axis),
    )),
    (_pyramid, (
        (_sedris("sedris:pyramid:useFullIntensity"), lambda light, where: light.use_full_intensity),
        (_sedris("sedris:pyramid:minimumColourIntensity"), lambda light, where: light.minimum_colour_intensity),
        (_sedris("sedris:pyramid:invisibleBehind"), lambda light, where: light.invisible_behind),
    )),
    (_cone, (
        (_sedris("sedris:cone:hasPlane"), _field("has_plane")),
        (_sedris("sedris:cone:planeAngularOffset"), _field("plane_angular_offset")),
        (_sedris("sedris:cone:useFullIntensity"), _field("use_full_intensity")),
        (_sedris("sedris:cone:minimumColourIntensity"), _field("minimum_colour_intensity")),
        (_sedris("sedris:cone:invisibleBehind"), _field("invisible_behind")),
    )),
    (_blend, (
        (_sedris("sedris:blend:upperPlaneAngularOffset"), _field("upper_plane_angular_offset")),
        (_sedris("sedris:blend:lowerPlaneAngularOffset"), _field("lower_plane_angular_offset")),
    )),
    (_point, (
        (_sedris("sedris:primary:colour"), lambda light, where: light.primary.rgb),
        (_sedris("sedris:primary:fullIntensity"), lambda light, where: light.primary.full_intensity),
    )),
    (_with_secondary, (
        (_sedris("sedris:secondary:colour"), lambda light, where: light.secondary.rgb),
        (_sedris("sedris:secondary:fullIntensity"), lambda light, where: light.secondary.full_intensity),
    )),
    (_point, (
        (_sedris("sedris:lrp:displayType"), lambda light, where: light.display_type),
        (_sedris("sedris:lrp:candelaValue"), lambda light, where: light.candela_value),
        (_sedris("sedris:lrp:lightDiameter"), lambda light, where: light.light_diameter),
        (_sedris("sedris:lrp:lightExtinguishingRange"), lambda light, where: light.light_extinguishing_range),
        (_sedris("sedris:lrp:randomAreaLight"), lambda light, where: light.random_area_light),
        (_sedris("sedris:lrp:activeLightValue"), lambda light, where: light.active_light_value),
    )),
    (_with_samples, (
        (_sedris("sedris:samples:horizontalAngle", TYPICAL), lambda light, where: where.samples[0]),
        (_sedris("sedris:samples:verticalAngle", TYPICAL), lambda light, where: where.samples[1]),
        (_sedris("sedris:samples:intensity", TYPICAL), lambda light, where: where.samples[2]),
        (_sedris("sedris:samples:colourSource", TYPICAL), lambda light, where: where.samples[3]),
    )),
    (_blend_samples, (
        (_sedris("sedris:samples:primaryWeight", TYPICAL), lambda light, where: where.samples[4]),
    )),
    # Time behaviours: their fields (shared: they make a light's kind); the animation itself is the writer's.
    (_flashing, (
        (_sedris("sedris:flashing:period"), lambda light, where: light.flashing.period),
        (_sedris("sedris:flashing:delay"), lambda light, where: light.flashing.delay),
        (_sedris("sedris:flashing:duration"), lambda light, where: light.flashing.duration),
    )),
    (_strobing, (
        (_sedris("sedris:strobing:period"), lambda light, where: light.strobing.period),
        (_sedris("sedris:strobing:delay"), lambda light, where: light.strobing.delay),
    )),
    (_rotating, (
        (_sedris("sedris:rotating:period"), _field("rotating_period")),
    )),
    (_moving, (
        (_sedris("sedris:moving:speed"), lambda light, where: light.moving.speed),
        (_sedris("sedris:moving:delay"), lambda light, where: light.moving.delay),
        (_sedris("sedris:moving:direction"), lambda light, where: light.moving.direction),
    )),
    (_twinkling, (
        (_sedris("sedris:twinkling"), lambda light, where: True),
    )),
    # Light sources: their DRM values in sedris:source:* and sedris:spot:* (their UsdLux inputs and placement are
    # the sections above, and a Spot_Light's lobe).
    (_source, (
        (_sedris("sedris:source:ambient"), lambda light, where: tuple(light.source.ambient)),
        (_sedris("sedris:source:diffuse"), lambda light, where: tuple(light.source.diffuse)),
        (_sedris("sedris:source:specular"), lambda light, where: tuple(light.source.specular)),
        (_sedris("sedris:source:applyToChildren"), lambda light, where: light.source.apply_to_children),
        (_sedris("sedris:source:overridePositionalLights"),
         lambda light, where: light.source.override_positional_lights),
        (_sedris("sedris:source:overrideInfiniteLights"), lambda light, where: light.source.override_infinite_lights),
        (_sedris("sedris:source:activeLightValue"), _field("active_light_value")),
    )),
    (_infinite, (
        (_sedris("sedris:source:lightDirection", OWN), lambda light, where: tuple(light.source.direction)),
    )),
    (_bounded_source, (
        (_sedris("sedris:source:radius"), lambda light, where: float(light.source.radius)),
        (_sedris("sedris:source:attenuation"), lambda light, where: tuple(light.source.attenuation)),
    )),
    (_spot, (
        (_sedris("sedris:spot:horizontalDropOffRate"), lambda light, where: light.source.horizontal_drop_off_rate),
        (_sedris("sedris:spot:verticalDropOffRate"), lambda light, where: light.source.vertical_drop_off_rate),
    )),
))

_DIRECTIONAL_SCHEMAS = ("ShapingAPI", LIGHT_API)
_OMNI_SCHEMAS = (LIGHT_API,)

Values = tuple[tuple[Attribute, Any], ...]


@dataclass(frozen=True, slots=True)
class LightAttributes:
    """Everything a light prim says, split as the module explains. ``sections``: which of :data:`SECTIONS` applied
    (bit i for section i), which with the prim type names every attribute the light has."""
    prim_type: str
    api_schemas: tuple[str, ...]
    sections: int
    shared: Values
    own: Values
    typical: Values
    #: :meth:`type_key`, when it is known already (an :class:`AttributeMemo`'s).
    key: bytes | None = None

    def type_key(self) -> bytes:
        """Equal for two lights exactly when their prim type, schemas, attributes and shared values are equal,
        value for value (see :func:`exact_bytes`)."""
        if self.key is not None:
            return self.key
        return exact_bytes((self.prim_type, self.api_schemas, self.sections, [v for _, v in self.shared]))


def exact_bytes(value: Any) -> bytes:
    """Plain values (lists, tuples, str, float, bool, int) as bytes that are equal exactly when the values are.

    Not the values themselves: Python's equality takes -0.0 for 0.0, and a class prim that held one for the other
    would give a light a value that differs from the flat layout's. Pickled floats are their bits; ``fast`` turns off
    the memo, whose back references depend on which objects are the same, not on their values.
    """
    buffer = io.BytesIO()
    pickler = pickle.Pickler(buffer, 5)
    pickler.fast = True
    pickler.dump(value)
    return buffer.getvalue()


_BITS = tuple(1 << number for number in range(len(SECTIONS)))


def light_attributes(light: Light, where: Where) -> LightAttributes:
    """The prim type, applied schemas and attribute values of ``light`` (see the module)."""
    sections = 0
    parts: tuple[list, list, list] = ([], [], [])
    for bit, (applies, rows) in zip(_BITS, SECTIONS):
        if applies(light, where):
            sections |= bit
            for attribute, value_of in rows:
                parts[attribute.part].append((attribute, value_of(light, where)))
    schemas = _DIRECTIONAL_SCHEMAS if light.lobe is not None else _OMNI_SCHEMAS
    prim_type = "DistantLight" if light.directional_class == "Infinite_Light" else "SphereLight"
    return LightAttributes(prim_type, schemas, sections, tuple(parts[SHARED]), tuple(parts[OWN]),
                           tuple(parts[TYPICAL]))


class AttributeMemo:
    """:func:`light_attributes` for the lights of one tile or group: lights whose records differ only in what their
    own attributes say (id, pointer, place, lobe and source vectors; a database's lights differ in little else),
    with the same IES asset and intensity options, share the shared and typical parts and type key of the first,
    and get their own part each (the origin and frame of ``where`` feed only those). Lights with samples are not
    memoised (their samples are their own)."""

    def __init__(self, entries: int = 4096):
        self._held: dict[bytes, LightAttributes] = {}
        self._entries = entries

    def attributes(self, light: Light, where: Where) -> LightAttributes:
        key = _content_key(light, where) if where.samples is None else None
        if key is None:
            return light_attributes(light, where)
        held = self._held.get(key)
        if held is None:
            held = light_attributes(light, where)
            held = dataclasses.replace(held, key=held.type_key())
            if len(self._held) >= self._entries:
                self._held.clear()
            self._held[key] = held
            return held
        own = tuple((attribute, value_of(light, where)) for attribute, value_of in _own_rows(held.sections))
        return LightAttributes(held.prim_type, held.api_schemas, held.sections, held.shared, own, held.typical,
                               held.key)


_OWN_ROWS: dict[int, tuple] = {}


def _own_rows(sections: int) -> tuple:
    """The rows of the own part for the sections that apply, in the order :func:`light_attributes` gives them."""
    rows = _OWN_ROWS.get(sections)
    if rows is None:
        rows = _OWN_ROWS[sections] = tuple(
            row for bit, (_, section) in zip(_BITS, SECTIONS) if sections & bit
            for row in section if row[0].part == OWN)
    return rows


#: The Light fields only own attributes read (and the location as read, which the layouts author on each light).
_OWN_FIELDS = tuple(LIGHT_FIELD_INDEX[name] for name in ("id", "pointer", "position", "location_as_read"))
_LOBE, _SOURCE = LIGHT_FIELD_INDEX["lobe"], LIGHT_FIELD_INDEX["source"]
_LOBE_SHARED = len(("horizontal_width", "vertical_width"))
_SOURCE_OWN = tuple(i for i, f in enumerate(dataclasses.fields(Source))
                    if f.name in ("direction", "direction_as_read"))
assert [f.name for f in dataclasses.fields(Lobe)][:_LOBE_SHARED] == ["horizontal_width", "vertical_width"]


def _content_key(light: Light, where: Where) -> bytes | None:
    """Bytes equal for two lights exactly when every value but their own attributes' is, bit for bit (-0.0 is not
    0.0), with the same IES asset and intensity options; None for a record marshal cannot hold as it is (it is then
    not memoised)."""
    values = light_fields(light)
    for index in _OWN_FIELDS:
        values[index] = None
    lobe = values[_LOBE]
    if lobe is not None:
        values[_LOBE] = lobe[:_LOBE_SHARED]
    source = values[_SOURCE]
    if source is not None:
        values[_SOURCE] = tuple(None if i in _SOURCE_OWN else v for i, v in enumerate(source))
    values += (where.ies_asset, where.scale_intensity_by_candela, where.photometric)
    values = tuple(values)
    try:
        key = marshal.dumps(values, 4)
    except ValueError:
        return None
    # marshal writes anything with a buffer (a numpy float) as its bytes: such a record comes back unequal.
    return key if marshal.loads(key) == values else None


def in_table_order(attributes: LightAttributes) -> Values:
    """All the values of a light, in the order of the table's rows."""
    return tuple(sorted(attributes.shared + attributes.own + attributes.typical, key=_row_order))


def _row_order(item: tuple[Attribute, Any]) -> int:
    return item[0].order


def author(prim: Sdf.PrimSpec, values: Values) -> None:
    """Author ``values`` on ``prim`` (a prim spec of a layer with no stage open)."""
    AttributeSpec = Sdf.AttributeSpec
    for attribute, value in values:
        spec = AttributeSpec(prim, attribute.name, attribute.type_name, attribute.variability, attribute.custom)
        convert = attribute.to_usd
        spec.default = value if convert is None else convert(value)


def identical(a: Any, b: Any) -> bool:
    """Whether two plain values author the same USD value, bit for bit (NaN equals NaN, -0.0 differs from 0.0)."""
    if type(a) is not type(b):
        return False
    if hasattr(a, "tobytes"):  # a numpy array
        return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()
    return a == b and exact_bytes(a) == exact_bytes(b)


def sample_arrays(samples, light: Light) -> tuple:
    """The sample arrays of ``samples`` (a :class:`~sedris_light.usd.writer.LightSamples`), checked: (h, v,
    intensity) as float64 numpy arrays, the colour sources as a tuple of str, and the primary weights (float64,
    or None when not given)."""
    import numpy as np

    arrays = []
    for label, values in (("horizontal_angle", samples.horizontal_angle), ("vertical_angle", samples.vertical_angle),
                          ("intensity", samples.intensity)):
        try:
            array = np.ascontiguousarray(np.asarray(values, dtype=np.float64).reshape(-1))
        except (TypeError, ValueError):
            raise UsdExportError(f"light {light.source_id!r}: samples {label} is not an array of numbers",
                                 pointer=light.pointer) from None
        arrays.append(array)
    sources = tuple(str(s) for s in samples.colour_source)
    lengths = {len(a) for a in arrays} | {len(sources)}
    if len(lengths) != 1:
        raise UsdExportError(f"light {light.source_id!r}: sample arrays differ in length ({sorted(lengths)})",
                             pointer=light.pointer)
    unknown = sorted(set(sources) - set(COLOUR_SOURCES))
    if unknown:
        raise UsdExportError(f"light {light.source_id!r}: unknown colour source(s) {unknown}; "
                             f"expected one of {', '.join(COLOUR_SOURCES)}", pointer=light.pointer)
    weights = getattr(samples, "primary_weight", None)
    if weights is not None:
        weights = np.ascontiguousarray(np.asarray(weights, dtype=np.float64).reshape(-1))
        if len(weights) != len(sources):
            raise UsdExportError(f"light {light.source_id!r}: sample arrays differ in length", pointer=light.pointer)
    elif light.directional_class == "Blend_Directional_Light":
        raise UsdExportError(f"light {light.source_id!r}: a Blend light's samples need their primary weights",
                             pointer=light.pointer)
    return (arrays[0], arrays[1], arrays[2], sources, weights)


def attribute_names(sections: Sequence = SECTIONS) -> tuple[str, ...]:
    """Every attribute name the table can author, in table order."""
    return tuple(attribute.name for _, rows in sections for attribute, _ in rows)
