"""The library side of ``evaluate`` (sedris_light.evaluate): sample grammar, sample files, output shapes."""
from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path

import numpy as np
import pytest

from sedris_light import evaluate as ev
from sedris_light.errors import EvaluationError, SedrisLightError
from test_numerics import make_light, seed_example_1, seed_example_2

SAMPLES = Path(__file__).resolve().parents[1] / "samples"


# ------------------------------------------------------------------------------------------------ the grammar

@pytest.mark.parametrize("text, value", [("0.177", 0.177), ("-1", -1.0), ("+.5", 0.5), ("1e-3", 1e-3), (" 2.5 ", 2.5),
                                         ("10deg", math.radians(10)), ("-90deg", -math.radians(90)),
                                         ("180deg", math.pi), ("1.5e1deg", math.radians(15)), ("0", 0.0)])
def test_parse_angle(text, value):
    assert ev.parse_angle(text) == value


@pytest.mark.parametrize("text", ["", "deg", "10 deg", "10degs", "10Deg", "inf", "nan", "1e999", "1_000", "0x10",
                                  "1,5", "rad", "10rad", "--1", "1e", "."])
def test_parse_angle_rejects(text):
    with pytest.raises(ev.AngleSyntaxError, match="not an angle"):
        ev.parse_angle(text)


def test_syntax_errors_are_distinguishable_library_errors():
    assert issubclass(ev.AngleSyntaxError, ev.SampleSyntaxError)
    with pytest.raises(ev.AngleSyntaxError):        # the CLI catches this name for --observer too
        ev.parse_triple("1,2")
    assert issubclass(ev.SampleSyntaxError, SedrisLightError)
    assert not issubclass(ev.SamplesFileError, ev.SampleSyntaxError)      # a bad file is exit 1, not exit 2
    assert not issubclass(EvaluationError, ev.SampleSyntaxError)


def test_parse_pair_and_triple():
    assert ev.parse_pair("0.177,0") == (0.177, 0.0)
    assert ev.parse_pair("10deg, -5deg") == (math.radians(10), math.radians(-5))
    assert ev.parse_triple("1, -2.5,3e6") == (1.0, -2.5, 3e6)
    for bad in ("0.177", "1,2,3", "1,", ",1", "a,b"):
        with pytest.raises(ev.AngleSyntaxError):
            ev.parse_pair(bad)
    for bad in ("1,2", "1,2,3,4", "1,2,3deg", "1,2,nan", "1,2,"):
        with pytest.raises(ev.SampleSyntaxError):
            ev.parse_triple(bad)


# ---------------------------------------------------------------------------------------------- sample files

def _write(tmp_path, text, name="s.csv", encoding="utf-8"):
    path = tmp_path / name
    path.write_bytes(text.encode(encoding))
    return path


def test_read_positions_and_angles(tmp_path):
    kind, values = ev.read_samples_csv(_write(tmp_path, "x,y,z\n1,2,3\n\n  4 , 5,6  \n\r\n"))
    assert kind == "positions" and values.tolist() == [[1, 2, 3], [4, 5, 6]]
    kind, values = ev.read_samples_csv(_write(tmp_path, "\ufeff h , v \r\n0.177,0\r\n-1e-3,2\r\n"))
    assert kind == "angles" and values.tolist() == [[0.177, 0.0], [-1e-3, 2.0]]
    kind, values = ev.read_samples_csv(_write(tmp_path, "h,v\n"))
    assert kind == "angles" and values.shape == (0, 2)


@pytest.mark.parametrize("text, line, message", [
    ("x,y\n1,2\n", 1, "header"), ("X,Y,Z\n", 1, "header"), ("x,y,z,w\n", 1, "header"), ("", 1, "empty"),
    ("\n\nh,v\n1,2\n\n1\n", 6, "expected 2 values"), ("x,y,z\n1,2,3\n1,2,inf\n", 3, "not a finite number"),
    ("h,v\n10 deg,0\n", 2, "not a finite number"), ("h,v\n1,1e999\n", 2, "not a finite number"),
    ("h,v\n1,2,\n", 2, "expected 2 values"), ("h,v\n1;2\n", 2, "expected 2 values"),
])
def test_read_samples_errors_name_the_file_and_line(tmp_path, text, line, message):
    path = _write(tmp_path, text)
    with pytest.raises(ev.SamplesFileError, match=message) as info:
        ev.read_samples_csv(path)
    assert info.value.path == str(path) and info.value.line == line
    assert f"{path}:{line}" in str(info.value) or message == "empty"


