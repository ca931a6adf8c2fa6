"""The ``sedris:`` attributes of an exported stage: one table, from which the writer, the reader and the codeless
schema plugin in ``schemas/usd/`` all follow.

Two single-apply API schemas, both codeless (no compiled library; the plugin is ``plugInfo.json`` plus
``generatedSchema.usda``):

- ``SedrisLightAPI`` on every light prim: the exact DRM light (SPEC 5's attributes) and evaluated samples;
- ``SedrisTransmittalAPI`` on every group prim: the transmittal's name and SRF.

The schema declares no fallback values: every value is authored explicitly on every prim, so a stage reads the same
with the plugin as without it. The attributes are authored ``custom`` for the same reason (to a reader without the
plugin no schema defines them).

The plugin files are generated from this table; after changing it run ``python -m sedris_light.usd.schema``
(a test fails when the files drift).
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

LIGHT_API = "SedrisLightAPI"
TRANSMITTAL_API = "SedrisTransmittalAPI"
PLUGIN_NAME = "sedrisLight"
LIBRARY_PREFIX = "SedrisLight"

#: Values of ``sedris:samples:colourSource``.
COLOUR_SOURCES = ("primary", "secondary", "none")
#: Values of ``sedris:class``.
LIGHT_CLASSES = ("Pyramid_Directional_Light", "Light_Rendering_Properties")
#: Values of ``sedris:lrp:displayType``.
DISPLAY_TYPES = ("SE_PTLTDISPTYP_RASTER", "SE_PTLTDISPTYP_CALLIGRAPHIC")
#: Values of ``sedris:transmittal:srf``.
SRFS = ("LOCAL_SPACE_RECTANGULAR_3D", "GEOCENTRIC_3D")


@dataclass(frozen=True, slots=True)
class AttributeDef:
    name: str
    type_name: str          # an Sdf.ValueTypeNames spelling as it appears in .usda
    doc: str
    allowed_tokens: tuple[str, ...] = ()


LIGHT_ATTRIBUTES: tuple[AttributeDef, ...] = (
    AttributeDef("sedris:class", "token", "The light's directional behaviour class, or Light_Rendering_Properties "
                 "for an omnidirectional light.", LIGHT_CLASSES),
    AttributeDef("sedris:sourceId", "string", "The Point's id in its transmittal, or its JSON pointer when it has "
                 "no id."),
    AttributeDef("sedris:lobe:horizontalWidth", "double", "Lobe_Data horizontal_width, radians (directional "
                 "lights only)."),
    AttributeDef("sedris:lobe:verticalWidth", "double", "Lobe_Data vertical_width, radians (directional lights "
                 "only)."),
    AttributeDef("sedris:lobe:lightDirection", "vector3d", "SE_REFVEC_LIGHT_DIRECTION unit_vector, normalised as "
                 "read (directional lights only)."),
    AttributeDef("sedris:lobe:verticalAxis", "vector3d", "SE_REFVEC_VERTICAL_AXIS unit_vector, normalised as read "
                 "(directional lights only)."),
    AttributeDef("sedris:pyramid:useFullIntensity", "bool", "Pyramid_Directional_Light use_full_intensity."),
    AttributeDef("sedris:pyramid:minimumColourIntensity", "double", "Pyramid_Directional_Light "
                 "minimum_colour_intensity."),
    AttributeDef("sedris:pyramid:invisibleBehind", "bool", "Pyramid_Directional_Light invisible_behind."),
    AttributeDef("sedris:primary:colour", "color3d", "The primary colour's RGB before any intensity."),
    AttributeDef("sedris:primary:fullIntensity", "double", "The primary colour's full intensity (a Colour_Index's "
                 "intensity_level; 1 for an Inline_Colour)."),
    AttributeDef("sedris:secondary:colour", "color3d", "The secondary colour's RGB (only when the light has one)."),
    AttributeDef("sedris:secondary:fullIntensity", "double", "The secondary colour's full intensity (only when the "
                 "light has one)."),
    AttributeDef("sedris:lrp:displayType", "token", "Light_Rendering_Properties display_type.", DISPLAY_TYPES),
    AttributeDef("sedris:lrp:candelaValue", "double", "Light_Rendering_Properties candela_value."),
    AttributeDef("sedris:lrp:lightDiameter", "double", "Light_Rendering_Properties light_diameter."),
    AttributeDef("sedris:lrp:lightExtinguishingRange", "double", "Light_Rendering_Properties "
                 "light_extinguishing_range."),
    AttributeDef("sedris:lrp:randomAreaLight", "bool", "Light_Rendering_Properties random_area_light."),
    AttributeDef("sedris:lrp:activeLightValue", "bool", "Light_Rendering_Properties active_light_value (a run-time "
                 "switch; it does not gate evaluation)."),
    AttributeDef("sedris:samples:horizontalAngle", "double[]", "Evaluated samples: plane angle h, radians (NaN where "
                 "the evaluation gives none: an omnidirectional light's observer samples)."),
    AttributeDef("sedris:samples:verticalAngle", "double[]", "Evaluated samples: plane angle v, radians (NaN where "
                 "the evaluation gives none)."),
    AttributeDef("sedris:samples:intensity", "double[]", "Evaluated samples: the intensity seen."),
    AttributeDef("sedris:samples:colourSource", "token[]", "Evaluated samples: which colour is seen.",
                 COLOUR_SOURCES),
)

TRANSMITTAL_ATTRIBUTES: tuple[AttributeDef, ...] = (
    AttributeDef("sedris:transmittal:name", "string", "The transmittal's name."),
    AttributeDef("sedris:transmittal:srf", "token", "The transmittal's spatial reference frame. For GEOCENTRIC_3D "
                 "the group's xformOp:translate is the double-precision origin its lights are relative to.", SRFS),
)

ATTRIBUTE_TYPES: dict[str, str] = {a.name: a.type_name for a in LIGHT_ATTRIBUTES + TRANSMITTAL_ATTRIBUTES}


def plugin_folder() -> Path:
    """``schemas/usd`` of the source tree or the installed package: the folder to put in PXR_PLUGINPATH_NAME."""
    try:
        import sedris_light_schemas  # the installed name of schemas/ (pyproject's package-dir)
        return Path(sedris_light_schemas.__file__).resolve().parent / "usd"
    except ImportError:
        return Path(__file__).resolve().parents[2] / "schemas" / "usd"


def _usda_string(text: str) -> str:
    return json.dumps(text, ensure_ascii=False)


def render_generated_schema() -> str:
    """The text of ``schemas/usd/generatedSchema.usda``."""
    lines = [
        "#usda 1.0",
        "(",
        '    "WARNING: THIS FILE IS GENERATED BY python -m sedris_light.usd.schema.  DO NOT EDIT."',
        ")",
        "",
    ]
    for schema, doc, attributes in (
            (LIGHT_API, "The exact SEDRIS light point (Pyramid_Directional_Light or omnidirectional "
                        "Light_Rendering_Properties) behind a UsdLux light, and its evaluated samples.",
             LIGHT_ATTRIBUTES),
            (TRANSMITTAL_API, "The SEDRIS transmittal a group of lights came from.", TRANSMITTAL_ATTRIBUTES)):
        lines += [f'class "{schema}" (', f"    doc = {_usda_string(doc)}", ")", "{"]
        for attribute in attributes:
            lines.append(f"    {attribute.type_name} {attribute.name} (")
            if attribute.allowed_tokens:
                tokens = ", ".join(_usda_string(t) for t in attribute.allowed_tokens)
                lines.append(f"        allowedTokens = [{tokens}]")
            lines.append(f"        doc = {_usda_string(attribute.doc)}")
            lines.append("    )")
        lines += ["}", ""]
    return "\n".join(lines)


def render_plug_info() -> str:
    """The text of ``schemas/usd/plugInfo.json``."""
    # The TfType's name must differ from the schema's identifier (its alias): a library prefix, as usdGenSchema does.
    types = {
        f"{LIBRARY_PREFIX}{schema}": {
            "alias": {"UsdSchemaBase": schema},
            "autoGenerated": True,
            "bases": ["UsdAPISchemaBase"],
            "schemaIdentifier": schema,
            "schemaKind": "singleApplyAPI",
        }
        for schema in (LIGHT_API, TRANSMITTAL_API)
    }
    plugin = {
        "Plugins": [{
            "Info": {"Types": types},
            "LibraryPath": "",
            "Name": PLUGIN_NAME,
            "ResourcePath": ".",
            "Root": ".",
            "Type": "resource",
        }]
    }
    return json.dumps(plugin, indent=4) + "\n"


def write_plugin_files(folder: Path | None = None) -> None:
    """Regenerate ``plugInfo.json`` and ``generatedSchema.usda`` in ``folder`` (default: :func:`plugin_folder`)."""
    folder = folder or plugin_folder()
    (folder / "plugInfo.json").write_text(render_plug_info(), encoding="utf-8")
    (folder / "generatedSchema.usda").write_text(render_generated_schema(), encoding="utf-8")


if __name__ == "__main__":
    write_plugin_files(Path(__file__).resolve().parents[2] / "schemas" / "usd")
