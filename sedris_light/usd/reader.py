"""Import: the lights of a stage that :func:`~sedris_light.usd.writer.write_stage` wrote, back as a transmittal.

The result is the JSON form of SPEC 2 (a plain dict); the JSON and XML writers turn it into a file. Only the
``sedris:`` attributes and the translations are read: they hold the exact light, while the UsdLux attributes are an
approximation of it (float32 colour and intensity, a cone for the pyramid).

What comes back, per light (one Point, in stage order):

- ``id`` = ``sedris:sourceId`` (the Point's id, or its pointer when it had none: then the pointer becomes the id);
- ``Location_3D`` = the light's translation, plus its group's origin for GEOCENTRIC_3D (added in binary64; the
  writer picks origins for which this restores every coordinate bit for bit);
- ``Light_Rendering_Properties`` with all six fields; a ``Pyramid_Directional_Light`` (with its ``Lobe_Data`` and
  two ``Reference_Vector``) when ``sedris:class`` says so;
- colours: a full intensity of exactly 1 comes back as an ``Inline_Colour`` (whose full intensity is 1 by
  definition); any other as a ``Colour_Index`` whose ``intensity_level`` is the full intensity, into one generated
  ``Colour_Table_Group`` (id ``sedris_light_palette``, one ``Colour_Table`` holding each distinct RGB once, in order
  of first use) appended after the Points. Colours are Emissive RGB. Either way the light validates and evaluates the
  same as the one exported (RGB and full intensity are what evaluation reads).

A stage of several transmittals comes back as one transmittal (:func:`read_stage`) named after them all, or as one
per group (:func:`read_stage_groups`).
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pxr import Sdf, Tf

from .errors import UsdImportError, usd_reason
from .writer import FORMAT, WORLD

PALETTE_ID = "sedris_light_palette"
PRIMARY = "Primary_Light_Rendering_Behaviour"
SECONDARY = "Secondary_Light_Rendering_Behaviour"


def read_stage(path: str | os.PathLike) -> dict[str, Any]:
    """The lights of the stage at ``path`` as one transmittal dict (SPEC 2's JSON form).

    With several groups (several input transmittals), their Points are concatenated in order, the name is their
    names joined by ``+``, and an id that an earlier group already used gets ``#2``, ``#3``... appended.
    """
    groups = _read_groups(path)
    if not groups:
        raise UsdImportError(f"{path}: the stage holds no sedris-light group under /{WORLD}", path=str(path))
    srfs = {g.srf for g in groups}
    if len(srfs) > 1:  # write_stage never does this; a hand-edited stage might
        raise UsdImportError(f"{path}: the stage mixes SRFs ({', '.join(sorted(srfs))})", path=str(path))
    name = groups[0].name if len(groups) == 1 else "+".join(g.name for g in groups)
    return _transmittal(name, groups[0].srf, [light for g in groups for light in g.lights])


def read_stage_groups(path: str | os.PathLike) -> list[dict[str, Any]]:
    """The lights of the stage at ``path`` as one transmittal dict per group, in stage order."""
    return [_transmittal(g.name, g.srf, g.lights) for g in _read_groups(path)]


# -- reading the layer ---------------------------------------------------------------------------------------------

@dataclass(slots=True)
class _Colour:
    rgb: tuple[float, float, float]
    full_intensity: float


@dataclass(slots=True)
class _Light:
    source_id: str
    position: tuple[float, float, float]
    directional_class: str
    values: dict[str, Any]
    primary: _Colour
    secondary: _Colour | None


@dataclass(slots=True)
class _Group:
    name: str
    srf: str
    lights: list[_Light] = field(default_factory=list)


def _open(path: str | os.PathLike) -> Sdf.Layer:
    if not Path(path).is_file():
        raise UsdImportError(f"{path}: no such file", path=str(path), code="file-not-found")
    try:
        # OpenAsAnonymous, not FindOrOpen: a layer cached by an earlier call would hide a rewritten file.
        layer = Sdf.Layer.OpenAsAnonymous(str(path))
    except Tf.ErrorException as exc:
        raise UsdImportError(f"{path}: not a readable USD file ({usd_reason(exc)})", path=str(path)) from None
    if layer is None:
        raise UsdImportError(f"{path}: not a readable USD file", path=str(path))
    return layer


def _read_groups(path: str | os.PathLike) -> list[_Group]:
    layer = _open(path)
    data = layer.customLayerData.get("sedris_light")
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise UsdImportError(f"{path}: not a stage written by sedris-light (customLayerData has no "
                             f"sedris_light format {FORMAT!r})", path=str(path))
    world = layer.GetPrimAtPath(f"/{WORLD}")
    if world is None:
        raise UsdImportError(f"{path}: the stage has no /{WORLD} prim", path=str(path))
    groups = []
    for group_prim in world.nameChildren:
        attributes = group_prim.attributes
        if "sedris:transmittal:srf" not in attributes:
            continue
        group = _Group(name=_value(attributes, "sedris:transmittal:name", group_prim.name),
                       srf=_value(attributes, "sedris:transmittal:srf"))
        origin = _vec3(_value(attributes, "xformOp:translate", (0.0, 0.0, 0.0)))
        for chunk in group_prim.nameChildren:
            for light_prim in chunk.nameChildren:
                if "sedris:class" in light_prim.attributes:
                    group.lights.append(_read_light(light_prim, origin, path))
        groups.append(group)
    return groups


def _value(attributes, name: str, fallback: Any = None) -> Any:
    spec = attributes.get(name)
    if spec is None:
        return fallback
    value = spec.default
    return fallback if value is None else value


def _vec3(value) -> tuple[float, float, float]:
    return (float(value[0]), float(value[1]), float(value[2]))


def _read_light(prim: Sdf.PrimSpec, origin: tuple[float, float, float], path) -> _Light:
    attributes = prim.attributes

    def required(name: str):
        value = _value(attributes, name)
        if value is None:
            raise UsdImportError(f"{path}: light {prim.path} has no {name}", path=str(path), pointer=str(prim.path))
        return value

    local = _vec3(_value(attributes, "xformOp:translate", (0.0, 0.0, 0.0)))
    position = (origin[0] + local[0], origin[1] + local[1], origin[2] + local[2])
    values = {name: _value(attributes, name) for name in _LRP_FIELDS}
    directional_class = required("sedris:class")
    if directional_class == "Pyramid_Directional_Light":
        for name in _PYRAMID_FIELDS:
            values[name] = required(name)
    secondary = None
    if "sedris:secondary:colour" in attributes:
        secondary = _Colour(_vec3(required("sedris:secondary:colour")),
                            float(required("sedris:secondary:fullIntensity")))
    return _Light(source_id=str(_value(attributes, "sedris:sourceId", prim.name)), position=position,
                  directional_class=str(directional_class), values=values,
                  primary=_Colour(_vec3(required("sedris:primary:colour")),
                                  float(required("sedris:primary:fullIntensity"))),
                  secondary=secondary)


_LRP_FIELDS = ("sedris:lrp:displayType", "sedris:lrp:lightDiameter", "sedris:lrp:lightExtinguishingRange",
               "sedris:lrp:randomAreaLight", "sedris:lrp:activeLightValue", "sedris:lrp:candelaValue")
_PYRAMID_FIELDS = ("sedris:pyramid:useFullIntensity", "sedris:pyramid:minimumColourIntensity",
                   "sedris:pyramid:invisibleBehind", "sedris:lobe:horizontalWidth", "sedris:lobe:verticalWidth",
                   "sedris:lobe:lightDirection", "sedris:lobe:verticalAxis")
_LRP_DEFAULTS = {"sedris:lrp:displayType": "SE_PTLTDISPTYP_RASTER", "sedris:lrp:lightDiameter": 0.0,
                 "sedris:lrp:lightExtinguishingRange": 0.0, "sedris:lrp:randomAreaLight": False,
                 "sedris:lrp:activeLightValue": False, "sedris:lrp:candelaValue": 0.0}


# -- building the transmittal --------------------------------------------------------------------------------------

class _Palette:
    """The generated Colour_Table_Group: each distinct RGB once, indices 1-based in order of first use."""

    def __init__(self):
        self.index_of: dict[tuple[float, float, float], int] = {}

    def index(self, rgb: tuple[float, float, float]) -> int:
        return self.index_of.setdefault(rgb, len(self.index_of) + 1)

    def table_group(self, palette_id: str) -> dict[str, Any]:
        return {"class": "Colour_Table_Group", "id": palette_id,
                "fields": {"primary_table_index": 1, "table_size": len(self.index_of)},
                "components": [{"class": "Colour_Table",
                                "components": [_primitive_colour(rgb) for rgb in self.index_of]}]}


def _primitive_colour(rgb: tuple[float, float, float]) -> dict[str, Any]:
    return {"class": "Primitive_Colour", "components": [
        {"class": "Emissive_Colour",
         "fields": {"colour_model": "SE_COLRMOD_RGB", "red": rgb[0], "green": rgb[1], "blue": rgb[2]}}]}


def _colour(colour: _Colour, mapping: str, palette: _Palette, palette_id: str) -> dict[str, Any]:
    if colour.full_intensity == 1.0:
        return {"class": "Inline_Colour", "fields": {"colour_mapping": [mapping]},
                "components": [_primitive_colour(colour.rgb)]}
    return {"class": "Colour_Index", "associations": [palette_id],
            "fields": {"colour_mapping": [mapping], "index": palette.index(colour.rgb),
                       "intensity_level": colour.full_intensity}}


def _lrp(light: _Light) -> dict[str, Any]:
    v = {name: (light.values[name] if light.values[name] is not None else _LRP_DEFAULTS[name])
         for name in _LRP_FIELDS}
    lrp: dict[str, Any] = {"class": "Light_Rendering_Properties", "fields": {
        "display_type": str(v["sedris:lrp:displayType"]),
        "light_diameter": float(v["sedris:lrp:lightDiameter"]),
        "light_extinguishing_range": float(v["sedris:lrp:lightExtinguishingRange"]),
        "random_area_light": bool(v["sedris:lrp:randomAreaLight"]),
        "active_light_value": bool(v["sedris:lrp:activeLightValue"]),
        "candela_value": float(v["sedris:lrp:candelaValue"]),
    }}
    if light.directional_class == "Pyramid_Directional_Light":
        values = light.values
        lrp["components"] = [{
            "class": "Pyramid_Directional_Light",
            "fields": {"use_full_intensity": bool(values["sedris:pyramid:useFullIntensity"]),
                       "minimum_colour_intensity": float(values["sedris:pyramid:minimumColourIntensity"]),
                       "invisible_behind": bool(values["sedris:pyramid:invisibleBehind"])},
            "components": [{
                "class": "Lobe_Data",
                "fields": {"horizontal_width": float(values["sedris:lobe:horizontalWidth"]),
                           "vertical_width": float(values["sedris:lobe:verticalWidth"])},
                "components": [
                    {"class": "Reference_Vector", "fields": {
                        "vector_type": "SE_REFVEC_LIGHT_DIRECTION",
                        "unit_vector": list(_vec3(values["sedris:lobe:lightDirection"]))}},
                    {"class": "Reference_Vector", "fields": {
                        "vector_type": "SE_REFVEC_VERTICAL_AXIS",
                        "unit_vector": list(_vec3(values["sedris:lobe:verticalAxis"]))}},
                ]}]}]
    return lrp


def _transmittal(name: str, srf: str, lights: list[_Light]) -> dict[str, Any]:
    taken_ids = {light.source_id for light in lights}
    palette_id = PALETTE_ID
    n = 2
    while palette_id in taken_ids:
        palette_id = f"{PALETTE_ID}_{n}"
        n += 1
    palette = _Palette()
    objects: list[dict[str, Any]] = []
    used_ids: dict[str, int] = {}
    for light in lights:
        point_id = light.source_id
        if point_id in used_ids:  # only across groups of one stage: ids are unique within a transmittal
            used_ids[point_id] += 1
            point_id = f"{point_id}#{used_ids[light.source_id]}"
        else:
            used_ids[point_id] = 1
        components = [{"class": "Location_3D", "fields": {"coordinates": list(light.position)}}, _lrp(light),
                      _colour(light.primary, PRIMARY, palette, palette_id)]
        if light.secondary is not None:
            components.append(_colour(light.secondary, SECONDARY, palette, palette_id))
        objects.append({"class": "Point", "id": point_id, "components": components})
    if palette.index_of:
        objects.append(palette.table_group(palette_id))
    return {"format": FORMAT, "name": name, "srf": srf, "objects": objects}
