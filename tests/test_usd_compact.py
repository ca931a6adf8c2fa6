"""The compact layout: lights of one kind inherit a shared class prim under /_sedris_types and author only their
placement, id and lobe vectors; through Usd.Stage every light composes to exactly what the flat layout writes.

Also here: the golden compact stage of a bundled sample, the progress callback and the writer's memory (it keeps no
Python objects per light while it writes)."""
from __future__ import annotations

import dataclasses
import gc
import math
import os
import random
import shutil
import tracemalloc
from collections.abc import Sequence
from pathlib import Path

import pytest
from pxr import Gf, Sdf, Usd, UsdGeom, UsdLux

from sedris_light.lights import Light, LightColour, Lobe
from sedris_light.usd import LightGroup, LightSamples, write_stage, writer
from sedris_light.usd.attributes import OWN, SECTIONS, AttributeMemo, Where, exact_bytes, light_attributes
from sedris_light.usd.frames import enu_frame
from sedris_light.usd.naming import TYPES_ROOT
from test_usd_helpers import (GEOCENTRIC, LSR, assert_valid, omni_light, run_with_plugin, seed_example_1,
                              seed_example_2, varied_lights)

SAMPLES = Path(__file__).resolve().parents[1] / "samples"
GOLDEN = Path(__file__).resolve().parent / "golden"
OWN_NAMES = {attribute.name for _, rows in SECTIONS for attribute, _ in rows if attribute.part == OWN}

api = pytest.importorskip("sedris_light.api")


# -- what a client sees ---------------------------------------------------------------------------------------------

def _exact(value):
    """A value as something that compares equal only when the values are the same bit for bit."""
    if isinstance(value, float):
        return value.hex()  # tells -0.0 from 0.0, and NaN equals NaN
    if isinstance(value, (Gf.Quatd, Gf.Quatf)):
        return ("quat", _exact(value.GetReal()), _exact(value.GetImaginary()))
    if isinstance(value, (str, bytes)) or value is None or isinstance(value, (bool, int)):
        return (type(value).__name__, value)
    if hasattr(value, "__len__"):
        return (type(value).__name__, tuple(_exact(v) for v in value))
    return (type(value).__name__, repr(value))


def composed_lights(path) -> dict[str, tuple]:
    """Per light prim: its type, its applied schemas, and every attribute (authored or a schema's fallback) with
    its type, variability, whether it is authored, and its value."""
    stage = Usd.Stage.Open(str(path))
    lights = {}
    for prim in stage.Traverse():
        if not prim.IsA(UsdLux.SphereLight):
            continue
        attributes = {a.GetName(): (str(a.GetTypeName()), a.GetVariability(), a.IsCustom(), a.HasAuthoredValue(),
                                    _exact(a.Get()))
                      for a in prim.GetAttributes()}
        world = UsdGeom.Xformable(prim).ComputeLocalToWorldTransform(Usd.TimeCode.Default())
        lights[str(prim.GetPath())] = (prim.GetTypeName(), tuple(prim.GetPrimTypeInfo().GetAppliedAPISchemas()),
                                       prim.GetSpecifier(), attributes, _exact(world))
    return lights


def _write_both(tmp_path, groups, suffix=".usdc", **options):
    flat, compact = tmp_path / f"flat{suffix}", tmp_path / f"compact{suffix}"
    write_stage(groups, flat, sources=["a.json"], version="t", layout="flat", **options)
    summary = write_stage(groups, compact, sources=["a.json"], version="t", layout="compact", **options)
    return flat, compact, summary


def _assert_same_lights(flat, compact):
    flat_lights, compact_lights = composed_lights(flat), composed_lights(compact)
    assert list(flat_lights) == list(compact_lights)
    for path, expected in flat_lights.items():
        assert compact_lights[path] == expected, path


# -- scenes ---------------------------------------------------------------------------------------------------------

