"""Write ``schemas/transmittal.xsd``: the XSD 1.0 of the XML encoding of ``sedris-light/1`` (SPEC 2 and 3).

Run ``python schemas/make_xsd.py`` after changing this file or ``sedris_light/data/drm-classes.txt``;
``tests/test_xsd.py`` fails when the committed schema differs from what this script writes. Standard library only,
so the schema can be rebuilt before the package is installed.

Why a generator and not a hand-written file:

* The ~290 DRM class names that SPEC 3 does not model must be accepted (the validator warns and passes over them)
  while any other name is rejected (a misspelt class is an error). ``xs:any`` cannot tell the two apart, so every
  name is declared, from ``drm-classes.txt``.
* XSD 1.0 cannot give one attribute both a lexical grammar and a numeric range: every numeric built-in type
  (``xs:double``, ``xs:decimal``) collapses white space before its facets apply, so ``" 1.0"`` would pass, and
  ``xs:double`` also admits ``NaN``, ``INF``, ``+1``, ``.5`` and ``1.``; a type derived from ``xs:string`` keeps
  the text as written but takes no ``minInclusive``. So every real is an ``xs:string`` with a pattern, and a
  range is part of that pattern. Writing such patterns by hand is error-prone; :func:`at_most_pattern` derives
  them from the bound. They are exact (they accept precisely the texts whose binary64 value, as ``float()``
  reads them, is in range) for plain decimals and for exponent forms with a one-digit integer part
  (``6.2831853071795862e0``, ``3.6e+02``, ``1e-05``: what printf, repr and JavaScript write), a zero integer
  part included up to three powers of ten past the bound (``0.2e1``). Other exponent spellings of a
  non-negative number (``10e-1``, ``0.00002e5``) are accepted and their range is left to the validator, so the
  schema never rejects a value that the validator accepts, with one exception: a negative number so small that
  it reads as -0.0 (``-1e-400``) is rejected here. A value that overflows to infinity (``1e999``) matches the
  grammar; the validator rejects it.
"""
from __future__ import annotations

import math
import os
import struct
import sys
import tempfile
import xml.etree.ElementTree as ET
from decimal import Decimal, getcontext
from fractions import Fraction
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
DRM_CLASSES = REPO / "sedris_light" / "data" / "drm-classes.txt"
OUTPUT = HERE / "transmittal.xsd"

XS = "http://www.w3.org/2001/XMLSchema"
ET.register_namespace("xs", XS)
getcontext().prec = 200  # thresholds are dyadic rationals: exact as decimals with far fewer digits than this

# ----------------------------------------------------------------------------------------------- value grammar
# XSD regular expressions are anchored to the whole value; [0-9] and not \d, which matches any Unicode digit.

EXPONENT = r"[eE][+-]?[0-9]+"
#: SPEC 2: a real is a JSON number.
REAL = rf"-?(0|[1-9][0-9]*)(\.[0-9]+)?({EXPONENT})?"
#: Negative zero in any spelling: -0.0 >= 0 holds, so it is inside every range that starts at 0.
NEGATIVE_ZERO = rf"-0(\.0+)?({EXPONENT})?"
NON_NEGATIVE_REAL = rf"(0|[1-9][0-9]*)(\.[0-9]+)?({EXPONENT})?|{NEGATIVE_ZERO}"


def _digit_below(d: str) -> str | None:
    """A character class for the digits below ``d`` (None when there are none)."""
    return None if d == "0" else ("0" if d == "1" else f"[0-{int(d) - 1}]")


def _fraction_at_most(tf: str, inclusive: bool) -> str:
    """A regex for digit strings F (at least one digit) with 0.F <= 0.tf (< when not inclusive).

    ``tf`` has no trailing zeros, so 0.tf[:k] < 0.tf for every k < len(tf): F may stop after any proper prefix.
    One flat alternative per digit of ``tf`` (F agrees with tf up to digit k, then stops or goes below it):
    libxml2 refuses regular expressions nested about 50 deep, and a binary64 threshold has over 50 digits.
    """
    if not tf:  # 0.F <= 0: only zeros, and only when equality counts
        return "0+" if inclusive else ""
    options = []
    for k in range(len(tf)):
        below = _digit_below(tf[k])
        tail = f"{below}[0-9]*" if below else ""
        if k == 0:
            if tail:
                options.append(tail)
        else:
            options.append(tf[:k] + (f"({tail})?" if tail else ""))
    if inclusive:
        options.append(f"{tf}0*")
    return "|".join(options)


