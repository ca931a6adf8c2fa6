"""The model: what the builder constructs equals what pydantic validates; defaults; normalisation on read."""
from __future__ import annotations

import json
import math

from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import SAMPLES, sample_files
from sedris_light.api import check_bytes, check_file
from sedris_light.formats import xml_format
from sedris_light.model import Transmittal


def test_built_models_equal_pydantic_validation_of_their_dump():
    for path in sample_files():
        built = check_file(path).transmittal
        dumped = built.model_dump(by_alias=True)
        assert Transmittal.model_validate(dumped).model_dump(by_alias=True) == dumped


def test_defaults_where_fields_are_omitted(seed_tree):
    lrp = seed_tree["objects"][0]["components"][1]
    lrp.pop("fields", None)
    pyramid = lrp["components"][0]
    pyramid.pop("fields")
    light = check_bytes(json.dumps(seed_tree).encode(), "x.json").lights[0]
    assert (light.use_full_intensity, light.minimum_colour_intensity, light.invisible_behind) == (False, 0.0, False)
    assert (light.display_type, light.light_diameter, light.light_extinguishing_range, light.candela_value,
            light.random_area_light, light.active_light_value) == ("SE_PTLTDISPTYP_RASTER", 0.0, 0.0, 0.0, False,
                                                                   False)


def test_reference_vectors_are_normalised_on_read(seed_tree):
    lobe = seed_tree["objects"][0]["components"][1]["components"][0]["components"][0]
    lobe["components"][0]["fields"]["unit_vector"] = [1.00005, 0.0, 0.0]
    lobe["components"][1]["fields"]["unit_vector"] = [0.0, 0.6, 0.80004]
    light = check_bytes(json.dumps(seed_tree).encode(), "x.json").lights[0]
    assert light.lobe.light_direction == (1.0, 0.0, 0.0)
    assert math.isclose(math.hypot(*light.lobe.vertical_axis), 1.0, abs_tol=1e-15)


def test_colour_models_convert_to_rgb(seed_tree):
    emissive = seed_tree["objects"][0]["components"][3]["components"][0]["components"][0]
    for fields, rgb in [({"colour_model": "SE_COLRMOD_CMY", "cyan": 0.25, "magenta": 1.0, "yellow": 0.0},
                         (0.75, 0.0, 1.0)),
                        ({"colour_model": "SE_COLRMOD_HSV", "hue": 360.0, "saturation": 1.0, "value": 0.5},
                         (0.5, 0.0, 0.0)),
                        ({"colour_model": "SE_COLRMOD_HSV", "hue": 120.0, "saturation": 1.0, "value": 1.0},
                         (0.0, 1.0, 0.0))]:
        emissive["fields"] = fields
        light = check_bytes(json.dumps(seed_tree).encode(), "x.json").lights[0]
        assert light.secondary.rgb == rgb and light.secondary.full_intensity == 1.0


def test_primitive_colour_preference(seed_tree):
    primitive = seed_tree["objects"][0]["components"][3]["components"][0]
    rgb = lambda r: {"colour_model": "SE_COLRMOD_RGB", "red": r, "green": 0.0, "blue": 0.0}  # noqa: E731
    primitive["components"] = [{"class": "Specular_Colour", "fields": rgb(0.1)},
                               {"class": "Ambient_Colour", "fields": rgb(0.2)},
                               {"class": "Diffuse_Colour", "fields": rgb(0.3)}]
    light = check_bytes(json.dumps(seed_tree).encode(), "x.json").lights[0]
    assert light.secondary.rgb == (0.3, 0.0, 0.0)


def test_colour_index_reads_the_primary_table(seed_tree):
    group = seed_tree["objects"][1]
    table = group["components"][0]
    second = json.loads(json.dumps(table))
    second["components"][0]["components"][0]["fields"].update(red=0.0, green=0.0, blue=1.0)
    group["components"].append(second)
    group["fields"]["primary_table_index"] = 2
    light = check_bytes(json.dumps(seed_tree).encode(), "x.json").lights[0]
    assert light.primary.rgb == (0.0, 0.0, 1.0) and light.primary.full_intensity == 0.9


def test_lights_inside_containers_are_found():
    loaded = check_file(SAMPLES / "aggregate-example.json")
    assert loaded.ok and loaded.lights
    assert {i.code for i in loaded.issues} == {"class-not-modelled"}


finite = st.floats(allow_nan=False, allow_infinity=False, width=64)


@settings(max_examples=60, deadline=None)
@given(width=st.floats(0.0, 2 * math.pi), minimum=st.floats(0.0, 1.0), level=st.floats(0.0, 1.0),
       position=st.tuples(finite, finite, finite), full=st.booleans(), behind=st.booleans())
def test_random_valid_lights_read_the_same_from_json_and_xml(width, minimum, level, position, full, behind):
    seed_tree = json.loads((SAMPLES / "pyramid-example-1.json").read_text())
    point = seed_tree["objects"][0]
    point["components"][0]["fields"]["coordinates"] = list(position)
    pyramid = point["components"][1]["components"][0]
    pyramid["fields"] = {"use_full_intensity": full, "minimum_colour_intensity": minimum, "invisible_behind": behind}
    pyramid["components"][0]["fields"] = {"horizontal_width": width, "vertical_width": 2 * math.pi - width}
    point["components"][2]["fields"]["intensity_level"] = level
    from_json = check_bytes(json.dumps(seed_tree).encode(), "x.json")
    from_xml = check_bytes(xml_format.write(seed_tree), "x.xml")
    assert from_json.ok and from_xml.ok
    assert from_json.lights == from_xml.lights
    light = from_json.lights[0]
    assert light.position == tuple(position) and light.minimum_colour_intensity == minimum
    assert light.lobe.horizontal_width == width and light.primary.full_intensity == level
