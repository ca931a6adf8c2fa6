"""``validate --jobs N`` of one file: its lights checked in chunks by worker processes give exactly the issues of
one process, or the file is checked in one process (sedris_light.chunks)."""
from __future__ import annotations

import copy
import json
import os

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from conftest import ROOT
from sedris_light import api, chunks

SEED = json.loads((ROOT / "samples" / "pyramid-example-1.json").read_text())
POINT, PALETTE = SEED["objects"]


def _light(i: int, *, id_first: bool = False) -> dict:
    light = copy.deepcopy(POINT)
    light["id"] = f"L{i:05d}"
    light["components"][0]["fields"]["coordinates"] = [float(i % 37), float(i // 37), 0.0]
    if id_first:
        light = {"id": light.pop("id"), **light}
    return light


def transmittal(n: int, *, container: bool = False, tables_after: bool = False, id_first: bool = False) -> dict:
    lights = [_light(i, id_first=id_first) for i in range(n)]
    objects = [{"class": "Aggregate_Geometry", "id": "region", "components": lights}] if container else lights
    objects = objects + [copy.deepcopy(PALETTE)] if tables_after else [copy.deepcopy(PALETTE)] + objects
    return {"format": "sedris-light/1", "name": "chunks", "srf": "LOCAL_SPACE_RECTANGULAR_3D", "objects": objects}


def slots(tree: dict) -> tuple[list, list[int]]:
    """The list that holds the lights, and their places in it."""
    for item in tree["objects"]:
        if item["class"] == "Aggregate_Geometry":
            return item["components"], list(range(len(item["components"])))
    objects = tree["objects"]
    return objects, [k for k, o in enumerate(objects) if o["class"] == "Point"]


def lights_of(tree: dict) -> list:
    holder, places = slots(tree)
    return [holder[k] for k in places]


def dump(tree: dict, style: str) -> str:
    if style == "minified":
        return json.dumps(tree, separators=(",", ":"), ensure_ascii=False)
    if style == "pretty":
        return json.dumps(tree, indent=2, ensure_ascii=False)
    # one light a line, the comma leading the next (as the scale benchmark writes them)
    text = json.dumps(tree, separators=(",", ":"), ensure_ascii=False)
    return text.replace(',{"class":"Point"', '\n,{"class":"Point"')


def both(path, jobs: int = 2, **options):
    """The chunks' result (or None) and one process's, of the same file."""
    chunked = chunks.validate_file_in_chunks(path, 1 << 30, jobs=jobs, min_bytes=0, survey_units=8, **options)
    return chunked, api.validate_file(path, 1 << 30, **options)


@pytest.mark.parametrize("style", ["minified", "pretty", "lines"])
@pytest.mark.parametrize("container", [False, True])
@pytest.mark.parametrize("jobs", [2, 3])
def test_a_clean_file_is_checked_in_chunks_and_gives_one_process_issues(tmp_path, style, container, jobs):
    path = tmp_path / "lights.json"
    path.write_text(dump(transmittal(400, container=container), style))
    planned = chunks.plan(path, jobs, min_bytes=0, survey_units=8)
    assert planned is not None and len(planned.ranges) == jobs
    data = path.read_bytes()
    for start, _ in planned.ranges:   # every range starts at a light
        assert data[start:start + 40].replace(b" ", b"").replace(b"\n", b"").startswith(b'{"class":"Point"')
    chunked, serial = both(path, jobs)
    assert chunked is not None
    assert chunked == serial
    # the container's class-not-modelled warning comes from the prefix every worker checks
    assert [i.code for i in serial.issues] == (["class-not-modelled"] if container else [])


@pytest.mark.parametrize("style", ["minified", "pretty", "lines"])
@pytest.mark.parametrize("container", [False, True])
def test_colour_tables_after_the_lights_are_read_by_every_worker(tmp_path, style, container):
    path = tmp_path / "lights.json"
    path.write_text(dump(transmittal(300, container=container, tables_after=True), style))
    planned = chunks.plan(path, 3, min_bytes=0, survey_units=8)
    assert path.read_bytes()[planned.tail:].lstrip(b" \n")[:1] == (b"]" if container else b",")
    chunked, serial = both(path, 3)
    assert serial.errors == 0
    assert chunked == serial


def test_an_id_of_a_light_reused_by_a_table_after_the_lights_is_one_process_duplicate(tmp_path):
    tree = transmittal(300, tables_after=True)
    tree["objects"][-1]["id"] = lights_of(tree)[10]["id"]   # the table takes the id of a light of the first range
    for light in lights_of(tree):
        light["components"][2]["associations"] = [lights_of(tree)[10]["id"]]
    path = tmp_path / "lights.json"
    path.write_text(dump(tree, "lines"))
    chunked, serial = both(path, 3)
    assert "id-duplicate" in [i.code for i in serial.issues]
    assert chunked is None


def test_without_the_end_of_the_last_light_the_ranges_are_closed_by_brackets(tmp_path, monkeypatch):
    tree = transmittal(300, container=True)
    path = tmp_path / "lights.json"
    path.write_text(dump(tree, "lines")[:-2] + "\n" * 10 + "]}")   # blanks before the last bracket: still found
    assert chunks.plan(path, 2, min_bytes=0, survey_units=8).tail is not None
    monkeypatch.setattr(chunks, "_TAIL_LIGHT", 500)
    lights_of(tree)[-1]["components"].append({"class": "Aggregate_Geometry", "components": [{"x": "y" * 1000}]})
    path.write_text(dump(tree, "lines"))   # the last light is larger than the window it is decoded from
    planned = chunks.plan(path, 2, min_bytes=0, survey_units=8)
    assert planned.tail is None and planned.closing == b"]}]}"
    chunked, serial = both(path)
    assert chunked == serial   # the tables come first: the brackets close the ranges well enough


def _error(light: dict) -> None:
    light["components"][0]["fields"]["coordinates"] = [0.0, "x", 0.0]


def _warning(light: dict) -> None:
    light["components"][1]["components"][0]["components"][0]["fields"]["horizontal_width"] = 0.0


def _unknown_class(light: dict) -> None:
    light["components"].append({"class": "Colour_Data_Unknown"})


MUTATIONS = {
    "error": _error,
    "warning": _warning,
    "unknown class": _unknown_class,
    "not an object": None,
    "duplicate id": None,
    "association to a later light": None,
    "cut pattern in a string": None,
    "lights after the container": None,
    "a table missing": None,
}


def mutate(tree: dict, how: str, where: float) -> None:
    lights = lights_of(tree)
    k = min(len(lights) - 1, int(where * len(lights)))
    if how == "not an object":
        holder, places = slots(tree)
        holder[places[k]] = 7
    elif how == "duplicate id":
        lights[k]["id"] = lights[len(lights) - 1 - k]["id"] if 2 * k + 1 != len(lights) else "L00000"
    elif how == "association to a later light":
        lights[k]["components"][2]["associations"] = [lights[-1]["id"]]
    elif how == "lights after the container":   # the last light found from the end is not the list's
        tree["objects"].extend([_light(100_000 + j) for j in range(3)] + [copy.deepcopy(PALETTE)])
        tree["objects"][-1]["id"] = "palette-2"
        lights[k]["id"] = "L100001"
    elif how == "a table missing":
        tree["objects"] = [o for o in tree["objects"] if o["class"] != "Colour_Table_Group"]
    elif how == "cut pattern in a string":
        for light in lights[k:]:   # ids that hold what the cuts look for: a cut may fall inside a string
            light["id"] = light["id"] + ',{"id":"Lx\n,{'
    else:
        MUTATIONS[how](lights[k])


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(how=st.sampled_from(sorted(MUTATIONS)), where=st.floats(0, 1), style=st.sampled_from(["minified", "pretty", "lines"]),
       container=st.booleans(), tables_after=st.booleans(), id_first=st.booleans(), jobs=st.integers(2, 4),
       limit=st.sampled_from([None, 1]))
def test_chunks_give_one_process_issues_or_leave_the_file_to_one_process(tmp_path, how, where, style, container,
                                                                           tables_after, id_first, jobs, limit):
    tree = transmittal(120, container=container, tables_after=tables_after, id_first=id_first)
    mutate(tree, how, where)
    path = tmp_path / "lights.json"
    path.write_text(dump(tree, style))
    chunked, serial = both(path, jobs, limit=limit)
    assert serial.total > 0 or how == "cut pattern in a string"
    assert chunked is None or chunked == serial


def test_an_id_used_in_two_chunks_is_one_process_duplicate(tmp_path):
    tree = transmittal(200)
    lights = lights_of(tree)
    lights[-1]["id"] = lights[0]["id"]
    path = tmp_path / "lights.json"
    path.write_text(dump(tree, "lines"))
    chunked, serial = both(path)
    assert chunked is None
    assert [i.code for i in serial.issues] == ["id-duplicate"]


@pytest.mark.parametrize("worker", ["check_chunk", "stream_chunk"])   # validate --jobs, convert --jobs
def test_a_worker_that_dies_leaves_the_file_to_one_process(tmp_path, monkeypatch, worker):
    from sedris_light.usd.tiles import LightPart, LightSpool
    path = tmp_path / "lights.json"
    path.write_text(dump(transmittal(200), "lines"))

    def die(chunk):
        os._exit(9)
    monkeypatch.setattr(chunks, worker, die)
    options = dict(min_bytes=0, survey_units=8)
    if worker == "check_chunk":
        assert chunks.validate_file_in_chunks(path, 1 << 30, jobs=2, **options) is None
    else:
        spool = LightSpool()
        assert chunks.stream_lights_in_chunks(path, 2, LightPart, spool.extend, spool.clear, **options) is None
        assert len(spool) == 0


def test_small_files_xml_and_few_lights_are_not_split(tmp_path):
    path = tmp_path / "lights.json"
    path.write_text(dump(transmittal(200), "lines"))
    assert chunks.plan(path, 2, min_bytes=path.stat().st_size + 1, survey_units=8) is None
    assert chunks.plan(path, 2, min_bytes=0, survey_units=500) is None   # fewer lights than the survey reads
    assert chunks.plan(path, 1, min_bytes=0, survey_units=8) is None
    xml = tmp_path / "lights.xml"
    xml.write_text('<Transmittal format="sedris-light/1"/>')
    assert chunks.validate_file_in_chunks(xml, 1 << 30, jobs=2, min_bytes=0, survey_units=8) is None


def test_validate_jobs_checks_one_large_file_in_chunks_with_the_same_output(tmp_path, monkeypatch, cli):
    clean = tmp_path / "clean.json"
    clean.write_text(dump(transmittal(100), "lines"))
    bad = tmp_path / "bad.json"
    tree = transmittal(100)
    _error(lights_of(tree)[60])
    bad.write_text(dump(tree, "lines"))
    monkeypatch.setattr(chunks, "SPLIT_BYTES", 0)
    monkeypatch.setattr(chunks, "SURVEY_UNITS", 8)
    used = []
    real = chunks.check_in_chunks

    def spy(planned, jobs):
        found = real(planned, jobs)
        used.append(found is not None)
        return found
    monkeypatch.setattr(chunks, "check_in_chunks", spy)
    for path, code, accepted in ((clean, 0, True), (bad, 1, False)):
        used.clear()
        one = cli("validate", "--format", "json", "-j", "1", path)
        two = cli("validate", "--format", "json", "-j", "2", path)
        assert one[0] == two[0] == code
        assert one[1] == two[1]
        assert used == [accepted]


def test_a_cut_inside_a_string_is_refused(tmp_path):
    # ids first and no class at a light's start: the cuts look for ',{', which these ids hold too
    tree = transmittal(300, id_first=True)
    for light in lights_of(tree):
        light["id"] += ",{" * 40
    path = tmp_path / "lights.json"
    path.write_text(dump(tree, "minified"))
    planned = chunks.plan(path, 3, min_bytes=0, survey_units=8)
    data = path.read_bytes()
    inside = [start for start, _ in planned.ranges[1:] if data[start - 2:start] != b"}," ]
    assert inside, "the cuts should have fallen inside an id"
    chunked, serial = both(path, 3)
    assert serial.total == 0
    assert chunked is None


@pytest.mark.parametrize("letter", ["L", "Ł"])   # the tail is found by characters, the cuts by bytes
def test_the_ids_of_a_range_end_where_the_tables_after_it_begin(tmp_path, letter):
    tree = transmittal(300, tables_after=True)
    for light in lights_of(tree):
        light["id"] = light["id"].replace("L", letter)
    path = tmp_path / "lights.json"
    path.write_text(dump(tree, "lines"), encoding="utf-8")
    planned = chunks.plan(path, 2, min_bytes=0, survey_units=8)
    first = chunks.check_chunk(chunks.Chunk(planned, 0))
    last = chunks.check_chunk(chunks.Chunk(planned, 1))
    ids = [light["id"] for light in lights_of(tree)]
    assert first.clean and last.clean
    assert first.ids == ids[:len(first.ids)]                # every light of the first range, no table
    assert last.ids == ids[len(first.ids):] + ["palette"]   # the rest, and the table once
    # the first range's last light and the second range's first share an id: one process's duplicate
    lights_of(tree)[len(first.ids)]["id"] = ids[len(first.ids) - 1]
    path.write_text(dump(tree, "lines"), encoding="utf-8")
    chunked, serial = both(path)
    assert [i.code for i in serial.issues] == ["id-duplicate"]
    assert chunked is None
