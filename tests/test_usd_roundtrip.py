"""Import (read_stage): a stage that write_stage wrote comes back as a transmittal whose lights are the ones exported:
the same parameters, validating without errors and evaluating the same."""
from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest

from sedris_light.lights import Light, LightColour
from sedris_light.usd import LightGroup, UsdImportError, read_stage, read_stage_groups, write_stage
from test_usd_helpers import GEOCENTRIC, LSR, assert_valid, omni_light, seed_example_1, seed_example_2, varied_lights


def _round_trip(tmp_path, groups, name="scene.usdc") -> dict:
    path = tmp_path / name
    write_stage(groups, path, sources=["in.json"], version="test", layout="flat")
    assert_valid(path)
    return read_stage(path)


def test_seed_example_1_comes_back_as_the_spec_example(tmp_path):
    tree = _round_trip(tmp_path, [LightGroup("pyramid-example-1", LSR, [seed_example_1()])], "seed.usda")
    assert tree == {
        "format": "sedris-light/1", "name": "pyramid-example-1", "srf": LSR,
        "objects": [
            {"class": "Point", "id": "L", "components": [
                {"class": "Location_3D", "fields": {"coordinates": [0.0, 0.0, 0.0]}},
                {"class": "Light_Rendering_Properties",
                 "fields": {"display_type": "SE_PTLTDISPTYP_RASTER", "light_diameter": 0.0,
                            "light_extinguishing_range": 0.0, "random_area_light": False,
                            "active_light_value": False, "candela_value": 0.0},
                 "components": [
                     {"class": "Pyramid_Directional_Light",
                      "fields": {"use_full_intensity": False, "minimum_colour_intensity": 0.0,
                                 "invisible_behind": False},
                      "components": [
                          {"class": "Lobe_Data", "fields": {"horizontal_width": 1.04, "vertical_width": 1.04},
                           "components": [
                               {"class": "Reference_Vector", "fields": {"vector_type": "SE_REFVEC_LIGHT_DIRECTION",
                                                                        "unit_vector": [1.0, 0.0, 0.0]}},
                               {"class": "Reference_Vector", "fields": {"vector_type": "SE_REFVEC_VERTICAL_AXIS",
                                                                        "unit_vector": [0.0, 0.0, 1.0]}}]}]}]},
                {"class": "Colour_Index", "associations": ["sedris_light_palette"],
                 "fields": {"colour_mapping": ["Primary_Light_Rendering_Behaviour"], "index": 1,
                            "intensity_level": 0.9}},
                {"class": "Inline_Colour", "fields": {"colour_mapping": ["Secondary_Light_Rendering_Behaviour"]},
                 "components": [{"class": "Primitive_Colour", "components": [
                     {"class": "Emissive_Colour", "fields": {"colour_model": "SE_COLRMOD_RGB", "red": 1.0,
                                                             "green": 0.0, "blue": 0.0}}]}]}]},
            {"class": "Colour_Table_Group", "id": "sedris_light_palette",
             "fields": {"primary_table_index": 1, "table_size": 1},
             "components": [{"class": "Colour_Table", "components": [
                 {"class": "Primitive_Colour", "components": [
                     {"class": "Emissive_Colour", "fields": {"colour_model": "SE_COLRMOD_RGB", "red": 1.0,
                                                             "green": 1.0, "blue": 1.0}}]}]}]},
        ]}


# -- parameters from the tree, independently of the file readers ---------------------------------------------------

def _component(obj: dict, cls: str) -> list[dict]:
    return [c for c in obj.get("components", []) if c["class"] == cls]


def _colours(point: dict, palettes: dict) -> dict:
    colours = {}
    for obj in point["components"]:
        if obj["class"] == "Inline_Colour":
            emissive = obj["components"][0]["components"][0]["fields"]
            colours[obj["fields"]["colour_mapping"][0]] = ((emissive["red"], emissive["green"], emissive["blue"]), 1.0)
        elif obj["class"] == "Colour_Index":
            (palette_id,) = obj["associations"]
            table = palettes[palette_id]
            assert table["fields"]["table_size"] == len(table["components"][0]["components"])
            entry = table["components"][0]["components"][obj["fields"]["index"] - 1]["components"][0]["fields"]
            colours[obj["fields"]["colour_mapping"][0]] = ((entry["red"], entry["green"], entry["blue"]),
                                                           obj["fields"]["intensity_level"])
    return colours


