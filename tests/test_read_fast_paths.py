"""The readers' fast paths give what their full paths give (benchmarks/parse_bench.py is what they are for).

* The XML reader reads a plain document (no text, namespaces, ``&`` or deep nesting) with a parser target, no
  element tree: its tree and the issues of the whole check equal the element-tree reader's, lines included.
* The builder constructs the model without validating it a second time: validating its dump again gives an equal
  model, every Point keeps its pointer, and the empty fields shared between objects are the defaults.
"""
from __future__ import annotations

from pathlib import Path

import pytest

from conftest import sample_files
from sedris_light import api
from sedris_light.formats import xml_format
from sedris_light.model import NoFields, Transmittal

CASES = Path(__file__).parent / "cases"
XML_FILES = sorted(p for p in [*sample_files(), *CASES.rglob("*.xml")] if p.suffix == ".xml")


def _typed(value):
    """A value with its types spelt out (1 == 1.0 == True, and 0.0 == -0.0, for ==)."""
    if isinstance(value, dict):
        return {key: _typed(item) for key, item in value.items()}
    if isinstance(value, list):
        return [_typed(item) for item in value]
    return type(value).__name__, repr(value)


def _full_reader(monkeypatch):
    monkeypatch.setattr(xml_format, "_read_plain", lambda data: None)


def _outcome(data: bytes):
    try:
        raw = xml_format.read(data)
    except xml_format.ReadFailure as failure:
        return "failure", failure.issue
    return _typed(raw.tree), raw.issues


def _check(data: bytes):
    loaded = api.check_bytes(data, "input.xml")
    return loaded.issues, loaded.transmittal.model_dump() if loaded.transmittal is not None else None


@pytest.mark.parametrize("path", XML_FILES, ids=lambda p: str(p.relative_to(p.parents[1])))
def test_plain_xml_reads_as_the_element_tree_does(path, monkeypatch):
    data = path.read_bytes()
    fast, fast_check = _outcome(data), _check(data)
    _full_reader(monkeypatch)
    assert fast == _outcome(data)
    assert fast_check == _check(data)


@pytest.mark.parametrize("snippet", [
    b"text", b"<![CDATA[x]]>", b"&#160;", b"&#32;", b" x='&amp;'", b"<a:Point xmlns:a='u'/>", b"\xc2\xa0",
    b"<Point id='p'> <Location_3D coordinates='1 2 3'/></Point>", b"<!-- c -->", b"<?pi x?>", b"<Transmittal/>",
])
def test_documents_that_are_not_plain_read_as_before(snippet, monkeypatch):
    base = (Path(__file__).parents[1] / "samples" / "pyramid-example-1.xml").read_bytes()
    at = base.index(b"<Point") if not snippet.startswith(b" ") else base.index(b" id=")
    data = base[:at] + snippet + base[at:]
    fast, fast_check = _outcome(data), _check(data)
    _full_reader(monkeypatch)
    assert fast == _outcome(data)
    assert fast_check == _check(data)


@pytest.mark.parametrize("path", sample_files(), ids=lambda p: p.name)
def test_built_model_equals_its_validation(path):
    transmittal = api.check_file(path).transmittal
    again = Transmittal.model_validate(transmittal.model_dump(by_alias=True))
    # The one thing validation cannot know: where each Point (behaviour, source) sits in its file.
    assert [p.pointer for p in again.points] == [""] * len(transmittal.points)

    def copy_pointers(validated, built):
        if getattr(built, "__pydantic_private__", None):
            object.__setattr__(validated, "__pydantic_private__", dict(built.__pydantic_private__))
        for v, b in zip(getattr(validated, "components", []), getattr(built, "components", [])):
            copy_pointers(v, b)
    for validated, built in zip(again.objects, transmittal.objects):
        copy_pointers(validated, built)
    assert again == transmittal
    if not path.name.startswith("aggregate"):  # no containers: each Point's pointer is its place among the objects
        assert [p.pointer for p in transmittal.points] == [f"/objects/{i}" for i, o in enumerate(transmittal.objects)
                                                           if o.drm_class == "Point"]
    for point in transmittal.points:
        assert point.fields == NoFields() and point.fields.model_fields_set == set()
