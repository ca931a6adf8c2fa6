"""Tiled stages (SPEC 5, "Tiled stage"; docs/USD.md, "Tiled stages"): with every payload loaded each light composes
to exactly what the single-layer stage has (its path gains the tile level); root and tiles validate; a Dask cluster
writes the same tiles as worker processes; an interrupted conversion leaves the old stage or the new one, never a
mix; import reads a tiled stage as it reads one layer, and refuses payloads that leave the stage's tile folder."""
from __future__ import annotations

import dataclasses
import json
import math
import os
import random
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st
from pxr import Gf, Sdf, Usd, UsdGeom, UsdLux

from sedris_light.lights import Flashing, Light, LightColour, Lobe, Moving, Strobing, decode_light, encode_light
from sedris_light.usd import LightGroup, LightSamples, placement, read_stage, write_stage
from sedris_light.usd import tiles
from sedris_light.usd.tiles import export_stage, split_tiles, tiled_group, write_tiled_stage
from test_usd_compact import random_scene
from test_usd_helpers import GEOCENTRIC, LSR, assert_valid, varied_lights

api = pytest.importorskip("sedris_light.api")
SAMPLES = Path(__file__).resolve().parents[1] / "samples"
HERE = Path(__file__).resolve().parent
CLI = [sys.executable, "-m", "sedris_light_cli.main"]
OPTIONS = dict(sources=["a.json"], version="t")


# -- what a client sees -------------------------------------------------------------------------------------------

def _exact(value):
    """A value as something equal only when the values are the same bit for bit; an asset by the file it resolves
    to (a tile, one folder down, names the same IES file by another relative path)."""
    if isinstance(value, Sdf.AssetPath):
        return ("asset", value.resolvedPath)
    if isinstance(value, float):
        return value.hex()
    if isinstance(value, (Gf.Quatd, Gf.Quatf)):
        return ("quat", _exact(value.GetReal()), _exact(value.GetImaginary()))
    if isinstance(value, (str, bytes)) or value is None or isinstance(value, (bool, int)):
        return (type(value).__name__, value)
    if hasattr(value, "__len__"):
        return (type(value).__name__, tuple(_exact(v) for v in value))
    return (type(value).__name__, repr(value))


def lights_of(path) -> dict[tuple[str, str], tuple]:
    """(group, light name) -> the light's prim type, applied schemas, specifier, every attribute (type,
    variability, custom, authored, default value and every time sample) and its world transform, with every
    payload loaded."""
    stage = Usd.Stage.Open(str(path))
    out = {}
    for prim in stage.Traverse():
        if not (prim.IsA(UsdLux.SphereLight) or prim.IsA(UsdLux.DistantLight)):
            continue
        attributes = {}
        for a in prim.GetAttributes():
            samples = tuple((t, _exact(a.Get(t))) for t in a.GetTimeSamples())
            attributes[a.GetName()] = (str(a.GetTypeName()), a.GetVariability(), a.IsCustom(), a.HasAuthoredValue(),
                                       _exact(a.Get()), samples)
        world = UsdGeom.Xformable(prim).ComputeLocalToWorldTransform(Usd.TimeCode.Default())
        parts = str(prim.GetPath()).split("/")
        key = (parts[2], parts[-1])
        assert key not in out, key
        out[key] = (prim.GetTypeName(), tuple(prim.GetPrimTypeInfo().GetAppliedAPISchemas()), prim.GetSpecifier(),
                    attributes, _exact(world))
    return out


def assert_same_lights(single, tiled) -> None:
    expected, got = lights_of(single), lights_of(tiled)
    assert sorted(expected) == sorted(got)
    for key, value in expected.items():
        assert got[key] == value, key


def write_both(tmp_path, groups, suffix=".usda", tile_size=3, **options):
    single, root = tmp_path / f"single{suffix}", tmp_path / f"tiled{suffix}"
    write_stage(groups, single, **OPTIONS, **options)
    summary = write_tiled_stage([tiled_group(g) for g in groups], root, tile_size=tile_size, **OPTIONS, **options)
    return single, root, summary


# -- the same lights as one layer -----------------------------------------------------------------------------------

