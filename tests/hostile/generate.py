"""The hostile inputs that are too big to commit (or depend on the test run), made at test time.

``python tests/hostile/generate.py OUT_FOLDER`` writes every generated case into OUT_FOLDER for inspection;
the tests call :func:`make` with a pytest ``tmp_path``. Each case is named in ``manifest.json`` beside this file
(``"generated": true``) with the exit code and the issues (code and pointer) it must give, like the committed
files. Nothing here is ever written into the repository: the biggest case is ~100 MB.

Also :func:`many_lights`, a valid transmittal of any number of lights, for the interrupt and size tests.
"""
from __future__ import annotations

import copy
import json
import sys
from pathlib import Path
from typing import Callable

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
SEED_JSON = ROOT / "samples" / "pyramid-example-1.json"
SEED_XML = ROOT / "samples" / "pyramid-example-1.xml"

MB = 1 << 20
#: 50 MB: five times libxml2's 10,000,000-byte limit for one attribute value, and far past the 4,096-character
#: limit for ids and names.
HUGE = 50 * MB


def seed_tree() -> dict:
    return json.loads(SEED_JSON.read_text())


def seed_json() -> bytes:
    return SEED_JSON.read_bytes()


def seed_xml() -> bytes:
    return SEED_XML.read_bytes()


