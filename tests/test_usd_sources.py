"""Light sources as UsdLux prims (sedris_light.usd.sources): a layer authored with its functions, opened with the Usd
API: prim types, schemas, colours, placement, the direction each light shines (its local -Z through its world
transform), the sedris: attributes, UsdValidation, and the way back through source_from_attributes.
"""
from __future__ import annotations

import dataclasses
import json
import math

import pytest
from pxr import Gf, Sdf, Usd, UsdLux

from conftest import SAMPLES
from sedris_light.api import check_bytes, load
from sedris_light.lights import Light, LightColour, Lobe, Source
from sedris_light.usd import sources as usd_sources
from sedris_light.usd.errors import UsdImportError
from test_usd_helpers import validation_errors

SAMPLE = SAMPLES / "light-sources.json"


def _author(lights, path, origin=(0.0, 0.0, 0.0)):
    layer = Sdf.Layer.CreateAnonymous(".usda")
    layer.defaultPrim = "World"
    layer.pseudoRoot.SetInfo("upAxis", "Z")
    layer.pseudoRoot.SetInfo("metersPerUnit", 1.0)
    world = Sdf.PrimSpec(layer, "World", Sdf.SpecifierDef, "Xform")
    group = Sdf.PrimSpec(world, "group", Sdf.SpecifierDef, "Xform")
    Sdf.AttributeSpec(group, "xformOp:translate", Sdf.ValueTypeNames.Double3).default = Gf.Vec3d(*origin)
    Sdf.AttributeSpec(group, "xformOpOrder", Sdf.ValueTypeNames.TokenArray, Sdf.VariabilityUniform).default = \
        ["xformOp:translate"]
    for k, light in enumerate(lights):
        local = tuple(p - o for p, o in zip(light.position, origin))
        usd_sources.author_source(group, f"light_{k}", light, local)
    assert layer.Export(str(path))
    return Usd.Stage.Open(str(path))


@pytest.fixture(scope="module")
def sample_lights():
    return load(SAMPLE).lights


@pytest.fixture
def stage(tmp_path, sample_lights):
    return _author(sample_lights, tmp_path / "sources.usda")


def _prims(stage):
    return [stage.GetPrimAtPath(f"/World/group/light_{k}") for k in range(len(list(stage.Traverse())) - 2)]


def _close(a, b, tolerance=1e-12):
    return all(abs(x - y) <= tolerance for x, y in zip(a, b))


def test_prim_types_and_schemas(stage, sample_lights):
    for prim, light in zip(_prims(stage), sample_lights):
        expected = {"Infinite_Light": "DistantLight", "Positional_Light": "SphereLight",
                    "Spot_Light": "SphereLight"}[light.directional_class]
        assert prim.GetTypeName() == expected, light.source_id
        assert prim.HasAPI(UsdLux.ShapingAPI) == (light.directional_class == "Spot_Light"), light.source_id
        if expected == "SphereLight":
            sphere = UsdLux.SphereLight(prim)
            assert sphere.GetRadiusAttr().Get() == 0.0 and sphere.GetTreatAsPointAttr().Get() is True
        else:
            assert UsdLux.DistantLight(prim).GetAngleAttr().Get() == 0.0


def test_colour_and_intensity(stage, sample_lights):
    for prim, light in zip(_prims(stage), sample_lights):
        lux = UsdLux.LightAPI(prim)
        assert _close(lux.GetColorAttr().Get(), light.source.diffuse, 1e-7)
        assert lux.GetIntensityAttr().Get() == 1.0


def test_placement_and_direction(stage, sample_lights):
    for prim, light in zip(_prims(stage), sample_lights):
        matrix = UsdLux.BoundableLightBase(prim).ComputeLocalToWorldTransform(Usd.TimeCode.Default())
        assert tuple(matrix.ExtractTranslation()) == light.position, light.source_id
        minus_z = matrix.TransformDir(Gf.Vec3d(0, 0, -1))
        if light.directional_class == "Infinite_Light":
            assert _close(minus_z, light.source.direction), light.source_id
            plus_y = matrix.TransformDir(Gf.Vec3d(0, 1, 0))
            assert plus_y[2] > 0, "an Infinite_Light's local +Y leans to the world's up"
        elif light.directional_class == "Spot_Light":
            assert _close(minus_z, light.lobe.light_direction), light.source_id
            plus_y = matrix.TransformDir(Gf.Vec3d(0, 1, 0))
            f, vertical = light.lobe.light_direction, light.lobe.vertical_axis
            # +Y is the vertical axis made orthogonal to f: in the plane of f and the vertical axis, towards it.
            assert abs(Gf.Dot(plus_y, Gf.Vec3d(*f))) < 1e-12 and Gf.Dot(plus_y, Gf.Vec3d(*vertical)) > 0
        else:
            assert _close(minus_z, (0.0, 0.0, -1.0))


