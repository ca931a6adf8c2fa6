"""The XSD of the XML encoding (``schemas/transmittal.xsd``) and the samples it must accept.

* The schema loads, and is what ``schemas/make_xsd.py`` writes (it is generated; a stale file fails here).
* It accepts every ``samples/*.xml`` and the structural variants docs/FORMAT.md/3 allow (components in any order, DRM
  classes that are not modelled, ...).
* It rejects structurally wrong input: a parametrised table of bad attribute values on one valid document, and
  the whole documents in ``tests/cases/xsd_invalid/`` (each says in a comment why it is wrong).
* Its range patterns agree with ``float()`` and the bounds (a property test), so the schema and the validator
  read numbers alike.
* The samples: reproducible from their generator, the same content in JSON and in XML, and clean under
  docs/FORMAT.md (checked here independently, and by the validator).

Run: ``/work/venv/bin/python -m pytest tests/test_xsd.py -q``.
"""
from __future__ import annotations

import copy
import importlib.util
import json
import math
import re
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import given, settings, strategies as st
from lxml import etree

ROOT = Path(__file__).resolve().parent.parent
XSD = ROOT / "schemas" / "transmittal.xsd"
MAKE_XSD = ROOT / "schemas" / "make_xsd.py"
SAMPLES = ROOT / "samples"
GENERATOR = SAMPLES / ".make_runway.py"
INVALID = Path(__file__).resolve().parent / "cases" / "xsd_invalid"
XS = "{http://www.w3.org/2001/XMLSchema}"

SAMPLE_XML = sorted(SAMPLES.glob("*.xml"))
SAMPLE_PAIRS = sorted(p.stem for p in SAMPLES.glob("*.json"))
INVALID_CASES = sorted(INVALID.glob("*.xml"))


@pytest.fixture(scope="module")
def schema() -> etree.XMLSchema:
    return etree.XMLSchema(etree.parse(str(XSD)))


def _load_module(path: Path, name: str):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _errors(schema: etree.XMLSchema, doc) -> list[str]:
    schema.validate(doc)
    return [f"{e.line}: {e.message}" for e in schema.error_log]


# ------------------------------------------------------------------------------------------------ the schema

def test_schema_is_a_valid_xsd(schema):
    assert isinstance(schema, etree.XMLSchema)


def test_schema_is_what_the_generator_writes():
    make_xsd = _load_module(MAKE_XSD, "_make_xsd_under_test")
    assert XSD.read_bytes() == make_xsd.render(), "schemas/transmittal.xsd is stale: run python schemas/make_xsd.py"


def test_only_transmittal_can_be_the_root():
    # Every other element is declared locally, so no fragment validates as a document on its own.
    tree = etree.parse(str(XSD))
    assert [e.get("name") for e in tree.getroot().findall(f"{XS}element")] == ["Transmittal"]


def test_every_drm_class_is_declared_and_nothing_else():
    names = {line.split()[0] for line in (ROOT / "sedris_light" / "data" / "drm-classes.txt").read_text().splitlines()
             if line.strip() and not line.startswith("#")}
    tree = etree.parse(str(XSD))
    declared = {e.get("name") for e in tree.iter(f"{XS}element")} - {"Transmittal"}
    assert declared == names


# ------------------------------------------------------------------------------------------------ accepted

@pytest.mark.parametrize("path", SAMPLE_XML, ids=lambda p: p.name)
def test_accepts_every_sample(schema, path):
    assert _errors(schema, etree.parse(str(path))) == []


def test_there_are_samples():
    assert {"pyramid-example-1", "pyramid-example-2", "runway", "geocentric-harbour"} <= set(SAMPLE_PAIRS)
    assert all((SAMPLES / f"{stem}.xml").exists() for stem in SAMPLE_PAIRS)


COLOUR = ('<Inline_Colour colour_mapping="Primary_Light_Rendering_Behaviour"><Primitive_Colour>'
          '<Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="1.0" blue="1.0"/>'
          "</Primitive_Colour></Inline_Colour>")
LOBE = ('<Lobe_Data horizontal_width="1.0" vertical_width="0.5">'
        '<Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="1 0 0"/>'
        '<Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0 0 1"/></Lobe_Data>')


def _doc(body: str, attrs: str = 'format="sedris-light/1"') -> bytes:
    return f'<?xml version="1.0" encoding="UTF-8"?><Transmittal {attrs}>{body}</Transmittal>'.encode()


