"""Fuzzing import: damaged stages through :func:`read_stage_sandboxed`; a transmittal that validates, or one clean
:class:`UsdImportError`, nothing else.

Strategies damage stages that ``convert`` wrote (flat and compact layouts, ``.usda`` and ``.usdc``, local and
geocentric groups) three ways:

- bytes: bit flips, bytes and 8-byte integers overwritten (crate offsets, counts and sizes), truncation, repeated,
  deleted and inserted runs;
- text (``.usda``): a type name or a value swapped for another's, lines dropped or repeated, prims nested, strings
  given control characters, arcs added;
- specs (through Sdf, so the file stays readable): an attribute retyped or given a value of another kind (NaN, a
  vector of 2 or 4, an array, a string with a control character, an asset path), removed, blocked, or only
  time-sampled; a prim made an ``over`` or a ``class``; inherits and references to other prims (cycles
  included); the format or the SRF changed.

For every damaged stage: nothing but a dict or UsdImportError comes back (a RuntimeError means the child hit a bug
of the reader); a dict validates with no error through the checker of every input; an error's text is located on
the file, one line unless it lists issues (then one per issue, at most the listed number and a count), holds no C++
name, USD source path or traceback, and no line is longer than 700 characters.

The stages are read through one :class:`WarmSandbox` (a fork per stage, a few ms), with 2 GiB and 10 s a stage.
CI runs a bounded number of examples (SEDRIS_FUZZ_EXAMPLES scales it; about 20 s);
``benchmarks/fuzz_import_long.py --minutes N`` is the long run on demand, through the same checks.
"""
from __future__ import annotations

import atexit
import json
import math
import os
import shutil
import tempfile
from collections import Counter
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sedris_light.api import check_bytes
from sedris_light.usd import LightGroup, UsdImportError
from sedris_light.usd.errors import LISTED_ISSUES
from sedris_light.usd.sandbox import WarmSandbox, read_stage_sandboxed
from test_usd_helpers import GEOCENTRIC, LSR, omni_light, seed_example_1, seed_example_2, varied_lights
import usd_attacks as attacks

EXAMPLES = float(os.environ.get("SEDRIS_FUZZ_EXAMPLES", "1"))
MEMORY = 2 << 30
CPU = 10

#: How many stages each strategy made, and what became of them (the long run reports both).
TRIED: Counter = Counter()
OUTCOMES: Counter = Counter()


# -- the seeds --------------------------------------------------------------------------------------------------------

def make_seeds(folder: Path) -> dict[str, bytes]:
    """The undamaged stages, by file name: flat and compact, .usda and .usdc."""
    lights = [seed_example_1(id="a"), seed_example_2(id="b"), omni_light(id="c")] + varied_lights(5)
    geocentric = varied_lights(4, srf=GEOCENTRIC)
    groups = [LightGroup("local", LSR, lights)]
    seeds = {}
    for suffix in (".usda", ".usdc"):
        flat = attacks.seed_stage(folder / f"flat{suffix}", groups=groups)
        seeds[flat.name] = flat.read_bytes()
        compact = attacks.compact_copy(flat, folder / f"compact{suffix}")
        seeds[compact.name] = compact.read_bytes()
    geo = attacks.seed_stage(folder / "geocentric.usdc", groups=[LightGroup("harbour", GEOCENTRIC, geocentric)])
    seeds[geo.name] = geo.read_bytes()
    return seeds


_SEED_FOLDER = Path(tempfile.mkdtemp(prefix="sedris-import-fuzz-seeds-"))
atexit.register(shutil.rmtree, _SEED_FOLDER, True)
SEEDS = make_seeds(_SEED_FOLDER)
TEXT_SEEDS = sorted(n for n in SEEDS if n.endswith(".usda"))


# -- bytes ------------------------------------------------------------------------------------------------------------

_INTEGERS = [0, 1, 2, 7, 8, 0x7F, 0x80, 0xFF, 0xFFFF, 0x7FFFFFFF, 0x80000000, 0xFFFFFFFF, 1 << 32, 1 << 40,
             6_000_000_000, (1 << 63) - 1, 1 << 63, (1 << 64) - 1]