@pytest.mark.parametrize("name", sorted(p.name for p in SAMPLES.glob("*.json")))
def test_every_sample_composes_as_the_single_layer_stage(tmp_path, name):
    loaded = api.load(SAMPLES / name)
    group = loaded.light_group()
    size = max(1, len(group.lights) // 5)
    single, root, summary = write_both(tmp_path, [group], tile_size=size, samples=None)
    assert summary.light_count == len(group.lights)
    assert len(summary.tile_files) == len(split_tiles(np.zeros((len(group.lights), 2)), size)) >= 1
    assert_same_lights(single, root)


def test_root_and_every_tile_validate(tmp_path):
    loaded = api.load(SAMPLES / "runway.json")
    group = loaded.light_group()
    for suffix in (".usda", ".usdc"):
        _, root, summary = write_both(tmp_path, [group], suffix=suffix, tile_size=40, ies_tolerance=0.2)
        assert len(summary.tile_files) == 5 and summary.ies_files
        assert_valid(root)
        for tile in summary.tile_files:
            assert_valid(tile)


def test_the_comparison_sees_a_difference(tmp_path):
    # Negative control: one value of one light changed in one tile is caught.
    lights = varied_lights(12)
    single, root, summary = write_both(tmp_path, [LightGroup("g", LSR, lights)], tile_size=4)
    tile = summary.tile_files[1]
    layer = Sdf.Layer.FindOrOpen(str(tile))
    light = next(p for p in _prim_paths(layer) if p.count("/") == 3)
    Sdf.AttributeSpec(layer.GetPrimAtPath(light), "sedris:lrp:candelaValue", Sdf.ValueTypeNames.Double,
                      Sdf.VariabilityVarying, True).default = -1.0
    layer.Save()
    with pytest.raises(AssertionError):
        assert_same_lights(single, root)


def _prim_paths(layer: Sdf.Layer) -> list[str]:
    found = []
    layer.Traverse(Sdf.Path("/Tile"), lambda p: found.append(str(p)) if p.IsPrimPath() else None)
    return found


SCENES = st.fixed_dictionaries({
    "seed": st.integers(0, 10_000),
    "count": st.integers(1, 70),
    "tile_size": st.integers(1, 25),
    "where": st.sampled_from(["local", "geocentric", "enu"]),
    "groups": st.integers(1, 3),
    "suffix": st.sampled_from([".usda", ".usdc"]),
    "layout": st.sampled_from(["compact", "compact", "flat"]),
    "intensity": st.sampled_from(["photometric", "relative"]),
    "samples": st.booleans(),
    "animated": st.booleans(),
})


def _random_behaviour(rng: random.Random, light: Light) -> Light:
    """The light with a random time behaviour or two (or none): periods, delays and durations of either sign of
    zero, turns both ways, motion along any direction."""
    def time():
        return rng.choice([0.0, -0.0, 0.25, rng.uniform(0.0, 30.0)])
    changes = {}
    pick = rng.randrange(6)
    if pick == 0:
        period = rng.choice([0.5, 1.0, rng.uniform(0.1, 10.0)])
        changes["flashing"] = Flashing(period, time(), rng.uniform(0.0, period))
    elif pick == 1:
        changes["strobing"] = Strobing(rng.choice([0.0, 0.5, rng.uniform(0.1, 5.0)]), time())
    elif pick == 2:
        direction = [rng.choice([0.0, -0.0, rng.gauss(0, 1)]) for _ in range(3)]
        if not any(direction):
            direction[rng.randrange(3)] = -1.0
        changes["moving"] = Moving(rng.choice([0.0, 2.0, rng.uniform(0.0, 300.0)]), time(), _unit(direction))
    if light.lobe is not None and rng.random() < 0.4:
        changes["rotating_period"] = rng.choice([-4.0, 2.5, rng.uniform(-60.0, 60.0) or 1.0])
    return dataclasses.replace(light, **changes)


#: ``SEDRIS_TILES_SCENES=500 python -m pytest tests/test_usd_tiles.py -k random_scenes`` hunts longer, on demand.
@settings(max_examples=int(os.environ.get("SEDRIS_TILES_SCENES", "14")), deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(scene=SCENES)
def test_random_scenes_compose_as_the_single_layer_stage(tmp_path_factory, scene):
    tmp_path = tmp_path_factory.mktemp("scene")
    srf = LSR if scene["where"] == "local" else GEOCENTRIC
    lights, samples, _ = random_scene(scene["seed"], count=scene["count"], srf=srf)
    rng = random.Random(scene["seed"])
    if scene["animated"]:
        lights = [_random_behaviour(rng, light) for light in lights]
    if srf == GEOCENTRIC and rng.random() < 0.5:  # sites tens of km apart, in one ENU frame or their own origins
        lights = [dataclasses.replace(light, position=(light.position[0] - 30000.0 * (i % 2), *light.position[1:]))
                  for i, light in enumerate(lights)]
    cuts = sorted(rng.sample(range(1, len(lights)), min(scene["groups"] - 1, len(lights) - 1)))
    bounds = [0, *cuts, len(lights)]
    groups = [LightGroup(f"g{k}", srf, lights[a:b]) for k, (a, b) in enumerate(zip(bounds, bounds[1:]))]
    # The samples mapping is keyed by (group, light) index.
    keyed = {}
    for k, (a, b) in enumerate(zip(bounds, bounds[1:])):
        for i in range(a, b):
            if (0, i) in samples:
                keyed[(k, i - a)] = samples[(0, i)]
    single, root, _ = write_both(tmp_path, groups, suffix=scene["suffix"], tile_size=scene["tile_size"],
                                 samples=keyed if scene["samples"] else None, layout=scene["layout"],
                                 intensity=scene["intensity"], frame="enu" if scene["where"] == "enu" else "geocentric")
    assert_same_lights(single, root)


def _signed_zeros(value) -> list[str]:
    """The -0.0s of a value as lights_of gives it (floats as hex)."""
    if isinstance(value, tuple):
        return [z for v in value for z in _signed_zeros(v)]
    return [value] if value == "-0x0.0p+0" else []


def test_a_zero_s_sign_does_not_hang_on_the_lights_written_before_it(tmp_path):
    """USD's crate writer keeps one copy of equal vectors and arrays, and -0.0 equals 0.0: a later light's (-0, 1, 0)
    would read back as an earlier light's (0, 1, 0) in one layer, and keep its sign in a tile of its own. Zeros in
    vectors, quaternions and arrays are written unsigned (sedris_light.usd.values), so one layer and tiles, .usda and
    .usdc, compose alike; a scalar keeps its sign, which the crate keeps too."""
    def light(i, zero):
        return Light(id=f"z{i}", pointer=f"/objects/{i}", position=(float(i), zero, zero),
                     directional_class="Pyramid_Directional_Light",
                     lobe=Lobe(0.3, 0.2, (zero, 1.0, zero), (zero, zero, 1.0)), use_full_intensity=False,
                     minimum_colour_intensity=0.0, invisible_behind=False,
                     primary=LightColour((1.0, zero, zero), 1.0), secondary=None, candela_value=zero)
    lights = [light(i, 0.0 if i % 2 == 0 else -0.0) for i in range(4)]
    samples = {(0, i): LightSamples([0.5], [0.0 if i % 2 == 0 else -0.0], [1.0], ["primary"]) for i in range(4)}
    group = LightGroup("g", LSR, lights)
    composed = []
    for suffix in (".usdc", ".usda"):
        folder = tmp_path / suffix[1:]
        folder.mkdir()
        single, root, _ = write_both(folder, [group], suffix=suffix, tile_size=1, samples=samples)
        composed += [lights_of(single), lights_of(root)]
    assert all(c == composed[0] for c in composed[1:])
    for key, (_, _, _, attributes, world) in composed[0].items():
        signed = {name for name, value in attributes.items() if _signed_zeros(value[4])}
        # Only the scalar: the odd lights' candela value, -0.0 as given.
        assert signed == ({"sedris:lrp:candelaValue"} if int(key[1][1:]) % 2 else set()), key
        assert not _signed_zeros(world)


def _unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


def animated_lights(count: int, srf: str = LSR) -> list[Light]:
    base = (6378137.0, 1000.0, -2000.0) if srf == GEOCENTRIC else (0.0, 0.0, 0.0)
    rng = random.Random(5)
    out = []
    for i in range(count):
        behaviour = [dict(flashing=Flashing(1.0 + i % 3, 0.25 * (i % 4), 0.4)), dict(strobing=Strobing(0.5, 0.1)),
                     dict(rotating_period=4.0 + i % 5), dict(moving=Moving(2.0, 1.0, _unit((1.0, i % 3, 0.5)))),
                     {}][i % 5]
        out.append(Light(id=f"A{i}", pointer=f"/objects/{i}",
                         position=tuple(b + rng.uniform(-500, 500) for b in base),
                         directional_class="Pyramid_Directional_Light",
                         lobe=Lobe(0.7, 0.35, _unit((rng.gauss(0, 1), rng.gauss(0, 1), 0.3)), (0.0, 0.0, 1.0)),
                         use_full_intensity=False, minimum_colour_intensity=0.2, invisible_behind=False,
                         primary=LightColour((1.0, 1.0, 1.0), 0.9), secondary=LightColour((1.0, 0.0, 0.0), 1.0),
                         candela_value=500.0, **behaviour))
    return out


@pytest.mark.parametrize("srf,frame", [(LSR, "geocentric"), (GEOCENTRIC, "geocentric"), (GEOCENTRIC, "enu")])
def test_animated_lights_compose_as_the_single_layer_stage(tmp_path, srf, frame):
    single, root, summary = write_both(tmp_path, [LightGroup("g", srf, animated_lights(23, srf))], tile_size=6,
                                       frame=frame)
    assert summary.time_span is not None
    root_layer = Sdf.Layer.FindOrOpen(str(root))
    single_layer = Sdf.Layer.FindOrOpen(str(single))
    for field in ("startTimeCode", "endTimeCode", "timeCodesPerSecond", "framesPerSecond"):
        assert getattr(root_layer, field) == getattr(single_layer, field)
        for tile in summary.tile_files:  # a tile's time codes are the root's (no rescaling through the payload)
            assert getattr(Sdf.Layer.FindOrOpen(str(tile)), field) == getattr(single_layer, field)
    assert_same_lights(single, root)


def test_stage_metadata_and_the_record_of_tiles(tmp_path):
    single, root, summary = write_both(tmp_path, [LightGroup("g", LSR, varied_lights(10))], tile_size=4)
    a, b = Sdf.Layer.FindOrOpen(str(single)), Sdf.Layer.FindOrOpen(str(root))
    assert (b.defaultPrim, b.pseudoRoot.GetInfo("upAxis"), b.pseudoRoot.GetInfo("metersPerUnit")) == \
        (a.defaultPrim, "Z", 1.0)
    data = dict(b.customLayerData["sedris_light"])
    assert data.pop("tiles") == {"folder": "tiled_tiles", "count": 3, "lightsPerTile": 4, "lights": 10}
    assert data == dict(a.customLayerData["sedris_light"])
    # With nothing loaded the root opens with its tile prims only, each with its extent.
    stage = Usd.Stage.Open(str(root), Usd.Stage.LoadNone)
    tile_prims = [p for p in stage.TraverseAll() if p.HasPayload()]
    assert len(tile_prims) == 3 and not any(p.IsA(UsdLux.SphereLight) for p in stage.TraverseAll())
    assert all(p.GetPayloads() for p in tile_prims)
    for prim in tile_prims:
        assert str(Sdf.Layer.FindOrOpen(str(root)).GetPrimAtPath(prim.GetPath()).GetInfo("payload")
                   .prependedItems[0].assetPath).startswith("./tiled_tiles/")


def test_extents_hint_holds_every_light_of_its_tile(tmp_path):
    _, root, _ = write_both(tmp_path, [LightGroup("g", LSR, animated_lights(20))], tile_size=5)
    stage = Usd.Stage.Open(str(root))
    times = [Usd.TimeCode.Default()] + [Usd.TimeCode(c) for c in (0.0, 24.0, 240.0, 1440.0)]
    tile_prims = [p for p in stage.Traverse() if p.HasPayload()]
    assert len(tile_prims) == 4
    for prim in tile_prims:
        lo, hi = (Gf.Vec3d(v) for v in UsdGeom.ModelAPI(prim).GetExtentsHintAttr().Get())
        for light in (p for p in Usd.PrimRange(prim) if p.IsA(UsdLux.SphereLight)):
            for t in times:
                box = UsdGeom.BBoxCache(t, ["default"]).ComputeWorldBound(light).ComputeAlignedRange()
                for axis in range(3):
                    assert lo[axis] <= box.GetMin()[axis] and box.GetMax()[axis] <= hi[axis], (light, t)


# -- tiling --------------------------------------------------------------------------------------------------------

@settings(max_examples=40, deadline=None)
@given(points=st.lists(st.tuples(st.floats(-1e4, 1e4), st.floats(-1e4, 1e4)), min_size=0, max_size=300),
       size=st.integers(1, 40))
def test_tiles_partition_the_lights_none_larger_than_asked(points, size):
    plane = np.array(points, dtype=np.float64).reshape(-1, 2)
    cells = split_tiles(plane, size)
    assert all(0 < len(c) <= size for c in cells)
    assert all(np.all(np.diff(c) > 0) for c in cells)
    assert sorted(np.concatenate(cells).tolist() if cells else []) == list(range(len(points)))
    assert len(cells) <= max(1, 2 * math.ceil(len(points) / size))
    again = split_tiles(plane.copy(), size)
    assert [c.tolist() for c in again] == [c.tolist() for c in cells]


def test_tiles_are_spatial_cells():
    rng = np.random.default_rng(3)
    plane = rng.uniform(-1000, 1000, size=(4000, 2))
    cells = split_tiles(plane, 500)
    assert len(cells) == 8
    boxes = [(plane[c].min(axis=0), plane[c].max(axis=0)) for c in cells]
    # k-d cells: two tiles' boxes overlap at most on a boundary line.
    for i, (alo, ahi) in enumerate(boxes):
        for blo, bhi in boxes[i + 1:]:
            overlap = np.minimum(ahi, bhi) - np.maximum(alo, blo)
            assert (overlap <= 0).any()


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(*[st.floats(-7e6, 7e6)] * 3), min_size=1, max_size=30))
def test_the_stage_origin_is_the_writer_s(points):
    assert tiles.stage_origin(np.array(points)) == placement.geocentric_origin(points)


