"""Import of hostile and damaged stages: whatever the file, one clean UsdImportError (exit 1, nothing written) or a
transmittal that validates.

The crash, limit and check cases go through :func:`import_stage`, so through a child process each (about half a
second of USD start-up): they are kept few. The value checks and the layouts read in-process through the same reader.
Big files are made at test time (``usd_attacks``), small on disk and huge to read.
"""
from __future__ import annotations

import dataclasses
import json
import math
import os
import signal
import subprocess
import sys
import time

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sedris_light.api import check_bytes
from sedris_light.errors import SedrisLightError
from sedris_light.usd import LightGroup, UsdImportError, read_stage, read_stage_groups
from sedris_light.usd.reader import DEFAULT_MAX_LIGHTS, StageReader
from sedris_light.usd.sandbox import (CPU_PER_LIGHT, DEFAULT_CPU_LIMIT, DEFAULT_MEMORY_LIMIT, MIN_MEMORY_LIMIT, format_size,
                                      import_stage, parse_size, read_stage_sandboxed)
from test_usd_helpers import GEOCENTRIC, LSR, omni_light, seed_example_1, seed_example_2, varied_lights
import usd_attacks as attacks

ELLIPSIS = "\u2026"


def assert_clean(error: SedrisLightError, path, *, lines: int = 1) -> str:
    """The product's words only: located on the file, no C++ names, no USD source paths, a bounded length."""
    text = error.located()
    assert text.startswith(str(path)), text
    assert len(text.splitlines()) <= lines, text
    for raw in ("pxrInternal", "/opt/USD", ".cpp", "Traceback", "Error in '", "Warning: in"):
        assert raw not in text, text
    assert all(len(line) <= 700 for line in text.splitlines()), text
    return text


# -- crashes and limits: each one child ------------------------------------------------------------------------------

def test_a_crate_that_crashes_usd_is_one_clean_error(tmp_path):
    """This kills a process that reads it with SIGSEGV (USD's crate reader recurses once per level)."""
    path = attacks.deep_dictionaries_usdc(tmp_path / "deep.usdc")
    with pytest.raises(UsdImportError) as caught:
        import_stage(path)
    text = assert_clean(caught.value, path)
    assert text.startswith(f"{path}: the stage could not be read: USD crashed on it (SIGSEGV)"), text
    assert "nests too deeply" in text


@pytest.mark.parametrize("make, line", [(attacks.deep_prims_usda, 212), (attacks.deep_dictionaries_usda, 103)],
                         ids=["prims-70000", "dicts-15000"])
def test_text_that_would_crash_usd_is_refused_before_it_parses(tmp_path, make, line):
    """These killed the reading process with SIGSEGV (USD's text parser recurses once per level); the guard in
    front of the parser refuses them first, at the line where the nesting passes the limit."""
    path = make(tmp_path / "deep.usda")
    with pytest.raises(UsdImportError) as caught:
        import_stage(path)
    text = assert_clean(caught.value, path)
    assert text == f"{path}: the stage could not be read: line {line} nests brackets more than 100 levels deep, " \
                   "more than USD's text parser can take", text


def test_nesting_too_deep_for_usds_text_parser_is_refused_before_it_parses(tmp_path):
    """Regression: 40 kB of 20,000 nested parentheses in one value ran USD's parser for 29 s up to 3.2 GB, stopped
    only by the 4 GiB limit. Refused by a scan of the text first: within seconds, at USD's smallest address space
    (so the parser cannot have run), with the line."""
    import time
    path = attacks.deep_parentheses_usda(tmp_path / "parens.usda")
    assert path.stat().st_size < 45_000
    started = time.monotonic()
    with pytest.raises(UsdImportError) as caught:
        import_stage(path, memory_limit=MIN_MEMORY_LIMIT, cpu_limit=20)
    assert time.monotonic() - started < 10
    text = assert_clean(caught.value, path)
    assert text == f"{path}: the stage could not be read: line 13 nests brackets more than 100 levels deep, more " \
                   "than USD's text parser can take", text


