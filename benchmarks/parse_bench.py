"""Reading and validating a large transmittal (docs/PERFORMANCE.md: the parse_* figures), as ratios measured in one run.

    python benchmarks/parse_bench.py [--lights 100000] [--quick] [--repeat 5]

Writes one transmittal of ``--lights`` lights (10,000 with --quick) in both encodings, with the same content,
and prints ``name: value`` lines, among them:

* parse_json_ratio: reading and validating the JSON file into the model (``sedris_light.api.check_bytes`` of the
  file's bytes: decode, parse, every field and rule checked, the model built) over the standard library's
  ``json.loads`` of the same bytes alone, called as a program calls it (the interpreter's collector on, its
  default thresholds). Bar: <= 3.0.
* parse_json_ratio_paused_baseline: the same over ``json.loads`` with the cyclic collector paused around it, as the
  product pauses it around its own parse (no bar: json.loads at its very best; with the collector on, CPython
  rescans the growing heap again and again and json.loads of 100,000 lights takes three to four times as long).
* parse_xml_ratio: the same content read and validated from XML over reading it from JSON. Bar: <= 1.5.

The scene is the conversion benchmark's (``usd_bench.raw_lights``: 3 in 4 lights directional, every other with a
secondary colour), as a DRM tree: per light a Point with its Location_3D, a Light_Rendering_Properties (with a
Pyramid_Directional_Light, its Lobe_Data and two Reference_Vectors), the primary colour inline (Inline_Colour,
Primitive_Colour, Emissive_Colour in RGB) and the secondary as a Colour_Index into one palette
(Colour_Table_Group): about 11 objects a light. The files are written by the product's own writers
(``formats.json_format.write``, ``formats.xml_format.write``) and checked clean before anything is timed.

Every timing is the best of ``--repeat`` runs taken in alternation (json.loads, json.loads paused, JSON, XML, ...),
in one process, so that a noisy neighbour hits all alike; a full collection runs before each run (outside the
clock), so that every run starts from the same heap. A run's result is dropped after its clock stops.

Which baseline carries the bar: the issue calibrates it by "a generic recursive pydantic model over the same file
already takes about 4x"; measured here, ``Transmittal.model_validate(json.loads(data))`` takes 4.0x ``json.loads``
at 100,000 lights with the collector on for both, and 6.8x with it paused for both. So the bar's baseline is the
plain call, and the paused one is printed beside it.
"""
from __future__ import annotations

import argparse
import gc
import json
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path[:0] = [str(HERE.parent), str(HERE)]

import usd_bench  # noqa: E402  (the scene shared with the conversion benchmark)

PALETTE = "bench-palette"
_SECONDARY_RGB = {(1.0, 0.0, 0.0): 1}   # usd_bench's secondary colour is red: palette entry 1


def _obj(cls, fields=None, components=None, id=None, associations=None) -> dict:
    node: dict = {"class": cls}
    if id is not None:
        node["id"] = id
    if associations:
        node["associations"] = associations
    if fields:
        node["fields"] = fields
    if components:
        node["components"] = components
    return node


def _emissive(rgb) -> dict:
    return _obj("Primitive_Colour", components=[_obj("Emissive_Colour", {
        "colour_model": "SE_COLRMOD_RGB", "red": rgb[0], "green": rgb[1], "blue": rgb[2]})])