def _unit(rng):
    while True:
        v = (rng.gauss(0, 1), rng.gauss(0, 1), rng.gauss(0, 1))
        n = math.hypot(*v)
        if n > 1e-3:
            return (v[0] / n, v[1] / n, v[2] / n)


def _random_kind(rng) -> dict:
    """The values lights of one kind share. Zeros are sometimes -0.0: a type must not mistake one for the other."""
    zero = rng.choice([0.0, -0.0])
    directional = rng.random() < 0.75
    return {
        "lobe": (rng.uniform(0.01, 2 * math.pi), rng.choice([rng.uniform(0.01, 2 * math.pi), 1.04]))
        if directional else None,
        "use_full_intensity": rng.random() < 0.5 if directional else False,
        "minimum_colour_intensity": rng.choice([zero, 0.2]) if directional else 0.0,
        "invisible_behind": rng.random() < 0.5 if directional else False,
        "primary": LightColour((rng.random(), rng.choice([1.0, zero]), rng.random()), rng.choice([1.0, 0.9, 0.35])),
        "secondary": LightColour((1.0, 0.0, 0.0), rng.choice([1.0, 0.5])) if rng.random() < 0.4 else None,
        "display_type": rng.choice(["SE_PTLTDISPTYP_RASTER", "SE_PTLTDISPTYP_CALLIGRAPHIC"]),
        "light_diameter": rng.choice([zero, 0.3]),
        "light_extinguishing_range": rng.choice([0.0, 12000.0]),
        "random_area_light": rng.random() < 0.3,
        "active_light_value": rng.random() < 0.3,
        "candela_value": rng.choice([zero, 1200.0, rng.uniform(0, 5000)]),
        "samples": rng.choice(["none", "angles", "observers"]),
        "ies": rng.random() < 0.3,
    }


def random_scene(seed: int, count: int, srf: str = LSR):
    """``count`` lights of a few kinds, each with its own position, direction and id; per kind, samples at fixed
    angles (the same for every light of the kind), at observers (different for every light) or none, and maybe an
    IES file. Returns (lights, samples mapping, IES assets mapping)."""
    rng = random.Random(seed)
    kinds = [_random_kind(rng) for _ in range(rng.randint(1, 5))]
    angle_samples = {}
    base = (6378137.0, 1000.0, -2000.0) if srf == GEOCENTRIC else (0.0, 0.0, 0.0)
    lights, samples, ies = [], {}, {}
    for index in range(count):
        number = rng.randrange(len(kinds))
        kind = kinds[number]
        lobe = None
        if kind["lobe"] is not None:
            direction = _unit(rng)
            axis = _unit(rng)
            while abs(sum(a * b for a, b in zip(direction, axis))) > 0.99:
                axis = _unit(rng)
            lobe = Lobe(kind["lobe"][0], kind["lobe"][1], direction, axis)
        position = tuple(b + rng.uniform(-4000, 4000) for b in base)
        light_id = rng.choice([f"L{index}", f"L{index}", None, "dup", f"x y {index}"])
        fields = {k: v for k, v in kind.items() if k not in ("lobe", "samples", "ies")}
        lights.append(Light(id=light_id, pointer=f"/objects/{index}", position=position,
                            directional_class="Pyramid_Directional_Light" if lobe else "Light_Rendering_Properties",
                            lobe=lobe, **fields))
        if kind["samples"] == "angles":
            if number not in angle_samples:
                n = rng.randint(1, 6)
                angle_samples[number] = LightSamples(
                    [rng.uniform(-1, 1) for _ in range(n)], [rng.choice([0.0, -0.0, 0.5]) for _ in range(n)],
                    [rng.random() for _ in range(n)], [rng.choice(["primary", "secondary", "none"]) for _ in range(n)])
            samples[(0, index)] = angle_samples[number]
        elif kind["samples"] == "observers":
            n = rng.randint(1, 4)
            samples[(0, index)] = LightSamples(
                [rng.choice([math.nan, rng.uniform(-1, 1)]) for _ in range(n)], [rng.uniform(-1, 1) for _ in range(n)],
                [rng.choice([0.0, 1.0, rng.random()]) for _ in range(n)], ["primary"] * n)
        if kind["ies"] and lobe is not None:
            ies[(0, index)] = f"./scene_ies/lobe_{number}.ies"
    return lights, samples, ies


