"""``convert --jobs N`` of one large JSON file: its lights read range by range in worker processes are the lights
one process reads, in the same order, with the same pointers, count and issues; or the file is left to one process
(sedris_light.chunks.stream_lights_in_chunks)."""
from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from conftest import SAMPLES
from sedris_light import chunks
from sedris_light.lightstream import stream_lights
from sedris_light.usd.tiles import LightPart, LightSpool
from test_chunks import MUTATIONS, dump, lights_of, mutate, transmittal


def serial_lights(path):
    lights = []
    with open(path, "rb") as fh:
        streamed = stream_lights(fh, "json", lights.append, on_restart=lights.clear)
    return streamed, lights


def chunked_lights(path, jobs: int = 2, range_bytes: int = 1 << 30):
    """The chunks' Streamed (or None), the spool's lights, and whether the spool was told to forget."""
    spool = LightSpool()
    cleared = []

    def clear():
        cleared.append(True)
        spool.clear()
    streamed = chunks.stream_lights_in_chunks(path, jobs, LightPart, spool.extend, clear, min_bytes=0,
                                              survey_units=8, range_bytes=range_bytes)
    return streamed, spool, cleared


def assert_same(chunked, spool, serial, lights):
    assert list(spool) == lights   # every field, the pointer in the whole file included
    assert spool.source_ids == [light.source_id for light in lights]
    assert spool.positions.tolist() == [list(light.position) for light in lights]
    assert chunked.count == serial.count
    assert chunked.first_ids == serial.first_ids
    assert chunked.checked.issues == serial.checked.issues
    assert (chunked.checked.name, chunked.checked.srf, chunked.checked.parameters) == \
        (serial.checked.name, serial.checked.srf, serial.checked.parameters)
    assert chunked.frame == serial.frame


def _without_ids(tree: dict, every: int) -> None:
    for light in lights_of(tree)[::every]:
        del light["id"]