def transmittal_tree(count: int) -> dict:
    """The JSON-form tree of a transmittal of ``count`` lights (see the module)."""
    palette = _obj("Colour_Table_Group", {"primary_table_index": 1, "table_size": 2},
                   [_obj("Colour_Table", components=[_emissive((1.0, 0.0, 0.0)), _emissive((0.0, 1.0, 0.0))])],
                   id=PALETTE)
    objects = [palette]
    for raw in usd_bench.raw_lights(count):
        directional = None
        if raw["directional"]:
            directional = _obj("Pyramid_Directional_Light", {
                "use_full_intensity": raw["use_full"], "minimum_colour_intensity": raw["minimum"],
                "invisible_behind": raw["invisible_behind"]}, [
                _obj("Lobe_Data", {"horizontal_width": raw["widths"][0], "vertical_width": raw["widths"][1]}, [
                    _obj("Reference_Vector", {"vector_type": "SE_REFVEC_LIGHT_DIRECTION",
                                              "unit_vector": list(raw["direction"])}),
                    _obj("Reference_Vector", {"vector_type": "SE_REFVEC_VERTICAL_AXIS",
                                              "unit_vector": list(raw["vertical_axis"])})])])
        lrp = _obj("Light_Rendering_Properties", {
            "display_type": "SE_PTLTDISPTYP_RASTER", "light_diameter": 0.0, "light_extinguishing_range": 0.0,
            "random_area_light": False, "active_light_value": False, "candela_value": raw["candela"]},
            [directional] if directional else None)
        rgb, full = raw["primary"]
        colours = [_obj("Inline_Colour", {"colour_mapping": ["Primary_Light_Rendering_Behaviour"]},
                        [_emissive(rgb)])]
        if raw["secondary"]:
            colours.append(_obj("Colour_Index", {"colour_mapping": ["Secondary_Light_Rendering_Behaviour"],
                                                 "index": _SECONDARY_RGB[raw["secondary"][0]],
                                                 "intensity_level": raw["secondary"][1]}, associations=[PALETTE]))
        objects.append(_obj("Point", components=[
            _obj("Location_3D", {"coordinates": list(raw["position"])}), lrp, *colours], id=raw["id"]))
    return {"format": "sedris-light/1", "name": "benchmark", "srf": usd_bench.LSR, "objects": objects}


def write_files(count: int, folder: Path) -> tuple[Path, Path]:
    from sedris_light.formats import json_format, xml_format
    tree = transmittal_tree(count)
    json_path, xml_path = folder / "bench.json", folder / "bench.xml"
    json_path.write_bytes(json_format.write(tree))
    xml_path.write_bytes(xml_format.write(tree))
    return json_path, xml_path


def count_objects(tree) -> int:
    stack, n = list(tree["objects"]), 0
    while stack:
        node = stack.pop()
        n += 1
        stack.extend(node.get("components", ()))
    return n


def best_alternating(functions, repeat: int) -> list[float]:
    """Best time of each function, run in alternation, each after a full collection (outside the clock)."""
    best = [float("inf")] * len(functions)
    for _ in range(repeat):
        for i, fn in enumerate(functions):
            gc.collect()
            start = time.perf_counter()
            result = fn()
            best[i] = min(best[i], time.perf_counter() - start)
            del result
    return best


def _json_loads_paused(data: bytes):
    was = gc.isenabled()
    gc.disable()
    try:
        return json.loads(data)
    finally:
        if was:
            gc.enable()


def measure(count: int, repeat: int, folder: Path) -> dict[str, float]:
    from sedris_light.api import check_bytes
    json_path, xml_path = write_files(count, folder)
    json_bytes, xml_bytes = json_path.read_bytes(), xml_path.read_bytes()
    for name, data in (("bench.json", json_bytes), ("bench.xml", xml_bytes)):
        loaded = check_bytes(data, name)
        if not loaded.ok or loaded.issues or len(loaded.transmittal.points) != count:
            raise SystemExit(f"parse_bench: {name} does not read clean: {loaded.issues[:3]}")
    del loaded  # nothing large stays alive while timing: a live heap slows json.loads's collector (the baseline)
    objects = count_objects(json.loads(json_bytes))
    t_loads, t_paused, t_json, t_xml = best_alternating([
        lambda: json.loads(json_bytes),
        lambda: _json_loads_paused(json_bytes),
        lambda: check_bytes(json_bytes, "bench.json"),
        lambda: check_bytes(xml_bytes, "bench.xml")], repeat)
    return {"parse_lights": count, "parse_objects": objects,
            "parse_json_mb": len(json_bytes) / 1e6, "parse_xml_mb": len(xml_bytes) / 1e6,
            "parse_json_loads_seconds": t_loads, "parse_json_loads_paused_seconds": t_paused,
            "parse_json_seconds": t_json, "parse_xml_seconds": t_xml,
            "parse_json_ratio": t_json / t_loads, "parse_json_ratio_paused_baseline": t_json / t_paused,
            "parse_xml_ratio": t_xml / t_json}


def main(argv=None) -> int:
    import tempfile
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lights", type=int, default=None)
    parser.add_argument("--quick", action="store_true", help="10,000 lights instead of 100,000")
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args(argv)
    count = args.lights or (10_000 if args.quick else 100_000)
    with tempfile.TemporaryDirectory(prefix="parse_bench_") as tmp:
        figures = measure(count, args.repeat, Path(tmp))
    for name, value in figures.items():
        print(f"{name}: {value:.3f}" if isinstance(value, float) else f"{name}: {value}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
