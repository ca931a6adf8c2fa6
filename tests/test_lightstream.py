"""Lights as a stream (sedris_light.lightstream) and the second pass of the checker: every command that reads lights
gets the model's lights, in the model's order, whatever the layout (colour tables before or after the lights, lights
in containers, the whole-file reader's documents), and the association issues of a second pass are those of one.
"""
from __future__ import annotations

import io
import json
import tracemalloc

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import ROOT, SAMPLES, sample_files
from sedris_light import api, build
from sedris_light.formats import xml_format
from sedris_light.lightstream import Spool, stream_lights
from sedris_light.reading import check_source

CASES = ROOT / "tests" / "cases"


def streamed(data: bytes, encoding: str, ids=None):
    lights: list = []
    restarts: list = []
    result = stream_lights(io.BytesIO(data), encoding, lights.append, ids=ids,
                           on_restart=lambda: (restarts.append(len(lights)), lights.clear()))
    return result, lights, restarts


def tables_after(tree: dict) -> dict:
    """The same transmittal with its colour tables after everything else."""
    objects = tree["objects"]
    tables = [o for o in objects if o.get("class") == "Colour_Table_Group"]
    return {**tree, "objects": [o for o in objects if o.get("class") != "Colour_Table_Group"] + tables}


def in_container(tree: dict) -> dict:
    """The same transmittal with every object but its colour tables inside one Aggregate_Geometry."""
    objects = tree["objects"]
    tables = [o for o in objects if o.get("class") == "Colour_Table_Group"]
    rest = [o for o in objects if o.get("class") != "Colour_Table_Group"]
    return {**tree, "objects": [{"class": "Aggregate_Geometry", "components": rest}] + tables}


@pytest.mark.parametrize("path", sample_files(), ids=lambda p: p.name)
def test_the_stream_gives_the_models_lights(path):
    loaded = api.load(path)
    result, lights, _ = streamed(path.read_bytes(), path.suffix[1:])
    assert result.checked.ok
    assert lights == loaded.lights
    assert result.count == len(loaded.lights)
    assert result.first_ids == sorted(light.source_id for light in loaded.lights)[:10]


@pytest.mark.parametrize("name", ["runway.json", "runway-utm.json", "runway-ltse.json", "aggregate-example.json",
                                  "light-sources.json"])
@pytest.mark.parametrize("encoding", ["json", "xml"])
@pytest.mark.parametrize("layout", [tables_after, in_container, lambda t: in_container(tables_after(t))],
                         ids=["tables-after", "container", "container-tables-after"])
def test_colour_tables_after_their_lights_give_the_same_lights_in_a_second_pass(name, encoding, layout):
    tree = json.loads((SAMPLES / name).read_text())
    expected = api.load(SAMPLES / name).lights
    moved = layout(tree)
    data = json.dumps(moved).encode() if encoding == "json" else xml_format.write(moved)
    result, lights, restarts = streamed(data, encoding)
    assert result.checked.ok, result.checked.issues
    # (an id-less light's source id is its pointer, which the layout moves)
    assert [light.id for light in lights] == [light.id for light in expected]
    assert [light.position for light in lights] == [light.position for light in expected]
    assert [light.primary for light in lights] == [light.primary for light in expected]
    forward = any(o.get("class") == "Colour_Table_Group" for o in moved["objects"][-1:])
    uses_tables = any(c.get("class") == "Colour_Index" for c in _walk(tree))
    assert (result.passes == 2) == (forward and uses_tables)
    assert (restarts != []) == (forward and uses_tables)


def _walk(node):
    if isinstance(node, dict):
        yield node
        for value in node.values():
            yield from _walk(value)
    elif isinstance(node, list):
        for value in node:
            yield from _walk(value)


def test_only_the_lights_named_are_given():
    data = (SAMPLES / "runway.json").read_bytes()
    every = api.load(SAMPLES / "runway.json").lights
    wanted = {every[3].source_id, every[-1].source_id, "no-such-light"}
    result, lights, _ = streamed(data, "json", ids=wanted)
    assert [light.source_id for light in lights] == [every[3].source_id, every[-1].source_id]
    assert result.count == len(every)