# Structures docs/FORMAT.md/3 allow that the samples do not all show; each must validate.
ACCEPTED_STRUCTURES = {
    "empty transmittal": _doc(""),
    "all root attributes": _doc("", 'format="sedris-light/1" name="n" srf="GEOCENTRIC_3D"'),
    "components in any order": _doc(f'<Point id="L">{COLOUR}<Light_Rendering_Properties/>'
                                    '<Location_3D coordinates="0 0 0"/></Point>'),
    "a Point that is not a light": _doc('<Point><LSR_3D_Location coordinates="0 0 0"/></Point>'),
    "pyramid with its reference location first":
        _doc(f'<Point><Location_3D coordinates="0 0 0"/><Light_Rendering_Properties><Pyramid_Directional_Light>'
             f'<LSR_3D_Location coordinates="1 2 3"/>{LOBE}</Pyramid_Directional_Light></Light_Rendering_Properties>'
             f"{COLOUR}</Point>"),
    "reference vector with a location":
        _doc('<Point><Location_3D coordinates="0 0 0"/><Light_Rendering_Properties><Pyramid_Directional_Light>'
             '<Lobe_Data horizontal_width="1" vertical_width="1">'
             '<Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0 0 1">'
             '<Location_3D coordinates="0 0 0"/></Reference_Vector>'
             '<Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="1 0 0"/>'
             f"</Lobe_Data></Pyramid_Directional_Light></Light_Rendering_Properties>{COLOUR}</Point>"),
    "primitive colour with all four, any order":
        _doc('<Point><Location_3D coordinates="0 0 0"/><Light_Rendering_Properties/>'
             '<Inline_Colour colour_mapping="Primary_Light_Rendering_Behaviour"><Primitive_Colour>'
             '<Specular_Colour colour_model="SE_COLRMOD_HSV" hue="360" saturation="0" value="1"/>'
             '<Ambient_Colour colour_model="SE_COLRMOD_CMY" cyan="0" magenta="0" yellow="0"/>'
             '<Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1" green="1" blue="1"/>'
             '<Diffuse_Colour colour_model="SE_COLRMOD_RGB" red="1" green="1" blue="1"/>'
             "</Primitive_Colour></Inline_Colour></Point>"),
    "colours that are not light colours":
        _doc('<Point><Location_3D coordinates="0 0 0"/><Light_Rendering_Properties/>'
             f'{COLOUR}<Inline_Colour colour_mapping="Front_Primary Back_Primary"><Primitive_Colour>'
             '<Diffuse_Colour colour_model="SE_COLRMOD_RGB" red="0.5" green="0.5" blue="0.5"/>'
             "</Primitive_Colour></Inline_Colour></Point>"),
    "colour table group with two tables":
        _doc('<Colour_Table_Group id="G" primary_table_index="2" table_size="1">'
             '<Colour_Table><Primitive_Colour><Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1" green="0" '
             'blue="0"/></Primitive_Colour></Colour_Table>'
             '<Colour_Table><Primitive_Colour><Emissive_Colour colour_model="SE_COLRMOD_RGB" red="0" green="1" '
             'blue="0"/></Primitive_Colour></Colour_Table></Colour_Table_Group>'),
    "empty associations on a class without any": _doc('<Point associations=""><Location_3D coordinates="0 0 0"/>'
                                                      "</Point>"),
    "DRM containers, nested, with any attributes":
        _doc('<Union_Of_Geometry_Hierarchy id="u" anything="goes"><Union_Of_Primitive_Geometry>'
             '<Point id="L"><Location_3D coordinates="0 0 0"/></Point></Union_Of_Primitive_Geometry>'
             '<Colour_Table_Library><Colour_Table_Group id="G" primary_table_index="1" table_size="1">'
             '<Colour_Table><Primitive_Colour><Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1" green="1" '
             'blue="1"/></Primitive_Colour></Colour_Table></Colour_Table_Group></Colour_Table_Library>'
             "</Union_Of_Geometry_Hierarchy>"),
    "an abstract DRM class as a container": _doc("<Aggregate_Geometry/>"),
    "a modelled class inside a container (checked, then left aside)":
        _doc(f"<Union_Of_Geometry_Hierarchy><Light_Rendering_Properties/>{LOBE}</Union_Of_Geometry_Hierarchy>"),
    "DRM classes passed over inside modelled objects":
        _doc('<Point><Location_3D coordinates="0 0 0"><LSR_3D_Location_Control_Link x="1"/></Location_3D>'
             "<Classification_Data><Property_Value a=\"b\"><Point weird=\"1\"/></Property_Value>"
             "</Classification_Data>"
             "<Light_Rendering_Properties><Light_Rendering_Properties_Control_Link/>"
             "</Light_Rendering_Properties>"
             f"<Translation_Control_Link/>{COLOUR}</Point>"),
    "an unmodelled class at the top level is a container": _doc("<Aggregate_Geometry/>"),
    "whitespace between elements": _doc('\n  <Point>\n    <Location_3D coordinates="0 0 0"/>\n  </Point>\n'),
}


@pytest.mark.parametrize("name", ACCEPTED_STRUCTURES)
def test_accepts_structures_the_format_allows(schema, name):
    assert _errors(schema, etree.fromstring(ACCEPTED_STRUCTURES[name])) == []