def _parameters_from_tree(tree: dict) -> list[dict]:
    palettes = {o["id"]: o for o in tree["objects"] if o["class"] == "Colour_Table_Group"}
    result = []
    for point in (o for o in tree["objects"] if o["class"] == "Point"):
        (location,) = _component(point, "Location_3D")
        (lrp,) = _component(point, "Light_Rendering_Properties")
        pyramid = _component(lrp, "Pyramid_Directional_Light")
        colours = _colours(point, palettes)
        entry = {"id": point["id"], "position": tuple(location["fields"]["coordinates"]), **lrp["fields"],
                 "primary": colours["Primary_Light_Rendering_Behaviour"],
                 "secondary": colours.get("Secondary_Light_Rendering_Behaviour")}
        if pyramid:
            (lobe,) = _component(pyramid[0], "Lobe_Data")
            vectors = {v["fields"]["vector_type"]: tuple(v["fields"]["unit_vector"]) for v in lobe["components"]}
            entry.update(pyramid[0]["fields"], **lobe["fields"], direction=vectors["SE_REFVEC_LIGHT_DIRECTION"],
                         axis=vectors["SE_REFVEC_VERTICAL_AXIS"])
        result.append(entry)
    return result


def _parameters_of(light: Light) -> dict:
    entry = {"id": light.source_id, "position": light.position, "display_type": light.display_type,
             "light_diameter": light.light_diameter, "light_extinguishing_range": light.light_extinguishing_range,
             "random_area_light": light.random_area_light, "active_light_value": light.active_light_value,
             "candela_value": light.candela_value,
             "primary": (light.primary.rgb, light.primary.full_intensity),
             "secondary": (light.secondary.rgb, light.secondary.full_intensity) if light.secondary else None}
    if light.lobe is not None:
        entry.update(use_full_intensity=light.use_full_intensity,
                     minimum_colour_intensity=light.minimum_colour_intensity,
                     invisible_behind=light.invisible_behind, horizontal_width=light.lobe.horizontal_width,
                     vertical_width=light.lobe.vertical_width, direction=light.lobe.light_direction,
                     axis=light.lobe.vertical_axis)
    return entry


@pytest.mark.parametrize("srf", [LSR, GEOCENTRIC])
def test_every_light_parameter_comes_back_exactly(tmp_path, srf):
    lights = [seed_example_1(id="a"), seed_example_2(id="b"), omni_light()] + varied_lights(500, srf=srf)
    if srf == GEOCENTRIC:
        lights = [dataclasses.replace(l, position=(l.position[0] + 6.4e6, l.position[1] - 2e5, l.position[2] + 1e6))
                  for l in lights]
    tree = _round_trip(tmp_path, [LightGroup("t", srf, lights)])
    assert tree["srf"] == srf and tree["name"] == "t"
    # Exact, positions included: geocentric ones are the group's origin plus the local translation, in binary64.
    assert _parameters_from_tree(tree) == [_parameters_of(light) for light in lights]
    # The palette holds each distinct colour once.
    (palette,) = [o for o in tree["objects"] if o["class"] == "Colour_Table_Group"]
    entries = [tuple(c["components"][0]["fields"][k] for k in ("red", "green", "blue"))
               for c in palette["components"][0]["components"]]
    assert len(entries) == len(set(entries))


def test_positions_near_a_zero_plane_come_back_exactly(tmp_path):
    # A geocentric scene straddling y = 0 (the Greenwich meridian plane): the origin is 0 on that axis.
    lights = [seed_example_1(id=f"p{i}", position=(6378137.0 + i, y, 1e-300 * i))
              for i, y in enumerate([-3999.5, -1e-9, 0.0, 5e-324, 1e-17, 2.5, 4000.25])]
    tree = _round_trip(tmp_path, [LightGroup("meridian", GEOCENTRIC, lights)])
    assert [p["position"] for p in _parameters_from_tree(tree)] == [light.position for light in lights]


def test_several_groups_become_one_transmittal_or_one_each(tmp_path):
    path = tmp_path / "two.usda"
    write_stage([LightGroup("left", LSR, [seed_example_1(id="L")]),
                 LightGroup("right", LSR, [seed_example_2(id="L"), omni_light()])], path, sources=["a", "b"],
                version="test", layout="flat")
    assert_valid(path)
    merged = read_stage(path)
    assert merged["name"] == "left+right"
    assert [o.get("id") for o in merged["objects"]] == ["L", "L#2", "/objects/1", "sedris_light_palette"]
    per_group = read_stage_groups(path)
    assert [t["name"] for t in per_group] == ["left", "right"]
    assert [[o.get("id") for o in t["objects"]] for t in per_group] == \
        [["L", "sedris_light_palette"], ["L", "/objects/1"]]