def test_read_samples_missing_and_binary_files(tmp_path):
    with pytest.raises(ev.SamplesFileError, match="cannot read"):
        ev.read_samples_csv(tmp_path / "missing.csv")
    with pytest.raises(ev.SamplesFileError, match="UTF-8"):
        ev.read_samples_csv(_write(tmp_path, "h,v\n\xff\n", encoding="latin-1"))


# ---------------------------------------------------------------------------------------------- evaluation

def test_evaluate_seed_example_1_at_angles():
    samples = ev.evaluate_light(seed_example_1(), angles=[[0.177, 0.0], [0.6195, 0.0]])
    assert samples.intensity[0] == pytest.approx(0.9 * (0.52 - 0.177) / 0.52, abs=1e-15)
    assert [samples.colour(0), samples.colour(1)] == ["primary", "secondary"]
    assert samples.rgb(0) == (1.0, 1.0, 1.0) and samples.rgb(1) == (1.0, 0.0, 0.0)
    assert samples.intensity[1] == 1.0 and list(samples.visible) == [True, True]
    assert list(samples.h) == [0.177, 0.6195] and list(samples.v) == [0.0, 0.0]


def test_evaluate_observers_gives_their_angles():
    samples = ev.evaluate_light(seed_example_2(), positions=[[1.0, 0.0, 0.0], [1.0, -1.0, 0.0]])
    assert list(samples.intensity) == [1.0, 0.2]
    assert samples.h[0] == 0.0 and samples.h[1] == pytest.approx(math.pi / 4, abs=1e-16)


def test_evaluate_small_and_large_inputs_agree(monkeypatch):
    light = make_light(widths=(0.7, 0.35), minimum=0.2, secondary=0.6)
    observers = np.random.default_rng(1).standard_normal((500, 3))
    small = ev.evaluate_light(light, positions=observers)
    monkeypatch.setattr(ev, "COMPILED_MIN_SAMPLES", 1)
    large = ev.evaluate_light(light, positions=observers)
    np.testing.assert_array_equal(small.source, large.source)
    np.testing.assert_allclose(small.intensity, large.intensity, rtol=0, atol=1e-15)