def _compose_with_ies(tmp_path, lights, samples, ies, srf=LSR, suffix=".usdc", scale=False,
                      intensity="photometric"):
    """Both layouts of the scene, the IES assets given directly (as write_stage hands them to the layer)."""
    for asset in set(ies.values()):  # present, so that validation resolves them
        (tmp_path / asset).parent.mkdir(exist_ok=True)
        (tmp_path / asset).write_text("IESNA:LM-63-2002\n")
    paths = []
    for layout in ("flat", "compact"):
        layer = Sdf.Layer.CreateAnonymous(suffix)
        writer.author_layer(layer, [LightGroup("scene", srf, lights)], srf=srf, sources=["a.json"], version="t",
                            samples=lambda gi, li, light: samples.get((gi, li)), ies_assets=ies,
                            scale_intensity_by_candela=scale, layout=layout, intensity=intensity)
        path = tmp_path / f"{layout}{suffix}"
        assert layer.Export(str(path))
        paths.append(path)
    return paths


# -- every light composes as in the flat layout ---------------------------------------------------------------------

@pytest.mark.parametrize("name", sorted(p.name for p in SAMPLES.glob("*.json")) +
                         sorted(p.name for p in SAMPLES.glob("*.xml")))
def test_bundled_samples_compose_as_the_flat_layout(tmp_path, name):
    loaded = api.load(SAMPLES / name)
    group = loaded.light_group()
    flat, compact, summary = _write_both(tmp_path, [group], suffix=".usda")
    assert summary.layout == "compact" and 0 < summary.type_count <= len(group.lights)
    assert_valid(compact)
    _assert_same_lights(flat, compact)


@pytest.mark.parametrize("seed", range(14))
def test_random_scenes_compose_as_the_flat_layout(tmp_path, seed):
    srf = GEOCENTRIC if seed % 3 == 2 else LSR
    lights, samples, ies = random_scene(seed, count=random.Random(seed).randint(1, 60), srf=srf)
    # Both mappings: relative (scaled by candela or not) for every other seed.
    flat, compact = _compose_with_ies(tmp_path, lights, samples, ies, srf=srf,
                                      suffix=".usda" if seed % 2 else ".usdc", scale=seed % 4 == 1,
                                      intensity="relative" if seed % 2 else "photometric")
    _assert_same_lights(flat, compact)
    if seed < 4:
        assert_valid(compact)


def test_the_comparison_sees_a_difference(tmp_path):
    # The negative control: a light whose inherited value is overridden wrongly is caught.
    lights = [seed_example_1(id="a"), seed_example_1(id="b")]
    flat, compact, _ = _write_both(tmp_path, [LightGroup("g", LSR, lights)], suffix=".usda")
    text = compact.read_text().replace('custom string sedris:sourceId = "b"',
                                       'custom string sedris:sourceId = "b"\n'
                                       '                custom double sedris:lrp:candelaValue = -0.0')
    assert "candelaValue = -0.0" in text
    compact.write_text(text)
    with pytest.raises(AssertionError):
        _assert_same_lights(flat, compact)


def test_zero_and_negative_zero_are_different_types(tmp_path):
    a = seed_example_1(id="a")
    b = dataclasses.replace(seed_example_1(id="b"), minimum_colour_intensity=-0.0)
    c = dataclasses.replace(seed_example_1(id="c"), candela_value=-0.0)
    flat, compact, summary = _write_both(tmp_path, [LightGroup("g", LSR, [a, b, c])], suffix=".usda")
    assert summary.type_count == 3
    _assert_same_lights(flat, compact)
    stage = Usd.Stage.Open(str(compact))
    values = [stage.GetPrimAtPath(f"/World/g/Lights_0000/{n}").GetAttribute(
        "sedris:pyramid:minimumColourIntensity").Get() for n in "abc"]
    assert [math.copysign(1.0, v) for v in values] == [1.0, -1.0, 1.0]