def test_the_text_guard_counts_only_brackets_that_nest(tmp_path):
    """Brackets in strings, asset paths and comments do not nest: a stage whose ids are all brackets imports."""
    from sedris_light.usd.text_guard import too_deep
    head = b'#usda 1.0\n( doc = """((((\n))""" )\n'
    assert too_deep(head + b'string a = "' + b"(" * 500 + b'"\n' + b"# " + b"{" * 500 + b"\n@" + b"[" * 500 +
                    b"@\n", limit=100) is None
    assert too_deep(head + b"(" * 100, limit=100) is None
    assert too_deep(head + b"\n" + b"(" * 101, limit=100) == 5
    stage = attacks.seed_stage(tmp_path / "brackets.usda", lights=[seed_example_1(id="(" * 300)])
    assert import_stage(stage)["objects"][0]["id"] == "(" * 300


def test_a_tiny_stage_that_makes_usd_allocate_24_gb_is_one_clean_error(tmp_path):
    path = attacks.allocation_bomb_usdc(tmp_path / "bomb.usdc")
    assert path.stat().st_size < 4096
    with pytest.raises(UsdImportError) as caught:
        import_stage(path)
    text = assert_clean(caught.value, path)
    assert text.startswith(f"{path}: the stage could not be read: the file is damaged"), text


def test_a_stage_over_the_cpu_limit_is_stopped(tmp_path):
    path = attacks.many_lights_usda(tmp_path / "many.usda", chunks=100)  # 100,000 lights: seconds of CPU
    with pytest.raises(UsdImportError) as caught:
        import_stage(path, cpu_limit=1)
    text = assert_clean(caught.value, path)
    assert text == f"{path}: the stage could not be read: it needs more CPU time than the limit of 1 s (raise " \
                   "it with --cpu-limit)"


def test_lights_are_counted_against_the_cap_before_anything_is_composed(tmp_path):
    """300,000 lights in 170 kB (chunks inheriting a class prim of 1,000 lights): refused by their composed names,
    before USD composes them (which alone takes GBs and minutes) and before anything is built."""
    path = attacks.many_lights_usda(tmp_path / "many.usda", chunks=300)
    assert path.stat().st_size < 200_000
    # The default cap is a time guard far above this (a tiled stage is read tile by tile); a cap below the count
    # shows that the count comes first.
    assert DEFAULT_MAX_LIGHTS >= 1_000_000
    with pytest.raises(UsdImportError) as caught:
        import_stage(path, max_lights=200_000)
    assert assert_clean(caught.value, path) == \
        f"{path}: the stage holds more than 200,000 lights, the limit (raise it with --max-lights)"
    assert caught.value.code == "limit-exceeded"
    with pytest.raises(UsdImportError, match="more than 1,000 lights"):
        StageReader(path, max_lights=1000)


def test_a_small_stage_that_needs_gigabytes_stops_at_the_memory_limit(tmp_path):
    """100,000 lights in 100 kB, each inheriting an id of 4,000 characters: GBs of ids (and their renamings) once
    read. Below the cap on lights, so the memory limit is what stops it: a MemoryError in the child, reported."""
    path = attacks.many_lights_usda(tmp_path / "ids.usda", chunks=100, shared_id="x" * 4000)
    assert path.stat().st_size < 120_000
    with pytest.raises(UsdImportError) as caught:
        import_stage(path, memory_limit=MIN_MEMORY_LIMIT)
    assert assert_clean(caught.value, path) == f"{path}: the stage could not be read: it needs more memory than " \
        f"the limit of {format_size(MIN_MEMORY_LIMIT)} (raise it with --memory-limit)"


def test_thousands_of_usd_warnings_become_a_count_and_the_first_few(tmp_path):
    path = attacks.warning_flood_usda(tmp_path / "flood.usda", count=3000)
    with pytest.raises(UsdImportError) as caught:
        import_stage(path)
    text = assert_clean(caught.value, path)
    assert text.startswith(f"{path}: the stage holds no sedris-light group under /World (USD reported 3,000 "
                           "problems, the first: \u201cIn </World/p"), text
    assert "Unresolved reference prim path </Missing" in text and "@anon:" not in text
    assert len(text) < 500


def test_the_command_line_exits_1_and_writes_nothing(tmp_path, cli):
    stage = attacks.deep_dictionaries_usdc(tmp_path / "deep.usdc")
    out = tmp_path / "back.json"
    code, stdout, stderr = cli("import", stage, "-o", out)
    assert code == 1 and stdout == ""
    assert stderr.startswith(f"error: {stage}: the stage could not be read: USD crashed on it") and \
        len(stderr.splitlines()) == 1, stderr
    assert not out.exists()