# ------------------------------------------------------------------------------------------------ values
# One valid document with every kind of field; each case sets (or, with None, removes) one attribute of the first
# element of a class, and says whether the schema must accept the result.

BASE = _doc(
    '<Point id="P"><Location_3D coordinates="0 0 0"/>'
    '<Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="1.0" '
    'light_extinguishing_range="10000.0" random_area_light="SE_FALSE" active_light_value="SE_TRUE" '
    'candela_value="100.0">'
    '<Pyramid_Directional_Light use_full_intensity="SE_FALSE" minimum_colour_intensity="0.0" '
    'invisible_behind="SE_FALSE">'
    '<Lobe_Data horizontal_width="1.04" vertical_width="1.04">'
    '<Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="1 0 0"/>'
    '<Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0 0 1"/>'
    "</Lobe_Data></Pyramid_Directional_Light></Light_Rendering_Properties>"
    '<Colour_Index associations="G" colour_mapping="Primary_Light_Rendering_Behaviour" index="1" '
    'intensity_level="0.9"/>'
    '<Inline_Colour colour_mapping="Secondary_Light_Rendering_Behaviour"><Primitive_Colour>'
    '<Emissive_Colour colour_model="SE_COLRMOD_HSV" hue="0.0" saturation="1.0" value="1.0"/>'
    "</Primitive_Colour></Inline_Colour></Point>"
    '<Colour_Table_Group id="G" primary_table_index="1" table_size="1"><Colour_Table><Primitive_Colour>'
    '<Diffuse_Colour colour_model="SE_COLRMOD_CMY" cyan="0.0" magenta="0.0" yellow="0.0"/>'
    "</Primitive_Colour></Colour_Table></Colour_Table_Group>",
    'format="sedris-light/1" name="values" srf="LOCAL_SPACE_RECTANGULAR_3D"')

LRP, PDL, LOBE_DATA, RV = "Light_Rendering_Properties", "Pyramid_Directional_Light", "Lobe_Data", "Reference_Vector"
CI, IC, EC, DC, CTG, LOC = ("Colour_Index", "Inline_Colour", "Emissive_Colour", "Diffuse_Colour",
                            "Colour_Table_Group", "Location_3D")
ONE_ABOVE_1 = repr(math.nextafter(1.0, 2.0))            # 1.0000000000000002
ONE_ABOVE_2PI = repr(math.nextafter(2 * math.pi, 7.0))  # 6.283185307179587
ONE_ABOVE_360 = repr(math.nextafter(360.0, 400.0))      # 360.00000000000006

#: The schema accepts the value and leaves its range to the validator, which rejects it (see make_xsd.py).
VALIDATOR = "left to the validator"