def test_geocentric_placement_is_relative_to_the_group_origin(tmp_path):
    origin = (4.0e6, 3.0e6, 3.5e6)
    light = _spot(position=(origin[0] + 12.5, origin[1] - 3.25, origin[2] + 0.125))
    stage = _author([light], tmp_path / "geo.usda", origin=origin)
    prim = stage.GetPrimAtPath("/World/group/light_0")
    assert tuple(prim.GetAttribute("xformOp:translate").Get()) == (12.5, -3.25, 0.125)
    matrix = UsdLux.BoundableLightBase(prim).ComputeLocalToWorldTransform(Usd.TimeCode.Default())
    assert tuple(matrix.ExtractTranslation()) == light.position


@pytest.mark.parametrize("direction", [(0.0, 0.0, -1.0), (0.0, 0.0, 1.0), (1e-3, 0.0, -1.0), (0.6, 0.0, -0.8),
                                       (1.0, 0.0, 0.0)])
def test_infinite_light_points_right_whatever_its_direction(tmp_path, direction):
    n = math.hypot(*direction)
    direction = tuple(c / n for c in direction)
    light = _infinite(direction)
    stage = _author([light], tmp_path / "sun.usda")
    prim = stage.GetPrimAtPath("/World/group/light_0")
    matrix = UsdLux.BoundableLightBase(prim).ComputeLocalToWorldTransform(Usd.TimeCode.Default())
    assert _close(matrix.TransformDir(Gf.Vec3d(0, 0, -1)), direction)
    quat = prim.GetAttribute("xformOp:orient").Get()
    assert abs(quat.GetLength() - 1.0) < 1e-15


def test_spot_cone_angle_is_the_larger_half_width():
    assert usd_sources.spot_cone_angle_degrees(1.2, 0.8) == pytest.approx(math.degrees(0.6), rel=1e-15)
    assert usd_sources.spot_cone_angle_degrees(0.5, 1.0) == pytest.approx(math.degrees(0.5), rel=1e-15)
    assert usd_sources.spot_cone_angle_degrees(2 * math.pi, 1.0) == 180.0
    assert usd_sources.spot_cone_angle_degrees(0.0, 1.0) == 0.0


def test_spot_shaping_attributes(stage, sample_lights):
    for prim, light in zip(_prims(stage), sample_lights):
        if light.directional_class != "Spot_Light":
            continue
        shaping = UsdLux.ShapingAPI(prim)
        half = max(light.lobe.horizontal_width, light.lobe.vertical_width) / 2
        assert shaping.GetShapingConeAngleAttr().Get() == pytest.approx(math.degrees(half), rel=1e-7)
        assert shaping.GetShapingConeSoftnessAttr().Get() == 0.0


def test_sedris_attributes_hold_the_exact_source(stage, sample_lights):
    for prim, light in zip(_prims(stage), sample_lights):
        get = lambda name: prim.GetAttribute(name).Get()  # noqa: E731
        src = light.source
        assert get("sedris:class") == light.directional_class
        assert get("sedris:sourceId") == light.source_id
        for member in ("ambient", "diffuse", "specular"):
            assert tuple(get(f"sedris:source:{member}")) == getattr(src, member)
            assert prim.GetAttribute(f"sedris:source:{member}").GetTypeName() == Sdf.ValueTypeNames.Color3d
        assert get("sedris:source:applyToChildren") is src.apply_to_children
        assert get("sedris:source:overridePositionalLights") is src.override_positional_lights
        assert get("sedris:source:overrideInfiniteLights") is src.override_infinite_lights
        assert get("sedris:source:activeLightValue") is light.active_light_value
        for attribute in prim.GetAttributes():
            if attribute.GetName().startswith("sedris:"):
                assert attribute.IsCustom(), attribute.GetName()
        if light.directional_class == "Infinite_Light":
            assert tuple(get("sedris:source:lightDirection")) == src.direction
            assert not prim.HasAttribute("sedris:source:radius")
            continue
        assert get("sedris:source:radius") == src.radius
        assert tuple(get("sedris:source:attenuation")) == src.attenuation
        assert prim.GetAttribute("sedris:source:attenuation").GetTypeName() == Sdf.ValueTypeNames.Double3
        if light.directional_class == "Spot_Light":
            assert get("sedris:spot:horizontalDropOffRate") == src.horizontal_drop_off_rate
            assert get("sedris:spot:verticalDropOffRate") == src.vertical_drop_off_rate
            assert get("sedris:lobe:horizontalWidth") == light.lobe.horizontal_width
            assert get("sedris:lobe:verticalWidth") == light.lobe.vertical_width
            assert tuple(get("sedris:lobe:lightDirection")) == light.lobe.light_direction
            assert tuple(get("sedris:lobe:verticalAxis")) == light.lobe.vertical_axis
        else:
            assert not prim.HasAttribute("sedris:spot:horizontalDropOffRate")
            assert not prim.HasAttribute("sedris:lobe:horizontalWidth")


