"""From the validated model to the light records that evaluation and export read."""
from __future__ import annotations

import colorsys
from dataclasses import replace
from typing import Container

from .lights import LIGHT_FIELD_INDEX, Flashing, Light, LightColour, Lobe, Moving, Source, Strobing, field_values
from .model import (AmbientColour, ColourIndex, ColourTableGroup, DiffuseColour, FlashingLightBehaviour,
                    InfiniteLight, InlineColour, LobeData, Location3D, MovingLightBehaviour, PrimitiveColour,
                    ReferenceVector, RotatingLightBehaviour, SpecularColour, SpotLight, StrobingLightBehaviour,
                    Transmittal, TwinklingLightBehaviour, unit_of)


def colour_data_rgb(data) -> tuple[float, float, float]:
    """A colour's fields (RGB, CMY or HSV) as RGB."""
    if data.colour_model == "SE_COLRMOD_RGB":
        return (data.red, data.green, data.blue)
    if data.colour_model == "SE_COLRMOD_CMY":
        return (1.0 - data.cyan, 1.0 - data.magenta, 1.0 - data.yellow)
    hue = 0.0 if data.hue == 360.0 else data.hue
    return colorsys.hsv_to_rgb(hue / 360.0, data.saturation, data.value)


def rgb_of(primitive: PrimitiveColour) -> tuple[float, float, float]:
    """A Primitive_Colour's light RGB: Emissive, else Diffuse, else Ambient, else Specular, converted to RGB."""
    return colour_data_rgb(primitive.light_colour_data().fields)


def light_colour(colour: ColourIndex | InlineColour, groups: dict[str, ColourTableGroup]) -> LightColour:
    if isinstance(colour, ColourIndex):
        group = groups[colour.associations[0]]
        return LightColour(rgb_of(group.primary_entry(colour.fields.index)), colour.fields.intensity_level)
    return LightColour(rgb_of(colour.primitive_colour), 1.0)


def _lobe(lobe_data: LobeData) -> Lobe:
    direction = tuple(lobe_data.vector("SE_REFVEC_LIGHT_DIRECTION"))
    vertical = tuple(lobe_data.vector("SE_REFVEC_VERTICAL_AXIS"))
    unit_direction, unit_vertical = unit_of(direction), unit_of(vertical)
    return Lobe(lobe_data.fields.horizontal_width, lobe_data.fields.vertical_width, unit_direction, unit_vertical,
                None if unit_direction == direction else direction, None if unit_vertical == vertical else vertical)


def _time_behaviours(lrp) -> dict:
    values: dict = {}
    for behaviour in lrp.components:
        f = behaviour.fields
        if isinstance(behaviour, FlashingLightBehaviour):
            values["flashing"] = Flashing(f.period, f.delay, f.duration)
        elif isinstance(behaviour, StrobingLightBehaviour):
            values["strobing"] = Strobing(f.period, f.delay)
        elif isinstance(behaviour, RotatingLightBehaviour):
            values["rotating_period"] = f.period
        elif isinstance(behaviour, MovingLightBehaviour):
            values["moving"] = Moving(f.speed, f.delay, unit_of(behaviour.direction))
        elif isinstance(behaviour, TwinklingLightBehaviour):
            values["twinkling"] = True
    return values


def _point_light(point, groups) -> Light | None:
    lrp = point.light_rendering_properties
    if lrp is None:
        return None
    primary = secondary = None
    for colour in point.colours:
        mapping = colour.fields.colour_mapping
        if mapping == ["Primary_Light_Rendering_Behaviour"]:
            primary = light_colour(colour, groups)
        elif mapping == ["Secondary_Light_Rendering_Behaviour"]:
            secondary = light_colour(colour, groups)
    directional = lrp.directional
    behaviour: dict = {}
    if directional is not None:
        behaviour = {name: getattr(directional.fields, name) for name in type(directional.fields).model_fields}
    lrp_fields = lrp.fields
    return Light(
        id=point.id, pointer=point.pointer, position=tuple(point.location.fields.coordinates),
        directional_class=directional.drm_class if directional is not None else "Light_Rendering_Properties",
        lobe=_lobe(directional.lobe) if directional is not None else None,
        use_full_intensity=behaviour.pop("use_full_intensity", False),
        minimum_colour_intensity=behaviour.pop("minimum_colour_intensity", 0.0),
        invisible_behind=behaviour.pop("invisible_behind", False),
        primary=primary, secondary=secondary,
        display_type=lrp_fields.display_type, light_diameter=lrp_fields.light_diameter,
        light_extinguishing_range=lrp_fields.light_extinguishing_range,
        random_area_light=lrp_fields.random_area_light, active_light_value=lrp_fields.active_light_value,
        candela_value=lrp_fields.candela_value,
        **behaviour, **_time_behaviours(lrp),
    )


def relocated(light: Light, point) -> Light:
    """The light of ``point`` when it is, but for its id and its location, the Point that ``light`` was resolved
    from (the checker's memo of Points says so): ``light`` with ``point``'s id, pointer and position. A database's
    lights differ in little else, and this costs a fifth of resolving the Point again."""
    values = list(_LIGHT_FIELDS(light))
    values[_ID], values[_POINTER] = point.id, point.pointer
    values[_POSITION] = tuple(point.location.fields.coordinates)
    return Light(*values)


def moved_light(light: Light, pointer: str) -> Light:
    """``light`` with another pointer (its place in the whole file, when a range of it was read on its own)."""
    values = list(_LIGHT_FIELDS(light))
    values[_POINTER] = pointer
    return Light(*values)