def test_evaluate_errors():
    light = seed_example_1()
    with pytest.raises(EvaluationError, match="sample 1 "):
        ev.evaluate_light(light, positions=[[1.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
    with pytest.raises(EvaluationError, match="sample 0 "):
        ev.evaluate_light(light, positions=[[math.nan, 0.0, 0.0]])
    with pytest.raises(EvaluationError, match="no direction"):
        ev.evaluate_light(light, angles=[[0.1, 2.0]])
    with pytest.raises(EvaluationError):
        ev.evaluate_light(light)
    with pytest.raises(EvaluationError):
        ev.evaluate_light(light, positions=[[1.0, 0.0, 0.0]], angles=[[0.0, 0.0]])
    with pytest.raises(EvaluationError):
        ev.evaluate_light(light, positions=[[1.0, 0.0]])


# ---------------------------------------------------------------------------------------------- output shapes

def _results():
    omni = make_light(omni=True, full=0.5, light_id="omni", extinguishing_range=10.0)
    return [("L", ev.evaluate_light(seed_example_1(), angles=[[0.177, 0.0], [0.6195, 0.0]])),
            ("omni", ev.evaluate_light(omni, positions=[[1.0, 2.0, 3.0], [100.0, 0.0, 0.0]])),
            ("none", ev.evaluate_light(make_light(secondary=None), angles=np.empty((0, 2))))]


def test_json_shape():
    text = ev.samples_to_json(_results())
    doc = json.loads(text)
    assert [light["id"] for light in doc["lights"]] == ["L", "omni", "none"]
    first = doc["lights"][0]["samples"]
    assert list(first[0]) == ["h", "v", "intensity", "colour", "rgb", "visible", "primary_weight"]
    assert first[0] == {"h": 0.177, "v": 0.0, "intensity": 0.9 * (1 - 0.177 / 0.52), "colour": "primary",
                        "rgb": [1.0, 1.0, 1.0], "visible": True, "primary_weight": 1.0}
    assert first[1] == {"h": 0.6195, "v": 0.0, "intensity": 1.0, "colour": "secondary", "rgb": [1.0, 0.0, 0.0],
                        "visible": True, "primary_weight": 0.0}
    omni = doc["lights"][1]["samples"]
    assert omni[0]["h"] is None and omni[0]["v"] is None and omni[0]["intensity"] == 0.5
    assert omni[1] == {"h": None, "v": None, "intensity": 0.0, "colour": "none", "rgb": None, "visible": False,
                       "primary_weight": None}
    assert doc["lights"][2]["samples"] == []
    assert "0.59365384615384" in text and text.endswith("\n")
    assert json.loads(ev.samples_to_json([])) == {"lights": []}


def test_csv_shape():
    text = ev.samples_to_csv(_results())
    rows = list(csv.reader(io.StringIO(text)))
    assert rows[0] == ["light", "h", "v", "intensity", "colour", "r", "g", "b", "visible", "primary_weight"]
    assert rows[1] == ["L", "0.177", "0.0", repr(0.9 * (1 - 0.177 / 0.52)), "primary", "1.0", "1.0", "1.0", "true",
                       "1.0"]
    assert rows[1][3].startswith("0.59365384615384")
    assert rows[2] == ["L", "0.6195", "0.0", "1.0", "secondary", "1.0", "0.0", "0.0", "true", "0.0"]
    assert rows[3] == ["omni", "", "", "0.5", "primary", "1.0", "1.0", "1.0", "true", "1.0"]
    assert rows[4] == ["omni", "", "", "0.0", "none", "", "", "", "false", ""]
    assert len(rows) == 5


def test_csv_quotes_an_awkward_light_id():
    samples = ev.evaluate_light(seed_example_1(), angles=[[0.0, 0.0]])
    rows = list(csv.reader(io.StringIO(ev.samples_to_csv([('a,"b"', samples)]))))
    assert rows[1][0] == 'a,"b"'


def test_floats_round_trip_exactly():
    samples = ev.evaluate_light(make_light(widths=(1.0, 0.7), minimum=0.1), angles=[[0.123456789, -0.2]])
    value = samples.intensity[0]
    assert json.loads(ev.samples_to_json([("L", samples)]))["lights"][0]["samples"][0]["intensity"] == value
    assert float(list(csv.reader(io.StringIO(ev.samples_to_csv([("L", samples)]))))[1][3]) == value


def test_json_records_are_what_json_dumps_writes_of_each_record():
    """The JSON writer formats records itself (for speed); they must be json.dumps's text of the same record, for
    every colour (blend included), missing angles (observers at a light's position give none), and timed samples."""
    from test_cone_blend import approach_slope
    rng = np.random.default_rng(11)
    angles = np.column_stack([rng.uniform(-0.3, 0.3, 400), rng.uniform(-0.2, 0.1, 400)])
    omni = make_light(omni=True, full=0.5, light_id="omni", extinguishing_range=10.0)
    cases = [ev.evaluate_light(approach_slope(), angles=angles),
             ev.evaluate_light(seed_example_1(), angles=angles * 4),
             ev.evaluate_light(omni, positions=rng.normal(size=(50, 3)) * 8),
             ev.evaluate_light(approach_slope(), angles=angles, t=2.5)]
    for samples in cases:
        weights = samples.primary_weight
        expected = [json.dumps(ev._sample_record(samples, k, weights), allow_nan=False) for k in range(len(samples))]
        assert ev._json_records(samples, 0, len(samples), weights) == expected
        assert ev._json_records(samples, 3, 9, weights) == expected[3:9]
    assert {c for s in cases for c in s.source.tolist()} == {0, 1, 2, 3}


@pytest.mark.parametrize("sample", ["runway.json", "light-sources.json", "aggregate-example.json"])
def test_resolving_named_lights_only_gives_those_lights_as_resolving_all(sample):
    from sedris_light.api import load
    from sedris_light.resolve import resolve_lights
    loaded = load(SAMPLES / sample)
    everything = loaded.lights
    assert resolve_lights(loaded.transmittal, ids={light.source_id for light in everything}) == everything
    some = everything[1::3]
    assert resolve_lights(loaded.transmittal, ids={light.source_id for light in some}) == some
    assert resolve_lights(loaded.transmittal, ids=set()) == []