def _moved(light: Light, rng: random.Random) -> Light:
    """The light with another id, pointer and place and other lobe and source vectors: what its own values hold."""
    def turned(v):
        return None if v is None else tuple(x + rng.uniform(-0.1, 0.1) for x in v)
    lobe, source = light.lobe, light.source
    if lobe is not None:
        lobe = dataclasses.replace(lobe, light_direction=turned(lobe.light_direction),
                                   vertical_axis=turned(lobe.vertical_axis),
                                   light_direction_as_read=turned(lobe.light_direction_as_read))
    if source is not None:
        source = dataclasses.replace(source, direction=turned(source.direction),
                                     direction_as_read=turned(source.direction_as_read))
    return dataclasses.replace(light, id=rng.choice([None, f"moved-{rng.random()}"]),
                               pointer=f"/objects/{rng.random()}", position=turned(light.position),
                               location_as_read=turned(light.location_as_read),
                               lobe=lobe, source=source)


def _parts(attributes):
    return (attributes.prim_type, attributes.api_schemas, attributes.sections, attributes.type_key(),
            *([(a.name, exact_bytes(v)) for a, v in getattr(attributes, part)]
              for part in ("shared", "own", "typical")))


@pytest.mark.parametrize("seed", range(6))
def test_the_attribute_memo_gives_every_light_the_values_of_its_own(seed):
    rng = random.Random(seed)
    srf = GEOCENTRIC if seed % 2 else LSR
    lights = random_scene(seed, count=60, srf=srf)[0] + varied_lights(30, srf=srf, seed=seed)
    for name in ("light-sources.json", "runway-geodetic.json", "approach-flashers.json", "runway-strobes.json"):
        lights += api.load(SAMPLES / name).lights
    again = [_moved(light, rng) for light in lights]
    # A light that differs from another in one value of its kind only (-0.0 is not 0.0) has values of its own.
    numbers = ("minimum_colour_intensity", "candela_value", "light_diameter", "light_extinguishing_range",
               "plane_angular_offset", "upper_plane_angular_offset", "lower_plane_angular_offset")
    flags = ("use_full_intensity", "invisible_behind", "random_area_light", "active_light_value", "has_plane",
             "twinkling")
    other = []
    for light in lights:
        name = rng.choice(numbers + flags)
        value = getattr(light, name)
        changed = (not value) if name in flags else (-value if value == 0.0 else value * 0.5)
        other.append(dataclasses.replace(light, **{name: changed}))
    signed = [dataclasses.replace(light, candela_value=-0.0) for light in lights if light.candela_value == 0.0]
    assert signed
    wheres = [Where(), Where((10.0, -20.0, 3.0), photometric=True), Where(ies_asset="./scene_ies/lobe_0.ies"),
              Where((6378137.0, 1000.0, -2000.0), None, None, True, enu_frame((6378137.0, 1000.0, -2000.0)), True),
              # the options of the second, another origin and a frame: what only the own part reads
              Where((6378137.0, 1000.0, -2000.0), None, None, False, enu_frame((6378137.0, 1000.0, -2000.0)), True)]
    for where in wheres:
        memo = AttributeMemo()
        stream = lights + again + other + signed + lights
        for light in stream:
            assert _parts(memo.attributes(light, where)) == _parts(light_attributes(light, where)), light
        assert len(memo._held) < len(stream) * 0.6   # the lights moved were given their first's shared part
    # One memo across the options that change shared values (the intensity mapping, the IES asset).
    memo = AttributeMemo()
    for light in lights:
        for where in wheres:
            assert _parts(memo.attributes(light, where)) == _parts(light_attributes(light, where)), light


# -- the table ------------------------------------------------------------------------------------------------------