@pytest.mark.parametrize("encoding", ["json", "xml"])
@pytest.mark.parametrize("layout", [tables_after, lambda t: in_container(tables_after(t))],
                         ids=["tables-after", "container-tables-after"])
def test_a_second_pass_for_some_lights_checks_only_those(monkeypatch, encoding, layout):
    from sedris_light import build
    moved = layout(json.loads((SAMPLES / "runway.json").read_text()))
    data = json.dumps(moved).encode() if encoding == "json" else xml_format.write(moved)
    _, every, _ = streamed(data, encoding)
    wanted = {every[3].source_id, every[-1].source_id, "no-such-light"}
    built = {False: 0, True: 0}
    original = build._Builder.object

    def counted(self, raw, pointer, depth, parent):
        if parent is None:
            built[self.second_pass] += 1
        return original(self, raw, pointer, depth, parent)

    monkeypatch.setattr(build._Builder, "object", counted)
    result, lights, restarts = streamed(data, encoding, ids=wanted)
    assert result.passes == 2 and restarts
    assert lights == [every[3], every[-1]]
    assert result.count == len(every)
    # The first pass checks every object; the second only the two lights (and the container around them).
    assert built[False] > len(every) and built[True] <= 3


def test_lights_of_a_file_with_errors_are_said_to_be_no_lights():
    tree = json.loads((SAMPLES / "runway.json").read_text())
    tree["objects"].append({"class": "Point", "id": "bad", "components": [{"class": "Location_3D"}]})
    result, _, _ = streamed(json.dumps(tree).encode(), "json")
    assert not result.checked.ok


@pytest.mark.parametrize("path", sorted((CASES / "invalid").glob("*")), ids=lambda p: p.name)
def test_a_file_with_errors_streams_without_a_crash(path):
    """Lights are resolved as they are checked, before the associations' errors are known (an index beyond its
    table): never a crash, and the result says there are no lights."""
    result, _, _ = streamed(path.read_bytes(), "xml" if path.suffix == ".xml" else "json")
    assert not result.checked.ok


@pytest.mark.parametrize("path", sorted(CASES.rglob("*.json")) + sorted(CASES.rglob("*.xml")),
                         ids=lambda p: str(p.relative_to(CASES)))
def test_associations_left_to_a_second_pass_give_the_same_issues(path, monkeypatch):
    """With no forward association kept (build.FORWARD_KEPT 0), every association is checked in a second pass
    against the first pass's ids: the same issues, in the same order, at the same lines and columns."""
    if path.name in ("expected.json", "manifest.json"):
        pytest.skip("not a transmittal")
    data = path.read_bytes()
    encoding = "xml" if path.suffix == ".xml" else "json"
    kept = check_source(io.BytesIO(data), encoding, on_node=lambda node: None)
    monkeypatch.setattr(build, "FORWARD_KEPT", 0)
    again = check_source(io.BytesIO(data), encoding, on_node=lambda node: None)
    assert [i.to_dict() for i in again.issues] == [i.to_dict() for i in kept.issues]
    assert again.ok == kept.ok


def test_a_second_pass_of_associations_keeps_their_issues_in_order_and_capped(monkeypatch):
    """Many lights naming tables that come after them, some of them missing: the second pass's issues are the
    first's, and --max-issues counts them all."""
    tree = tables_after(json.loads((SAMPLES / "runway.json").read_text()))
    points = [o for o in tree["objects"] if o.get("class") == "Point"]
    for k, point in enumerate(points[::7]):
        for component in _walk(point):
            if component.get("class") == "Colour_Index":
                component["associations"] = [f"missing-{k}"]
    data = json.dumps(tree, indent=1).encode()
    whole = api.check_bytes(data, "x.json").issues
    assert sum(i.code == "association-unresolved" for i in whole) >= 10
    monkeypatch.setattr(build, "FORWARD_KEPT", 3)
    again = check_source(io.BytesIO(data), "json", on_node=lambda node: None)
    assert again.passes == 2
    assert [i.to_dict() for i in again.issues] == [i.to_dict() for i in whole]
    capped = api.validate_file(_written(data), limit=4)
    assert [i.to_dict() for i in capped.issues] == [i.to_dict() for i in whole[:4]]
    assert capped.errors == sum(i.severity == "error" for i in whole)