@pytest.mark.parametrize("style", ["minified", "pretty", "lines"])
@pytest.mark.parametrize("container", [False, True])
@pytest.mark.parametrize("jobs,range_bytes", [(2, 1 << 30), (2, 20_000), (3, 1 << 30)])
def test_a_clean_file_is_read_in_ranges_and_gives_one_process_lights(tmp_path, style, container, jobs,
                                                                      range_bytes):
    tree = transmittal(400, container=container)
    _without_ids(tree, 3)   # their source id is their pointer: it must be the whole file's
    path = tmp_path / "lights.json"
    path.write_text(dump(tree, style))
    serial, lights = serial_lights(path)
    chunked, spool, cleared = chunked_lights(path, jobs, range_bytes)
    assert chunked is not None and not cleared
    assert len(lights) == 400
    assert_same(chunked, spool, serial, lights)
    assert len(chunks.plan(path, max(jobs, -(-path.stat().st_size // range_bytes)), min_bytes=0,
                           survey_units=8).ranges) > (5 if range_bytes < 1 << 20 else 1)


@pytest.mark.parametrize("container", [False, True])
def test_colour_tables_after_the_lights_are_read_by_every_worker(tmp_path, container):
    path = tmp_path / "lights.json"
    path.write_text(dump(transmittal(300, container=container, tables_after=True), "lines"))
    serial, lights = serial_lights(path)
    assert serial.passes == 2   # one process reads the lights again once it knows the tables
    chunked, spool, cleared = chunked_lights(path, 3)
    assert chunked is not None
    assert_same(chunked, spool, serial, lights)


@pytest.mark.parametrize("name", sorted(p.name for p in SAMPLES.glob("*.json")))
def test_every_sample_read_in_ranges_gives_one_process_lights_or_is_refused(name):
    # geographic SRFs (turned to WGS 84 geocentric in batches), time behaviours, light sources, containers
    path = SAMPLES / name
    serial, lights = serial_lights(path)
    spool = LightSpool()
    chunked = chunks.stream_lights_in_chunks(path, 2, LightPart, spool.extend, spool.clear, min_bytes=0,
                                             survey_units=4, range_bytes=5000)
    if chunked is None:
        assert len(lights) < 20 and len(spool) == 0   # too few lights to cut, or lights outside the list
    else:
        assert_same(chunked, spool, serial, lights)
    if name.startswith("runway") and name != "runway-strobes.json":
        assert chunked is not None, "a runway's 193 lights are read in ranges"


def test_a_light_outside_the_list_leaves_the_file_to_one_process(tmp_path):
    tree = transmittal(300)
    tree["objects"].insert(0, lights_of(tree)[5] | {"id": "before"})   # in the prefix every worker reads
    path = tmp_path / "lights.json"
    path.write_text(dump(tree, "lines"))
    chunked, spool, _ = chunked_lights(path)
    assert chunked is None and len(spool) == 0
    assert len(serial_lights(path)[1]) == 301


def test_a_refused_result_tells_the_spool_to_forget_what_it_was_given(tmp_path):
    tree = transmittal(300)
    MUTATIONS["warning"](lights_of(tree)[-1])   # a warning in the last range: the first parts were given already
    path = tmp_path / "lights.json"
    path.write_text(dump(tree, "lines"))
    chunked, spool, cleared = chunked_lights(path, 2, 20_000)
    assert chunked is None and cleared and len(spool) == 0


def test_a_count_of_the_cuts_that_a_worker_does_not_find_is_refused(tmp_path, monkeypatch):
    path = tmp_path / "lights.json"
    path.write_text(dump(transmittal(300), "lines"))
    real = chunks.range_items
    monkeypatch.setattr(chunks, "range_items", lambda planned: [n + 1 for n in real(planned)])
    assert chunked_lights(path, 3)[0] is None


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(how=st.sampled_from(sorted(MUTATIONS) + ["no ids"]), where=st.floats(0, 1),
       style=st.sampled_from(["minified", "pretty", "lines"]), container=st.booleans(), tables_after=st.booleans(),
       id_first=st.booleans(), jobs=st.integers(2, 4), range_bytes=st.sampled_from([10_000, 1 << 30]))
def test_chunks_give_one_process_lights_or_leave_the_file_to_one_process(tmp_path, how, where, style, container,
                                                                           tables_after, id_first, jobs,
                                                                           range_bytes):
    tree = transmittal(120, container=container, tables_after=tables_after, id_first=id_first)
    if how == "no ids":
        _without_ids(tree, 2)
    else:
        mutate(tree, how, where)
    path = tmp_path / "lights.json"
    path.write_text(dump(tree, style))
    serial, lights = serial_lights(path)
    chunked, spool, cleared = chunked_lights(path, jobs, range_bytes)
    if chunked is None:
        assert len(spool) == 0
        return
    assert serial.checked.ok   # a file with errors is never read in ranges
    assert_same(chunked, spool, serial, lights)


def test_convert_jobs_reads_one_large_file_in_ranges_with_the_same_stage(tmp_path, monkeypatch, cli):
    tree = transmittal(300)
    _without_ids(tree, 4)
    path = tmp_path / "lights.json"
    path.write_text(dump(tree, "lines"))
    monkeypatch.setattr(chunks, "SPLIT_BYTES", 0)
    monkeypatch.setattr(chunks, "SURVEY_UNITS", 8)
    monkeypatch.setattr(chunks, "LIGHT_RANGE_BYTES", 50_000)
    used = []
    real = chunks.stream_lights_in_chunks

    def spy(*args, **kwargs):
        found = real(*args, **kwargs)
        used.append(found is not None)
        return found
    monkeypatch.setattr(chunks, "stream_lights_in_chunks", spy)
    stages = []
    for jobs in ("1", "2"):
        out = tmp_path / f"out{jobs}.usda"
        code, _, err = cli("convert", path, "-o", out, "-j", jobs, "--tiles", "100")
        assert code == 0, err
        tiles = sorted((tmp_path / f"out{jobs}_tiles").iterdir())
        stages.append(out.read_text() + "".join(tile.read_text() for tile in tiles))
    assert used == [True]   # -j 1 reads in one process
    assert stages[0] == stages[1].replace("out2", "out1")
    # A light with an error in a later range: the file is read again in one process, which reports it.
    from test_chunks import _error
    _error(lights_of(tree)[250])
    path.write_text(dump(tree, "lines"))
    used.clear()
    one = cli("convert", path, "-o", tmp_path / "bad1.usda", "-j", "1")
    two = cli("convert", path, "-o", tmp_path / "bad2.usda", "-j", "2")
    assert one[0] == two[0] == 1 and one[2] == two[2] and "/objects/251" in two[2]
    assert used == [False]
    assert not (tmp_path / "bad2.usda").exists()