def _integers_below(ti: str, one_digit: bool) -> str | None:
    """A regex for JSON integer parts (0 or no leading zero) with a value below int(ti)."""
    n = len(ti)
    if one_digit or n == 1:
        if n > 1:
            return "[0-9]"
        return _digit_below(ti)
    options = ["0", f"[1-9][0-9]{{0,{n - 2}}}"] if n > 1 else []
    for k in range(n):
        low = "1" if k == 0 else "0"
        if ti[k] > low:
            cls = f"[{low}-{int(ti[k]) - 1}]" if int(ti[k]) - 1 > int(low) else low
            options.append(ti[:k] + cls + (f"[0-9]{{{n - k - 1}}}" if n - k - 1 else ""))
    return "|".join(options)


def _plain_at_most(t: Decimal, inclusive: bool, one_digit: bool = False) -> str:
    """A regex for plain decimals I(.F)? with value <= t (< when not inclusive); t >= 0.

    ``one_digit`` restricts the integer part to one digit (the mantissa of an exponent form).
    """
    text = format(t.normalize(), "f")
    ti, _, tf = text.partition(".")
    tf = tf.rstrip("0")
    options = []
    below = _integers_below(ti, one_digit)
    if below:
        options.append(rf"({below})(\.[0-9]+)?")
    if not one_digit or len(ti) == 1:
        fraction = _fraction_at_most(tf, inclusive)
        if tf or inclusive:  # I == ti and no fraction: t itself (or below it when t has a fraction)
            options.append(rf"{ti}(\.({fraction}))?" if fraction else ti)
    return "|".join(options)


def _rounding_threshold(bound: float) -> tuple[Decimal, bool]:
    """The largest decimal that float() reads as a value <= bound, and whether it is itself included.

    float() rounds to nearest, ties to even: texts up to the midpoint between ``bound`` and the next double read
    as ``bound`` or below; the midpoint itself reads as ``bound`` when ``bound``'s significand is even.
    """
    above = math.nextafter(bound, math.inf)
    mid = (Fraction(bound) + Fraction(above)) / 2
    even = struct.unpack("<Q", struct.pack("<d", bound))[0] % 2 == 0
    return Decimal(mid.numerator) / Decimal(mid.denominator), even


def at_most_pattern(bound: float) -> str:
    """The pattern of JSON numbers whose binary64 value lies in [0, bound] (bound >= 1: see the module doc)."""
    assert bound >= 1.0
    t, inclusive = _rounding_threshold(bound)
    kmax = int(math.floor(math.log10(bound)))  # one-digit mantissas times 10**k for k > kmax exceed the bound
    options = [NEGATIVE_ZERO, _plain_at_most(t, inclusive)]
    # d.F e-k with k >= 1 is below 10 * 10**-1 = 1 <= bound.
    options.append(r"[0-9](\.[0-9]+)?[eE]-0*[1-9][0-9]*")
    # d.F e+k for k <= kmax; beyond kmax only 0.F can be in range, exact for three more exponents (0.2e1 = 2).
    last = kmax + 3
    for k in range(last + 1):
        exponent = r"[eE][+-]?0+" if k == 0 else rf"[eE]\+?0*{k}"
        options.append(rf"({_plain_at_most(t / Decimal(10) ** k, inclusive, one_digit=True)}){exponent}")
    # Left to the validator: 0.F e+k with k > last, and multi-digit integer parts with an exponent.
    assert last < 9
    options.append(rf"0(\.[0-9]+)?[eE]\+?0*([1-9][0-9]+|[{last + 1}-9])")
    options.append(rf"[1-9][0-9]+(\.[0-9]+)?{EXPONENT}")
    return "|".join(f"({o})" for o in options)


#: SPEC 2: integers are decimal digits with an optional sign; SE_Integer_Positive is >= 1.
POSITIVE_INTEGER = r"\+?0*[1-9][0-9]*"
#: Vectors: exactly three reals, single spaces between them (the reader splits on one space).
VECTOR_3 = f"({REAL}) ({REAL}) ({REAL})"
LIGHT_MAPPINGS = ("Primary_Light_Rendering_Behaviour", "Secondary_Light_Rendering_Behaviour")
OTHER_MAPPINGS = ("Front_Primary", "Front_Distance_Blend", "Front_Image_Blend", "Back_Primary",
                  "Back_Distance_Blend", "Back_Image_Blend")