def _written(data: bytes):
    import tempfile
    handle = tempfile.NamedTemporaryFile(suffix=".json", delete=False)
    with handle:
        handle.write(data)
    return handle.name


@pytest.mark.parametrize("name", ["runway-utm.xml", "runway.xml"])
def test_the_whole_file_readers_documents_give_the_same_lights(name, monkeypatch):
    """A document the stream hands to the whole-file reader (here: every text node over the limit) gives the same
    lights, converted with its SRF's parameters, also when its tables come after its lights."""
    from sedris_light.formats import xml_stream
    expected = api.load(SAMPLES / name)
    moved = xml_format.write(tables_after(xml_format.read((SAMPLES / name).read_bytes()).tree))
    monkeypatch.setattr(xml_stream, "_TEXT_LIMIT", -1)
    for data in ((SAMPLES / name).read_bytes(), moved):
        result, lights, _ = streamed(data, "xml")
        assert result.checked.builder is None   # the whole-file reader read it
        assert result.checked.parameters == expected.transmittal.srf_parameters
        assert [light.position for light in lights] == [light.position for light in expected.lights]
        assert [light.primary for light in lights] == [light.primary for light in expected.lights]


def _many_lights(n: int) -> bytes:
    tree = json.loads((SAMPLES / "pyramid-example-1.json").read_text())
    point, palette = tree["objects"]
    text = json.dumps(point, separators=(",", ":"))
    body = ",".join(text.replace('"id":"L"', f'"id":"L{i:06d}"') for i in range(n))
    return ('{"format":"sedris-light/1","objects":[{"class":"Aggregate_Geometry","components":[' + body + "]},"
            + json.dumps(palette) + "]}").encode()


def _peak(n: int) -> tuple[int, int]:
    data = _many_lights(n)
    tracemalloc.start()
    try:
        checked = check_source(io.BytesIO(data), "json", on_node=lambda node: None, chunk_size=1 << 16)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert checked.ok
    return peak, checked.passes


def test_memory_grows_by_a_small_table_a_light_when_tables_come_last(monkeypatch):
    """Lights in a container, their colour table after them: what validating holds per light (tracemalloc's peak
    over 4,000 more lights) is the ids table's entry and a compact entry of the pending associations' table; past
    build.FORWARD_KEPT of them none is kept and a second pass resolves them (SPEC 6: a small table a light)."""
    _peak(1_000)   # what the first check imports is not the lights'
    (small, passes_small), (large, passes_large) = _peak(1_000), _peak(5_000)
    kept = (large - small) / 4_000
    assert passes_small == passes_large == 1   # under FORWARD_KEPT: kept, not read again
    monkeypatch.setattr(build, "FORWARD_KEPT", 100)
    (small, passes_small), (large, passes_large) = _peak(1_000), _peak(5_000)
    per_light = (large - small) / 4_000
    assert passes_small == passes_large == 2
    assert per_light < 200, f"{per_light:.0f} bytes a light (kept associations: {kept:.0f})"
    # The compact table of pending associations: its pointer and the place of its unit, some 130 bytes a light.
    assert kept - per_light < 160, f"{kept - per_light:.0f} bytes a pending association"
    assert kept < 350


@settings(max_examples=60, deadline=None)
@given(st.lists(st.one_of(st.integers(), st.text(max_size=5), st.tuples(st.floats(allow_nan=False))), max_size=60),
       st.integers(min_value=1, max_value=9), st.lists(st.integers(min_value=-70, max_value=70), max_size=10))
def test_a_spool_gives_back_what_it_was_given(items, batch, probes):
    with Spool(batch=batch) as spool:
        for item in items:
            spool.append(item)
        assert len(spool) == len(items)
        assert list(spool) == items
        assert list(spool) == items   # read twice (a writer goes over a group more than once)
        for index in probes:
            if -len(items) <= index < len(items):
                assert spool[index] == items[index]
            else:
                with pytest.raises(IndexError):
                    spool[index]
        spool.clear()
        assert len(spool) == 0 and list(spool) == []
        spool.append("again")
        assert list(spool) == ["again"]