@st.composite
def damaged_bytes(draw):
    name = draw(st.sampled_from(sorted(SEEDS)))
    data = bytearray(SEEDS[name])
    for _ in range(draw(st.integers(1, 3))):
        size = len(data)
        if size < 16:
            break
        at = draw(st.integers(0, size - 9))
        op = draw(st.sampled_from(["flip", "byte", "int", "int", "truncate", "repeat", "delete", "insert"]))
        if op == "flip":
            data[at] ^= 1 << draw(st.integers(0, 7))
        elif op == "byte":
            data[at] = draw(st.integers(0, 255))
        elif op == "int":
            width = draw(st.sampled_from([1, 2, 4, 8]))
            if name.endswith(".usdc") and draw(st.booleans()):
                at -= at % width  # crate integers sit at their alignment more often than not
            value = draw(st.sampled_from(_INTEGERS) | st.integers(0, (1 << 64) - 1))
            data[at:at + width] = (value & ((1 << (8 * width)) - 1)).to_bytes(width, "little")
        elif op == "truncate":
            del data[at:]
        else:
            length = draw(st.integers(1, 64))
            if op == "repeat":
                data[at:at] = data[at:at + length] * draw(st.integers(1, 50))
            elif op == "delete":
                del data[at:at + length]
            else:
                data[at:at] = draw(st.binary(min_size=1, max_size=length))
    return name, bytes(data)


# -- text -------------------------------------------------------------------------------------------------------------

_TYPES = ["double", "float", "half", "int", "int64", "bool", "string", "token", "asset", "double2", "double3",
          "double4", "float3", "color3d", "color3f", "vector3d", "point3d", "quatd", "matrix4d", "double[]",
          "token[]", "string[]", "double3[]", "dictionary", "timecode", "uchar", "uint"]
_LITERALS = ["nan", "inf", "-inf", "1e309", "-0", "5e-324", "123456789012345678901234567890", '"0.5"', '"\\x01"',
             '"\\u0000"', '"' + "w" * 5000 + '"', "(1, 2)", "(1, 0, 0, 0)", "(nan, 0, 0)", "(1e308, 1e308, 1e308)",
             "[1, 2, 3]", "[(0, 0, 1)]", "@/dev/zero@", "@./other.usda@", "None", "true", "0", "1", '"é"',
             '"Pyramid_Directional_Light"', '"Cone_Directional_Light"', '"Light_Rendering_Properties"',
             '"SE_PTLTDISPTYP_CALLIGRAPHIC"', '"GEOCENTRIC_3D"', '"MARS_3D"', "{}", "(0, 0, 0)"]
_SNIPPETS = ["prepend inherits = </World>", "prepend references = </World/local>", "prepend inherits = </Nowhere>",
             "active = false", "instanceable = true", "prepend payload = </World>", 'kind = "component"',
             "prepend specializes = </SedrisLightClasses>", "variants = { string v = \"a\" }",
             "prepend references = @./x.usda@</X>"]


@st.composite
def damaged_text(draw):
    name = draw(st.sampled_from(TEXT_SEEDS))
    lines = SEEDS[name].decode("utf-8").split("\n")
    for _ in range(draw(st.integers(1, 4))):
        at = draw(st.integers(0, len(lines) - 1))
        line = lines[at]
        op = draw(st.sampled_from(["retype", "revalue", "revalue", "drop", "repeat", "nest", "chars", "arc"]))
        if op == "retype" and " = " in line:
            words = line.split(" = ", 1)[0].split()
            if len(words) >= 2:
                old = words[-2]
                lines[at] = line.replace(f"{old} ", f"{draw(st.sampled_from(_TYPES))} ", 1)
        elif op == "revalue" and " = " in line:
            lines[at] = line.split(" = ", 1)[0] + " = " + draw(st.sampled_from(_LITERALS))
        elif op == "drop":
            del lines[at]
        elif op == "repeat":
            lines[at:at] = [line] * draw(st.integers(1, 20))
        elif op == "nest":
            depth = draw(st.sampled_from([1, 2, 10, 200, 3000, 70_000]))  # the last crashes USD
            lines[at:at] = ['def "n" {'] * depth + ["}"] * depth
        elif op == "chars" and '"' in line:
            char = draw(st.sampled_from(["\\x01", "\\x1b", "\\u200b", "\\ud800", "\\\\", '\\"', "\u2028", "\x7f"]))
            lines[at] = line.replace('"', '"' + char, 1)
        elif op == "arc" and line.strip().startswith("def ") and line.rstrip().endswith('"'):
            lines[at:at + 1] = [line + " (", "    " + draw(st.sampled_from(_SNIPPETS)), ")"]
    return name, "\n".join(lines).encode("utf-8", "surrogatepass")


# -- specs ------------------------------------------------------------------------------------------------------------