_OTHER = "(" + "|".join(OTHER_MAPPINGS) + ")"
#: A set: never empty, single spaces, and a light flag only alone (SPEC 3). Duplicates are the validator's.
COLOUR_MAPPING = "|".join(LIGHT_MAPPINGS) + f"|{_OTHER}( {_OTHER})*"

# ----------------------------------------------------------------------------------------------- the classes
# SPEC 3. Field: (name, simple type, required?, DRM default or None).

LOCATIONS = ("Location_3D", "LSR_3D_Location", "CC_3D_Location")
COLOUR_DATA = ("Ambient_Colour", "Diffuse_Colour", "Emissive_Colour", "Specular_Colour")
NOT_SUPPORTED_IN_LRP = ("Cone_Directional_Light", "Blend_Directional_Light")

FIELDS = {
    "Point": [],
    "Location": [("coordinates", "Vector3", True, None)],
    "Light_Rendering_Properties": [
        ("display_type", "PointLightDisplayType", False, "SE_PTLTDISPTYP_RASTER"),
        ("light_diameter", "NonNegativeReal", False, "0.0"),
        ("light_extinguishing_range", "NonNegativeReal", False, "0.0"),
        ("random_area_light", "Boolean", False, "SE_FALSE"),
        ("active_light_value", "Boolean", False, "SE_FALSE"),
        ("candela_value", "NonNegativeReal", False, "0.0"),
    ],
    "Pyramid_Directional_Light": [
        ("use_full_intensity", "Boolean", False, "SE_FALSE"),
        ("minimum_colour_intensity", "UnitIntervalReal", False, "0.0"),
        ("invisible_behind", "Boolean", False, "SE_FALSE"),
    ],
    "Lobe_Data": [("horizontal_width", "LobeWidth", True, None), ("vertical_width", "LobeWidth", True, None)],
    "Reference_Vector": [("vector_type", "LobeReferenceVectorType", True, None),
                         ("unit_vector", "Vector3", True, None)],
    "Colour_Index": [("colour_mapping", "ColourMapping", True, None), ("index", "PositiveInteger", True, None),
                     ("intensity_level", "UnitIntervalReal", True, None)],
    "Inline_Colour": [("colour_mapping", "ColourMapping", True, None)],
    "Primitive_Colour": [],
    # XSD 1.0 has no co-occurrence constraints: which three components go with which colour_model is the
    # validator's, so all nine are optional here.
    "Colour_Data": [("colour_model", "ColourModel", True, None)] +
                   [(name, "UnitIntervalReal", False, None) for name in ("red", "green", "blue", "cyan",
                                                                          "magenta", "yellow")] +
                   [("hue", "HueDegrees", False, None), ("saturation", "UnitIntervalReal", False, None),
                    ("value", "UnitIntervalReal", False, None)],
    "Colour_Table_Group": [("primary_table_index", "PositiveInteger", True, None),
                           ("table_size", "PositiveInteger", True, None)],
    "Colour_Table": [],
}

ENUMERATIONS = {
    "Srf": ("LOCAL_SPACE_RECTANGULAR_3D", "GEOCENTRIC_3D"),
    "Boolean": ("SE_TRUE", "SE_FALSE", "true", "false"),
    "PointLightDisplayType": ("SE_PTLTDISPTYP_RASTER", "SE_PTLTDISPTYP_CALLIGRAPHIC"),
    # The DRM has 17 vector types; a Lobe_Data holds only these two, and SPEC 3 models Reference_Vector only
    # inside a Lobe_Data, so any other type is an error either way (the validator's is a rule on the Lobe_Data).
    "LobeReferenceVectorType": ("SE_REFVEC_LIGHT_DIRECTION", "SE_REFVEC_VERTICAL_AXIS"),
    "ColourModel": ("SE_COLRMOD_RGB", "SE_COLRMOD_CMY", "SE_COLRMOD_HSV"),
}

