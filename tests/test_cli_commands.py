"""evaluate, convert, import and plot through the command line (the library is tested in its own files)."""
from __future__ import annotations

import json
import math

import pytest

from conftest import SAMPLES
from sedris_light.api import load
from sedris_light.evaluate import evaluate_light

EX1 = SAMPLES / "pyramid-example-1.json"
EX2 = SAMPLES / "pyramid-example-2.json"


def test_evaluate_seed_example_1_json(cli):
    code, out, err = cli("evaluate", EX1, "--at", "0.177,0", "--format", "json")
    assert code == 0, err
    sample = json.loads(out)["lights"][0]["samples"][0]
    assert out.count("0.5936538461538") == 1
    assert sample == {"h": 0.177, "v": 0.0, "intensity": pytest.approx(0.9 * (0.52 - 0.177) / 0.52, abs=1e-15),
                      "colour": "primary", "rgb": [1.0, 1.0, 1.0], "visible": True, "primary_weight": 1.0}


def test_evaluate_secondary_outside_and_degrees(cli):
    code, out, _ = cli("evaluate", EX1, "--at", "0.6195,0", "--at", "10deg,0", "--format", "json")
    first, second = json.loads(out)["lights"][0]["samples"]
    assert code == 0
    assert (first["colour"], first["intensity"], first["rgb"]) == ("secondary", 1.0, [1.0, 0.0, 0.0])
    assert second["h"] == math.radians(10)


def test_evaluate_seed_example_2_edge_is_outside(cli):
    code, out, _ = cli("evaluate", EX2, "--at", "0,0", "--at", "0.177,0")
    on_axis, on_edge = json.loads(out)["lights"][0]["samples"]
    assert (on_axis["intensity"], on_axis["colour"]) == (1.0, "primary")
    assert (on_edge["intensity"], on_edge["colour"]) == (0.2, "primary")


def test_evaluate_csv_shape(cli):
    code, out, _ = cli("evaluate", EX1, "--observer", "10,0,0", "--observer", "-10,0,0", "--format", "csv")
    lines = out.splitlines()
    assert code == 0
    assert lines[0] == "light,h,v,intensity,colour,r,g,b,visible,primary_weight"
    assert lines[1].startswith("L,0.0,0.0,0.9,primary,1.0,1.0,1.0,")
    assert len(lines) == 3


@pytest.mark.parametrize("args, code, words", [
    (["--observer", "0,0,0"], 1, "sample 0"),                 # at the light: no direction
    (["--at", "2,0.1"], 1, "no direction"),                  # a mixed pair
    (["--at", "0,0", "--light", "nope"], 1, "'nope'"),      # an unknown light id
    (["--at", "0.1"], 2, "--at"),                            # not two angles: a malformed command line
    (["--at", "0.1,abc"], 2, "--at"),
    ([], 2, "exactly one"),
    (["--at", "0,0", "--observer", "1,0,0"], 2, "exactly one"),
])
def test_evaluate_mistakes(cli, args, code, words):
    got, out, err = cli("evaluate", EX1, *args)
    assert got == code, err
    assert words in err and "Traceback" not in err
    assert out == ""


def test_evaluate_samples_csv(cli, tmp_path):
    good = tmp_path / "s.csv"
    good.write_text("h,v\n 0.177 , 0 \n\n0.6195,0\n")
    code, out, _ = cli("evaluate", EX1, "--samples", good)
    assert code == 0 and len(json.loads(out)["lights"][0]["samples"]) == 2
    bad = tmp_path / "bad.csv"
    bad.write_text("h,v\n0.1,0\n0.2,zero\n")
    code, _, err = cli("evaluate", EX1, "--samples", bad)
    assert code == 1 and f"{bad}:3" in err


def test_evaluate_invalid_transmittal_names_file_and_pointer(cli):
    from conftest import ROOT
    path = ROOT / "tests" / "cases" / "invalid" / "index-zero.json"
    code, _, err = cli("evaluate", path, "--at", "0,0")
    assert code == 1
    assert f"{path}:" in err and "/objects/0/components/2/fields/index" in err


def test_convert_runway_passes_usd_validation(tmp_path, cli):
    from pxr import Usd, UsdValidation
    out = tmp_path / "runway.usda"
    code, _, err = cli("convert", SAMPLES / "runway.json", "-o", out)
    assert code == 0, err
    stage = Usd.Stage.Open(str(out))
    registry = UsdValidation.ValidationRegistry()
    context = UsdValidation.ValidationContext(registry.GetOrLoadAllValidators())
    errors = [e for e in context.Validate(stage) if e.GetType() == UsdValidation.ValidationErrorType.Error]
    assert errors == [], [e.GetMessage() for e in errors]
    lights = [p for p in stage.Traverse() if p.GetTypeName() == "SphereLight"]
    assert len(lights) == len(load(SAMPLES / "runway.json").lights)