def test_command_line_limits(tmp_path, cli):
    stage = attacks.seed_stage(tmp_path / "seed.usda")
    out = tmp_path / "back.json"
    code, _, stderr = cli("import", stage, "-o", out, "--max-lights", "2")
    assert code == 1 and "more than 2 lights" in stderr and not out.exists()
    for option, value in (("--memory-limit", "1G"), ("--memory-limit", "lots"), ("--cpu-limit", "0"),
                          ("--max-lights", "0")):
        code, _, stderr = cli("import", stage, "-o", out, option, value)
        assert code == 2 and option in stderr, stderr
    code, _, stderr = cli("import", stage, "-o", out, "--memory-limit", "2GiB", "--cpu-limit", "30",
                          "--max-lights", "3")
    assert code == 0, stderr
    assert check_bytes(out.read_bytes(), str(out)).ok


def test_sizes_and_defaults(cli):
    code, out, _ = cli("import", "--help")
    help_text = " ".join(out.split())
    assert code == 0 and f"(default {DEFAULT_MAX_LIGHTS:,})" in help_text
    assert f"(default {format_size(DEFAULT_MEMORY_LIMIT)})" in help_text and f"(default {DEFAULT_CPU_LIMIT:g} s and {CPU_PER_LIGHT * 1e3:g} ms for each light" in help_text
    assert [parse_size(t) for t in ("4G", "4GiB", "4 gb", "512M", "1.5G", "123")] == \
        [4 << 30, 4 << 30, 4 << 30, 512 << 20, 3 << 29, 123]
    with pytest.raises(ValueError):
        parse_size("4 parsecs")
    assert DEFAULT_MEMORY_LIMIT >= 2 * MIN_MEMORY_LIMIT and DEFAULT_CPU_LIMIT >= 60
    with pytest.raises(ValueError):
        import_stage("x.usda", memory_limit=MIN_MEMORY_LIMIT - 1)


# -- values: every one type-checked, located on the stage --------------------------------------------------------------

def test_every_bad_value_is_a_located_issue(tmp_path):
    path, expected = attacks.faulty_stage(tmp_path / "faulty.usda")
    with pytest.raises(UsdImportError) as caught:
        read_stage(path)
    found = [(i.code, i.pointer) for i in caught.value.issues]
    assert sorted(found) == sorted(expected)
    # The sound last light is not reported; every message names the attribute and quotes at most a little.
    text = caught.value.located()
    assert len(text.splitlines()) == len(expected)
    lines = {line.split()[1]: line for line in text.splitlines()}
    for code, pointer in expected:
        line = lines[pointer]
        assert line.startswith(f"{path} {pointer} — error: {pointer.split('.', 1)[1]} ") and line.endswith(
            f"[{code}]"), line
        assert len(line) < 300, line
    assert "x" * 100 not in text


def test_the_command_line_reports_bad_values_and_writes_nothing(tmp_path, cli):
    path, expected = attacks.faulty_stage(tmp_path / "faulty.usdc")
    out = tmp_path / "back.xml"
    code, _, stderr = cli("import", path, "-o", out)
    assert code == 1 and not out.exists()
    lines = stderr.splitlines()
    assert len(lines) == len(expected), stderr
    assert all(line.startswith(f"error: {path} /World/t/Lights_0000/L") or line.startswith(f"{path} /World/t/")
               for line in lines), stderr
    assert {pointer for _, pointer in expected} == {line.split(" — ")[0].split()[-1] for line in lines}


def test_a_group_with_a_bad_srf_or_name(tmp_path):
    from pxr import Sdf
    path = attacks.seed_stage(tmp_path / "group.usda")
    layer = Sdf.Layer.FindOrOpen(str(path))
    attacks.retype(layer, "/World/t", "sedris:transmittal:srf", Sdf.ValueTypeNames.Token, "MARS_3D")
    attacks.retype(layer, "/World/t", "sedris:transmittal:name", Sdf.ValueTypeNames.String, "a\x1bb")
    layer.Save()
    with pytest.raises(UsdImportError) as caught:
        read_stage(path)
    assert sorted((i.code, i.pointer) for i in caught.value.issues) == [
        ("character-invalid", "/World/t.sedris:transmittal:name"), ("srf-invalid", "/World/t.sedris:transmittal:srf")]