# (class, attribute, value or None to remove it, accepted by the schema: True, False or VALIDATOR)
VALUE_CASES = [
    # reals: the JSON number grammar, nothing else
    (LRP, "light_diameter", "abc", False),
    (LRP, "light_diameter", "", False),
    (LRP, "light_diameter", "NaN", False),
    (LRP, "light_diameter", "INF", False),
    (LRP, "light_diameter", "-INF", False),
    (LRP, "light_diameter", "Infinity", False),
    (LRP, "light_diameter", "1.0e", False),
    (LRP, "light_diameter", " 1.0", False),
    (LRP, "light_diameter", "1.0 ", False),
    (LRP, "light_diameter", "\t1.0", False),
    (LRP, "light_diameter", "1_000", False),
    (LRP, "light_diameter", "+1.0", False),
    (LRP, "light_diameter", ".5", False),
    (LRP, "light_diameter", "1.", False),
    (LRP, "light_diameter", "01", False),
    (LRP, "light_diameter", "0x10", False),
    (LRP, "light_diameter", "1,5", False),
    (LRP, "light_diameter", "\u0661", False),  # ARABIC-INDIC DIGIT ONE: what \d would let through
    (LRP, "light_diameter", "-1.0", False),    # range: >= 0
    (LRP, "light_diameter", "-1e-3", False),
    (LRP, "light_diameter", "0", True),
    (LRP, "light_diameter", "-0", True),       # -0.0 >= 0
    (LRP, "light_diameter", "-0.0e5", True),
    (LRP, "light_diameter", "1E+3", True),
    (LRP, "light_diameter", "12.5e-1", True),
    (LRP, "candela_value", "20000", True),
    (LRP, "light_extinguishing_range", "1e4", True),
    # [0, 1], to the last bit: what float() reads as at most 1.0
    (CI, "intensity_level", "1.5", False),
    (CI, "intensity_level", "-0.1", False),
    (CI, "intensity_level", "2e0", False),
    (CI, "intensity_level", "0.2e1", False),
    (CI, "intensity_level", "1e1", False),
    (CI, "intensity_level", "0.02e2", False),
    (CI, "intensity_level", "0.001e3", True),
    (CI, "intensity_level", "0.00002e4", True),
    (CI, "intensity_level", "0.00002e5", VALIDATOR),  # a zero integer part far past the bound (= 2.0)
    (CI, "intensity_level", "10e-1", True),           # a two-digit integer part with an exponent: in range,
    (CI, "intensity_level", "11e-1", VALIDATOR),      # or not: the validator's to say
    (CI, "intensity_level", ONE_ABOVE_1, False),
    (CI, "intensity_level", "1.00000000000000011102230246251565404236316680908203126", False),
    (CI, "intensity_level", "1.00000000000000011102230246251565404236316680908203125", True),  # the tie: reads 1.0
    (CI, "intensity_level", "1", True),
    (CI, "intensity_level", "1.0", True),
    (CI, "intensity_level", "1.000", True),
    (CI, "intensity_level", "1e0", True),
    (CI, "intensity_level", "1.000000e+00", True),  # printf %e
    (CI, "intensity_level", "0.1e1", True),
    (CI, "intensity_level", "1e-05", True),         # repr of 0.00001
    (CI, "intensity_level", "9.99e-1", True),
    (CI, "intensity_level", "0.999999999999999999999", True),
    (CI, "intensity_level", "-0.0", True),
    (PDL, "minimum_colour_intensity", "0.2", True),
    (PDL, "minimum_colour_intensity", "1.01", False),
    (EC, "saturation", "1.1", False),
    (DC, "cyan", "-0.5", False),
    # lobe widths: [0, 2 pi]
    (LOBE_DATA, "horizontal_width", "6.283185307179586", True),   # repr(2 * pi)
    (LOBE_DATA, "horizontal_width", "6.2831853071795862", True),  # %.17g of 2 pi
    (LOBE_DATA, "horizontal_width", "6.283185307179586e0", True),
    (LOBE_DATA, "horizontal_width", "6.2831853071795864769", True),  # 2 pi itself, to 20 digits: reads as 2 pi
    (LOBE_DATA, "horizontal_width", ONE_ABOVE_2PI, False),
    (LOBE_DATA, "horizontal_width", "6.2831853071795868", False),
    (LOBE_DATA, "horizontal_width", "6.3", False),
    (LOBE_DATA, "horizontal_width", "7", False),
    (LOBE_DATA, "horizontal_width", "10", False),
    (LOBE_DATA, "vertical_width", "3.141592653589793", True),
    (LOBE_DATA, "vertical_width", "0", True),
    (LOBE_DATA, "vertical_width", "-0.5", False),
    (LOBE_DATA, "vertical_width", "6.3e0", False),
    # hue: degrees, [0, 360]
    (EC, "hue", "360", True),
    (EC, "hue", "360.0", True),
    (EC, "hue", "3.6e2", True),
    (EC, "hue", "3.600000e+02", True),
    (EC, "hue", "359.99", True),
    (EC, "hue", "36e1", True),   # a two-digit integer part with an exponent, in range
    (EC, "hue", "37e1", VALIDATOR),
    (EC, "hue", ONE_ABOVE_360, False),
    (EC, "hue", "361", False),
    (EC, "hue", "3.61e2", False),
    (EC, "hue", "1e3", False),
    (EC, "hue", "-1", False),
    # integers: decimal digits with an optional sign, >= 1
    (CI, "index", "1", True),
    (CI, "index", "+1", True),
    (CI, "index", "001", True),
    (CI, "index", "1.0", False),
    (CI, "index", "1e0", False),
    (CI, "index", "0", False),
    (CI, "index", "-1", False),
    (CI, "index", " 1", False),
    (CI, "index", "one", False),
    (CTG, "table_size", "0", False),
    (CTG, "primary_table_index", "2.5", False),
    # booleans: SE_TRUE, SE_FALSE, true, false only
    (PDL, "use_full_intensity", "true", True),
    (PDL, "use_full_intensity", "false", True),
    (PDL, "use_full_intensity", "SE_TRUE", True),
    (PDL, "use_full_intensity", "1", False),
    (PDL, "use_full_intensity", "0", False),
    (PDL, "use_full_intensity", "True", False),
    (PDL, "use_full_intensity", "yes", False),
    (PDL, "use_full_intensity", "SE_True", False),
    (PDL, "use_full_intensity", " SE_TRUE", False),
    (LRP, "active_light_value", "on", False),
    # enumerants: the SEDRIS names, case as written, no numeric codes
    (LRP, "display_type", "SE_PTLTDISPTYP_CALLIGRAPHIC", True),
    (LRP, "display_type", "se_ptltdisptyp_raster", False),
    (LRP, "display_type", "SE_PTLTDISPTYP_RASTER ", False),
    (LRP, "display_type", "0", False),
    (RV, "vector_type", "LIGHT_DIRECTION", False),
    (RV, "vector_type", "SE_REFVEC_FACE_NORMAL", VALIDATOR),  # a DRM type: which one a Lobe_Data holds is a rule
    (RV, "vector_type", "SE_REFVEC_LIGHT_DIRECTIONS", False),
    (RV, "vector_type", "6", False),
    (EC, "colour_model", "SE_COLRMOD_RGBA", False),
    (EC, "colour_model", "3", False),
    ("Transmittal", "srf", "GEOCENTRIC_3D", True),
    ("Transmittal", "srf", "WGS84", False),
    ("Transmittal", "srf", "local_space_rectangular_3d", False),
    ("Transmittal", "format", "sedris-light/2", False),
    ("Transmittal", "format", " sedris-light/1", False),
    # vectors: exactly three reals, single spaces
    (RV, "unit_vector", "1.0 -0.0 0e0", True),
    (RV, "unit_vector", "1 0", False),
    (RV, "unit_vector", "1 0 0 0", False),
    (RV, "unit_vector", "1,0,0", False),
    (RV, "unit_vector", "1  0 0", False),
    (RV, "unit_vector", " 1 0 0", False),
    (RV, "unit_vector", "1 0 NaN", False),
    (LOC, "coordinates", "0 0 x", False),
    (LOC, "coordinates", "3.7e6 6.6e5 5.2e6", True),
    # sets: member names, single spaces, light flags alone
    (IC, "colour_mapping", "Front_Primary Back_Primary", True),
    (IC, "colour_mapping", "", False),
    (IC, "colour_mapping", "Secondary_Light_Rendering_Behaviour Front_Primary", False),
    (IC, "colour_mapping", "Primary_Light_Rendering_Behaviour Secondary_Light_Rendering_Behaviour", False),
    (IC, "colour_mapping", "Front_Primary  Back_Primary", False),
    (IC, "colour_mapping", " Front_Primary", False),
    (IC, "colour_mapping", "front_primary", False),
    (IC, "colour_mapping", "Lgt_Render_Bhvr_Primary", False),  # the DRM 4.0 name
    # ids and associations
    ("Point", "id", "", False),
    ("Point", "associations", "G", False),  # docs/FORMAT.md gives associations to Colour_Index only
    (CI, "associations", "", False),
    (CI, "associations", "G H", False),
    (CI, "associations", None, False),
    # unknown attributes
    (LRP, "colour", "red", False),
    ("Point", "radius", "1.0", False),
    (LOBE_DATA, "roll", "0.0", False),
    ("Transmittal", "version", "1", False),
    # missing required fields
    (LOBE_DATA, "horizontal_width", None, False),
    (LOC, "coordinates", None, False),
    (RV, "vector_type", None, False),
    (RV, "unit_vector", None, False),
    (CI, "index", None, False),
    (CI, "intensity_level", None, False),
    (CI, "colour_mapping", None, False),
    (IC, "colour_mapping", None, False),
    (EC, "colour_model", None, False),
    (CTG, "table_size", None, False),
    ("Transmittal", "format", None, False),
    # optional fields may go: the DRM defaults apply
    (LRP, "display_type", None, True),
    (PDL, "minimum_colour_intensity", None, True),
    ("Transmittal", "srf", None, True),
    ("Transmittal", "name", None, True),
]