def test_the_table_authors_every_schema_attribute_and_only_placement_id_and_lobe_vectors_are_own():
    from sedris_light.usd import schema
    from sedris_light.usd.attributes import attribute_names
    names = attribute_names()
    assert len(names) == len(set(names))
    # The writer adds the ENU frame's exact location to the rare light that needs it, and a geographic light's
    # coordinates as read, outside the table: a light's own values that must not make a compact type of their own.
    assert {n for n in names if n.startswith("sedris:")} == \
        {a.name for a in schema.LIGHT_ATTRIBUTES} - {"sedris:frame:geocentricLocation", "sedris:location"}
    # An Infinite_Light's direction is its lobe vector (it has no Lobe_Data): its own, like the lobes'.
    assert OWN_NAMES == {"xformOp:translate", "xformOp:orient", "sedris:sourceId", "sedris:lobe:lightDirection",
                         "sedris:lobe:verticalAxis", "sedris:source:lightDirection"}


# -- the structure of a compact stage -------------------------------------------------------------------------------

def _specs(layer: Sdf.Layer, root: str):
    found = []
    layer.Traverse(Sdf.Path(root), lambda path: found.append(path) if path.IsPrimPath() else None)
    return [layer.GetPrimAtPath(p) for p in found]


def test_lights_inherit_one_class_per_kind_and_author_only_their_own_values(tmp_path):
    kinds = [seed_example_1, seed_example_2, omni_light]
    lights = [kinds[i % 3](id=f"L{i}", position=(float(i), 2.0 * i, 0.5)) for i in range(30)]
    lights += varied_lights(8)  # all different: one type each
    path = tmp_path / "scene.usda"
    summary = write_stage([LightGroup("g", LSR, lights)], path, sources=[], version="t")
    assert summary.type_count == 3 + 8
    layer = Sdf.Layer.FindOrOpen(str(path))

    root = layer.GetPrimAtPath(f"/{TYPES_ROOT}")
    assert root.specifier == Sdf.SpecifierClass and root.typeName == ""
    assert [p.name for p in layer.rootPrims] == ["World", TYPES_ROOT]
    types = list(root.nameChildren)
    assert len(types) == summary.type_count
    assert all(t.specifier == Sdf.SpecifierClass and t.typeName == "SphereLight" for t in types)
    assert [t.name for t in types][:3] == ["Pyramid_Directional_Light_0000", "Pyramid_Directional_Light_0001",
                                           "Light_Rendering_Properties_0000"]
    counts = {t.path: t.GetInfo("customData")["sedris_light"]["typeLightCount"] for t in types}
    assert sum(counts.values()) == len(lights)
    assert list(counts.values())[:3] == [10, 10, 10]
    for t in types:
        assert set(t.attributes.keys()).isdisjoint(OWN_NAMES)
        assert "xformOpOrder" in t.attributes

    light_specs = [s for s in _specs(layer, "/World") if s.path.pathElementCount == 4]
    assert len(light_specs) == len(lights)
    for spec, light in zip(light_specs, lights):
        assert spec.specifier == Sdf.SpecifierDef and spec.typeName == ""
        assert not spec.HasInfo("apiSchemas")
        (inherited,) = spec.inheritPathList.prependedItems
        assert inherited in counts
        own = {"xformOp:translate", "xformOp:orient", "sedris:sourceId"}
        if light.lobe is not None:
            own |= {"sedris:lobe:lightDirection", "sedris:lobe:verticalAxis"}
        assert set(spec.attributes.keys()) == own
    # Lights of one kind share a type; the types hold what lights would otherwise repeat.
    by_type = {}
    for spec, light in zip(light_specs[:30], lights[:30]):
        by_type.setdefault(spec.inheritPathList.prependedItems[0], set()).add(light.lobe and light.lobe.vertical_width)
    assert len(by_type) == 3 and all(len(v) == 1 for v in by_type.values())