PATTERNS = {
    "Real": (REAL, "A JSON number (SPEC 2): no NaN, INF, leading +, .5, 1., 1_000 or surrounding spaces."),
    "NonNegativeReal": (NON_NEGATIVE_REAL, "A real >= 0 (-0 included)."),
    "UnitIntervalReal": (at_most_pattern(1.0), "A real in [0, 1]."),
    "LobeWidth": (at_most_pattern(2 * math.pi), "A full lobe width in radians, in [0, 2 pi] (DRM 4.1)."),
    "HueDegrees": (at_most_pattern(360.0), "A hue in degrees, in [0, 360] (360 is read as 0)."),
    "PositiveInteger": (POSITIVE_INTEGER, "SE_Integer_Positive: decimal digits with an optional +, >= 1."),
    "Vector3": (VECTOR_3, "Three reals separated by single spaces."),
    "ColourMapping": (COLOUR_MAPPING, "An SE_Colour_Mapping set: member names separated by single spaces; "
                      "Primary_/Secondary_Light_Rendering_Behaviour only alone. A repeated member is the "
                      "validator's to reject."),
    "SingleId": (r"\S+", "One id (a Colour_Index's association)."),
}

SCHEMA_DOC = """\
sedris-light/1, XML encoding (SPEC 2 and 3). Generated by schemas/make_xsd.py from
sedris_light/data/drm-classes.txt: do not edit by hand.

An element is a DRM class, its attributes are the class's fields plus the reserved id and associations, its
child elements are its components. No namespace. Values follow SPEC 2 exactly: reals in the JSON number
grammar, booleans SE_TRUE/SE_FALSE/true/false, integers as decimal digits, vectors and sets separated by single
spaces; ranges are in the patterns (see make_xsd.py for the few spellings whose range is left to the validator).

Components may come in any order. The counts SPEC 3 gives are enforced whatever the order (Point: one
location, at most one Light_Rendering_Properties; Light_Rendering_Properties: at most one
Pyramid_Directional_Light; Pyramid_Directional_Light: one Lobe_Data, at most one location; Lobe_Data: two
Reference_Vector; Reference_Vector: at most one location; Inline_Colour: one Primitive_Colour; Primitive_Colour:
at most one of each colour, at least one; Colour_Table_Group: at least one Colour_Table; Colour_Table: at least
one Primitive_Colour). A Colour_Index has exactly one id in associations; no other modelled class has any.

Left to the validator (sedris-light validate), because XSD 1.0 cannot express them: the unit length of
Reference_Vector.unit_vector and the angle between the two vectors; that a Lobe_Data holds one vector of each
type; which components go with a colour_model; a repeated colour_mapping member; that a Colour_Table holds
exactly table_size entries and primary_table_index does not exceed the number of tables; that a Colour_Index's
index does not exceed its group's table_size and that its association resolves to a Colour_Table_Group; unique
ids; one primary and at most one secondary colour per light; that LSR_3D_Location / CC_3D_Location appear only in
a transmittal of their srf; values that overflow to infinity (1e999); the warnings of SPEC 3.

DRM classes that SPEC 3 does not model (every other name in drm-classes.txt) are accepted with any attributes,
as the validator accepts them with a warning. At the top level and inside one another they are containers, holding
what the top level holds (and, as the validator reads them, any modelled class, which is checked); inside a
modelled object they are passed over with their subtree, whose elements must still be DRM class names.
Cone_Directional_Light and Blend_Directional_Light are refused inside a Light_Rendering_Properties (SPEC 3: an
error, not a warning). A name that is not a DRM class is refused everywhere."""


def drm_names(path: Path = DRM_CLASSES) -> list[str]:
    names = []
    for line in path.read_text(encoding="utf-8").splitlines():
        line = line.strip()
        if line and not line.startswith("#"):
            names.append(line.split()[0])
    return names


MODELLED = ("Point",) + LOCATIONS + ("Light_Rendering_Properties", "Pyramid_Directional_Light", "Lobe_Data",
                                     "Reference_Vector", "Colour_Index", "Inline_Colour", "Primitive_Colour") + \
    COLOUR_DATA + ("Colour_Table_Group", "Colour_Table")
#: The complex type of each modelled element.
TYPE_OF = {name: name for name in MODELLED}
TYPE_OF.update({name: "Location" for name in LOCATIONS})
TYPE_OF.update({name: "Colour_Data" for name in COLOUR_DATA})

