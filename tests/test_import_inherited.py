"""Import shares the values that lights compose from the same class prims, and stays exact where they differ.

The reader composes an attribute a light does not author itself once per set of weaker specs (class prims) and
reuses it (``reader.InheritedValues``). These stages make lights differ from their class in every way a stage can:
an override of a shared value, a blocked value, a light that inherits a second class, a light whose own type
differs. Each is read with the sharing and without it (every attribute composed through ``Usd``); the two must be
equal, and the edited values must show.
"""
from __future__ import annotations

from pathlib import Path

import pytest
from pxr import Sdf, Usd

from sedris_light.usd import read_stage, reader
from sedris_light.usd.writer import write_stage

from test_usd_helpers import LSR, varied_lights

RUNWAY = Path(__file__).resolve().parents[1] / "samples" / "runway.json"


def _compact_stage(tmp_path, count=12, layout="compact"):
    path = tmp_path / f"{layout}.usda"
    write_stage([("scene", LSR, varied_lights(count))], path, sources=["scene.json"], version="test",
                layout=layout)
    return path


def _lights(layer: Sdf.Layer) -> list[Sdf.PrimSpec]:
    lights = []
    layer.Traverse("/World", lambda path: lights.append(path) if path.IsPrimPath()
                   and layer.GetPrimAtPath(path).HasInfo("inheritPaths") else None)
    return [layer.GetPrimAtPath(p) for p in sorted(lights)]


def _read_composing_everything(path, monkeypatch):
    with monkeypatch.context() as m:
        m.setattr(reader, "InheritedValues", lambda: None)
        return read_stage(path)


def _points(tree):
    return {o["id"]: o for o in tree["objects"] if o["class"] == "Point"}


@pytest.mark.parametrize("layout", ["compact", "flat"])
def test_shared_values_are_read_as_usd_composes_them(tmp_path, monkeypatch, layout):
    path = _compact_stage(tmp_path, layout=layout)
    shared = read_stage(path)
    assert shared == _read_composing_everything(path, monkeypatch)
    assert len(_points(shared)) == 12


def test_a_light_that_overrides_or_blocks_a_shared_value(tmp_path, monkeypatch):
    path = _compact_stage(tmp_path)
    layer = Sdf.Layer.FindOrOpen(str(path))
    first, second, third = _lights(layer)[:3]
    # The first light authors its own candela value; the second blocks its class's light diameter (then import
    # finds no value and takes the field's default, as for any unauthored attribute).
    Sdf.AttributeSpec(first, "sedris:lrp:candelaValue", Sdf.ValueTypeNames.Double, Sdf.VariabilityVarying,
                      True).default = 1234.5
    Sdf.AttributeSpec(second, "sedris:lrp:lightDiameter", Sdf.ValueTypeNames.Double, Sdf.VariabilityVarying,
                      True).default = Sdf.ValueBlock()
    layer.Save()
    stage = Usd.Stage.Open(str(path))
    assert stage.GetPrimAtPath(first.path).GetAttribute("sedris:lrp:candelaValue").Get() == 1234.5
    shared = read_stage(path)
    assert shared == _read_composing_everything(path, monkeypatch)
    ids = [stage.GetPrimAtPath(s.path).GetAttribute("sedris:sourceId").Get() for s in (first, second, third)]
    points = _points(shared)
    lrp = {i: next(c for c in points[i]["components"] if c["class"] == "Light_Rendering_Properties")["fields"]
           for i in ids}
    assert lrp[ids[0]]["candela_value"] == 1234.5
    assert stage.GetPrimAtPath(second.path).GetAttribute("sedris:lrp:lightDiameter").Get() is None
    assert stage.GetPrimAtPath(third.path).GetAttribute("sedris:lrp:lightDiameter").Get() is not None


def test_a_light_with_another_class_or_type_than_its_neighbours(tmp_path, monkeypatch):
    path = _compact_stage(tmp_path)
    layer = Sdf.Layer.FindOrOpen(str(path))
    lights = _lights(layer)
    classes = sorted({str(p) for s in lights for p in s.inheritPathList.GetAddedOrExplicitItems()})
    if len(classes) < 2:
        pytest.skip("the scene needs two kinds of light")
    # The first light inherits a second class, weaker than its own; the second light's type is a DistantLight.
    own = lights[0].inheritPathList.GetAddedOrExplicitItems()[0]
    other = next(c for c in classes if c != str(own))
    lights[0].inheritPathList.explicitItems = [own, Sdf.Path(other)]
    lights[1].typeName = "DistantLight"
    layer.Save()
    assert read_stage(path) == _read_composing_everything(path, monkeypatch)


def test_a_bad_shared_value_is_an_issue_of_every_light_that_inherits_it(tmp_path):
    """A shared piece is kept only when it reads clean, so each light reports the bad value it inherits."""
    from sedris_light.api import load
    from sedris_light.usd import UsdImportError
    path = tmp_path / "runway.usda"
    write_stage([("runway", LSR, load(RUNWAY).lights)], path, sources=["runway.json"], version="test")
    layer = Sdf.Layer.FindOrOpen(str(path))
    lights = _lights(layer)
    kind = lights[0].inheritPathList.GetAddedOrExplicitItems()[0]
    heirs = [s for s in lights if kind in s.inheritPathList.GetAddedOrExplicitItems()]
    assert len(heirs) > 10
    layer.GetPrimAtPath(kind).attributes["sedris:lrp:candelaValue"].default = float("nan")
    layer.GetPrimAtPath(kind).attributes["sedris:primary:fullIntensity"].default = float("inf")
    layer.Save()
    with pytest.raises(UsdImportError) as caught:
        read_stage(path)
    where = sorted(i.pointer for i in caught.value.issues)
    assert where == sorted([f"{s.path}.sedris:lrp:candelaValue" for s in heirs]
                           + [f"{s.path}.sedris:primary:fullIntensity" for s in heirs])