def test_composed_type_and_schemas_come_through_the_class(tmp_path):
    path = tmp_path / "scene.usdc"
    write_stage([LightGroup("g", LSR, [seed_example_1(), omni_light()])], path, sources=[], version="t")
    stage = Usd.Stage.Open(str(path))
    directional = stage.GetPrimAtPath("/World/g/Lights_0000/L")
    omni = stage.GetPrimAtPath("/World/g/Lights_0000/_objects_1")
    assert directional.GetTypeName() == omni.GetTypeName() == "SphereLight"
    assert directional.IsA(UsdLux.SphereLight) and directional.HasAPI(UsdLux.ShapingAPI)
    assert not omni.HasAPI(UsdLux.ShapingAPI)
    assert list(directional.GetPrimTypeInfo().GetAppliedAPISchemas()) == ["ShapingAPI", "SedrisLightAPI"]
    assert list(omni.GetPrimTypeInfo().GetAppliedAPISchemas()) == ["SedrisLightAPI"]
    assert list(UsdGeom.Xformable(directional).GetXformOpOrderAttr().Get()) == ["xformOp:translate", "xformOp:orient"]
    # No client draws the types: the default traversal does not see them.
    assert [p.GetPath().pathString for p in stage.Traverse() if p.IsA(UsdLux.SphereLight)] == \
        ["/World/g/Lights_0000/L", "/World/g/Lights_0000/_objects_1"]
    assert all(p.IsAbstract() for p in stage.GetPrimAtPath(f"/{TYPES_ROOT}").GetAllChildren())


_SCHEMA_THROUGH_INHERITS = r"""
import json, sys
from pxr import Usd
stage = Usd.Stage.Open(sys.argv[1])
print(json.dumps({str(p.GetPath()): [p.HasAPI("SedrisLightAPI"), list(p.GetAppliedSchemas()),
                                     p.GetPrimDefinition().GetPropertyDefinition("sedris:class") is not None]
                  for p in stage.Traverse() if p.GetTypeName() == "SphereLight"}))
"""


def test_the_codeless_schema_applies_to_lights_through_their_class(tmp_path):
    import json
    path = tmp_path / "scene.usda"
    write_stage([LightGroup("g", LSR, [seed_example_1(), omni_light()])], path, sources=[], version="t")
    result = run_with_plugin(_SCHEMA_THROUGH_INHERITS, str(path))
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    assert set(report) == {"/World/g/Lights_0000/L", "/World/g/Lights_0000/_objects_1"}
    for has_api, applied, defined in report.values():
        assert has_api and "SedrisLightAPI" in applied and defined
    assert "ShapingAPI" in report["/World/g/Lights_0000/L"][1]


def test_the_same_input_gives_the_same_bytes(tmp_path):
    lights, samples, ies = random_scene(5, 200)
    for suffix in (".usda", ".usdc"):
        first, second = tmp_path / f"a{suffix}", tmp_path / f"b{suffix}"
        for path in (first, second):
            write_stage([LightGroup("g", LSR, lights)], path, sources=["x"], version="t", samples=samples)
        assert first.read_bytes() == second.read_bytes()


# -- samples and IES files ------------------------------------------------------------------------------------------