def test_what_the_checker_finds_in_the_tree_is_located_on_the_stage(tmp_path):
    """Values of the right type that no light may have (an unknown display type, a vector that is not unit, a colour
    out of range in the generated palette) are found by the checker of every input, then named by prim and
    attribute; nothing is returned."""
    from pxr import Gf, Sdf
    T = Sdf.ValueTypeNames
    path = attacks.seed_stage(tmp_path / "range.usda", [seed_example_1(id=f"L{i}") for i in range(6)])
    layer = Sdf.Layer.FindOrOpen(str(path))
    light = "/World/t/Lights_0000/L{}".format
    attacks.retype(layer, light(0), "sedris:lrp:displayType", T.Token, "SE_PTLTDISPTYP_BOGUS")
    attacks.retype(layer, light(1), "sedris:lobe:lightDirection", T.Vector3d, Gf.Vec3d(2, 0, 0))
    attacks.retype(layer, light(2), "sedris:primary:colour", T.Color3d, Gf.Vec3d(2, 0, 0))  # full intensity 0.9
    attacks.retype(layer, light(3), "sedris:lrp:lightDiameter", T.Double, -1.0)
    attacks.retype(layer, light(4), "sedris:secondary:colour", T.Color3d, Gf.Vec3d(-1, 0, 0))  # inline: 1.0
    layer.Save()
    with pytest.raises(UsdImportError) as caught:
        import_stage(path)
    found = {(i.code, i.pointer) for i in caught.value.issues}
    assert found >= {("field-enum", f"{light(0)}.sedris:lrp:displayType"),
                     ("vector-not-unit", f"{light(1)}.sedris:lobe:lightDirection"),
                     ("field-range", f"{light(2)}.sedris:primary:colour"),
                     ("field-range", f"{light(3)}.sedris:lrp:lightDiameter"),
                     ("field-range", f"{light(4)}.sedris:secondary:colour")}, found
    assert all(i.pointer.startswith(light("")) for i in caught.value.issues), found
    assert not any(p.startswith(light(5)) for _, p in found)


def test_arcs_to_other_files_are_refused(tmp_path):
    from pxr import Sdf
    secret = tmp_path / "other.usda"
    secret.write_text("#usda 1.0\ndef Xform \"X\" {}\n")
    for arc in ("reference", "sublayer", "payload"):
        path = attacks.seed_stage(tmp_path / f"{arc}.usda")
        layer = Sdf.Layer.FindOrOpen(str(path))
        if arc == "sublayer":
            layer.subLayerPaths.append(str(secret))
        else:
            prim = layer.GetPrimAtPath("/World/t/Lights_0000/a")
            items = (prim.referenceList if arc == "reference" else prim.payloadList)
            items.Prepend(Sdf.Reference(str(secret), "/X") if arc == "reference" else Sdf.Payload(str(secret), "/X"))
        layer.Save()
        with pytest.raises(UsdImportError, match="refers to other files .*other.usda.*self-contained"):
            read_stage(path)


def test_value_clips_are_refused(tmp_path):
    from pxr import Sdf, Usd
    other = tmp_path / "values.usda"
    other.write_text("#usda 1.0\ndef Xform \"X\" {}\n")
    path = attacks.seed_stage(tmp_path / "clips.usda")
    stage = Usd.Stage.Open(str(path))
    clips = Usd.ClipsAPI(stage.GetPrimAtPath("/World/t"))
    clips.SetClipAssetPaths([Sdf.AssetPath(str(other))])  # opened when a value is asked for
    clips.SetClipPrimPath("/X")
    clips.SetClipActive([(0.0, 0)])
    stage.Save()
    with pytest.raises(UsdImportError, match="/World/t has value clips"):
        read_stage(path)


# -- ids that collide across groups -----------------------------------------------------------------------------------

