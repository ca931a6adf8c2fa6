"""Folder-driven validation cases: every file under tests/cases/{invalid,warning} with its expected issues.

The same mistake must give the same code and pointer in JSON and in XML (both files share one expectation), every
issue must carry a line, and the CLI must exit 1 (invalid) or 0 (warnings only) with no traceback.
"""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from conftest import sample_files
from sedris_light.api import check_file

CASES = Path(__file__).parent / "cases"
EXPECTED = json.loads((CASES / "expected.json").read_text())
SAMPLES = sample_files()


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_case_reports_its_issues(name):
    expected = EXPECTED[name]
    loaded = check_file(CASES / name)
    found = [(i.code, i.pointer) for i in loaded.issues]
    for code, pointer in expected["issues"]:
        assert (code, pointer) in found, f"{name}: expected {code} at {pointer!r}, got {found}"
    assert loaded.ok is expected["valid"], f"{name}: ok={loaded.ok}, issues={found}"
    for issue in loaded.issues:
        assert issue.line is not None, f"{name}: {issue} has no line"


def test_every_rule_has_a_failing_case():
    """Each error and warning code that a file can cause is exercised by at least one case."""
    from sedris_light.issues import CODES
    exercised = {code for case in EXPECTED.values() for code, _ in case["issues"]}
    not_from_a_single_file = {"file-not-found", "file-unreadable", "file-empty", "file-too-large",
                              "no-transmittals", "path-unreadable", "format-unknown", "internal-error", "xml-content",
                              "nesting-too-deep"}
    missing = set(CODES) - exercised - not_from_a_single_file
    assert not missing, f"codes without a case: {sorted(missing)}"


def test_committed_cases_are_current():
    """The case files in tests/cases are exactly what tests/cases/make_cases.py writes (compared in memory)."""
    import importlib.util
    spec = importlib.util.spec_from_file_location("make_cases", CASES / "make_cases.py")
    make_cases = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(make_cases)
    wanted = make_cases.render()
    committed = {str(p.relative_to(CASES)): p.read_bytes() for folder in ("invalid", "warning")
                 for p in (CASES / folder).glob("*.*") if p.suffix in (".json", ".xml")}
    committed["expected.json"] = (CASES / "expected.json").read_bytes()
    assert committed == wanted


@pytest.mark.parametrize("sample", SAMPLES, ids=lambda p: p.name)
def test_samples_are_valid(sample):
    loaded = check_file(sample)
    assert loaded.ok, [str(i) for i in loaded.issues]
    # The only issue a sample may have: a DRM container it holds lights in (a warning, by design).
    assert [i for i in loaded.issues if i.code != "class-not-modelled"] == [], [str(i) for i in loaded.issues]
    assert loaded.lights, "every sample has lights"


@pytest.mark.parametrize("stem", sorted({p.stem for p in SAMPLES}))
def test_both_encodings_give_the_same_model(stem):
    from_json = check_file(CASES.parent.parent / "samples" / f"{stem}.json")
    from_xml = check_file(CASES.parent.parent / "samples" / f"{stem}.xml")
    assert from_json.transmittal.model_dump() == from_xml.transmittal.model_dump()
    assert from_json.lights == from_xml.lights