def test_tiles_option():
    assert tiles.tile_size_for("auto", tiles.AUTO_THRESHOLD) is None
    assert tiles.tile_size_for("auto", tiles.AUTO_THRESHOLD + 1) == tiles.DEFAULT_TILE_SIZE
    assert tiles.tile_size_for("none", 10 ** 7) is None
    assert tiles.tile_size_for("250", 3) == 250
    for bad in ("0", "-3", "lots", "1e3", True):
        with pytest.raises(ValueError):
            tiles.parse_tiles(bad)
    # The command line's help says what auto does, in the library's numbers.
    from sedris_light_cli.convert import convert
    help_text = next(p.help for p in convert.params if p.name == "tiles")
    assert f"{tiles.AUTO_THRESHOLD:,} lights" in help_text and f"({tiles.DEFAULT_TILE_SIZE:,} a tile)" in help_text


# -- on disk -------------------------------------------------------------------------------------------------------

def _folder_files(folder: Path) -> set[str]:
    return {p.name for p in folder.iterdir()} - {tiles.LOCK_NAME}


def test_identical_tiles_are_kept_and_orphans_removed(tmp_path):
    lights = varied_lights(30)
    target = tmp_path / "scene.usdc"
    first = write_tiled_stage([tiled_group(LightGroup("g", LSR, lights))], target, tile_size=8, **OPTIONS)
    assert first.tiles_written == len(first.tile_files) == 4
    stamps = {p.name: p.stat().st_mtime_ns for p in first.tile_files}
    # One light moved: its tile changes, the others are the same bytes and stay as they are.
    moved = lights[:5] + [dataclasses.replace(lights[5], position=(1.0, 2.0, 3.0))] + lights[6:]
    second = write_tiled_stage([tiled_group(LightGroup("g", LSR, moved))], target, tile_size=8, **OPTIONS)
    kept = {p.name for p in second.tile_files} & set(stamps)
    assert 2 <= len(kept) < 4 and second.tiles_written == 4 - len(kept)
    assert all(p.stat().st_mtime_ns == stamps[p.name] for p in second.tile_files if p.name in kept)
    assert _folder_files(first.tile_folder) == {p.name for p in second.tile_files}
    assert second.tiles_removed == 4 - len(kept)
    # Back to one layer: the folder goes.
    export_stage([LightGroup("g", LSR, moved)], target, tiles="none", **OPTIONS)
    assert not first.tile_folder.exists()