def test_colliding_ids_become_unique_ids_that_validate(tmp_path):
    long_id = "y" * 4096
    groups = [LightGroup("a", LSR, [seed_example_1(id="L"), seed_example_2(id="L#2"), omni_light(id="L"),
                                    omni_light(id=long_id)]),
              LightGroup("b", LSR, [seed_example_1(id="L"), omni_light(id=long_id),
                                    seed_example_2(id="sedris_light_palette")])]
    path = attacks.seed_stage(tmp_path / "ids.usda", groups=groups)
    tree = read_stage(path)
    ids = [o["id"] for o in tree["objects"]]
    assert ids == ["L", "L#2", "L#3", long_id, "L#4", long_id[:4094] + "#2", "sedris_light_palette",
                   "sedris_light_palette_2"]
    loaded = check_bytes(json.dumps(tree).encode(), "ids.json")
    assert loaded.ok and len(loaded.lights) == 7, [i.message for i in loaded.issues]
    # One transmittal per group keeps each group's own ids (unique within it).
    assert [o["id"] for o in read_stage_groups(path)[1]["objects"]] == ["L", long_id, "sedris_light_palette",
                                                                        "sedris_light_palette_2"]


# -- layouts: values read composed -----------------------------------------------------------------------------------

@pytest.mark.parametrize("srf", [LSR, GEOCENTRIC])
def test_the_compact_layout_reads_as_the_flat_one(tmp_path, srf):
    # Lights that share all but their placement and id (one class each), and lights that share nothing.
    makers = (seed_example_1, seed_example_2, omni_light)
    lights = [makers[i % 3](id=f"s{i}", position=(i * 10.0, -i * 3.0, 0.5 * i)) for i in range(45)]
    lights += varied_lights(18, srf=srf)
    if srf == GEOCENTRIC:
        lights = [dataclasses.replace(l, position=(l.position[0] + 6.4e6, l.position[1], l.position[2]))
                  for l in lights]
    flat = attacks.seed_stage(tmp_path / "flat.usdc", groups=[LightGroup("g1", srf, lights[:30]),
                                                               LightGroup("g2", srf, lights[30:])])
    compact = attacks.compact_copy(flat, tmp_path / "compact.usda")
    text = compact.read_text()
    assert 'class "SedrisLightClasses"' in text and "inherits = </SedrisLightClasses/Shared_" in text
    assert text.count("sedris:lrp:candelaValue") < len(lights) / 2  # shared values moved to the classes
    flat_tree = read_stage(flat)
    assert len(flat_tree["objects"]) > len(lights)
    assert read_stage(compact) == flat_tree


def test_import_stage_reads_both_layouts_and_returns_what_validates(tmp_path):
    flat = attacks.seed_stage(tmp_path / "flat.usda", varied_lights(40) + [seed_example_1(id="s")])
    compact = attacks.compact_copy(flat, tmp_path / "compact.usdc")
    imported = read_stage_sandboxed(compact)
    assert imported.tree == read_stage(flat) and imported.light_count == 41
    assert check_bytes(json.dumps(imported.tree).encode(), "back.json").ok


def test_a_hand_made_compact_stage(tmp_path):
    """A class prim under a root prim outside /World holds the shared values; lights inherit it."""
    path = attacks.many_lights_usda(tmp_path / "compact.usda", chunks=2, per_chunk=3)
    tree = read_stage(path)
    points = [o for o in tree["objects"] if o["class"] == "Point"]
    assert [p["id"] for p in points] == ["L0", "L1", "L2", "L0#2", "L1#2", "L2#2"]
    the_light = dataclasses.replace(seed_example_1(id="L0"), secondary=None)  # what the class prim holds
    (expected,) = [o for o in read_stage(attacks.seed_stage(tmp_path / "one.usda", [the_light]))["objects"]
                   if o["class"] == "Point"]
    assert all(p["components"] == expected["components"] for p in points)
    assert StageReader(path).light_count == 6


def test_a_stage_with_very_many_bad_values_lists_the_first_and_counts_the_rest(tmp_path):
    from pxr import Sdf
    path = attacks.seed_stage(tmp_path / "many-bad.usdc", [seed_example_1(id=f"L{i}") for i in range(30)])
    layer = Sdf.Layer.FindOrOpen(str(path))
    for i in range(30):
        attacks.retype(layer, f"/World/t/Lights_0000/L{i}", "sedris:lobe:verticalWidth", Sdf.ValueTypeNames.Double,
                       float("nan"))
    layer.Save()
    with pytest.raises(UsdImportError) as caught:
        read_stage(path)
    lines = caught.value.located().splitlines()
    assert len(lines) == 21 and lines[-1] == f"{path} — and 10 more errors", lines[-2:]
    assert caught.value.issue_count == 30