def test_stage_passes_validation(tmp_path, sample_lights):
    path = tmp_path / "sources.usda"
    _author(sample_lights, path)
    assert validation_errors(path) == []


def test_the_attribute_table_declares_every_authored_source_attribute(sample_lights):
    declared = {a.name: a.type_name for a in usd_sources.SOURCE_ATTRIBUTES}
    shared = {"sedris:class", "sedris:sourceId", "sedris:lobe:horizontalWidth", "sedris:lobe:verticalWidth",
              "sedris:lobe:lightDirection", "sedris:lobe:verticalAxis"}
    for light in sample_lights:
        for name, type_name, _, _ in usd_sources.sedris_attributes(light):
            if name not in shared:
                assert declared.get(name) == str(type_name), name


# ---------------------------------------------------------------------------------------------------- the way back

def _read_back(stage, count, srf="LOCAL_SPACE_RECTANGULAR_3D"):
    objects = []
    for k in range(count):
        prim = stage.GetPrimAtPath(f"/World/group/light_{k}")
        matrix = UsdLux.BoundableLightBase(prim).ComputeLocalToWorldTransform(Usd.TimeCode.Default())

        def get(name, prim=prim):
            attribute = prim.GetAttribute(name)
            return attribute.Get() if attribute else None
        objects.append(usd_sources.source_from_attributes(get, tuple(matrix.ExtractTranslation())))
    return {"format": "sedris-light/1", "name": "back", "srf": srf, "objects": objects}


def test_source_from_attributes_gives_sources_that_validate_and_evaluate_the_same(stage, sample_lights):
    tree = _read_back(stage, len(sample_lights))
    loaded = check_bytes(json.dumps(tree).encode(), "back.json")
    assert loaded.ok and loaded.issues == [], [str(i) for i in loaded.issues]
    back = loaded.lights
    assert len(back) == len(sample_lights)
    for original, imported in zip(sample_lights, back):
        # The pointer is where the object sits in its file; an object without an id gets its pointer as id.
        assert imported.id == original.source_id
        assert dataclasses.replace(imported, pointer=original.pointer, id=original.id) == original


def test_source_from_attributes_uses_the_translation_by_default_and_names_what_is_missing(sample_lights):
    light = next(l for l in sample_lights if l.directional_class == "Positional_Light")
    values = {name: value for name, _, value, _ in usd_sources.sedris_attributes(light)}
    values["xformOp:translate"] = light.position
    obj = usd_sources.source_from_attributes(values.get)
    assert obj["components"][0] == {"class": "Location_3D", "fields": {"coordinates": list(light.position)}}
    del values["sedris:source:attenuation"]
    with pytest.raises(UsdImportError, match="sedris:source:attenuation"):
        usd_sources.source_from_attributes(values.get)
    with pytest.raises(UsdImportError, match="not a light source"):
        usd_sources.source_from_attributes({"sedris:class": "Pyramid_Directional_Light"}.get)


def test_a_light_point_is_refused():
    point = dataclasses.replace(_spot(), directional_class="Pyramid_Directional_Light", source=None)
    with pytest.raises(ValueError):
        usd_sources.prim_type(point)


# ------------------------------------------------------------------------------------------------------ helpers

def _spot(position=(1.0, 2.0, 3.0)) -> Light:
    direction = (0.0, 0.6, -0.8)
    return Light(id="spot", pointer="/objects/0", position=position, directional_class="Spot_Light",
                 lobe=Lobe(0.5, 0.3, direction, (0.0, 0.0, 1.0)), use_full_intensity=False,
                 minimum_colour_intensity=0.0, invisible_behind=False, primary=LightColour((1.0, 1.0, 1.0), 1.0),
                 secondary=None, source=Source(ambient=(0.0, 0.0, 0.0), diffuse=(1.0, 1.0, 1.0),
                                               specular=(1.0, 1.0, 1.0), radius=10.0, attenuation=(1.0, 0.0, 0.0)))


def _infinite(direction) -> Light:
    return Light(id="sun", pointer="/objects/0", position=(0.0, 0.0, 0.0), directional_class="Infinite_Light",
                 lobe=None, use_full_intensity=False, minimum_colour_intensity=0.0, invisible_behind=False,
                 primary=LightColour((1.0, 1.0, 0.9), 1.0), secondary=None,
                 source=Source(ambient=(0.0, 0.0, 0.0), diffuse=(1.0, 1.0, 0.9), specular=(1.0, 1.0, 1.0),
                               direction=direction))