# ----------------------------------------------------------------------------------------------- XML building


def xs(tag: str, parent: ET.Element | None = None, **attrs: str) -> ET.Element:
    element = ET.Element(f"{{{XS}}}{tag}", attrs) if parent is None else \
        ET.SubElement(parent, f"{{{XS}}}{tag}", attrs)
    return element


def documentation(parent: ET.Element, text: str) -> None:
    xs("documentation", xs("annotation", parent)).text = text


def element(parent: ET.Element, name: str, **attrs: str) -> ET.Element:
    return xs("element", parent, name=name, type=attrs.pop("type", TYPE_OF.get(name, name)), **attrs)


def others(parent: ET.Element, group: str) -> None:
    """Any number of the components whose count is free (a named choice group)."""
    xs("group", parent, ref=group, minOccurs="0", maxOccurs="unbounded")


def slot(parent: ET.Element, names: tuple[str, ...]) -> None:
    """One occurrence of one of ``names`` (a location is any of the three location classes)."""
    if len(names) == 1:
        element(parent, names[0])
    else:
        choice = xs("choice", parent)
        for name in names:
            element(choice, name)


def any_order(parent: ET.Element, required: list, optional: list, group: str, at_least_one: bool = False) -> None:
    """Each slot of ``required`` exactly once and of ``optional`` at most once, in any order, with any number of
    ``group`` members around them.

    XSD 1.0's xs:all cannot hold the free components, so this writes the tree of all orders: at each step a
    choice of the slots still to come, each followed by the free components. Every branch starts with a
    different name, so the content model is deterministic (Unique Particle Attribution).
    """
    sequence = xs("sequence", parent)
    others(sequence, group)
    _remaining(sequence, required, optional, group, at_least_one, taken=0)


def _remaining(parent, required, optional, group, at_least_one, taken) -> None:
    slots = [(s, True) for s in required] + [(s, False) for s in optional]
    if not slots:
        return
    may_stop = not required and (not at_least_one or taken > 0)
    choice = xs("choice", parent, **({"minOccurs": "0"} if may_stop else {}))
    for s, is_required in slots:
        branch = xs("sequence", choice)
        slot(branch, s)
        others(branch, group)
        rest_required = [r for r in required if r is not s] if is_required else required
        rest_optional = [o for o in optional if o is not s] if not is_required else optional
        _remaining(branch, rest_required, rest_optional, group, at_least_one, taken + 1)


def one_or_more(parent: ET.Element, name: str, group: str, group_with_name: str) -> None:
    """At least one ``name`` among any number of ``group`` members, in any order (``group_with_name`` is
    ``group`` and ``name`` in one flat choice)."""
    sequence = xs("sequence", parent)
    others(sequence, group)
    element(sequence, name)
    others(sequence, group_with_name)


def flat_group(schema: ET.Element, name: str, doc: str, members: list[tuple[str, str]]) -> None:
    """A named choice of elements, listed flat: libxml2 takes seconds to compile a repeated choice that nests
    another group of a few hundred names, and milliseconds for the same names in one flat choice."""
    choice = xs("choice", xs("group", schema, name=name))
    if doc:
        documentation(choice, doc)
    for member, type_ in members:
        element(choice, member, type=type_)


def object_attributes(complex_type: ET.Element, cls: str) -> None:
    for name, type_, required, default in FIELDS[cls]:
        attrs = {"name": name, "type": type_}
        if required:
            attrs["use"] = "required"
        elif default is not None:
            attrs["default"] = default
        xs("attribute", complex_type, **attrs)
    xs("attributeGroup", complex_type, ref="ObjectId")
    if cls == "Colour_Index":
        xs("attribute", complex_type, name="associations", type="SingleId", use="required")
    else:
        xs("attribute", complex_type, name="associations", type="NoAssociations")