def _readers_of(path) -> list[int]:
    """The processes whose command line names ``path``: the stage readers still reading it."""
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/cmdline", "rb") as fh:
                    if str(path).encode() in fh.read():
                        found.append(int(entry))
            except OSError:
                pass
    return found


@pytest.mark.parametrize("how", [signal.SIGINT, signal.SIGTERM, signal.SIGKILL], ids=["ctrl-c", "term", "kill"])
def test_stopping_the_command_stops_its_reader(tmp_path, how):
    """Ctrl-C and SIGTERM: the command kills its child and exits as interrupted; kill -9 (no clean-up possible):
    the child dies with its parent (PR_SET_PDEATHSIG) instead of reading on."""
    stage = attacks.many_lights_usda(tmp_path / "slow.usda", chunks=150)  # 150,000 lights: many seconds to read
    out = tmp_path / "back.json"
    process = subprocess.Popen([sys.executable, "-m", "sedris_light_cli.main", "import", str(stage), "-o", str(out)],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not [pid for pid in _readers_of(stage) if pid != process.pid]:  # the reader has started
        assert process.poll() is None and time.monotonic() < deadline, process.communicate()
        time.sleep(0.05)
    time.sleep(0.5)
    process.send_signal(how)
    _, stderr = process.communicate(timeout=60)
    if how == signal.SIGKILL:
        assert process.returncode == -signal.SIGKILL
    else:
        assert process.returncode == 128 + how and "Traceback" not in stderr, stderr
    while _readers_of(stage):
        assert time.monotonic() < deadline, "the stage reader outlived the command"
        time.sleep(0.05)
    assert not out.exists()


@settings(max_examples=200, deadline=None)
@given(st.binary(max_size=60).map(lambda b: b.replace(b"\x00", b"\n")), st.integers(min_value=1, max_value=7))
def test_the_childs_status_line_is_found_from_the_end_whatever_its_length(data, piece):
    """The status line (which lists every light's prim: tens of megabytes for a million lights) is read backwards
    a piece at a time: the same line and place as a search of the whole output."""
    import io
    from sedris_light.usd import sandbox
    saved = sandbox._PIECE
    sandbox._PIECE = piece
    try:
        got = sandbox._last_line(io.BytesIO(data), len(data))
    finally:
        sandbox._PIECE = saved
    stripped = data.rstrip(b"\n")
    newline = stripped.rfind(b"\n")
    assert got == ((newline + 1, stripped[newline + 1:]) if newline >= 0 else (-1, b""))


_COUNTING_CPU = """
import resource, sys
from sedris_light.usd.reader import StageReader
StageReader(sys.argv[1], max_lights=10**7)
usage = resource.getrusage(resource.RUSAGE_SELF)
print(usage.ru_utime + usage.ru_stime)
"""


def test_the_default_cpu_limit_grows_with_the_lights_counted(tmp_path, monkeypatch):
    """The default CPU limit is a time guard: 120 s before the lights are counted, then 1 ms more a light; the
    allowance is what lets a stage through that a fixed limit of the same base stops."""
    from sedris_light.usd import sandbox
    # The base sits between what the sandbox spends up to the count (Python, USD, the stage opened and its lights
    # counted: measured here, in a process of the same work, since the host's speed moves by half within an hour)
    # and the whole import, about three times that for these 40,000 lights.
    path = attacks.many_lights_usda(tmp_path / "many.usda", chunks=40)
    counting = float(subprocess.run([sys.executable, "-c", _COUNTING_CPU, str(path)], capture_output=True,
                                    text=True, check=True).stdout)
    base = math.ceil(counting * 1.5)
    monkeypatch.setattr(sandbox, "DEFAULT_CPU_LIMIT", float(base))
    monkeypatch.setattr(sandbox, "CPU_PER_LIGHT", 5e-3)                  # 200 s more, once counted
    assert len(import_stage(path)["objects"]) >= 40_000
    with pytest.raises(UsdImportError, match=f"more CPU time than the limit of {base} s"):
        import_stage(path, cpu_limit=base)