def test_a_sibling_root_of_the_other_format_keeps_its_tiles(tmp_path):
    group = LightGroup("g", LSR, varied_lights(9))
    a = write_tiled_stage([tiled_group(group)], tmp_path / "s.usda", tile_size=4, **OPTIONS)
    b = write_tiled_stage([tiled_group(LightGroup("g", LSR, varied_lights(9, seed=2)))], tmp_path / "s.usdc",
                          tile_size=4, **OPTIONS)
    assert _folder_files(a.tile_folder) == {p.name for p in a.tile_files + b.tile_files}
    assert len(lights_of(tmp_path / "s.usda")) == 9


def test_a_failed_run_leaves_the_old_stage_and_no_new_tile(tmp_path):
    target = tmp_path / "scene.usdc"
    old = write_tiled_stage([tiled_group(LightGroup("g", LSR, varied_lights(12)))], target, tile_size=5, **OPTIONS)
    before = {p.name: p.read_bytes() for p in old.tile_folder.iterdir()} | {"root": target.read_bytes()}

    def broken(group_index, light_index, light):
        if light_index == 9:
            raise ValueError("no samples for this one")
        return None

    with pytest.raises(Exception):
        write_tiled_stage([tiled_group(LightGroup("g", LSR, varied_lights(12, seed=9)))], target, tile_size=5,
                          samples=broken, **OPTIONS)
    after = {p.name: p.read_bytes() for p in old.tile_folder.iterdir()} | {"root": target.read_bytes()}
    assert after == before
    # A first run that fails leaves no folder behind.
    fresh = tmp_path / "fresh.usdc"
    with pytest.raises(Exception):
        write_tiled_stage([tiled_group(LightGroup("g", LSR, varied_lights(12)))], fresh, tile_size=5,
                          samples=broken, **OPTIONS)
    assert not fresh.exists() and not tiles.tile_folder_of(fresh).exists()