def _case_id(case) -> str:
    cls, attr, value, accepted = case
    what = "removed" if value is None else repr(value)
    verdict = {True: "ok", False: "bad", VALIDATOR: "validator"}[accepted]
    return f"{verdict}:{cls}@{attr}={what}"


def _with_value(case):
    cls, attr, value, _ = case
    root = etree.fromstring(BASE)
    target = root if cls == "Transmittal" else next(root.iter(cls))
    if value is None:
        assert attr in target.attrib, "the base document must have the attribute the case removes"
        del target.attrib[attr]
    else:
        target.set(attr, value)
    return root


@pytest.mark.parametrize("case", VALUE_CASES, ids=[_case_id(c) for c in VALUE_CASES])
def test_attribute_values(schema, case):
    errors = _errors(schema, _with_value(case))
    assert (errors == []) is (case[3] is not False), errors


def test_base_document_is_valid(schema):
    assert _errors(schema, etree.fromstring(BASE)) == []


# ------------------------------------------------------------------------------------------------ structures

@pytest.mark.parametrize("path", INVALID_CASES, ids=lambda p: p.stem)
def test_rejects_structurally_invalid_documents(schema, path):
    text = path.read_text(encoding="utf-8")
    assert "<!--" in text, "each case says in a comment why it is invalid"
    assert _errors(schema, etree.parse(str(path))) != []


def test_there_are_invalid_cases():
    assert len(INVALID_CASES) >= 20


