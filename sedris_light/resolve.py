"""From the validated model to the light records that evaluation and export read."""
from __future__ import annotations

import colorsys

from .lights import Light, LightColour, Lobe
from .model import ColourIndex, ColourTableGroup, InlineColour, PrimitiveColour, Transmittal


def rgb_of(primitive: PrimitiveColour) -> tuple[float, float, float]:
    """A Primitive_Colour's light RGB: Emissive, else Diffuse, else Ambient, else Specular, converted to RGB."""
    data = primitive.light_colour_data().fields
    if data.colour_model == "SE_COLRMOD_RGB":
        return (data.red, data.green, data.blue)
    if data.colour_model == "SE_COLRMOD_CMY":
        return (1.0 - data.cyan, 1.0 - data.magenta, 1.0 - data.yellow)
    hue = 0.0 if data.hue == 360.0 else data.hue
    return colorsys.hsv_to_rgb(hue / 360.0, data.saturation, data.value)


def light_colour(colour: ColourIndex | InlineColour, groups: dict[str, ColourTableGroup]) -> LightColour:
    if isinstance(colour, ColourIndex):
        group = groups[colour.associations[0]]
        return LightColour(rgb_of(group.primary_entry(colour.fields.index)), colour.fields.intensity_level)
    return LightColour(rgb_of(colour.primitive_colour), 1.0)


def resolve_lights(transmittal: Transmittal) -> list[Light]:
    """Every Point that has Light_Rendering_Properties, as a :class:`Light`, in document order."""
    groups = transmittal.colour_table_groups
    lights = []
    for point in transmittal.points:
        lrp = point.light_rendering_properties
        if lrp is None:
            continue
        primary = secondary = None
        for colour in point.colours:
            mapping = colour.fields.colour_mapping
            if mapping == ["Primary_Light_Rendering_Behaviour"]:
                primary = light_colour(colour, groups)
            elif mapping == ["Secondary_Light_Rendering_Behaviour"]:
                secondary = light_colour(colour, groups)
        pyramid = lrp.pyramid
        lobe = None
        if pyramid is not None:
            lobe_data = pyramid.lobe
            lobe = Lobe(lobe_data.fields.horizontal_width, lobe_data.fields.vertical_width,
                        tuple(lobe_data.vector("SE_REFVEC_LIGHT_DIRECTION")),
                        tuple(lobe_data.vector("SE_REFVEC_VERTICAL_AXIS")))
            behaviour = pyramid.fields
        lrp_fields = lrp.fields
        lights.append(Light(
            id=point.id, pointer=point.pointer, position=tuple(point.location.fields.coordinates),
            directional_class="Pyramid_Directional_Light" if pyramid is not None else "Light_Rendering_Properties",
            lobe=lobe,
            use_full_intensity=behaviour.use_full_intensity if pyramid is not None else False,
            minimum_colour_intensity=behaviour.minimum_colour_intensity if pyramid is not None else 0.0,
            invisible_behind=behaviour.invisible_behind if pyramid is not None else False,
            primary=primary, secondary=secondary,
            display_type=lrp_fields.display_type, light_diameter=lrp_fields.light_diameter,
            light_extinguishing_range=lrp_fields.light_extinguishing_range,
            random_area_light=lrp_fields.random_area_light, active_light_value=lrp_fields.active_light_value,
            candela_value=lrp_fields.candela_value,
        ))
    return lights
