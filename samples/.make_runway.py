"""Write the generated samples, each in both encodings of ``sedris-light/1`` (SPEC 2), with the same content:

* ``runway.json`` / ``runway.xml`` — an airfield in a local SRF (metres), 193 lights;
* ``geocentric-harbour.json`` / ``.xml`` — 10 harbour lights at Earth-centred (ECEF) coordinates;
* ``aggregate-example.json`` / ``.xml`` — lights inside DRM aggregate containers (valid, with warnings).

Usage: ``python samples/.make_runway.py [--out DIR]`` (default: ``samples/``). Standard library only;
the output is deterministic (``tests/test_xsd.py`` regenerates it and compares bytes). The script's name
starts with a dot so that ``sedris-light validate samples/*`` is handed only transmittals (the shell's ``*``
skips dot names; the validator refuses a named file that is not a transmittal, and a named folder
without one).

Runway layout (X east along the runway, Y north, Z up; runway 09/27, 3,000 m x 45 m, from x = 0 to x = 3,000):

* Edge lights every 60 m on both sides (x = 0 … 3,000, y = ±23.5: 1 m outside the edge), 102 lights:
  - in the middle of the runway (600 m < x < 2,400 m): omnidirectional white (Colour_Index 1, palette white);
  - in the last 600 m for each landing direction (the caution zone): unidirectional along the runway, yellow
    (Colour_Index 2) toward aircraft landing into that end and white (Colour_Index 1, secondary) the other way.
    x ≥ 2,400 is the caution zone for runway 09 (landing toward +X): its lights point to −X; x ≤ 600 is the zone
    for 27 (landing toward −X): its lights point to +X. Lobes are π x π (a half-space) with invisible_behind
    false and minimum_colour_intensity 0, so (SPEC 4) the yellow primary is seen in front, falling off linearly
    away from the axis, and the white secondary at its own full intensity (0.8) everywhere outside the lobe.
* Threshold / runway-end lights, 15 across each end (y = −21 … 21, every 3 m), 30 lights: green
  (Colour_Index 3) toward the approach and red (secondary, an HSV Inline_Colour) toward the runway, the same
  π x π half-space construction: at x = 0 the green lobe points to −X (aircraft approaching 09 see green; an
  aircraft rolling out on 27 sees red ahead), at x = 3,000 to +X.
* Approach lights for runway 09 (a simple centreline with two crossbars), 46 lights: a centreline light every
  30 m from 30 m to 900 m before the threshold, crossbars 18 m wide at 150 m and 30 m wide at 300 m; white
  (Colour_Index 1), pointing back along the approach at the 3° glide slope, lobes 30° x 15°,
  minimum_colour_intensity 0.05 (a dim glow outside the beam, no secondary colour), invisible from behind;
  calligraphic.
* PAPI for runway 09, 4 units 320 m past the threshold on the north side (15 m from the edge, 9 m apart): each
  shows white (CMY Inline_Colour) above its transition angle (3°30', 3°10', 2°50', 2°30' from the runway
  outward) and red (CMY, secondary) below: the lobe's lower edge lies on the transition angle (vertical width
  15°, axis at the transition angle + 7.5°), use_full_intensity for the sharp change, invisible from behind.
  On the 3° glide slope a pilot sees two white and two red. (Outside the lobe sideways the unit also shows
  red: a Pyramid lobe has one secondary colour for the whole outside.)
* A taxiway link at x = 1,500 to the south, 8 blue omnidirectional edge lights (Colour_Index 5), written with
  LSR_3D_Location (the SRF's concrete location class) to show it is read as Location_3D.
* 3 red omnidirectional obstacle lights (Colour_Index 4): the glide-path antenna mast south of the runway and
  the localiser array beyond the end of 09.

The palette is one Colour_Table_Group "airfield-palette" with two tables of five entries (1 white, 2 yellow,
3 green, 4 red, 5 blue): table 1 (primary) for LED fittings in RGB, table 2 for incandescent fittings in HSV.
Light_Rendering_Properties carry typical values (ICAO Annex 14 orders of magnitude): candela_value of the main
beam, light_extinguishing_range 10 km (approach 15 km), light_diameter in pixels, active_light_value true.

Harbour layout (a fictional harbour at 54.35° N, 10.17° E on the WGS 84 ellipsoid; the channel runs out to sea
on a bearing of 300°): red and green pier-head lights at the entrance and red and green channel buoys
600 m out (IALA region A: red to port for a ship coming in), a front and a rear leading light on the channel
axis pointing out to sea, a three-colour sector light (white on the axis, red to the port side, green to the
starboard side of it, seen from seaward) written as three co-located Points, and a yellow light on the
breakwater. Every direction is in the ECEF frame: horizontal directions in each light's own local
east/north plane and VERTICAL_AXIS the ellipsoid normal at the light (the geodetic up, not the direction from
the Earth's centre, which differs from it by up to 0.19°).
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile
from pathlib import Path
from xml.sax.saxutils import escape

SAMPLES = Path(__file__).resolve().parent

# ------------------------------------------------------------------------------------------------ the tree
# Objects are built in the JSON form of SPEC 2 (class, id, associations, fields, components) and written to both
# encodings from that one tree, so the two files cannot drift apart.


def obj(cls: str, fields: dict | None = None, components: list | None = None, id: str | None = None,
        associations: list[str] | None = None) -> dict:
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


def unit(v) -> list[float]:
    """``v`` normalised in full precision (hypot is correctly rounded to within an ulp)."""
    n = math.hypot(*v)
    out = [float(c / n) for c in v]
    assert abs(math.hypot(*out) - 1.0) < 1e-12
    return out


def angle_between(a, b) -> float:
    cross = (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
    return math.atan2(math.hypot(*cross), sum(p * q for p, q in zip(a, b)))


def pyramid(direction, vertical, horizontal_width: float, vertical_width: float, *, use_full: bool = False,
            minimum: float = 0.0, invisible_behind: bool = False) -> dict:
    f, u = unit(direction), unit(vertical)
    # SPEC 3: an error below 1e-9 rad from parallel, a warning below 1e-3 rad; keep well clear of both.
    off = angle_between(f, u)
    assert 1e-2 < off < math.pi - 1e-2, off
    for w in (horizontal_width, vertical_width):
        assert 0.0 < w <= 2 * math.pi, w
    assert 0.0 <= minimum <= 1.0
    return obj("Pyramid_Directional_Light",
               {"use_full_intensity": use_full, "minimum_colour_intensity": float(minimum),
                "invisible_behind": invisible_behind},
               [obj("Lobe_Data", {"horizontal_width": float(horizontal_width), "vertical_width": float(vertical_width)},
                    [obj("Reference_Vector", {"vector_type": "SE_REFVEC_LIGHT_DIRECTION", "unit_vector": f}),
                     obj("Reference_Vector", {"vector_type": "SE_REFVEC_VERTICAL_AXIS", "unit_vector": u})])])


def lrp(*, display: str = "RASTER", diameter: float, extinguish: float, candela: float,
        directional: dict | None = None) -> dict:
    return obj("Light_Rendering_Properties",
               {"display_type": f"SE_PTLTDISPTYP_{display}", "light_diameter": float(diameter),
                "light_extinguishing_range": float(extinguish), "random_area_light": False,
                "active_light_value": True, "candela_value": float(candela)},
               [directional] if directional else None)


PRIMARY = "Primary_Light_Rendering_Behaviour"
SECONDARY = "Secondary_Light_Rendering_Behaviour"


def colour_index(mapping: str, index: int, level: float, group: str) -> dict:
    return obj("Colour_Index", {"colour_mapping": [mapping], "index": index, "intensity_level": float(level)},
               associations=[group])


def colour_data(model: str, *values: float, cls: str = "Emissive_Colour") -> dict:
    names = {"RGB": ("red", "green", "blue"), "CMY": ("cyan", "magenta", "yellow"),
             "HSV": ("hue", "saturation", "value")}[model]
    return obj(cls, {"colour_model": f"SE_COLRMOD_{model}", **{n: float(v) for n, v in zip(names, values)}})


def primitive(model: str, *values: float) -> dict:
    return obj("Primitive_Colour", components=[colour_data(model, *values)])


def inline(mapping: str, model: str, *values: float) -> dict:
    return obj("Inline_Colour", {"colour_mapping": [mapping]}, [primitive(model, *values)])


def point(id: str, position, light: dict, colours: list[dict], location: str = "Location_3D") -> dict:
    mappings = [c["fields"]["colour_mapping"] for c in colours]
    # SPEC 3: exactly one primary colour, at most one secondary.
    assert mappings.count([PRIMARY]) == 1 and mappings.count([SECONDARY]) <= 1, id
    coordinates = [float(c) for c in position]
    assert all(math.isfinite(c) for c in coordinates)
    return obj("Point", components=[obj(location, {"coordinates": coordinates}), light, *colours], id=id)


def colour_table_group(id: str, tables: list[list[dict]], primary: int = 1) -> dict:
    size = len(tables[0])
    assert all(len(t) == size for t in tables) and 1 <= primary <= len(tables)
    return obj("Colour_Table_Group", {"primary_table_index": primary, "table_size": size},
               [obj("Colour_Table", components=t) for t in tables], id=id)


def transmittal(name: str, srf: str, objects: list[dict]) -> dict:
    ids: list[str] = []

    def walk(node):
        if "id" in node:
            ids.append(node["id"])
        for child in node.get("components", ()):
            walk(child)
    for o in objects:
        walk(o)
    assert len(ids) == len(set(ids)), "ids must be unique"
    return {"format": "sedris-light/1", "name": name, "srf": srf, "objects": objects}


# ------------------------------------------------------------------------------------------------ the runway

PALETTE = "airfield-palette"
WHITE, YELLOW, GREEN, RED, BLUE = 1, 2, 3, 4, 5
GLIDE_SLOPE = math.radians(3.0)
UP = (0.0, 0.0, 1.0)
LENGTH, HALF_WIDTH = 3000.0, 22.5
CAUTION = 600.0


def toward(dx: float, elevation: float) -> tuple[float, float, float]:
    """A direction along ±X (sign of dx), raised by ``elevation`` radians."""
    return (math.copysign(math.cos(elevation), dx), 0.0, math.sin(elevation))


def runway() -> dict:
    objects: list[dict] = []
    half_space = math.pi  # a lobe of π x π: the whole front half-space; the secondary colour is seen behind

    # Edge lights.
    for side, y in (("N", HALF_WIDTH + 1.0), ("S", -(HALF_WIDTH + 1.0))):
        for i in range(51):
            x = 60.0 * i
            pid = f"edge-{side}-{int(x):04d}"
            if CAUTION < x < LENGTH - CAUTION:
                objects.append(point(pid, (x, y, 0.35),
                                     lrp(diameter=2.0, extinguish=10000.0, candela=10000.0),
                                     [colour_index(PRIMARY, WHITE, 0.8, PALETTE)]))
                continue
            # Caution zone: yellow toward the aircraft landing into this end, white behind.
            dx = -1.0 if x >= LENGTH - CAUTION else 1.0
            objects.append(point(pid, (x, y, 0.35),
                                 lrp(diameter=2.0, extinguish=10000.0, candela=10000.0,
                                     directional=pyramid(toward(dx, GLIDE_SLOPE), UP, half_space, half_space)),
                                 [colour_index(PRIMARY, YELLOW, 1.0, PALETTE),
                                  colour_index(SECONDARY, WHITE, 0.8, PALETTE)]))

    # Threshold / runway-end lights: green to the approach, red (HSV red) to the runway.
    for end, x, dx in (("09", 0.0, -1.0), ("27", LENGTH, 1.0)):
        for i in range(15):
            y = -21.0 + 3.0 * i
            objects.append(point(f"thr{end}-{i + 1:02d}", (x, y, 0.05),
                                 lrp(diameter=2.5, extinguish=10000.0, candela=10000.0,
                                     directional=pyramid(toward(dx, GLIDE_SLOPE), UP, half_space, half_space)),
                                 [colour_index(PRIMARY, GREEN, 1.0, PALETTE),
                                  inline(SECONDARY, "HSV", 0.0, 1.0, 1.0)]))

    # Approach lights for 09: centreline every 30 m to 900 m, crossbars at 150 m and 300 m.
    def approach(pid: str, x: float, y: float) -> dict:
        return point(pid, (x, y, 0.5),
                     lrp(display="CALLIGRAPHIC", diameter=3.0, extinguish=15000.0, candela=20000.0,
                         directional=pyramid(toward(-1.0, GLIDE_SLOPE), UP, math.radians(30.0),
                                             math.radians(15.0), minimum=0.05, invisible_behind=True)),
                     [colour_index(PRIMARY, WHITE, 1.0, PALETTE)])
    for d in range(30, 901, 30):
        objects.append(approach(f"appr09-cl-{d:03d}", -float(d), 0.0))
    for d, half in ((150, 9), (300, 15)):
        for y in range(3, half + 1, 3):
            for sign, side in ((1, "N"), (-1, "S")):
                objects.append(approach(f"appr09-xb{d:03d}-{side}{y:02d}", -float(d), float(sign * y)))

    # PAPI for 09: white above the unit's transition angle, red below.
    transition = [math.radians(a) for a in (3.5, 3.0 + 10 / 60, 2.0 + 50 / 60, 2.5)]  # inner unit first
    vertical_width = math.radians(15.0)
    for i, angle in enumerate(transition):
        y = HALF_WIDTH + 15.0 + 9.0 * i
        objects.append(point(f"papi09-{'ABCD'[i]}", (320.0, y, 0.6),
                             lrp(display="CALLIGRAPHIC", diameter=3.0, extinguish=10000.0, candela=15000.0,
                                 directional=pyramid(toward(-1.0, angle + vertical_width / 2), UP,
                                                     math.radians(20.0), vertical_width, use_full=True,
                                                     invisible_behind=True)),
                             [inline(PRIMARY, "CMY", 0.0, 0.0, 0.0), inline(SECONDARY, "CMY", 0.0, 1.0, 1.0)]))

    # Taxiway link at x = 1500 to the south: blue omnidirectional edge lights, 23 m apart.
    for x, side in ((1488.5, "W"), (1511.5, "E")):
        for y in (-40.0, -70.0, -100.0, -130.0):
            objects.append(point(f"twy-A-{side}{int(-y):03d}", (x, y, 0.3),
                                 lrp(diameter=1.5, extinguish=3000.0, candela=200.0),
                                 [colour_index(PRIMARY, BLUE, 0.6, PALETTE)], location="LSR_3D_Location"))

    # Obstacle lights (ICAO low-intensity type B, 32 cd): glide-path mast and localiser array.
    for pid, position in (("obst-gp-mast", (320.0, -150.0, 15.0)), ("obst-loc-N", (3300.0, 25.0, 3.0)),
                          ("obst-loc-S", (3300.0, -25.0, 3.0))):
        objects.append(point(pid, position, lrp(diameter=2.0, extinguish=5000.0, candela=32.0),
                             [colour_index(PRIMARY, RED, 1.0, PALETTE)]))

    led = [primitive("RGB", 1.0, 1.0, 1.0), primitive("RGB", 1.0, 0.8, 0.0), primitive("RGB", 0.0, 0.9, 0.45),
           primitive("RGB", 1.0, 0.05, 0.05), primitive("RGB", 0.1, 0.3, 1.0)]
    incandescent = [primitive("HSV", 40.0, 0.25, 1.0), primitive("HSV", 45.0, 0.9, 1.0),
                    primitive("HSV", 150.0, 0.7, 0.9), primitive("HSV", 5.0, 0.95, 1.0),
                    primitive("HSV", 225.0, 0.8, 1.0)]
    objects.append(colour_table_group(PALETTE, [led, incandescent], primary=1))
    assert sum(o["class"] == "Point" for o in objects) == 193
    return transmittal("runway-09-27", "LOCAL_SPACE_RECTANGULAR_3D", objects)


# ------------------------------------------------------------------------------------------------ the harbour
# WGS 84.
A = 6378137.0
F = 1 / 298.257223563
E2 = F * (2 - F)


def geodetic_to_ecef(lat: float, lon: float, h: float) -> tuple[float, float, float]:
    n = A / math.sqrt(1 - E2 * math.sin(lat) ** 2)
    return ((n + h) * math.cos(lat) * math.cos(lon), (n + h) * math.cos(lat) * math.sin(lon),
            (n * (1 - E2) + h) * math.sin(lat))


def enu_basis(lat: float, lon: float):
    """East, north and up (the ellipsoid normal) at a geodetic position, as ECEF unit vectors."""
    east = (-math.sin(lon), math.cos(lon), 0.0)
    north = (-math.sin(lat) * math.cos(lon), -math.sin(lat) * math.sin(lon), math.cos(lat))
    up = (math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat))
    return east, north, up


ORIGIN = (math.radians(54.35), math.radians(10.17))
SEAWARD = math.radians(300.0)      # bearing of the channel from the harbour out to sea
PORT = SEAWARD + math.radians(90)  # port side for a ship coming in (heading 120°): bearing 30°


def harbour_place(along: float, across: float, height: float):
    """A light ``along`` metres seaward on the channel axis, ``across`` metres to the port side, at ``height``
    metres above the ellipsoid: its ECEF position and its local east/north/up."""
    east = along * math.sin(SEAWARD) + across * math.sin(PORT)
    north = along * math.cos(SEAWARD) + across * math.cos(PORT)
    lat0, lon0 = ORIGIN
    # Offsets of a few hundred metres to latitude and longitude with the radii of curvature at the origin.
    meridian = A * (1 - E2) / (1 - E2 * math.sin(lat0) ** 2) ** 1.5
    normal = A / math.sqrt(1 - E2 * math.sin(lat0) ** 2)
    lat = lat0 + north / meridian
    lon = lon0 + east / (normal * math.cos(lat0))
    position = tuple(round(c, 3) for c in geodetic_to_ecef(lat, lon, height))  # millimetres
    return position, enu_basis(lat, lon)


def horizontal(basis, bearing: float, elevation: float = 0.0) -> list[float]:
    east, north, up = basis
    return unit([math.cos(elevation) * (math.sin(bearing) * e + math.cos(bearing) * n) + math.sin(elevation) * u
                 for e, n, u in zip(east, north, up)])


def harbour() -> dict:
    objects: list[dict] = []
    group = "harbour-palette"

    def omni(pid, place, colour, candela, range_m):
        position, _ = harbour_place(*place)
        return point(pid, position, lrp(diameter=2.0, extinguish=range_m, candela=candela), [colour],
                     location="CC_3D_Location")

    nautical_mile = 1852.0
    objects.append(omni("pier-head-port", (0.0, 75.0, 10.0), inline(PRIMARY, "RGB", 1.0, 0.0, 0.0), 120.0,
                        5 * nautical_mile))
    objects.append(omni("pier-head-starboard", (0.0, -75.0, 10.0), inline(PRIMARY, "RGB", 0.0, 1.0, 0.0), 120.0,
                        5 * nautical_mile))
    objects.append(omni("buoy-port-1", (600.0, 100.0, 2.0), inline(PRIMARY, "RGB", 1.0, 0.0, 0.0), 30.0,
                        3 * nautical_mile))
    objects.append(omni("buoy-starboard-2", (600.0, -100.0, 2.0), inline(PRIMARY, "RGB", 0.0, 1.0, 0.0), 30.0,
                        3 * nautical_mile))
    objects.append(omni("breakwater-yellow", (-80.0, 260.0, 6.0), inline(PRIMARY, "HSV", 60.0, 1.0, 1.0), 50.0,
                        4 * nautical_mile))

    def directional(pid, place, bearing, h_width, v_width, colour_index_number, candela, range_m, elevation=0.0):
        position, basis = harbour_place(*place)
        light = lrp(diameter=2.5, extinguish=range_m, candela=candela,
                    directional=pyramid(horizontal(basis, bearing, elevation), basis[2], h_width, v_width,
                                        use_full=True, invisible_behind=True))
        return point(pid, position, light, [colour_index(PRIMARY, colour_index_number, 1.0, group)],
                     location="CC_3D_Location")

    # Leading lights: narrow beams out to sea along the axis; the rear one stands higher.
    objects.append(directional("leading-front", (-300.0, 0.0, 12.0), SEAWARD, math.radians(4.0),
                               math.radians(8.0), 1, 5000.0, 10 * nautical_mile, elevation=math.radians(1.0)))
    objects.append(directional("leading-rear", (-700.0, 0.0, 25.0), SEAWARD, math.radians(4.0),
                               math.radians(8.0), 1, 8000.0, 10 * nautical_mile, elevation=math.radians(1.0)))
    # Sector light: white ±1.5° about the axis, red 10° on its port side, green 10° on its starboard side (seen
    # from seaward); the sectors meet edge to edge.
    sector = (-1000.0, 0.0, 30.0)
    half_white = math.radians(1.5)
    coloured = math.radians(10.0)
    objects.append(directional("sector-white", sector, SEAWARD, 2 * half_white, math.radians(10.0), 1, 10000.0,
                               12 * nautical_mile))
    objects.append(directional("sector-red", sector, SEAWARD + half_white + coloured / 2, coloured,
                               math.radians(10.0), 2, 10000.0, 9 * nautical_mile))
    objects.append(directional("sector-green", sector, SEAWARD - half_white - coloured / 2, coloured,
                               math.radians(10.0), 3, 10000.0, 9 * nautical_mile))

    objects.append(colour_table_group(group, [[primitive("RGB", 1.0, 1.0, 1.0), primitive("RGB", 1.0, 0.0, 0.0),
                                               primitive("RGB", 0.0, 1.0, 0.0)]]))
    for o in objects:
        if o["class"] == "Point":
            radius = math.hypot(*o["components"][0]["fields"]["coordinates"])
            assert 6.3e6 < radius < 6.4e6, radius
    return transmittal("geocentric-harbour", "GEOCENTRIC_3D", objects)


# ------------------------------------------------------------------------------------------------ aggregates

def aggregate() -> dict:
    """A threshold bar grouped the way a DRM exporter groups it: Points inside Union_Of_Geometry_Hierarchy and
    Union_Of_Primitive_Geometry, the colour table group inside a Colour_Table_Library. The validator warns once
    per class name and looks through all three for lights and colour table groups."""
    group = "aggregate-palette"

    def threshold_light(i: int) -> dict:
        return point(f"bar-{i}", (0.0, -6.0 + 3.0 * i, 0.05),
                     lrp(diameter=2.5, extinguish=10000.0, candela=10000.0,
                         directional=pyramid(toward(-1.0, GLIDE_SLOPE), UP, math.pi, math.pi)),
                     [colour_index(PRIMARY, 1, 1.0, group), colour_index(SECONDARY, 2, 1.0, group)])

    objects = [
        obj("Colour_Table_Library", components=[
            colour_table_group(group, [[primitive("RGB", 0.0, 0.9, 0.45), primitive("RGB", 1.0, 0.05, 0.05)]])]),
        obj("Union_Of_Geometry_Hierarchy", id="threshold-09", components=[
            threshold_light(0),
            obj("Union_Of_Primitive_Geometry", id="threshold-09-centre",
                components=[threshold_light(i) for i in range(1, 4)]),
            threshold_light(4)]),
        point("wind-cone-obstacle", (150.0, -80.0, 6.0), lrp(diameter=2.0, extinguish=5000.0, candela=32.0),
              [inline(PRIMARY, "RGB", 1.0, 0.0, 0.0)]),
    ]
    return transmittal("aggregate-example", "LOCAL_SPACE_RECTANGULAR_3D", objects)


# ------------------------------------------------------------------------------------------------ writers

def _json_object(node: dict, indent: int) -> str:
    """One object on one line with its fields; its components below it, one more level in (SPEC 2's layout)."""
    pad = " " * indent
    head = [f'"class": {json.dumps(node["class"])}']
    for key in ("id", "associations", "fields"):
        if key in node:
            head.append(f'"{key}": {json.dumps(node[key], ensure_ascii=False, allow_nan=False)}')
    if "components" not in node:
        return pad + "{" + ", ".join(head) + "}"
    children = ",\n".join(_json_object(c, indent + 1) for c in node["components"])
    return pad + "{" + ", ".join(head) + ', "components": [\n' + children + "]}"


def to_json(tree: dict) -> bytes:
    head = ", ".join(f'"{k}": {json.dumps(tree[k])}' for k in ("format", "name", "srf"))
    body = ",\n".join(_json_object(o, 1) for o in tree["objects"])
    return ("{" + head + ',\n "objects": [\n' + body + "]}\n").encode("utf-8")


def xml_value(value) -> str:
    """SPEC 2's attribute text: SE_TRUE/SE_FALSE, repr() for reals (shortest text that reads back exactly),
    single spaces between the members of a vector or a set."""
    if isinstance(value, bool):  # before int: bool is an int in Python
        return "SE_TRUE" if value else "SE_FALSE"
    if isinstance(value, float):
        assert math.isfinite(value)
        return repr(value)
    if isinstance(value, int):
        return str(value)
    if isinstance(value, list):
        return " ".join(xml_value(v) for v in value)
    return str(value)


def _xml_object(node: dict, indent: int, out: list[str]) -> None:
    pad = "  " * indent
    attrs = []
    if "id" in node:
        attrs.append(("id", node["id"]))
    if "associations" in node:
        attrs.append(("associations", " ".join(node["associations"])))
    attrs += [(k, xml_value(v)) for k, v in node.get("fields", {}).items()]
    text = "".join(f' {k}="{escape(v, {chr(34): "&quot;"})}"' for k, v in attrs)
    if "components" not in node:
        out.append(f"{pad}<{node['class']}{text}/>")
        return
    out.append(f"{pad}<{node['class']}{text}>")
    for child in node["components"]:
        _xml_object(child, indent + 1, out)
    out.append(f"{pad}</{node['class']}>")


def to_xml(tree: dict) -> bytes:
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           f'<Transmittal format="{tree["format"]}" name="{escape(tree["name"])}" srf="{tree["srf"]}">']
    for o in tree["objects"]:
        _xml_object(o, 1, out)
    out.append("</Transmittal>")
    return ("\n".join(out) + "\n").encode("utf-8")


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_atomic(path: Path, data: bytes) -> None:
    """Write beside the target and rename: an interrupted run never leaves a truncated sample."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes the file private; a sample is an ordinary file
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


SAMPLES_BUILT = {"runway": runway, "geocentric-harbour": harbour, "aggregate-example": aggregate}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=SAMPLES, help="folder to write to (default: samples/)")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    for stem, make in SAMPLES_BUILT.items():
        tree = make()
        write_atomic(args.out / f"{stem}.json", to_json(tree))
        write_atomic(args.out / f"{stem}.xml", to_xml(tree))
        print(f"wrote {stem}.json and {stem}.xml", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