def _source_light(source) -> Light:
    f = source.fields
    ambient = colour_data_rgb(source.component(AmbientColour).fields)
    diffuse = colour_data_rgb(source.component(DiffuseColour).fields)
    specular = colour_data_rgb(source.component(SpecularColour).fields)
    common = dict(ambient=ambient, diffuse=diffuse, specular=specular, apply_to_children=f.apply_to_children,
                  override_positional_lights=f.override_positional_lights,
                  override_infinite_lights=f.override_infinite_lights)
    if isinstance(source, InfiniteLight):
        vector = source.component(ReferenceVector)
        position = tuple(vector.component(Location3D).fields.coordinates)
        record = Source(direction=unit_of(vector.fields.unit_vector), **common)
        lobe = None
    else:
        position = tuple(source.location.fields.coordinates)
        extra = {}
        if isinstance(source, SpotLight):
            extra = dict(horizontal_drop_off_rate=f.horizontal_drop_off_rate,
                         vertical_drop_off_rate=f.vertical_drop_off_rate)
        record = Source(radius=f.radius, attenuation=(f.constant_attenuation_factor, f.linear_attenuation_factor,
                                                      f.quadratic_attenuation_factor), **extra, **common)
        lobe = _lobe(source.lobe) if isinstance(source, SpotLight) else None
    return Light(id=source.id, pointer=source.pointer, position=position, directional_class=source.drm_class,
                 lobe=lobe, use_full_intensity=False, minimum_colour_intensity=0.0, invisible_behind=False,
                 primary=LightColour(diffuse, 1.0), secondary=None, active_light_value=f.active_light_value,
                 source=record)


def to_earth(lights: list[Light], frame) -> list[Light]:
    """``lights`` of a geographic SRF in WGS 84 geocentric terms, converted together (one call of the frame's
    vectorised conversion): positions in ECEF metres, and every vector (lobe, movement, an Infinite_Light's
    direction) turned from the SRF's axes at the light's location into ECEF ones and normalised, as each was on read.
    What was read is kept (``location_as_read``, the vectors' ``*_as_read``). ``frame``: the transmittal's
    :class:`~sedris_light.srf.EarthFrame`; None leaves the lights as they are."""
    if frame is None or not lights:
        return lights
    import numpy as np
    positions, bases = frame.convert(np.array([light.position for light in lights], dtype=np.float64))
    turned = _Turned(bases)
    places = positions.tolist()
    out = []
    for k, light in enumerate(lights):
        values = list(_LIGHT_FIELDS(light))
        values[_POSITION], values[_LOCATION_AS_READ] = tuple(places[k]), light.position
        lobe = light.lobe
        if lobe is not None:
            values[_LOBE] = Lobe(lobe.horizontal_width, lobe.vertical_width, turned(k, lobe.light_direction),
                                 turned(k, lobe.vertical_axis), lobe.read_light_direction, lobe.read_vertical_axis)
        if light.moving is not None:
            moving = light.moving
            values[_MOVING] = Moving(moving.speed, moving.delay, turned(k, moving.direction), moving.direction)
        if light.source is not None and light.source.direction is not None:
            values[_SOURCE] = replace(light.source, direction=turned(k, light.source.direction),
                                      direction_as_read=light.source.direction)
        out.append(Light(*values))
    return out


# A light's fields in order (a record is rebuilt from them: dataclasses.replace costs twice as much a light).
_LIGHT_FIELDS = field_values(Light)
_ID, _POINTER, _POSITION, _LOCATION_AS_READ, _LOBE, _MOVING, _SOURCE = (
    LIGHT_FIELD_INDEX[name] for name in ("id", "pointer", "position", "location_as_read", "lobe", "moving", "source"))


class _Turned:
    """Vectors turned from an SRF's axes at each light's location into ECEF ones (``bases[k]``'s columns) and
    normalised as on read (:func:`~sedris_light.model.unit_of`), each light's as plain floats."""

    def __init__(self, bases):
        self.rows = bases.tolist()

    def __call__(self, k: int, vector) -> tuple[float, float, float]:
        (b00, b01, b02), (b10, b11, b12), (b20, b21, b22) = self.rows[k]
        x, y, z = vector
        return unit_of((b00 * x + b01 * y + b02 * z, b10 * x + b11 * y + b12 * z, b20 * x + b21 * y + b22 * z))


def resolve_lights(transmittal: Transmittal, ids: Container[str] | None = None) -> list[Light]:
    """Every light in document order: each Point that has Light_Rendering_Properties, and each light source.

    ``ids``: only the lights whose id (their pointer when they have none, as ``Light.source_id``) is in it; the
    others are not resolved at all (one light of 50,000 is then found in milliseconds, not seconds).
    """
    groups = transmittal.colour_table_groups
    lights = []
    for obj in transmittal.objects:
        if ids is not None and (obj.id if obj.id is not None else obj.pointer) not in ids:
            continue
        if obj.drm_class == "Point":
            light = _point_light(obj, groups)
            if light is not None:
                lights.append(light)
        elif obj.drm_class in ("Infinite_Light", "Positional_Light", "Spot_Light"):
            lights.append(_source_light(obj))
    return to_earth(lights, frame_of(transmittal.srf, transmittal.srf_parameters))


def frame_of(srf: str, parameters: dict | None):
    """The :class:`~sedris_light.srf.EarthFrame` a geographic SRF's lights are converted with; None for the others
    (read as they are)."""
    from .model import GEOGRAPHIC_SRFS
    if srf not in GEOGRAPHIC_SRFS:
        return None
    from .srf import earth_frame
    return earth_frame(srf, parameters or {})