def test_palette_id_avoids_point_ids(tmp_path):
    tree = _round_trip(tmp_path, [LightGroup("t", LSR, [seed_example_1(id="sedris_light_palette")])])
    assert [o["id"] for o in tree["objects"]] == ["sedris_light_palette", "sedris_light_palette_2"]
    assert tree["objects"][0]["components"][2]["associations"] == ["sedris_light_palette_2"]


def test_files_that_are_not_sedris_stages_are_refused(tmp_path):
    with pytest.raises(UsdImportError, match="no such file"):
        read_stage(tmp_path / "missing.usda")
    other = tmp_path / "other.usda"
    other.write_text('#usda 1.0\ndef Xform "World" {}\n')
    with pytest.raises(UsdImportError, match="not a stage written by sedris-light"):
        read_stage(other)
    garbage = tmp_path / "garbage.usdc"
    garbage.write_bytes(b"not a crate file")
    with pytest.raises(UsdImportError, match="not a readable USD file"):
        read_stage(garbage)


def test_reading_a_rewritten_file_sees_the_new_content(tmp_path):
    path = tmp_path / "scene.usda"
    write_stage([LightGroup("first", LSR, [seed_example_1()])], path, sources=[], version="test")
    assert read_stage(path)["name"] == "first"
    write_stage([LightGroup("second", LSR, [seed_example_2()])], path, sources=[], version="test")
    assert_valid(path)
    assert read_stage(path)["name"] == "second"


# -- through the project's own reader and numerical core -----------------------------------------------------------

def _check_tree(tree: dict):
    api = pytest.importorskip("sedris_light.api")
    loaded = api.check_bytes(json.dumps(tree).encode("utf-8"), "roundtrip.json")
    errors = [i for i in loaded.issues if i.severity == "error"]
    assert errors == [], errors[:5]
    return loaded.lights


def _close_vectors(a, b) -> bool:
    return all(abs(x - y) <= 4e-16 for x, y in zip(a, b))


@pytest.mark.parametrize("srf", [LSR, GEOCENTRIC])
def test_imported_lights_validate_and_evaluate_the_same(tmp_path, srf):
    numerics = pytest.importorskip("sedris_light.behaviours.pyramid")
    lights = [seed_example_1(id="a"), seed_example_2(id="b"), omni_light()] + varied_lights(120, srf=srf)
    back = _check_tree(_round_trip(tmp_path, [LightGroup("t", srf, lights)]))
    assert len(back) == len(lights)
    rng = np.random.default_rng(5)
    h = rng.uniform(-math.pi / 2 + 1e-9, math.pi / 2 - 1e-9, 2000)
    v = rng.uniform(-math.pi / 2 + 1e-9, math.pi / 2 - 1e-9, 2000)
    for original, imported in zip(lights, back):
        assert imported.id == original.source_id
        assert imported.position == original.position
        assert imported.directional_class == original.directional_class
        assert imported.primary == original.primary and imported.secondary == original.secondary
        for name in ("use_full_intensity", "minimum_colour_intensity", "invisible_behind", "display_type",
                     "light_diameter", "light_extinguishing_range", "random_area_light", "active_light_value",
                     "candela_value"):
            assert getattr(imported, name) == getattr(original, name), name
        if original.lobe is None:
            assert imported.lobe is None
            continue
        assert (imported.lobe.horizontal_width, imported.lobe.vertical_width) == \
            (original.lobe.horizontal_width, original.lobe.vertical_width)
        # Normalised again on read: equal within an ulp or two.
        assert _close_vectors(imported.lobe.light_direction, original.lobe.light_direction)
        assert _close_vectors(imported.lobe.vertical_axis, original.lobe.vertical_axis)
        # Evaluation over angle samples is identical; over observer samples, within docs/EVALUATION.md's accuracy.
        for a, b in zip(numerics.angle_intensity(original, h, v), numerics.angle_intensity(imported, h, v)):
            assert np.array_equal(a, b)
        observers = np.array(original.position) + rng.normal(size=(500, 3)) * 50.0
        (io, so), (ii, si) = (numerics.observer_intensity(light, observers) for light in (original, imported))
        assert np.abs(io - ii).max() <= 1e-12
        assert np.mean(so == si) > 0.99  # only samples within an ulp of an edge may differ


def test_imported_seed_example_keeps_its_colour_index(tmp_path):
    # The primary's full intensity 0.9 survives as a Colour_Index's intensity_level.
    (light,) = _check_tree(_round_trip(tmp_path, [LightGroup("t", LSR, [seed_example_1()])]))
    assert light.primary == LightColour((1.0, 1.0, 1.0), 0.9)
    assert light.secondary == LightColour((1.0, 0.0, 0.0), 1.0)
