"""Conversion benchmark: sedris-light's USD writer against a bare Sdf script (SPEC 7, issue 6).

    python benchmarks/usd_bench.py            # 100,000 lights
    python benchmarks/usd_bench.py --quick    # 10,000 lights
    python benchmarks/usd_bench.py --lights N --repeat R

From another script: ``measure(count, repeat)`` returns the same figures as a dict.

Prints ``name: value`` lines, among them ``convert_sdf_time_ratio`` and ``convert_sdf_memory_ratio`` (bars: <= 1.5).

Each side runs in a fresh Python process, so neither inherits the other's heap:

- ``library``: builds the model (a list of :class:`sedris_light.lights.Light`) and then times
  :func:`sedris_light.usd.write_stage` from that model to the saved ``.usdc`` (atomic write included);
- ``bare``: builds plain data (per light its prim name and a list of ``(attribute, type, variability, custom,
  value)`` with every value already computed, tuples and floats) and then times the plainest Sdf script that writes
  the same prims, attribute names, types and values: ``Sdf.PrimSpec``, ``Sdf.AttributeSpec(...).default = value``,
  ``layer.Export``.

Memory is the process's peak RSS (``ru_maxrss``) above its RSS right after its imports, so it counts each side's
input data, its layer, and the save. The two sides run alternately, ``--repeat`` times each (3 by default), and
each side's best time and smallest peak are kept: the machine is shared, and other load only ever adds (the
process CPU-time ratio and every run's time are printed too, to show that noise). Before
measuring, both sides write the same 300 lights to ``.usda`` and the
texts are compared, so the two really write the same scene.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import random
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
LSR = "LOCAL_SPACE_RECTANGULAR_3D"
GROUP_NAME = "benchmark"
SOURCES = ["benchmark.json"]
VERSION = "bench"


# -- the scene ------------------------------------------------------------------------------------------------------

def raw_lights(count: int, seed: int = 2024):
    """Deterministic raw parameters of ``count`` lights: runway-like, 3 in 4 directional, every other with a secondary.

    Plain tuples, shared by both sides: the library makes Light records of them, the bare script plain values.
    """
    rng = random.Random(seed)
    for i in range(count):
        position = (rng.uniform(-4000, 4000), rng.uniform(-30, 30), rng.uniform(0, 5))
        directional = i % 4 != 3
        heading = rng.uniform(0, 2 * math.pi)
        direction = (math.cos(heading), math.sin(heading), 0.05)
        n = math.hypot(*direction)
        direction = (direction[0] / n, direction[1] / n, direction[2] / n)
        yield {
            "id": f"runway-{i:06d}",
            "position": position,
            "directional": directional,
            "widths": (rng.uniform(0.1, 1.2), rng.uniform(0.05, 0.6)),
            "direction": direction,
            "vertical_axis": (0.0, 0.0, 1.0),
            "use_full": i % 3 == 0,
            "minimum": 0.1 if i % 5 == 0 else 0.0,
            "invisible_behind": i % 2 == 0,
            "primary": ((1.0, rng.uniform(0.8, 1.0), rng.uniform(0.5, 1.0)), 0.9 if i % 2 else 1.0),
            "secondary": ((1.0, 0.0, 0.0), 1.0) if i % 2 == 0 else None,
            "candela": rng.uniform(100, 20000),
        }


def build_model(count: int):
    from sedris_light.lights import Light, LightColour, Lobe
    lights = []
    for raw in raw_lights(count):
        lobe = Lobe(raw["widths"][0], raw["widths"][1], raw["direction"], raw["vertical_axis"]) \
            if raw["directional"] else None
        secondary = LightColour(*raw["secondary"]) if raw["secondary"] else None
        lights.append(Light(id=raw["id"], pointer="/objects/0", position=raw["position"],
                            directional_class="Pyramid_Directional_Light" if lobe else "Light_Rendering_Properties",
                            lobe=lobe, use_full_intensity=raw["use_full"] if lobe else False,
                            minimum_colour_intensity=raw["minimum"] if lobe else 0.0,
                            invisible_behind=raw["invisible_behind"] if lobe else False,
                            primary=LightColour(*raw["primary"]), secondary=secondary,
                            candela_value=raw["candela"]))
    return lights


def build_plain(count: int):
    """Per light: (chunk index, name, directional, [(attribute, type key, uniform, custom, value), ...]).

    Every value is final (quaternion, cone angle, softness), computed here, before the clock starts; the same
    formulas as the library's (its pure-math module), so the two sides write the same numbers.
    """
    from sedris_light.usd import placement
    plain = []
    for index, raw in enumerate(raw_lights(count)):
        directional = raw["directional"]
        rgb, full = raw["primary"]
        attributes = [
            ("inputs:color", "Color3f", False, False, rgb),
            ("inputs:intensity", "Float", False, False, full),
            ("inputs:radius", "Float", False, False, 0.0),
            ("treatAsPoint", "Bool", False, False, True),
            ("xformOp:translate", "Double3", False, False, raw["position"]),
            ("xformOp:orient", "Quatd", False, False,
             placement.orientation_quaternion(raw["direction"], raw["vertical_axis"]) if directional
             else placement.IDENTITY_QUATERNION),
            ("xformOpOrder", "TokenArray", True, False, ("xformOp:translate", "xformOp:orient")),
            ("sedris:class", "Token", False, True,
             "Pyramid_Directional_Light" if directional else "Light_Rendering_Properties"),
            ("sedris:sourceId", "String", False, True, raw["id"]),
        ]
        if directional:
            use_full, minimum = raw["use_full"], raw["minimum"]
            attributes += [
                ("inputs:shaping:cone:angle", "Float", False, False, placement.cone_angle_degrees(*raw["widths"])),
                ("inputs:shaping:cone:softness", "Float", False, False,
                 placement.cone_softness(use_full, minimum, full)),
                ("sedris:lobe:horizontalWidth", "Double", False, True, raw["widths"][0]),
                ("sedris:lobe:verticalWidth", "Double", False, True, raw["widths"][1]),
                ("sedris:lobe:lightDirection", "Vector3d", False, True, raw["direction"]),
                ("sedris:lobe:verticalAxis", "Vector3d", False, True, raw["vertical_axis"]),
                ("sedris:pyramid:useFullIntensity", "Bool", False, True, use_full),
                ("sedris:pyramid:minimumColourIntensity", "Double", False, True, minimum),
                ("sedris:pyramid:invisibleBehind", "Bool", False, True, raw["invisible_behind"]),
            ]
        attributes += [
            ("sedris:primary:colour", "Color3d", False, True, rgb),
            ("sedris:primary:fullIntensity", "Double", False, True, full),
        ]
        if raw["secondary"]:
            attributes += [
                ("sedris:secondary:colour", "Color3d", False, True, raw["secondary"][0]),
                ("sedris:secondary:fullIntensity", "Double", False, True, raw["secondary"][1]),
            ]
        attributes += [
            ("sedris:lrp:displayType", "Token", False, True, "SE_PTLTDISPTYP_RASTER"),
            ("sedris:lrp:candelaValue", "Double", False, True, raw["candela"]),
            ("sedris:lrp:lightDiameter", "Double", False, True, 0.0),
            ("sedris:lrp:lightExtinguishingRange", "Double", False, True, 0.0),
            ("sedris:lrp:randomAreaLight", "Bool", False, True, False),
            ("sedris:lrp:activeLightValue", "Bool", False, True, False),
        ]
        plain.append((index // 1000, raw["id"].replace("-", "_"), directional, attributes))
    return plain


# -- the two writers ------------------------------------------------------------------------------------------------

def write_library(model, path: Path) -> None:
    from sedris_light.usd import LightGroup, write_stage
    write_stage([LightGroup(GROUP_NAME, LSR, model)], path, sources=SOURCES, version=VERSION)


def write_bare(plain, path: Path) -> None:
    from pxr import Gf, Sdf, Vt
    types = Sdf.ValueTypeNames
    layer = Sdf.Layer.CreateAnonymous(path.suffix)
    layer.defaultPrim = "World"
    layer.pseudoRoot.SetInfo("upAxis", "Z")
    layer.pseudoRoot.SetInfo("metersPerUnit", 1.0)
    layer.customLayerData = {"sedris_light": {"format": "sedris-light/1", "sources": Vt.StringArray(SOURCES),
                                              "version": VERSION, "srf": LSR}}
    world = Sdf.PrimSpec(layer, "World", Sdf.SpecifierDef, "Xform")
    group = Sdf.PrimSpec(world, GROUP_NAME, Sdf.SpecifierDef, "Xform")
    group.SetInfo("apiSchemas", Sdf.TokenListOp.Create(prependedItems=["SedrisTransmittalAPI"]))
    Sdf.AttributeSpec(group, "sedris:transmittal:name", types.String, Sdf.VariabilityVarying, True).default = \
        GROUP_NAME
    Sdf.AttributeSpec(group, "sedris:transmittal:srf", types.Token, Sdf.VariabilityVarying, True).default = LSR
    chunk_count = -(-len(plain) // 1000)
    width = max(4, len(str(chunk_count - 1)))
    chunks = {}
    for chunk_index, name, directional, attributes in plain:
        chunk = chunks.get(chunk_index)
        if chunk is None:
            chunk = chunks[chunk_index] = Sdf.PrimSpec(group, f"Lights_{chunk_index:0{width}d}", Sdf.SpecifierDef,
                                                       "Xform")
        prim = Sdf.PrimSpec(chunk, name, Sdf.SpecifierDef, "SphereLight")
        prim.SetInfo("apiSchemas", Sdf.TokenListOp.Create(
            prependedItems=["ShapingAPI", "SedrisLightAPI"] if directional else ["SedrisLightAPI"]))
        for attribute, type_key, uniform, custom, value in attributes:
            if type_key == "Quatd":
                value = Gf.Quatd(*value)
            elif type_key == "TokenArray":
                value = Vt.TokenArray(value)
            Sdf.AttributeSpec(prim, attribute, getattr(types, type_key),
                              Sdf.VariabilityUniform if uniform else Sdf.VariabilityVarying, custom).default = value
    layer.Export(str(path))


# -- measurement ----------------------------------------------------------------------------------------------------

def _rss_bytes() -> int:
    with open("/proc/self/statm") as fh:
        return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def worker(side: str, count: int, out: Path) -> dict:
    """Run one side in this (fresh) process; return seconds and peak bytes above the post-import RSS."""
    import pxr.Sdf  # noqa: F401  (the imports both sides need, before the baseline)
    import pxr.Gf  # noqa: F401
    import sedris_light.usd  # noqa: F401
    import sedris_light.usd.placement  # noqa: F401
    baseline = _rss_bytes()
    data = build_model(count) if side == "library" else build_plain(count)
    start, start_cpu = time.perf_counter(), time.process_time()
    (write_library if side == "library" else write_bare)(data, out)
    seconds, cpu_seconds = time.perf_counter() - start, time.process_time() - start_cpu
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024  # kilobytes on Linux
    return {"seconds": seconds, "cpu_seconds": cpu_seconds, "peak_bytes": peak - baseline,
            "file_bytes": out.stat().st_size}


def _run_worker(side: str, count: int, out: Path) -> dict:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(REPO)] + ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else []))
    result = subprocess.run([sys.executable, __file__, "--worker", side, "--lights", str(count), "--out", str(out)],
                            env=env, capture_output=True, text=True, check=True)
    return json.loads(result.stdout.strip().splitlines()[-1])


def check_same_scene(folder: Path, count: int = 300) -> None:
    """Both sides write the same .usda text for a small scene (else the comparison would be meaningless)."""
    library, bare = folder / "check_library.usda", folder / "check_bare.usda"
    write_library(build_model(count), library)
    write_bare(build_plain(count), bare)
    if library.read_text() != bare.read_text():
        raise SystemExit("usd_bench: the library and the bare script do not write the same scene")


def measure(count: int, repeat: int = 3) -> dict[str, float]:
    """Every figure of this benchmark for ``count`` lights, as ``{name: value}`` (for benchmarks/run.py too)."""
    if str(REPO) not in sys.path:
        sys.path.insert(0, str(REPO))
    with tempfile.TemporaryDirectory(prefix="usd_bench_") as tmp:
        folder = Path(tmp)
        check_same_scene(folder)
        runs = {"library": [], "bare": []}
        for _ in range(max(1, repeat)):
            for side in ("library", "bare"):
                out = folder / f"{side}.usdc"
                runs[side].append(_run_worker(side, count, out))
                out.unlink()
    library_seconds = min(r["seconds"] for r in runs["library"])
    bare_seconds = min(r["seconds"] for r in runs["bare"])
    library_cpu = min(r["cpu_seconds"] for r in runs["library"])
    bare_cpu = min(r["cpu_seconds"] for r in runs["bare"])
    library_peak = min(r["peak_bytes"] for r in runs["library"])
    bare_peak = min(r["peak_bytes"] for r in runs["bare"])
    return {
        "convert_lights": count,
        "convert_library_seconds": round(library_seconds, 3),
        "convert_bare_sdf_seconds": round(bare_seconds, 3),
        "convert_library_peak_mb": round(library_peak / 1e6, 1),
        "convert_bare_sdf_peak_mb": round(bare_peak / 1e6, 1),
        "convert_usdc_mb": round(runs["library"][0]["file_bytes"] / 1e6, 1),
        "convert_sdf_time_ratio": round(library_seconds / bare_seconds, 3),
        "convert_sdf_memory_ratio": round(library_peak / bare_peak, 3),
        # Process CPU time: less sensitive than wall time to other load on a shared machine (information only).
        "convert_sdf_cpu_time_ratio": round(library_cpu / bare_cpu, 3),
        "convert_library_runs_seconds": " ".join(f"{r['seconds']:.2f}" for r in runs["library"]),
        "convert_bare_sdf_runs_seconds": " ".join(f"{r['seconds']:.2f}" for r in runs["bare"]),
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lights", type=int, default=None)
    parser.add_argument("--quick", action="store_true", help="10,000 lights instead of 100,000")
    parser.add_argument("--repeat", type=int, default=3, help="runs of each side (best kept)")
    parser.add_argument("--worker", choices=["library", "bare"], help=argparse.SUPPRESS)
    parser.add_argument("--out", type=Path, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    count = args.lights or (10_000 if args.quick else 100_000)
    if args.worker:
        print(json.dumps(worker(args.worker, count, args.out)))
        return 0
    for name, value in measure(count, args.repeat).items():
        print(f"{name}: {value}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