def test_worker_processes_write_the_tiles_one_process_writes(tmp_path):
    group = tiled_group(LightGroup("g", GEOCENTRIC, varied_lights(40, srf=GEOCENTRIC)))
    one = write_tiled_stage([group], tmp_path / "one.usdc", tile_size=7, jobs=1, **OPTIONS)
    two = write_tiled_stage([group], tmp_path / "two.usdc", tile_size=7, jobs=2, **OPTIONS)
    assert [p.name for p in one.tile_files] == [p.name for p in two.tile_files]
    assert [p.read_bytes() for p in one.tile_files] == [p.read_bytes() for p in two.tile_files]


def test_a_dask_cluster_writes_the_same_tiles_as_two_jobs(tmp_path):
    distributed = pytest.importorskip("distributed")
    lights = varied_lights(60) + animated_lights(10)
    group = tiled_group(LightGroup("g", LSR, lights))
    local = write_tiled_stage([group], tmp_path / "local.usdc", tile_size=9, jobs=2, **OPTIONS)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  silence_logs=50) as cluster:
        dask = write_tiled_stage([group], tmp_path / "dask.usdc", tile_size=9, scheduler=cluster.scheduler_address,
                                 **OPTIONS)
    assert len(local.tile_files) == 8
    assert [p.name for p in dask.tile_files] == [p.name for p in local.tile_files]
    assert [p.read_bytes() for p in dask.tile_files] == [p.read_bytes() for p in local.tile_files]
    assert lights_of(tmp_path / "dask.usdc") == lights_of(tmp_path / "local.usdc")


def test_an_unreachable_scheduler_is_one_line(tmp_path):
    from sedris_light.errors import SedrisLightError
    with pytest.raises(SedrisLightError, match="cannot reach the Dask scheduler"):
        write_tiled_stage([tiled_group(LightGroup("g", LSR, varied_lights(3)))], tmp_path / "s.usdc",
                          tile_size=2, scheduler="tcp://127.0.0.1:9", connect_timeout=0.5, **OPTIONS)
    assert not (tmp_path / "s.usdc").exists()


# -- import ------------------------------------------------------------------------------------------------------

def test_import_of_a_tiled_stage_is_the_import_of_the_single_layer(tmp_path):
    from sedris_light.usd.sandbox import import_stage
    lights, _, _ = random_scene(11, count=60, srf=GEOCENTRIC)
    groups = [LightGroup("a", GEOCENTRIC, lights[:25]), LightGroup("b", GEOCENTRIC, lights[25:] + animated_lights(
        7, GEOCENTRIC))]
    for frame in ("geocentric", "enu"):
        single, root, summary = write_both(tmp_path, groups, suffix=".usdc", tile_size=6, frame=frame)
        assert len(summary.tile_files) > 4
        assert read_stage(root) == read_stage(single)
    assert import_stage(root) == import_stage(single)


def test_import_counts_every_tile_before_composing(tmp_path):
    from sedris_light.usd import UsdImportError
    from sedris_light.usd.sandbox import import_stage
    _, root, _ = write_both(tmp_path, [LightGroup("g", LSR, varied_lights(30))], tile_size=7)
    with pytest.raises(UsdImportError, match="more than 29 lights"):
        import_stage(root, max_lights=29)
    assert len(import_stage(root, max_lights=30)["objects"]) >= 30