# ------------------------------------------------------------------------------------------------ ranges
# The range patterns against the reading rule they stand for: a JSON number whose float() is finite and within
# the bounds. Exact except the spellings make_xsd.py leaves to the validator (accepted here whatever the value)
# and negative numbers that underflow to -0.0 (rejected here).

_NUMBER = re.compile(r"-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?\Z")


def _pattern_schema(type_name: str) -> etree.XMLSchema:
    tree = etree.parse(str(XSD))
    simple = tree.getroot().find(f"{XS}simpleType[@name='{type_name}']")
    pattern = simple.find(f"{XS}restriction/{XS}pattern").get("value")
    wrapper = etree.Element(f"{XS}schema", nsmap={"xs": XS[1:-1]})
    element = etree.SubElement(wrapper, f"{XS}element", name="v")
    restriction = etree.SubElement(etree.SubElement(element, f"{XS}simpleType"), f"{XS}restriction",
                                   base="xs:string")
    etree.SubElement(restriction, f"{XS}pattern", value=pattern)
    return etree.XMLSchema(wrapper)


BOUNDED = {"UnitIntervalReal": 1.0, "LobeWidth": 2 * math.pi, "HueDegrees": 360.0}


@pytest.fixture(scope="module")
def pattern_schemas():
    return {name: _pattern_schema(name) for name in list(BOUNDED) + ["NonNegativeReal", "Real"]}


def _left_to_validator(text: str, bound: float) -> bool:
    mantissa, _, exponent = text.partition("e") if "e" in text else text.partition("E")
    if not exponent:
        return False
    integer = mantissa.split(".")[0]
    kmax = math.floor(math.log10(bound))
    return len(integer) > 1 or (integer == "0" and int(exponent) > kmax + 3)


def _reads_in_range(text: str, low: float, high: float) -> bool:
    if not _NUMBER.match(text):
        return False
    value = float(text)
    return math.isfinite(value) and low <= value <= high


def _near(bound: float):
    """Texts near 0 and near ``bound``: shortest forms, 17 and 25 digits, %e, exponent shifts."""
    def spell(x: float, style: int, shift: int) -> str:
        if style == 0:
            return repr(x)
        if style == 1:
            return f"{x:.17g}"
        if style == 2:
            return f"{x:.25f}".rstrip("0").rstrip(".") if x != int(x) else str(int(x))
        if style == 3:
            return f"{x:e}"
        mantissa = f"{x / 10 ** shift:.20f}".rstrip("0")
        return (mantissa + "0" if mantissa.endswith(".") else mantissa) + f"e{shift:+d}"
    around = st.sampled_from([0.0, bound, bound / 2, 1.0])
    ulps = st.integers(-4, 4)

    @st.composite
    def texts(draw):
        x = draw(around)
        for _ in range(abs(n := draw(ulps))):
            x = math.nextafter(x, math.inf if n > 0 else -math.inf)
        text = spell(x, draw(st.integers(0, 4)), draw(st.integers(-2, 3)))
        return text if _NUMBER.match(text) else repr(x)
    return texts()


@pytest.mark.parametrize("name", BOUNDED)
@settings(max_examples=400, deadline=None)
@given(data=st.data())
def test_range_patterns_read_numbers_as_float_does(pattern_schemas, name, data):
    bound = BOUNDED[name]
    text = data.draw(st.one_of(_near(bound), st.floats(-1.0, bound * 1.5).map(repr),
                               st.from_regex(r"\A-?(0|[1-9][0-9]{0,3})(\.[0-9]{1,20})?([eE][+-]?0?[0-9])?\Z")))
    accepted = pattern_schemas[name].validate(etree.fromstring(f'<v>{text}</v>'.encode()))
    wanted = _reads_in_range(text, 0.0, bound)
    if accepted and not wanted:
        assert _left_to_validator(text, bound), f"{text!r} is accepted but reads as {float(text)!r}"
    if wanted and not accepted:
        assert text.startswith("-") and float(text) == 0.0, f"{text!r} reads in range but is rejected"


@settings(max_examples=300, deadline=None)
@given(text=st.one_of(st.floats(allow_nan=False, allow_infinity=False).map(repr),
                      st.from_regex(r"\A-?[0-9]{1,4}(\.[0-9]{1,5})?([eE][+-]?[0-9]{1,3})?\Z"),
                      st.text(alphabet="0123456789.-+eE xINFNa_", max_size=8)))
def test_real_and_non_negative_patterns_are_the_json_grammar(pattern_schemas, text):
    element = etree.Element("v")
    element.text = text
    is_number = bool(_NUMBER.match(text))
    assert pattern_schemas["Real"].validate(element) is is_number
    non_negative = is_number and (not text.startswith("-") or float(text) == 0.0 and
                                  re.fullmatch(r"-0(\.0+)?([eE][+-]?[0-9]+)?", text) is not None)
    assert pattern_schemas["NonNegativeReal"].validate(element) is bool(non_negative)


