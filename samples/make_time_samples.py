"""Writes the bundled transmittals of lights in time (run from the repository root):

    python samples/make_time_samples.py

* approach-flashers: a sequenced-flasher approach line ("the rabbit"): ten white flashers 30 m apart on the
  extended centre line, each on for 40 ms of every 0.5 s, each 40 ms after the one before it, so the flash runs
  towards the threshold twice a second.
* runway-strobes: a runway end identifier pair: two white strobes either side of the threshold, toed out 15 degrees
  and up 10, strobing together every 2 seconds (the DRM's own strobe example uses that period).
* rotating-beacon: an airport beacon on a 30 m mast: a white and a green lamp back to back, turning once every
  5 s (12 turns a minute, so 24 flashes a minute seen from afar) about the vertical.

Each is written as .json and, through the XML adapter, as .xml.
"""
from __future__ import annotations

import json
import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from sedris_light.formats import xml_format  # noqa: E402

PALETTE_ID = "airfield-palette"
WHITE, GREEN = 1, 2


def palette() -> dict:
    entries = [(1.0, 1.0, 1.0), (0.0, 0.9, 0.45)]
    return {"class": "Colour_Table_Group", "id": PALETTE_ID,
            "fields": {"primary_table_index": 1, "table_size": len(entries)},
            "components": [{"class": "Colour_Table", "components": [
                {"class": "Primitive_Colour", "components": [
                    {"class": "Emissive_Colour",
                     "fields": {"colour_model": "SE_COLRMOD_RGB", "red": r, "green": g, "blue": b}}]}
                for r, g, b in entries]}]}


def unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


def light_point(point_id, position, direction, widths, behaviours, colour_index, intensity, minimum=0.0,
                candela=0.0):
    lobe = {"class": "Lobe_Data", "fields": {"horizontal_width": widths[0], "vertical_width": widths[1]},
            "components": [
                {"class": "Reference_Vector",
                 "fields": {"vector_type": "SE_REFVEC_LIGHT_DIRECTION", "unit_vector": unit(direction)}},
                {"class": "Reference_Vector",
                 "fields": {"vector_type": "SE_REFVEC_VERTICAL_AXIS", "unit_vector": [0.0, 0.0, 1.0]}}]}
    pyramid = {"class": "Pyramid_Directional_Light",
               "fields": {"use_full_intensity": False, "minimum_colour_intensity": minimum,
                          "invisible_behind": True},
               "components": [lobe]}
    lrp = {"class": "Light_Rendering_Properties",
           "fields": {"display_type": "SE_PTLTDISPTYP_RASTER", "light_diameter": 0.3,
                      "light_extinguishing_range": 20000.0, "active_light_value": True, "candela_value": candela},
           "components": [pyramid, *behaviours]}
    colour = {"class": "Colour_Index", "associations": [PALETTE_ID],
              "fields": {"colour_mapping": ["Primary_Light_Rendering_Behaviour"], "index": colour_index,
                         "intensity_level": intensity}}
    return {"class": "Point", "id": point_id, "components": [
        {"class": "Location_3D", "fields": {"coordinates": list(position)}}, lrp, colour]}


def approach_flashers() -> dict:
    glide = math.radians(3.0)
    towards_approach = [-math.cos(glide), 0.0, math.sin(glide)]
    points = []
    count, spacing, period, flash = 10, 30.0, 0.5, 0.04
    for k in range(count):
        x = -spacing * (count - k)            # the farthest light (k = 0) flashes first
        behaviour = {"class": "Flashing_Light_Behaviour",
                     "fields": {"period": period, "delay": round(k * flash, 10), "duration": flash}}
        points.append(light_point(f"sfl-{k + 1:02d}", (x, 0.0, 0.5), towards_approach,
                                  (math.radians(30.0), math.radians(20.0)), [behaviour], WHITE, 1.0,
                                  minimum=0.1, candela=20000.0))
    return {"format": "sedris-light/1", "name": "approach-flashers", "srf": "LOCAL_SPACE_RECTANGULAR_3D",
            "objects": [*points, palette()]}


def runway_strobes() -> dict:
    toe, up = math.radians(15.0), math.radians(10.0)
    points = []
    for side, y in (("left", 35.5), ("right", -35.5)):
        outward = 1.0 if y > 0 else -1.0
        direction = [-math.cos(up) * math.cos(toe), outward * math.cos(up) * math.sin(toe), math.sin(up)]
        strobe = {"class": "Strobing_Light_Behaviour", "fields": {"period": 2.0, "delay": 0.0}}
        points.append(light_point(f"reil-{side}", (0.0, y, 0.4), direction,
                                  (math.radians(30.0), math.radians(10.0)), [strobe], WHITE, 1.0,
                                  minimum=0.0, candela=15000.0))
    return {"format": "sedris-light/1", "name": "runway-strobes", "srf": "LOCAL_SPACE_RECTANGULAR_3D",
            "objects": [*points, palette()]}


def rotating_beacon() -> dict:
    elevation = math.radians(2.0)
    points = []
    for lamp, sign, colour in (("white", 1.0, WHITE), ("green", -1.0, GREEN)):
        direction = [sign * math.cos(elevation), 0.0, math.sin(elevation)]
        rotating = {"class": "Rotating_Light_Behaviour", "fields": {"period": 5.0}}
        points.append(light_point(f"beacon-{lamp}", (520.0, 340.0, 30.0), direction,
                                  (math.radians(8.0), math.radians(10.0)), [rotating], colour, 1.0,
                                  minimum=0.0, candela=100000.0))
    return {"format": "sedris-light/1", "name": "rotating-beacon", "srf": "LOCAL_SPACE_RECTANGULAR_3D",
            "objects": [*points, palette()]}


def _json(tree: dict) -> str:
    # One object a line below the top level, like the other bundled samples, so a diff stays readable.
    lines = [json.dumps(obj) for obj in tree["objects"]]
    head = json.dumps({k: v for k, v in tree.items() if k != "objects"})[:-1]
    return head + ",\n \"objects\": [\n " + ",\n ".join(lines) + "]}\n"


def main() -> None:
    for name, tree in (("approach-flashers", approach_flashers()), ("runway-strobes", runway_strobes()),
                       ("rotating-beacon", rotating_beacon())):
        (ROOT / "samples" / f"{name}.json").write_text(_json(tree), encoding="utf-8")
        (ROOT / "samples" / f"{name}.xml").write_bytes(xml_format.write(tree))


if __name__ == "__main__":
    main()