def build(names: list[str]) -> ET.ElementTree:
    missing = [n for n in MODELLED if n not in names]
    if missing:
        raise SystemExit(f"drm-classes.txt lacks modelled classes {missing}")
    unmodelled = [n for n in names if n not in MODELLED]

    schema = xs("schema", elementFormDefault="unqualified", attributeFormDefault="unqualified")
    documentation(schema, SCHEMA_DOC)

    # --- simple types
    schema.append(ET.Comment(" Values (SPEC 2): every type derives from xs:string so that no white space is "
                             "collapsed away. "))
    for name, values in ENUMERATIONS.items():
        simple = xs("simpleType", schema, name=name)
        restriction = xs("restriction", simple, base="xs:string")
        for value in values:
            xs("enumeration", restriction, value=value)
    for name, (pattern, doc) in PATTERNS.items():
        simple = xs("simpleType", schema, name=name)
        documentation(simple, doc)
        restriction = xs("restriction", simple, base="xs:string")
        xs("pattern", restriction, value=pattern)
    simple = xs("simpleType", schema, name="Id")
    documentation(simple, "An object's id: a non-empty string (an id with a space cannot be referred to in XML).")
    xs("minLength", xs("restriction", simple, base="xs:string"), value="1")
    simple = xs("simpleType", schema, name="NoAssociations")
    documentation(simple, "SPEC 3 gives associations to Colour_Index only; elsewhere the attribute may stand only "
                  "empty, the JSON form's [].")
    xs("length", xs("restriction", simple, base="xs:string"), value="0")
    group = xs("attributeGroup", schema, name="ObjectId")
    xs("attribute", group, name="id", type="Id")

    # --- the root
    schema.append(ET.Comment(" The root: the only global element, so no other element can stand as a document. "))
    root = xs("element", schema, name="Transmittal")
    root_type = xs("complexType", root)
    others(root_type, "TopLevel")
    xs("attribute", root_type, name="format", type="xs:string", use="required", fixed="sedris-light/1")
    xs("attribute", root_type, name="name", type="xs:string")
    xs("attribute", root_type, name="srf", type="Srf", default="LOCAL_SPACE_RECTANGULAR_3D")

    # --- groups of elements
    schema.append(ET.Comment(" What the top level holds; DRM containers hold the same and, as the validator "
                             "reads them, any modelled class. "))
    top = xs("choice", xs("group", schema, name="TopLevel"))
    element(top, "Point")
    element(top, "Colour_Table_Group")
    for name in unmodelled:
        element(top, name, type="DRM_Container")
    flat_group(schema, "InsideContainer", "A container holds what the top level holds; the validator also checks "
               "(and then leaves aside) any other modelled class it finds there.",
               [(n, TYPE_OF[n]) for n in MODELLED] + [(n, "DRM_Container") for n in unmodelled])
    skipped = [(n, "DRM_Skipped") for n in unmodelled]
    flat_group(schema, "NotModelled", "DRM classes that SPEC 3 does not model, inside a modelled object: passed "
               "over.", skipped)
    flat_group(schema, "NotModelledInLightRenderingProperties", "As NotModelled, without Cone_Directional_Light "
               "and Blend_Directional_Light: skipping those would export a wrong light, so SPEC 3 makes them "
               "errors here.", [m for m in skipped if m[0] not in NOT_SUPPORTED_IN_LRP])
    flat_group(schema, "AnyDRMClass", "Inside a passed-over subtree: any DRM class name, fields not checked.",
               [(n, "DRM_Skipped") for n in names])
    flat_group(schema, "PointFree", "A Point's components whose count is free: its colours, and passed-over "
               "classes.", [("Colour_Index", "Colour_Index"), ("Inline_Colour", "Inline_Colour")] + skipped)
    flat_group(schema, "ColourTableOrNotModelled", "", [("Colour_Table", "Colour_Table")] + skipped)
    flat_group(schema, "PrimitiveColourOrNotModelled", "", [("Primitive_Colour", "Primitive_Colour")] + skipped)

    # --- unmodelled classes
    container = xs("complexType", schema, name="DRM_Container")
    documentation(container, "A DRM class that SPEC 3 does not model, at the top level or in another such class: "
                  "looked through for lights. Any attributes; no text.")
    others(container, "InsideContainer")
    xs("anyAttribute", container, processContents="skip")
    passed = xs("complexType", schema, name="DRM_Skipped")
    documentation(passed, "A DRM class that SPEC 3 does not model, inside a modelled object: passed over with its "
                  "subtree. Any attributes; no text.")
    others(passed, "AnyDRMClass")
    xs("anyAttribute", passed, processContents="skip")

    # --- modelled classes
    schema.append(ET.Comment(" The classes of SPEC 3. "))

    def modelled(name: str, doc: str) -> ET.Element:
        complex_type = xs("complexType", schema, name=name)
        documentation(complex_type, doc)
        return complex_type

    t = modelled("Point", "One location, at most one Light_Rendering_Properties (none: not a light), its colours.")
    any_order(t, [LOCATIONS], [("Light_Rendering_Properties",)], "PointFree")
    object_attributes(t, "Point")

    t = modelled("Location", "Location_3D, or LSR_3D_Location / CC_3D_Location in a transmittal of their srf.")
    others(t, "NotModelled")
    object_attributes(t, "Location")

    t = modelled("Light_Rendering_Properties", "At most one directional behaviour: none is an omnidirectional "
                 "light.")
    any_order(t, [], [("Pyramid_Directional_Light",)], "NotModelledInLightRenderingProperties")
    object_attributes(t, "Light_Rendering_Properties")

    t = modelled("Pyramid_Directional_Light", "One Lobe_Data; at most one location (validated, not used).")
    any_order(t, [("Lobe_Data",)], [LOCATIONS], "NotModelled")
    object_attributes(t, "Pyramid_Directional_Light")

    t = modelled("Lobe_Data", "Exactly two Reference_Vector (one of each type: the validator's).")
    sequence = xs("sequence", t)
    for _ in range(2):
        others(sequence, "NotModelled")
        element(sequence, "Reference_Vector")
    others(sequence, "NotModelled")
    object_attributes(t, "Lobe_Data")

    t = modelled("Reference_Vector", "At most one location (validated, not used).")
    any_order(t, [], [LOCATIONS], "NotModelled")
    object_attributes(t, "Reference_Vector")

    t = modelled("Colour_Index", "Associated to exactly one Colour_Table_Group (its id in associations).")
    others(t, "NotModelled")
    object_attributes(t, "Colour_Index")

    t = modelled("Inline_Colour", "Exactly one Primitive_Colour.")
    any_order(t, [("Primitive_Colour",)], [], "NotModelled")
    object_attributes(t, "Inline_Colour")

    t = modelled("Primitive_Colour", "At most one of each colour, at least one.")
    any_order(t, [], [(name,) for name in COLOUR_DATA], "NotModelled", at_least_one=True)
    object_attributes(t, "Primitive_Colour")

    t = modelled("Colour_Data", "Ambient/Diffuse/Emissive/Specular_Colour: RGB (red, green, blue), CMY (cyan, "
                 "magenta, yellow) or HSV (hue, saturation, value); which go with which colour_model is the "
                 "validator's.")
    others(t, "NotModelled")
    object_attributes(t, "Colour_Data")

    t = modelled("Colour_Table_Group", "One or more Colour_Table, in order.")
    one_or_more(t, "Colour_Table", "NotModelled", "ColourTableOrNotModelled")
    object_attributes(t, "Colour_Table_Group")

    t = modelled("Colour_Table", "One or more Primitive_Colour, in order (exactly table_size: the validator's).")
    one_or_more(t, "Primitive_Colour", "NotModelled", "PrimitiveColourOrNotModelled")
    object_attributes(t, "Colour_Table")

    ET.indent(schema, space="  ")
    return ET.ElementTree(schema)


def render(names: list[str] | None = None) -> bytes:
    """The schema's bytes (what the committed file must hold)."""
    tree = build(drm_names() if names is None else names)
    body = ET.tostring(tree.getroot(), encoding="unicode")
    return ('<?xml version="1.0" encoding="UTF-8"?>\n'
            "<!-- Generated by schemas/make_xsd.py: do not edit by hand. -->\n" + body + "\n").encode("utf-8")


def main() -> int:
    data = render()
    # Write beside the target and rename, so a failed run never leaves a truncated schema.
    fd, tmp = tempfile.mkstemp(dir=OUTPUT.parent, prefix=".transmittal.", suffix=".xsd")
    try:
        with os.fdopen(fd, "wb") as out:
            out.write(data)
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(tmp, 0o666 & ~mask)  # mkstemp makes the file private; the schema is an ordinary file
        os.replace(tmp, OUTPUT)
    except BaseException:
        os.unlink(tmp)
        raise
    print(f"wrote {OUTPUT.relative_to(REPO)} ({len(data)} bytes)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