@pytest.mark.parametrize("path", sample_files(), ids=lambda p: p.name)
def test_points_seen_before_give_the_lights_and_issues_a_fresh_check_gives(path, monkeypatch):
    """The memo of Points (build.memo_point) and of shared subtrees changes nothing a light or an issue says: ids,
    pointers, locations, colours and every issue, against a checker that memoises nothing."""
    data = path.read_bytes()
    encoding = path.suffix[1:]
    memoised = api.check_bytes(data, path.name)
    _, lights, _ = streamed(data, encoding)
    validated = api.validate_file(path)
    monkeypatch.setattr(build, "MEMO_ENTRIES", 0)
    fresh = api.check_bytes(data, path.name)
    assert lights == fresh.lights == memoised.lights
    assert [i.to_dict() for i in memoised.issues] == [i.to_dict() for i in fresh.issues]
    assert [i.to_dict() for i in validated.issues] == [i.to_dict() for i in fresh.issues]


@pytest.mark.parametrize("encoding", ["json", "xml"])
def test_the_compact_table_of_pending_associations_says_what_a_second_pass_says(encoding, monkeypatch):
    """Tables after their lights: associations kept in build's compact table (a kind resolved once, its entries one
    by one only when it has an issue) give the issues, order, lines and columns of the second pass, for missing
    ids and indices beyond a table among clean ones."""
    tree = tables_after(json.loads((SAMPLES / "runway.json").read_text()))
    points = [o for o in tree["objects"] if o.get("class") == "Point"]
    for k, point in enumerate(points):
        for component in _walk(point):
            if component.get("class") == "Colour_Index":
                if k % 11 == 3:
                    component["associations"] = [f"missing-{k % 2}"]
                elif k % 13 == 5:
                    component["fields"]["index"] = 99
    data = json.dumps(tree, indent=1).encode() if encoding == "json" else xml_format.write(tree)
    kept = check_source(io.BytesIO(data), encoding, on_node=lambda node: None)
    assert kept.passes == 1
    codes = [i.code for i in kept.issues]
    assert codes.count("association-unresolved") >= 10 and codes.count("colour-index-range") >= 10
    monkeypatch.setattr(build, "FORWARD_KEPT", 0)
    again = check_source(io.BytesIO(data), encoding, on_node=lambda node: None)
    assert again.passes == 2
    assert [i.to_dict() for i in kept.issues] == [i.to_dict() for i in again.issues]


@pytest.mark.parametrize("path", sample_files(), ids=lambda p: p.name)
@pytest.mark.parametrize("layout", [None, tables_after, in_container], ids=["as-given", "tables-after", "container"])
def test_a_light_resolved_once_per_memoised_point_is_the_light_resolving_it_gives(path, layout, monkeypatch):
    """Points that the checker's memo makes from one node (all but their id and location alike) are resolved once
    and relocated: the lights are those of a checker that memoises nothing (which resolves every Point), in every
    SRF (a geographic one's vectors are turned at each light's own location afterwards) and in a second pass."""
    from sedris_light import lightstream
    encoding = path.suffix[1:]
    data = path.read_bytes()
    if layout is not None:
        if encoding == "json":
            data = json.dumps(layout(json.loads(data))).encode()
        else:
            data = xml_format.write(layout(xml_format.read(data).tree))
    resolved = []
    real = lightstream._point_light
    monkeypatch.setattr(lightstream, "_point_light", lambda node, groups: resolved.append(1) or real(node, groups))
    result, lights, _ = streamed(data, encoding)
    assert result.checked.ok
    monkeypatch.setattr(build, "MEMO_ENTRIES", 0)
    resolved_before = len(resolved)
    _, fresh, _ = streamed(data, encoding)
    assert len(resolved) - resolved_before >= sum(1 for light in fresh if light.source is None)  # every one
    assert lights == fresh
    if path.name in ("runway.json", "runway.xml"):   # lights of a few kinds each (UTM: vectors by place)
        assert resolved_before < len(lights) / 5