# ------------------------------------------------------------------------------------------------ the validator
# The schema and the validator describe one format: what one refuses, the other refuses too (the validator with
# its own codes and pointers), apart from the differences make_xsd.py documents.

#: The schema checks the names inside a passed-over subtree; the validator does not look inside one.
SCHEMA_ONLY = {"unknown-class-in-skipped-subtree"}


def _validator_errors(data: bytes) -> list[tuple[str, str]]:
    api = pytest.importorskip("sedris_light.api")
    loaded = api.check_bytes(data, "case.xml")
    return [(i.code, i.pointer) for i in loaded.issues if i.severity == "error"]


@pytest.mark.parametrize("path", INVALID_CASES, ids=lambda p: p.stem)
def test_validator_refuses_what_the_schema_refuses(path):
    errors = _validator_errors(path.read_bytes())
    assert (errors == []) is (path.stem in SCHEMA_ONLY), errors


@pytest.mark.parametrize("name", ACCEPTED_STRUCTURES)
def test_validator_accepts_what_the_schema_accepts(name):
    assert _validator_errors(ACCEPTED_STRUCTURES[name]) == []


@pytest.mark.parametrize("case", VALUE_CASES, ids=[_case_id(c) for c in VALUE_CASES])
def test_validator_reads_values_as_the_schema_does(case):
    errors = _validator_errors(etree.tostring(_with_value(case)))
    assert (errors == []) is (case[3] is True), errors


# ------------------------------------------------------------------------------------------------ samples

def test_generated_samples_are_up_to_date(tmp_path):
    # -B: no __pycache__ beside the generator
    subprocess.run([sys.executable, "-B", str(GENERATOR), "--out", str(tmp_path)], check=True,
                   capture_output=True)
    written = sorted(p.name for p in tmp_path.iterdir())
    assert written, "the generator wrote nothing"
    for name in written:
        assert (SAMPLES / name).read_bytes() == (tmp_path / name).read_bytes(), \
            f"samples/{name} is stale: run python samples/.make_runway.py"


def _xml_to_tree(element) -> dict:
    node = {"class": element.tag}
    fields = {}
    for key, value in element.attrib.items():
        if key == "id":
            node["id"] = value
        elif key == "associations":
            node["associations"] = value.split(" ") if value else []
        else:
            fields[key] = value
    if fields:
        node["fields"] = fields
    children = [c for c in element if isinstance(c.tag, str)]
    if children:
        node["components"] = [_xml_to_tree(c) for c in children]
    return node


def _same_value(json_value, text: str) -> bool:
    if isinstance(json_value, bool):
        return text in (("SE_TRUE", "true") if json_value else ("SE_FALSE", "false"))
    if isinstance(json_value, (int, float)):
        return _NUMBER.match(text) is not None and float(text) == float(json_value)
    if isinstance(json_value, list):
        parts = text.split(" ") if text else []
        return len(parts) == len(json_value) and all(_same_value(v, p) for v, p in zip(json_value, parts))
    return json_value == text


def _assert_same(json_node: dict, xml_node: dict, where: str) -> None:
    assert json_node["class"] == xml_node["class"], where
    assert json_node.get("id") == xml_node.get("id"), where
    assert json_node.get("associations", []) == xml_node.get("associations", []), where
    json_fields, xml_fields = json_node.get("fields", {}), xml_node.get("fields", {})
    assert set(json_fields) == set(xml_fields), where
    for key, value in json_fields.items():
        assert _same_value(value, xml_fields[key]), f"{where}/fields/{key}: {value!r} vs {xml_fields[key]!r}"
    json_children, xml_children = json_node.get("components", []), xml_node.get("components", [])
    assert len(json_children) == len(xml_children), where
    for i, (a, b) in enumerate(zip(json_children, xml_children)):
        _assert_same(a, b, f"{where}/components/{i}")


@pytest.mark.parametrize("stem", SAMPLE_PAIRS)
def test_json_and_xml_samples_hold_the_same_tree(stem):
    tree = json.loads((SAMPLES / f"{stem}.json").read_text(encoding="utf-8"))
    root = etree.parse(str(SAMPLES / f"{stem}.xml")).getroot()
    assert root.tag == "Transmittal"
    for key in ("format", "name", "srf"):
        assert tree.get(key) == root.get(key), key
    xml_objects = [_xml_to_tree(c) for c in root if isinstance(c.tag, str)]
    assert len(tree["objects"]) == len(xml_objects)
    for i, (a, b) in enumerate(zip(tree["objects"], xml_objects)):
        _assert_same(a, b, f"/objects/{i}")


# An independent check of the docs/FORMAT.md rules the samples promise (the validator checks them too, below).