def _value_pool():
    from pxr import Gf, Sdf, Vt
    T = Sdf.ValueTypeNames
    nan, inf = float("nan"), float("inf")
    return [(T.Double, nan), (T.Double, inf), (T.Double, -0.0), (T.Double, 1e308), (T.Double, 5e-324),
            (T.Double, -1.0), (T.Double, 4.0), (T.Float, 0.5), (T.Half, 0.5), (T.Int, 3), (T.Int64, 1 << 62),
            (T.UChar, 1), (T.Bool, True), (T.Bool, False), (T.String, "x"), (T.String, "\x01"), (T.String, ""),
            (T.String, "\u00e9" * 5000), (T.String, "L#2"), (T.String, "sedris_light_palette"),
            (T.Token, "Pyramid_Directional_Light"), (T.Token, "Light_Rendering_Properties"),
            (T.Token, "Cone_Directional_Light"), (T.Token, "SE_PTLTDISPTYP_CALLIGRAPHIC"),
            (T.Token, "GEOCENTRIC_3D"), (T.Token, "x\x02y"), (T.Asset, Sdf.AssetPath("/etc/hostname")),
            (T.Double2, Gf.Vec2d(1, 2)), (T.Double3, Gf.Vec3d(1, 0, 0)), (T.Double3, Gf.Vec3d(nan, 0, 0)),
            (T.Double3, Gf.Vec3d(0, 0, 0)), (T.Double3, Gf.Vec3d(1e308, 1e308, 0)), (T.Double4, Gf.Vec4d(1, 0, 0, 0)),
            (T.Float3, Gf.Vec3f(0, 0, 1)), (T.Color3f, Gf.Vec3f(0.5, 0.5, 0.5)), (T.Color3d, Gf.Vec3d(2, 0, 0)),
            (T.Vector3d, Gf.Vec3d(0, 1, 0)), (T.Quatd, Gf.Quatd(1, 0, 0, 0)), (T.Matrix4d, Gf.Matrix4d(1)),
            (T.DoubleArray, Vt.DoubleArray([1, 2, 3])), (T.Vector3dArray, Vt.Vec3dArray([(0, 0, 1)])),
            (T.StringArray, Vt.StringArray(["a"])), (T.TokenArray, Vt.TokenArray([]))]


_ATTRIBUTES = ["sedris:class", "sedris:sourceId", "sedris:lobe:horizontalWidth", "sedris:lobe:verticalWidth",
               "sedris:lobe:lightDirection", "sedris:lobe:verticalAxis", "sedris:pyramid:useFullIntensity",
               "sedris:pyramid:minimumColourIntensity", "sedris:pyramid:invisibleBehind", "sedris:primary:colour",
               "sedris:primary:fullIntensity", "sedris:secondary:colour", "sedris:secondary:fullIntensity",
               "sedris:lrp:displayType", "sedris:lrp:candelaValue", "sedris:lrp:lightDiameter",
               "sedris:lrp:lightExtinguishingRange", "sedris:lrp:randomAreaLight", "sedris:lrp:activeLightValue",
               "xformOp:translate"]
_GROUP_ATTRIBUTES = ["sedris:transmittal:name", "sedris:transmittal:srf", "xformOp:translate"]


@st.composite
def damaged_specs(draw):
    """(seed name, suffix to write, edits): each edit a tuple applied by :func:`apply_edits`."""
    name = draw(st.sampled_from(sorted(SEEDS)))
    pool_size = len(_value_pool())
    edits = []
    for _ in range(draw(st.integers(1, 4))):
        op = draw(st.sampled_from(["set", "set", "set", "group", "remove", "block", "samples", "specifier",
                                   "inherit", "reference", "format", "class-value"]))
        edits.append((op, draw(st.integers(0, 10_000)), draw(st.sampled_from(_ATTRIBUTES)),
                      draw(st.integers(0, pool_size - 1)), draw(st.sampled_from(_GROUP_ATTRIBUTES))))
    return name, draw(st.sampled_from([".usda", ".usdc"])), edits


def apply_edits(source: Path, target: Path, edits) -> None:
    from pxr import Sdf
    layer = Sdf.Layer.FindOrOpen(str(source))
    out = Sdf.Layer.CreateAnonymous(target.suffix)
    out.TransferContent(layer)
    groups = list(out.GetPrimAtPath("/World").nameChildren)
    lights = [light for g in groups for c in g.nameChildren for light in c.nameChildren]
    classes = [c for root in out.rootPrims if root.specifier == Sdf.SpecifierClass for c in root.nameChildren]
    everything = [p.path for p in lights + groups + classes]
    pool = _value_pool()
    for op, pick, attribute, value_index, group_attribute in edits:
        light = lights[pick % len(lights)]
        type_name, value = pool[value_index]
        if op == "set":
            attacks.retype(out, str(light.path), attribute, type_name, value)
        elif op == "class-value" and classes:
            attacks.retype(out, str(classes[pick % len(classes)].path), attribute, type_name, value)
        elif op == "group":
            attacks.retype(out, str(groups[pick % len(groups)].path), group_attribute, type_name, value)
        elif op == "remove":
            attacks.retype(out, str(light.path), attribute)
        elif op == "block" and attribute in light.attributes:
            light.attributes[attribute].default = Sdf.ValueBlock()
        elif op == "samples" and attribute in light.attributes:
            spec = light.attributes[attribute]
            default = spec.default
            spec.ClearDefaultValue()
            if default is not None:
                out.SetTimeSample(spec.path, 1.0, default)
        elif op == "specifier":
            light.specifier = (Sdf.SpecifierOver, Sdf.SpecifierClass)[pick % 2]
        elif op == "inherit":
            light.inheritPathList.Prepend(everything[pick % len(everything)])
        elif op == "reference":
            light.referenceList.Prepend(Sdf.Reference("", everything[pick % len(everything)]))
        elif op == "format":
            data = dict(out.customLayerData)
            inner = dict(data.get("sedris_light", {}))
            inner["format"] = ("sedris-light/2", 1, "", "sedris-light/1")[pick % 4]
            data["sedris_light"] = inner
            out.customLayerData = data
    out.Export(str(target))