def _tampered(root: Path, old: str, new: str) -> Path:
    text = root.read_text()
    assert old in text
    root.write_text(text.replace(old, new, 1))
    return root


REASONS = {"outside": "not into its tile folder", "dotdot": "not into its tile folder",
           "absolute": "not into its tile folder", "other-folder": "not into its tile folder",
           "symlink": "is not a regular file", "reference": "has a reference", "inside-a-tile": "inside a tile",
           "class-at-root": "prims other than /World", "missing": "is missing",
           "tile-refers-out": "refers to other files", "deep-tile": "is no tile prim"}


@pytest.mark.parametrize("case", ["outside", "dotdot", "absolute", "other-folder", "symlink", "reference",
                                  "inside-a-tile", "class-at-root", "missing", "tile-refers-out", "deep-tile"])
def test_import_refuses_what_leaves_the_tile_folder(tmp_path, case):
    from sedris_light.usd import UsdImportError
    _, root, summary = write_both(tmp_path, [LightGroup("g", LSR, varied_lights(6))], tile_size=3)
    first = summary.tile_files[0]
    asset = f"./tiled_tiles/{first.name}"
    outside = tmp_path / "elsewhere.usda"
    shutil.copy(first, outside)
    if case == "outside":
        _tampered(root, asset, "./elsewhere.usda")
    elif case == "dotdot":
        _tampered(root, asset, f"./tiled_tiles/../tiled_tiles/{first.name}")
    elif case == "absolute":
        _tampered(root, asset, str(first))
    elif case == "other-folder":
        (tmp_path / "other").mkdir()
        shutil.copy(first, tmp_path / "other" / first.name)
        _tampered(root, asset, f"./other/{first.name}")
    elif case == "symlink":
        first.unlink()
        first.symlink_to(outside)
    elif case == "reference":
        _tampered(root, 'kind = "component"', 'kind = "component"\n            references = @./elsewhere.usda@')
    elif case == "inside-a-tile":
        _tampered(root, "float3[] extentsHint", 'float3[] extentsHint')
        root.write_text(root.read_text().replace('float3[] extentsHint', 'over "Lights_0000"\n{\nover "x"\n{\n'
                                                 'double y = 1\n}\n}\nfloat3[] extentsHint', 1))
    elif case == "class-at-root":
        root.write_text(root.read_text() + '\nclass "_sedris_types"\n{\n}\n')
    elif case == "missing":
        first.unlink()
    elif case == "tile-refers-out":
        _tampered(first, 'def Xform "Tile"', 'def Xform "Tile" (\n    references = @../elsewhere.usda@\n)')
    elif case == "deep-tile":
        _tampered(root, 'def Xform "Tile_0000"', 'def Xform "Deeper" {\n def Xform "Tile_0000"')
        root.write_text(root.read_text().replace('def Xform "Tile_0001"', '}\n        def Xform "Tile_0001"', 1))
    with pytest.raises(UsdImportError) as caught:
        read_stage(root)
    assert "\n" not in caught.value.message and caught.value.message.startswith(str(root))
    assert REASONS[case] in caught.value.message


def test_import_guards_every_tile_s_text(tmp_path):
    from sedris_light.usd import UsdImportError
    _, root, summary = write_both(tmp_path, [LightGroup("g", LSR, varied_lights(6))], tile_size=3)
    tile = summary.tile_files[1]
    tile.write_text(tile.read_text() + "\n" + "(" * 200 + ")" * 200 + "\n")
    with pytest.raises(UsdImportError, match="nests brackets"):
        read_stage(root)


# -- the command line, interrupted ---------------------------------------------------------------------------------

sys.path.insert(0, str(HERE / "hostile"))
import generate  # noqa: E402  (tests/hostile/generate.py)


def _transmittal(path: Path, n: int, candela: float) -> None:
    tree = generate.many_lights(n)
    for obj in tree["objects"]:
        if obj["class"] == "Point":
            obj["components"][1].setdefault("fields", {})["candela_value"] = candela
    path.write_text(json.dumps(tree))


def _stage_state(root: Path, count: int) -> float:
    """The one candela value every light of the stage on disk has (the old run's or the new one's); fails on a
    mix, a missing light or a missing tile."""
    layer = Sdf.Layer.OpenAsAnonymous(str(root))
    for asset in layer.GetCompositionAssetDependencies():
        assert (root.parent / asset).is_file(), asset
    stage = Usd.Stage.Open(str(root))
    values = [p.GetAttribute("sedris:lrp:candelaValue").Get() for p in stage.Traverse() if p.IsA(UsdLux.SphereLight)]
    assert len(values) == count and len(set(values)) == 1, (len(values), set(values))
    return values[0]


def _descendants(pid: int) -> list[int]:
    children: dict[int, list[int]] = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                parent = int(Path(f"/proc/{entry}/stat").read_text().rsplit(")", 1)[1].split()[1])
            except (OSError, ValueError, IndexError):
                continue
            children.setdefault(parent, []).append(int(entry))
    out, stack = [], list(children.get(pid, []))
    while stack:
        p = stack.pop()
        out.append(p)
        stack += children.get(p, [])
    return out