def _walk(node: dict, parent=None):
    yield node, parent
    for child in node.get("components", []):
        yield from _walk(child, node)


def _points_and_groups(tree: dict):
    points, groups, ids = [], {}, []
    for top in tree["objects"]:
        for node, _ in _walk(top):
            if "id" in node:
                ids.append(node["id"])
            if node["class"] == "Point":
                points.append(node)
            elif node["class"] == "Colour_Table_Group":
                groups[node["id"]] = node
    return points, groups, ids


@pytest.mark.parametrize("stem", SAMPLE_PAIRS)
def test_samples_keep_spec3_rules(stem):
    tree = json.loads((SAMPLES / f"{stem}.json").read_text(encoding="utf-8"))
    points, groups, ids = _points_and_groups(tree)
    assert len(ids) == len(set(ids)), "ids are unique"
    for group in groups.values():
        size = group["fields"]["table_size"]
        tables = [c for c in group["components"] if c["class"] == "Colour_Table"]
        assert 1 <= group["fields"]["primary_table_index"] <= len(tables)
        assert all(len(t["components"]) == size for t in tables), "every table has table_size entries"
    for p in points:
        where = p.get("id")
        lrp = [c for c in p["components"] if c["class"] == "Light_Rendering_Properties"]
        assert len(lrp) == 1, where
        mappings = [c["fields"]["colour_mapping"] for c in p["components"]
                    if c["class"] in ("Colour_Index", "Inline_Colour")]
        assert mappings.count(["Primary_Light_Rendering_Behaviour"]) == 1, where
        assert mappings.count(["Secondary_Light_Rendering_Behaviour"]) <= 1, where
        for c in p["components"]:
            if c["class"] == "Colour_Index":
                (group_id,) = c["associations"]
                assert 1 <= c["fields"]["index"] <= groups[group_id]["fields"]["table_size"], where
                assert 0.0 <= c["fields"]["intensity_level"] <= 1.0, where
        for node, _ in _walk(lrp[0]):
            if node["class"] == "Lobe_Data":
                for w in (node["fields"]["horizontal_width"], node["fields"]["vertical_width"]):
                    assert 0.0 < w <= 2 * math.pi, where
                vectors = {v["fields"]["vector_type"]: v["fields"]["unit_vector"] for v in node["components"]}
                assert set(vectors) == {"SE_REFVEC_LIGHT_DIRECTION", "SE_REFVEC_VERTICAL_AXIS"}, where
                f, u = vectors["SE_REFVEC_LIGHT_DIRECTION"], vectors["SE_REFVEC_VERTICAL_AXIS"]
                assert abs(math.hypot(*f) - 1.0) <= 1e-12 and abs(math.hypot(*u) - 1.0) <= 1e-12, where
                cross = (f[1] * u[2] - f[2] * u[1], f[2] * u[0] - f[0] * u[2], f[0] * u[1] - f[1] * u[0])
                angle = math.atan2(math.hypot(*cross), sum(a * b for a, b in zip(f, u)))
                assert 1e-3 < angle < math.pi - 1e-3, where
        if tree["srf"] == "GEOCENTRIC_3D":
            (location,) = [c for c in p["components"] if c["class"].endswith("Location") or c["class"] == LOC]
            assert 6.3e6 < math.hypot(*location["fields"]["coordinates"]) < 6.4e6, where


def test_runway_is_a_realistic_scene():
    tree = json.loads((SAMPLES / "runway.json").read_text(encoding="utf-8"))
    points, groups, _ = _points_and_groups(tree)
    assert len(points) >= 100
    (group,) = groups.values()
    assert len([c for c in group["components"] if c["class"] == "Colour_Table"]) >= 2
    assert group["fields"]["table_size"] >= 3
    models = {node["fields"]["colour_model"] for p in points for node, parent in _walk(p)
              if node["class"] == "Emissive_Colour" and parent["class"] == "Primitive_Colour"}
    assert {"SE_COLRMOD_CMY", "SE_COLRMOD_HSV"} <= models, "some inline colours are CMY and HSV"


# The validator is the authority on docs/FORMAT.md; when it is importable, the samples must pass it cleanly (the
# aggregate example with class-not-modelled warnings only).

@pytest.mark.parametrize("path", sorted(SAMPLES.glob("*.json")) + SAMPLE_XML, ids=lambda p: p.name)
def test_samples_pass_the_validator(path):
    api = pytest.importorskip("sedris_light.api")
    loaded = api.check_file(path)
    issues = [(i.code, i.severity, i.pointer) for i in loaded.issues]
    if path.stem in ("aggregate-example", "light-sources"):   # lights inside DRM containers
        assert loaded.ok, issues
        assert {code for code, _, _ in issues} == {"class-not-modelled"}, issues
    else:
        assert issues == []