# -- the checks -------------------------------------------------------------------------------------------------------

def check_stage(path: Path, sandbox: WarmSandbox) -> str:
    """Import ``path``; fail unless it is a valid transmittal or one clean error. Returns what it was."""
    try:
        imported = read_stage_sandboxed(path, memory_limit=MEMORY, cpu_limit=CPU, sandbox=sandbox)
    except UsdImportError as error:
        text = error.located()
        lines = text.splitlines()
        assert lines and all(line.startswith(str(path)) for line in lines), text
        assert len(lines) <= (LISTED_ISSUES + 1 if error.issues else 1), text
        for raw in ("pxrInternal", "/opt/USD", ".cpp'", "Traceback", "Error in '", "Warning: in"):
            assert raw not in text, text
        assert all(len(line) <= 700 for line in lines), text
        if error.issues:
            kind = f"issue {error.issues[0].code}"
        elif "could not be read: " in text:
            reason = text.split("could not be read: ", 1)[1]
            kind = "unreadable: " + ("crash" if reason.startswith("USD crashed") else
                                     "memory" if "more memory" in reason else
                                     "cpu" if "CPU time" in reason else "USD error")
        else:
            kind = f"refused {error.code}"
        OUTCOMES[kind] += 1
        return kind
    tree = imported.tree
    loaded = check_bytes(json.dumps(tree, allow_nan=False).encode("utf-8"), "imported.json")
    errors = [i for i in loaded.issues if i.severity == "error"]
    assert not errors, errors[:3]
    assert all(math.isfinite(c) for o in tree["objects"] if o["class"] == "Point"
               for c in o["components"][0]["fields"]["coordinates"])
    OUTCOMES["valid"] += 1
    return "valid"


@pytest.fixture(scope="module")
def sandbox():
    with WarmSandbox() as warm:
        yield warm


@pytest.fixture(scope="module")
def folder():
    path = Path(tempfile.mkdtemp(prefix="sedris-import-fuzz-"))
    yield path
    shutil.rmtree(path, ignore_errors=True)


def write_case(folder: Path, name: str, data: bytes) -> Path:
    TRIED["stages"] += 1
    path = folder / f"case-{TRIED['stages']}{Path(name).suffix}"
    path.write_bytes(data)
    return path


def check_bytes_case(case, folder: Path, sandbox: WarmSandbox) -> str:
    TRIED["bytes"] += 1
    path = write_case(folder, *case)
    try:
        return check_stage(path, sandbox)
    finally:
        path.unlink()


def check_text_case(case, folder: Path, sandbox: WarmSandbox) -> str:
    TRIED["text"] += 1
    path = write_case(folder, *case)
    try:
        return check_stage(path, sandbox)
    finally:
        path.unlink()


def check_specs_case(case, folder: Path, sandbox: WarmSandbox) -> str:
    TRIED["specs"] += 1
    TRIED["stages"] += 1
    name, suffix, edits = case
    path = folder / f"case-{TRIED['stages']}{suffix}"
    apply_edits(_SEED_FOLDER / name, path, edits)
    try:
        return check_stage(path, sandbox)
    finally:
        path.unlink()


def _settings(examples: int):
    return settings(max_examples=max(1, int(examples * EXAMPLES)), deadline=None, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


@_settings(100)
@given(case=damaged_bytes())
def test_damaged_bytes(case, folder, sandbox):
    check_bytes_case(case, folder, sandbox)


@_settings(70)
@given(case=damaged_text())
def test_damaged_text(case, folder, sandbox):
    check_text_case(case, folder, sandbox)


@_settings(100)
@given(case=damaged_specs())
def test_damaged_specs(case, folder, sandbox):
    check_specs_case(case, folder, sandbox)


def test_the_fuzzing_reaches_both_outcomes():
    """Not only rejections: some damaged stages still import (and validate), and some are refused."""
    if EXAMPLES < 1:
        pytest.skip("too few examples to expect both outcomes")
    assert OUTCOMES["valid"] > 0, OUTCOMES
    assert sum(v for k, v in OUTCOMES.items() if k != "valid") > 0, OUTCOMES
