"""Writes the bundled transmittal of Cone and Blend lights (run from the repository root):

    python samples/make_lobe_samples.py

* approach-slope: a PAPI-like approach-slope indicator left of a runway threshold: four Blend_Directional_Light
  units 9 m apart, looking down the approach, each white above its upper plane and red below its lower plane with a
  narrow blend between them (the DRM's own approach-slope planes are U = 0.027, L = -0.044 rad; here each unit's
  pair is raised by a quarter of a degree more than the last, 2.5 to 3.25 degrees above the horizon, so that a pilot
  on the 3-degree glide path sees two white and two red); and eight elliptical-cone edge lights along the runway
  edge, 60 m apart, each a Cone_Directional_Light 20 x 8 degrees with a linear falloff to a minimum of 0.15, split by
  a plane 1 degree below the axis into a white upper and a yellow lower section.

Written as .json and, through the XML adapter, as .xml.
"""
from __future__ import annotations

import json
import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from sedris_light.formats import xml_format  # noqa: E402


def _rgb(r, g, b):
    return {"colour_model": "SE_COLRMOD_RGB", "red": r, "green": g, "blue": b}


def _inline(mapping, rgb):
    return {"class": "Inline_Colour", "fields": {"colour_mapping": [mapping]},
            "components": [{"class": "Primitive_Colour", "components": [
                {"class": "Emissive_Colour", "fields": _rgb(*rgb)}]}]}


def _lobe(h_deg, v_deg, direction, vertical=(0.0, 0.0, 1.0)):
    return {"class": "Lobe_Data", "fields": {"horizontal_width": math.radians(h_deg),
                                             "vertical_width": math.radians(v_deg)},
            "components": [
                {"class": "Reference_Vector", "fields": {"vector_type": "SE_REFVEC_LIGHT_DIRECTION",
                                                         "unit_vector": list(direction)}},
                {"class": "Reference_Vector", "fields": {"vector_type": "SE_REFVEC_VERTICAL_AXIS",
                                                         "unit_vector": list(vertical)}}]}


def _point(ident, position, behaviour, primary, secondary, lrp_fields=None):
    return {"class": "Point", "id": ident, "components": [
        {"class": "Location_3D", "fields": {"coordinates": list(position)}},
        {"class": "Light_Rendering_Properties", "fields": lrp_fields or {}, "components": [behaviour]},
        _inline("Primary_Light_Rendering_Behaviour", primary),
        _inline("Secondary_Light_Rendering_Behaviour", secondary)]}


def approach_slope() -> dict:
    objects = []
    # The approach comes from -x; the units look along -x (towards the aircraft), up is +z.
    look = (-1.0, 0.0, 0.0)
    for k in range(4):
        centre = math.radians(2.5 + 0.25 * k)
        blend = {"class": "Blend_Directional_Light",
                 "fields": {"upper_plane_angular_offset": centre + 0.0015,
                            "lower_plane_angular_offset": centre - 0.0015},
                 "components": [_lobe(30.0, 16.0, look)]}
        objects.append(_point(f"papi-{k + 1}", (300.0, -30.0 - 9.0 * k, 0.5), blend, (1.0, 1.0, 1.0),
                              (1.0, 0.0, 0.0), {"candela_value": 20000.0}))
    for k in range(8):
        cone = {"class": "Cone_Directional_Light",
                "fields": {"has_plane": True, "plane_angular_offset": math.radians(-1.0),
                           "minimum_colour_intensity": 0.15},
                "components": [_lobe(20.0, 8.0, look)]}
        objects.append(_point(f"edge-{k + 1}", (60.0 * k, -23.0, 0.3), cone, (1.0, 1.0, 1.0), (1.0, 0.8, 0.0),
                              {"candela_value": 10000.0}))
    return {"format": "sedris-light/1", "name": "approach-slope", "srf": "LOCAL_SPACE_RECTANGULAR_3D",
            "objects": objects}


def main() -> None:
    tree = approach_slope()
    (ROOT / "samples" / "approach-slope.json").write_text(json.dumps(tree, indent=1) + "\n")
    (ROOT / "samples" / "approach-slope.xml").write_bytes(xml_format.write(tree))


if __name__ == "__main__":
    main()