def many_lights(n: int, *, name: str = "many") -> dict:
    """A valid transmittal of ``n`` copies of the seed's light on a 1 m grid, ids ``L000000``… and one palette."""
    tree = seed_tree()
    point, palette = tree["objects"]
    objects = []
    for i in range(n):
        light = copy.deepcopy(point)
        light["id"] = f"L{i:06d}"
        light["components"][0]["fields"]["coordinates"] = [float(i % 1000), float(i // 1000), 0.0]
        objects.append(light)
    objects.append(palette)
    tree["objects"] = objects
    tree["name"] = name
    return tree


def many_lights_json(n: int) -> bytes:
    return json.dumps(many_lights(n), separators=(",", ":")).encode()


# ----------------------------------------------------------------------------------------------- the cases

def _deep_json_arrays(levels: int) -> bytes:
    # Inside "objects", so it gets past the root check to the part of the parser that recurses.
    return b'{"format":"sedris-light/1","objects":' + b"[" * levels + b"]" * levels + b"}"


def _deep_json_containers(levels: int) -> bytes:
    # DRM containers (not modelled, looked through for lights): the builder's own recursion, not the parser's.
    opening = b'{"class":"Aggregate_Feature","components":['
    return b'{"format":"sedris-light/1","objects":[' + opening * levels + b"]}" * levels + b"]}"


def _deep_json_truncated(levels: int) -> bytes:
    return b'{"format":"sedris-light/1","objects":' + b"[" * levels


def _deep_xml(levels: int, tag: bytes = b"Aggregate_Feature") -> bytes:
    return (b'<Transmittal format="sedris-light/1">' + (b"<" + tag + b">") * levels
            + (b"</" + tag + b">") * levels + b"</Transmittal>")


def _huge_id_json() -> bytes:
    return seed_json().replace(b'"id": "L"', b'"id": "' + b"L" * HUGE + b'"', 1)


def _huge_name_json() -> bytes:
    return seed_json().replace(b'"name": "pyramid-example-1"', b'"name": "' + b"n" * HUGE + b'"', 1)


def _huge_id_xml() -> bytes:
    return seed_xml().replace(b'id="L"', b'id="' + b"L" * HUGE + b'"', 1)


def _big_id_xml() -> bytes:
    # Under libxml2's limit, over sedris-light's: the builder's limit, at the id's pointer, as in JSON.
    return seed_xml().replace(b'id="L"', b'id="' + b"L" * (5 * MB) + b'"', 1)


def _huge_name_xml() -> bytes:
    return seed_xml().replace(b'name="pyramid-example-1"', b'name="' + b"n" * HUGE + b'"', 1)


def _huge_text_xml() -> bytes:
    return seed_xml().replace(b"</Point>", b"x" * HUGE + b"</Point>", 1)


def _huge_enumerant_json() -> bytes:
    return seed_json().replace(b'"SE_REFVEC_LIGHT_DIRECTION"', b'"' + b"E" * HUGE + b'"', 1)


def _huge_unknown_field_json() -> bytes:
    return seed_json().replace(b'"use_full_intensity"', b'"' + b"k" * HUGE + b'": 1, "use_full_intensity"', 1)


def _many_attributes_xml() -> bytes:
    # lxml's items() is quadratic in the attribute count: 100,000 of them took minutes before the reader used XPath.
    attributes = b" ".join(b'f%d="1"' % i for i in range(100_000))
    return seed_xml().replace(b"<Location_3D ", b"<Location_3D " + attributes + b" ", 1)


def _many_issues_json() -> bytes:
    # 300,000 objects without a class: one issue each, located (line and column) in linear time, not quadratic.
    return b'{"format":"sedris-light/1","objects":[' + b",".join([b"{}"] * 300_000) + b"]}"


def _many_issues_xml() -> bytes:
    return b'<Transmittal format="sedris-light/1">' + b"<Banana/>" * 100_000 + b"</Transmittal>"


def _many_duplicate_keys_json() -> bytes:
    return b'{"format":"sedris-light/1",' + b",".join([b'"name":"x"'] * 100_000) + b',"objects":[]}'


def _quadratic_blowup_xml() -> bytes:
    # The "quadratic blowup" variant of the entity bomb: one 50 kB entity referenced 20,000 times (no nesting, so
    # a parser's nesting guard does not see it); 1 GB if expanded.
    refs = b"&a;" * 20_000
    return (b'<?xml version="1.0"?>\n<!DOCTYPE Transmittal [<!ENTITY a "' + b"a" * 50_000 + b'">]>\n'
            b'<Transmittal format="sedris-light/1" name="' + refs + b'"/>\n')


def _network_entity_xml(url: str) -> bytes:
    return (f'<?xml version="1.0"?>\n<!DOCTYPE Transmittal [<!ENTITY remote SYSTEM "{url}/entity">]>\n'
            '<Transmittal format="sedris-light/1" name="&remote;"/>\n').encode()


def _network_dtd_xml(url: str) -> bytes:
    return (f'<?xml version="1.0"?>\n<!DOCTYPE Transmittal SYSTEM "{url}/transmittal.dtd">\n'
            '<Transmittal format="sedris-light/1"/>\n').encode()


def _network_parameter_entity_xml(url: str) -> bytes:
    return (f'<?xml version="1.0"?>\n<!DOCTYPE Transmittal [<!ENTITY % remote SYSTEM "{url}/evil.dtd"> %remote;]>\n'
            '<Transmittal format="sedris-light/1"/>\n').encode()


def _network_xinclude_xml(url: str) -> bytes:
    # No DOCTYPE at all: XInclude is just a namespaced element to a reader that does not process it.
    return ('<?xml version="1.0"?>\n<Transmittal format="sedris-light/1" '
            'xmlns:xi="http://www.w3.org/2001/XInclude">\n'
            f'  <xi:include href="{url}/include.xml" parse="xml"/>\n</Transmittal>\n').encode()


def _network_schema_location_xml(url: str) -> bytes:
    return ('<?xml version="1.0"?>\n<?xml-stylesheet type="text/xsl" href="' + url + '/style.xsl"?>\n'
            '<Transmittal format="sedris-light/1" '
            'xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
            f'xsi:noNamespaceSchemaLocation="{url}/transmittal.xsd"/>\n').encode()


#: name -> a function of the test server's URL (for the network cases; others ignore it) giving the bytes.
CASES: dict[str, Callable[[str], bytes]] = {
    "deep-arrays-100000.json": lambda url: _deep_json_arrays(100_000),
    "deep-containers-100000.json": lambda url: _deep_json_containers(100_000),
    "deep-truncated-100000.json": lambda url: _deep_json_truncated(100_000),
    "deep-elements-100000.xml": lambda url: _deep_xml(100_000),
    "deep-points-100000.xml": lambda url: _deep_xml(100_000, b"Point"),
    "huge-id.json": lambda url: _huge_id_json(),
    "huge-name.json": lambda url: _huge_name_json(),
    "huge-id.xml": lambda url: _huge_id_xml(),
    "big-id.xml": lambda url: _big_id_xml(),
    "huge-name.xml": lambda url: _huge_name_xml(),
    "huge-text.xml": lambda url: _huge_text_xml(),
    "huge-enumerant.json": lambda url: _huge_enumerant_json(),
    "huge-unknown-field.json": lambda url: _huge_unknown_field_json(),
    "many-attributes.xml": lambda url: _many_attributes_xml(),
    "many-issues.json": lambda url: _many_issues_json(),
    "many-issues.xml": lambda url: _many_issues_xml(),
    "many-duplicate-keys.json": lambda url: _many_duplicate_keys_json(),
    "quadratic-blowup.xml": lambda url: _quadratic_blowup_xml(),
    "network-entity.xml": _network_entity_xml,
    "network-dtd.xml": _network_dtd_xml,
    "network-parameter-entity.xml": _network_parameter_entity_xml,
    "network-xinclude.xml": _network_xinclude_xml,
    "network-schema-location.xml": _network_schema_location_xml,
}


def make(name: str, folder: Path, url: str = "http://127.0.0.1:9") -> Path:
    """Write the generated case ``name`` into ``folder``; ``url`` is where the network cases point."""
    path = Path(folder) / name
    path.write_bytes(CASES[name](url))
    return path


if __name__ == "__main__":
    out = Path(sys.argv[1] if len(sys.argv) > 1 else "hostile-generated")
    out.mkdir(parents=True, exist_ok=True)
    for case in CASES:
        print(make(case, out))