@pytest.mark.parametrize("stem", ["pyramid-example-1", "pyramid-example-2", "runway", "geocentric-harbour"])
@pytest.mark.parametrize("suffix, back", [(".usda", ".json"), (".usdc", ".xml")])
def test_convert_then_import_evaluates_identically(tmp_path, cli, stem, suffix, back):
    import numpy as np
    source = SAMPLES / f"{stem}.json"
    stage, returned = tmp_path / f"s{suffix}", tmp_path / f"back{back}"
    assert cli("convert", source, "-o", stage)[0] == 0
    assert cli("import", stage, "-o", returned)[0] == 0
    assert cli("validate", "--strict", returned)[0] == 0
    before, after = load(source).lights, load(returned).lights
    assert len(before) == len(after)
    rng = np.random.default_rng(7)
    for a, b in zip(before, after):
        offsets = rng.normal(size=(200, 3)) * 50.0
        angles = rng.uniform(-1.5, 1.5, size=(200, 2))
        for kind, values in (("positions", np.asarray(a.position) + offsets), ("angles", angles)):
            ea, eb = evaluate_light(a, **{kind: values}), evaluate_light(b, **{kind: values})
            np.testing.assert_array_equal(ea.source, eb.source)
            np.testing.assert_allclose(ea.intensity, eb.intensity, rtol=0, atol=1e-12)


def test_import_writes_a_line_per_object_that_reads_back_as_the_stage(tmp_path, cli):
    import json
    from sedris_light.usd import read_stage
    stage, back = tmp_path / "runway.usdc", tmp_path / "back.json"
    assert cli("convert", SAMPLES / "runway.json", "-o", stage)[0] == 0
    code, _, err = cli("import", stage, "-o", back)
    assert code == 0 and err == f"wrote {len(load(SAMPLES / 'runway.json').lights)} lights to {back}\n", err
    text = back.read_text(encoding="utf-8")
    tree = json.loads(text)
    assert tree == read_stage(stage)
    lines = text.splitlines()
    assert lines[0] == "{" and lines[-1] == "}" and lines[1] == ' "format": "sedris-light/1",'
    objects = [line.rstrip(",") for line in lines if line.startswith("  {")]
    assert [json.loads(line) for line in objects] == tree["objects"]


def test_convert_with_samples_grid(tmp_path, cli):
    from pxr import Sdf
    out = tmp_path / "g.usda"
    assert cli("convert", EX1, "-o", out, "--samples", "grid:5x3")[0] == 0
    layer = Sdf.Layer.FindOrOpen(str(out))
    light = next(spec for spec in _prims(layer.pseudoRoot) if spec.typeName == "SphereLight")
    intensity = light.attributes["sedris:samples:intensity"].default
    sources = light.attributes["sedris:samples:colourSource"].default
    assert len(intensity) == len(sources) == 15
    assert sources[7] == "primary" and intensity[7] == pytest.approx(0.9)  # the grid's centre is on the axis
    assert cli("convert", EX1, "-o", out, "--samples", "grid:0x3")[0] == 2


def test_convert_mistakes(tmp_path, cli):
    code, _, err = cli("convert", EX1, "-o", tmp_path / "out.obj")
    assert code == 1 and ".usda or .usdc" in err
    code, _, err = cli("convert", EX1, "-o", tmp_path / "no" / "folder" / "out.usda")
    assert code == 1 and "does not exist" in err
    (tmp_path / "folder.usda").mkdir()
    code, _, err = cli("convert", EX1, "-o", tmp_path / "folder.usda")
    assert code == 1 and "not a regular file" in err
    code, _, err = cli("convert", "missing.json", "-o", tmp_path / "x.usda")
    assert code == 1 and "missing.json" in err
    code, _, err = cli("convert", EX1, SAMPLES / "geocentric-harbour.json", "-o", tmp_path / "mixed.usda")
    assert code == 1 and "Traceback" not in err


def test_plot_writes_a_png(tmp_path, cli):
    pytest.importorskip("matplotlib")
    out = tmp_path / "lobe.png"
    code, _, err = cli("plot", EX1, "--light", "L", "-o", out)
    assert code == 0, err
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert cli("plot", EX1, "--light", "nope", "-o", out)[0] == 1


def _prims(spec):
    for child in spec.nameChildren:
        yield child
        yield from _prims(child)


def test_convert_with_ies_profiles(tmp_path, cli):
    out = tmp_path / "ex1.usda"
    code, _, err = cli("convert", EX1, "-o", out, "--ies-tolerance", "0.01")
    assert code == 0, err
    profiles = sorted(tmp_path.rglob("*.ies"))
    assert len(profiles) == 1 and profiles[0].read_text().startswith("IESNA:LM-63-2002")
    reference = profiles[0].relative_to(tmp_path).as_posix()
    assert f"@{reference}@" in out.read_text() or f"@./{reference}@" in out.read_text()
    assert cli("convert", EX1, "-o", out, "--ies-tolerance", "0")[0] == 2