def test_angle_samples_go_on_the_type_and_observer_samples_on_each_light(tmp_path):
    lights = [seed_example_1(id=f"A{i}") for i in range(4)] + [seed_example_2(id=f"B{i}") for i in range(3)] + \
        [omni_light(id="C")]
    shared = LightSamples([0.0, 0.177], [0.0, 0.0], [0.9, 0.9 * (0.52 - 0.177) / 0.52], ["primary", "primary"])
    samples = {(0, i): shared for i in range(4)}
    samples.update({(0, 4 + i): LightSamples([0.1 * i], [0.0], [1.0], ["primary"]) for i in range(3)})
    # C has no samples; nor has A's kind without them, which must not inherit any.
    flat, compact, summary = _write_both(tmp_path, [LightGroup("g", LSR, lights)], suffix=".usda", samples=samples)
    _assert_same_lights(flat, compact)
    assert summary.type_count == 3
    layer = Sdf.Layer.FindOrOpen(str(compact))
    chunk = "/World/g/Lights_0000"
    a_type, b_type = (layer.GetPrimAtPath(f"/{TYPES_ROOT}/Pyramid_Directional_Light_000{n}") for n in (0, 1))
    assert list(a_type.attributes["sedris:samples:intensity"].default) == list(shared.intensity)
    assert all("sedris:samples:intensity" not in layer.GetPrimAtPath(f"{chunk}/A{i}").attributes for i in range(4))
    # B's samples differ per light: the type holds the first's, the others their own.
    assert list(b_type.attributes["sedris:samples:horizontalAngle"].default) == [0.0]
    assert "sedris:samples:horizontalAngle" not in layer.GetPrimAtPath(f"{chunk}/B0").attributes
    for i in (1, 2):
        own = layer.GetPrimAtPath(f"{chunk}/B{i}").attributes
        assert list(own["sedris:samples:horizontalAngle"].default) == [0.1 * i]
        assert "sedris:samples:colourSource" not in own  # equal to the type's
    stage = Usd.Stage.Open(str(compact))
    assert not stage.GetPrimAtPath(f"{chunk}/C").GetAttribute("sedris:samples:intensity").HasAuthoredValue()


def test_a_light_without_samples_never_inherits_some(tmp_path):
    lights = [seed_example_1(id="with"), seed_example_1(id="without")]
    flat, compact, summary = _write_both(tmp_path, [LightGroup("g", LSR, lights)],
                                         samples={(0, 0): LightSamples([0.0], [0.0], [0.9], ["primary"])})
    assert summary.type_count == 2
    _assert_same_lights(flat, compact)
    stage = Usd.Stage.Open(str(compact))
    prim = stage.GetPrimAtPath("/World/g/Lights_0000/without")
    assert not [a for a in prim.GetAttributes() if a.GetName().startswith("sedris:samples:")]


def test_ies_files_go_on_the_type(tmp_path):
    lights = [seed_example_1(id=f"A{i}") for i in range(5)] + [seed_example_2(id="B")]
    target = tmp_path / "scene.usda"
    summary = write_stage([LightGroup("g", LSR, lights)], target, sources=[], version="t", ies_tolerance=0.05)
    assert len(summary.ies_files) == 2 and summary.type_count == 2
    assert_valid(target)
    text = target.read_text()
    assert text.count("inputs:shaping:ies:file") == 2
    stage = Usd.Stage.Open(str(target))
    files = {stage.GetPrimAtPath(f"/World/g/Lights_0000/{n}").GetAttribute("inputs:shaping:ies:file").Get().path
             for n in ["A0", "A4", "B"]}
    assert len(files) == 2 and all((tmp_path / f).resolve().exists() for f in files)


# -- the golden compact stage ---------------------------------------------------------------------------------------

def test_compact_golden_of_the_aggregate_sample(tmp_path):
    # Regenerate (after an intended change, and review the diff):
    #   SEDRIS_LIGHT_UPDATE_GOLDEN=1 python -m pytest tests/test_usd_compact.py -k golden
    loaded = api.load(SAMPLES / "aggregate-example.json")
    written = tmp_path / "usd_aggregate_example_compact.usda"
    write_stage([loaded.light_group()], written,
                sources=["aggregate-example.json"], version="golden", intensity="relative")
    assert_valid(written)
    golden = GOLDEN / written.name
    if os.environ.get("SEDRIS_LIGHT_UPDATE_GOLDEN") == "1":
        shutil.copyfile(written, golden)
    assert golden.exists(), f"missing {golden}; regenerate as this test says"

    def printed(path):
        return Sdf.Layer.OpenAsAnonymous(str(path)).ExportToString()

    assert printed(written) == printed(golden)
    assert "class SphereLight" in golden.read_text() and "inherits" in golden.read_text()


# -- options --------------------------------------------------------------------------------------------------------

def test_an_unknown_layout_is_refused(tmp_path):
    with pytest.raises(ValueError, match="unknown layout 'dense'"):
        write_stage([LightGroup("g", LSR, [seed_example_1()])], tmp_path / "x.usda", sources=[], version="t",
                    layout="dense")
    assert list(tmp_path.iterdir()) == []