def _convert(source: Path, target: Path) -> subprocess.Popen:
    return subprocess.Popen([*CLI, "convert", str(source), "-o", str(target), "--tiles", "60", "--jobs", "2"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def test_kill_9_of_the_parent_or_a_worker_leaves_the_old_stage_or_the_new_one(tmp_path):
    count = 900
    old, new = tmp_path / "old.json", tmp_path / "new.json"
    _transmittal(old, count, 1000.0)
    _transmittal(new, count, 2000.0)
    target = tmp_path / "scene.usdc"
    start = time.monotonic()
    proc = _convert(old, target)
    assert proc.wait(timeout=300) == 0, proc.stderr.read()
    duration = time.monotonic() - start
    assert _stage_state(target, count) == 1000.0
    rng = random.Random(int(os.environ.get("SEDRIS_TILES_KILL_SEED", "7")))
    inputs = {1000.0: old, 2000.0: new}
    state = 1000.0
    for victim in ["parent", "worker", "parent", "both"]:
        wanted = 3000.0 - state  # each run writes the other lights over the stage on disk
        proc = _convert(inputs[wanted], target)
        moment = time.monotonic() + rng.uniform(0.2, duration)
        while time.monotonic() < moment and proc.poll() is None:
            time.sleep(0.005)
        if proc.poll() is None:
            grandchildren = [p for p in _descendants(proc.pid) if p not in _children(proc.pid)]
            if victim in ("worker", "both") and grandchildren:
                os.kill(rng.choice(grandchildren), signal.SIGKILL)
            if victim in ("parent", "both"):
                os.kill(proc.pid, signal.SIGKILL)
        code = proc.wait(timeout=300)
        err = proc.stderr.read()
        assert "Traceback" not in err
        if code not in (0, -9):  # a tile whose worker died twice: one line, exit 1
            assert code == 1 and err.count("\n") == 1, err
        before, state = state, _stage_state(target, count)
        assert state == (wanted if code == 0 else state) and state in (before, wanted)
    # A successful run cleans up what the killed ones left.
    wanted = 3000.0 - state
    assert subprocess.run([*CLI, "convert", str(inputs[wanted]), "-o", str(target), "--tiles", "60",
                           "-q"]).returncode == 0
    assert _stage_state(target, count) == wanted
    layer = Sdf.Layer.OpenAsAnonymous(str(target))
    referenced = {Path(a).name for a in layer.GetCompositionAssetDependencies()}
    assert _folder_files(tmp_path / "scene_tiles") == referenced
    assert sorted(p.name for p in tmp_path.iterdir()) == ["new.json", "old.json", "scene.usdc", "scene_tiles"]


def _children(pid: int) -> list[int]:
    try:
        return [int(c) for c in Path(f"/proc/{pid}/task/{pid}/children").read_text().split()]
    except OSError:
        return []


def test_the_command_line_writes_a_tiled_stage_and_says_so(tmp_path):
    target = tmp_path / "r.usda"
    done = subprocess.run([*CLI, "convert", str(SAMPLES / "runway.json"), "-o", str(target), "--tiles", "50",
                           "-j", "1"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stderr.strip().endswith("(4 tiles in " + str(tmp_path / "r_tiles") + ")")
    bad = subprocess.run([*CLI, "convert", str(SAMPLES / "runway.json"), "-o", str(target), "--tiles", "some"],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "Traceback" not in bad.stderr
    away = subprocess.run([*CLI, "convert", str(SAMPLES / "runway.json"), "-o", str(target), "--tiles", "50",
                           "--scheduler", "127.0.0.1:9", "--connect-timeout", "0.5"], capture_output=True, text=True)
    assert away.returncode == 1 and away.stderr.count("\n") == 1 and "Dask scheduler" in away.stderr


@settings(max_examples=25, deadline=None)
@given(st.integers(min_value=0, max_value=40), st.integers(min_value=1, max_value=9), st.data())
def test_a_light_spool_keeps_what_a_pass_over_its_lights_would_find(count, batch, data):
    from sedris_light.usd.animation import TimeReach, animation_span
    lights = data.draw(st.sampled_from([varied_lights, animated_lights]))(count)
    with tiles.LightSpool(batch=batch) as spool:
        for light in lights[: count // 2]:
            spool.append(light)
        spool.clear()          # a second pass of the reader starts again
        for light in lights:
            spool.append(light)
        assert list(spool) == lights and len(spool) == count
        if count:
            index = data.draw(st.integers(min_value=-count, max_value=count - 1))
            assert spool[index] == lights[index]
            assert decode_light(spool.packed_at(index)) == lights[index]
        assert spool.source_ids == [light.source_id for light in lights]
        assert spool.positions.shape == (count, 3)
        assert spool.positions.tolist() == [list(light.position) for light in lights]
        halves = [TimeReach(), TimeReach()]
        for k, light in enumerate(lights):
            halves[k % 2].add(light)
        halves[0].merge(halves[1])
        for span in (None, (1.0, 4.0)):
            assert spool.time_reach.span(span) == animation_span(lights, span) == halves[0].span(span)


@pytest.mark.parametrize("spool_class", ["Spool", "LightSpool"])
def test_lights_on_disk_give_the_tiles_lights_in_memory_give(tmp_path, spool_class, monkeypatch):
    # The command line's groups are spools (lights read as a stream): sorted into tiles in one pass, not by seeking.
    from sedris_light import lightstream
    spool_type = getattr(tiles, spool_class) if spool_class == "LightSpool" else lightstream.Spool
    lights, _, _ = random_scene(5, count=70, srf=GEOCENTRIC)
    lights += animated_lights(20, GEOCENTRIC)     # a span to find
    with spool_type(batch=7) as spool:
        for light in lights:
            spool.append(light)
        spooled = tiled_group(LightGroup("g", GEOCENTRIC, spool))
        assert spooled.partition is not None
        if spool_class == "LightSpool":
            # What it kept stands for a pass over its lights, which travel as their bytes: none is unpickled here.
            assert list(spooled.source_ids) == [light.source_id for light in lights]
            assert np.array_equal(spooled.positions, np.array([light.position for light in lights]))
            monkeypatch.setattr(tiles.LightSpool, "__iter__", lambda self: pytest.fail("a pass over the lights"))
            monkeypatch.setattr(tiles.LightSpool, "__getitem__", lambda self, i: pytest.fail("a light sought"))
            real = tiles.author_tile
            monkeypatch.setattr(tiles, "author_tile", lambda context, job: real(context, job) if job.packed and all(
                isinstance(raw, bytes) for raw in job.lights) else pytest.fail("a tile's lights unpickled here"))
        on_disk = write_tiled_stage([spooled], tmp_path / "disk.usda", tile_size=11, **OPTIONS)
        monkeypatch.undo()
    in_memory = write_tiled_stage([tiled_group(LightGroup("g", GEOCENTRIC, lights))], tmp_path / "memory.usda",
                                  tile_size=11, **OPTIONS)
    assert len(on_disk.tile_files) == 9
    assert [p.name for p in on_disk.tile_files] == [p.name for p in in_memory.tile_files]
    root = (tmp_path / "disk.usda").read_text().replace("disk_tiles", "memory_tiles")
    assert root == (tmp_path / "memory.usda").read_text()


@pytest.mark.parametrize("srf", ["geocentric", "geodetic", "utm", "ltse"])
def test_a_geographic_runway_tiled_imports_back_as_the_single_layer(tmp_path, srf):
    source = SAMPLES / f"runway-{srf}.json"
    out = {}
    for tiling in ("none", "40"):
        target = tmp_path / f"{tiling}.usdc"
        done = subprocess.run([*CLI, "convert", str(source), "-o", str(target), "--tiles", tiling, "-j", "2",
                               "--frame", "enu"], capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        back = tmp_path / f"{tiling}.json"
        done = subprocess.run([*CLI, "import", str(target), "-o", str(back)], capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        out[tiling] = json.loads(back.read_text())
    assert (tmp_path / "40_tiles").is_dir() and len(list((tmp_path / "40_tiles").glob("*.usdc"))) == 5
    assert out["40"] == out["none"]
    assert out["none"]["srf"] == json.loads(source.read_text())["srf"]


def test_import_checks_a_tiled_stage_s_palette_before_its_lights(tmp_path, monkeypatch):
    # A tiled stage's palette is known before its lights are given: the reader gives it first, so the checker of
    # the stream resolves every light's Colour_Index as it reads (no second pass over a million lights), and the
    # transmittal written still has it last, byte for byte as the single layer's import.
    from sedris_light import build, reading
    from sedris_light.usd.sandbox import import_stage
    monkeypatch.setattr(build, "FORWARD_KEPT", 2)       # more forward associations than this: a second pass
    again = []
    real = reading._read_again
    monkeypatch.setattr(reading, "_read_again", lambda *a, **k: again.append(1) or real(*a, **k))
    single, root, summary = write_both(tmp_path, [LightGroup("g", LSR, varied_lights(40))], tile_size=7)
    assert len(summary.tile_files) > 4
    tiled_tree = import_stage(root)
    assert again == []
    single_tree = import_stage(single)
    assert again == [1]        # its palette comes after the lights: a second pass
    assert tiled_tree == single_tree and tiled_tree["objects"][-1]["class"] == "Colour_Table_Group"
    for suffix in ("json", "xml"):
        outs = []
        for stage in (single, root):
            out = tmp_path / f"{stage.stem}.{suffix}"
            done = subprocess.run([*CLI, "import", str(stage), "-o", str(out)], capture_output=True, text=True)
            assert done.returncode == 0, done.stderr
            outs.append(out.read_bytes())
        assert outs[0] == outs[1]


@settings(max_examples=30, deadline=None)
@given(st.integers(min_value=1, max_value=12), st.data())
def test_a_light_as_bytes_is_the_same_light_again(count, data):
    """What travels to a tile's worker and sits in the command line's spool: every field back, equal and of the
    same types; a record with a value marshal would change (a numpy float, an array) goes as a pickle instead."""
    lights = data.draw(st.sampled_from([varied_lights, animated_lights]))(count)
    for light in lights:
        data_ = encode_light(light)
        back = decode_light(data_)
        assert data_[:1] == b"m" and back == light
        assert [type(v) for v in dataclasses.astuple(back)] == [type(v) for v in dataclasses.astuple(light)]
    odd = [dataclasses.replace(lights[0], position=(np.float64(1.5), 2.0, 3.0)),
           dataclasses.replace(lights[0], candela_value=np.float32(100.0))]
    for light in odd:
        data_ = encode_light(light)
        assert data_[:1] == b"p" and decode_light(data_) == light
        assert type(decode_light(data_).position[0]) is type(light.position[0])