def test_empty_stage_has_no_types(tmp_path):
    path = tmp_path / "empty.usda"
    summary = write_stage([], path, sources=[], version="t")
    assert summary.type_count == 0
    assert_valid(path)
    assert TYPES_ROOT not in path.read_text()


@pytest.mark.parametrize("layout", ["compact", "flat"])
def test_progress_reports_writing_per_chunk_then_saving(tmp_path, layout):
    calls = []
    lights = [seed_example_1(id=f"L{i}") for i in range(2345)] + [omni_light(id="o")]
    write_stage([LightGroup("a", LSR, lights[:2000]), LightGroup("b", LSR, lights[2000:])], tmp_path / "x.usdc",
                sources=[], version="t", layout=layout, progress=lambda *call: calls.append(call))
    total = len(lights)
    assert calls == [("writing", 0, total), ("writing", 1000, total), ("writing", 2000, total),
                     ("writing", 2346, total), ("saving", 0, 1), ("saving", 1, 1)]


def test_a_progress_callback_that_raises_leaves_no_output(tmp_path):
    target = tmp_path / "x.usda"
    target.write_text("previous output")

    def stop(stage, done, total):
        if stage == "saving":
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        write_stage([LightGroup("a", LSR, [seed_example_1()])], target, sources=[], version="t", progress=stop)
    assert target.read_text() == "previous output"
    assert sorted(os.listdir(tmp_path)) == ["x.usda"]


# -- memory ---------------------------------------------------------------------------------------------------------

class _LightsOnDemand(Sequence):
    """Lights made when asked for and not kept: what the writer keeps alive is then the writer's own doing."""

    def __init__(self, count: int):
        self._count = count

    def __len__(self):
        return self._count

    def __getitem__(self, index):
        if isinstance(index, slice):
            raise TypeError("no slices")
        if not 0 <= index < self._count:
            raise IndexError(index)
        angle = index * 0.001
        return Light(id=f"runway-{index:06d}", pointer=f"/objects/{index}",
                     position=(float(index), 1.0, 2.0), directional_class="Pyramid_Directional_Light",
                     lobe=Lobe(0.35, 0.12, (math.cos(angle), math.sin(angle), 0.0), (0.0, 0.0, 1.0)),
                     use_full_intensity=False, minimum_colour_intensity=0.1, invisible_behind=index % 2 == 0,
                     primary=LightColour((1.0, 1.0, 1.0), 1.0), secondary=None, candela_value=10000.0)


def _python_peak_while_writing(tmp_path, count: int, layout: str) -> int:
    gc.collect()
    tracemalloc.start()
    try:
        baseline = tracemalloc.get_traced_memory()[0]
        write_stage([LightGroup("g", LSR, _LightsOnDemand(count))], tmp_path / f"m{count}{layout}.usdc", sources=[],
                    version="t", layout=layout)
        return tracemalloc.get_traced_memory()[1] - baseline
    finally:
        tracemalloc.stop()


@pytest.mark.parametrize("layout", ["compact", "flat"])
def test_the_writer_keeps_no_python_objects_per_light(tmp_path, layout):
    # The layer is C++ (not traced); what Python holds while writing grows by no more than a name per light
    # (names stay unique across a group's chunks), not by a light's values.
    small = _python_peak_while_writing(tmp_path, 1000, layout)
    large = _python_peak_while_writing(tmp_path, 4000, layout)
    per_light = (large - small) / 3000
    assert per_light < 250, (small, large)


# -- import ---------------------------------------------------------------------------------------------------------

def test_import_reads_a_compact_stage_as_a_flat_one(tmp_path):
    from sedris_light.usd import read_stage
    lights, _, _ = random_scene(3, 40)
    flat, compact, _ = _write_both(tmp_path, [LightGroup("g", LSR, lights)])
    assert read_stage(compact) == read_stage(flat)
