"""Light sources (Infinite_Light, Positional_Light, Spot_Light): the factor with which a source lights a point, held
to a 50-digit reference (tests/mp_reference_sources.py); their validation rules in both encodings; the sample.
"""
from __future__ import annotations

import copy
import json
import math
import os

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import mp_reference_sources as ref
from conftest import SAMPLES
from sedris_light import numerics
from sedris_light.api import check_file
from sedris_light.behaviours import rule_for, sources
from sedris_light.errors import EvaluationError
from sedris_light.evaluation import evaluate_light
from sedris_light.formats import xml_format
from sedris_light.lights import Light, LightColour, Lobe, Source

PROPERTY = settings(max_examples=2000 if os.environ.get("SEDRIS_LONG_PROPERTIES") else 150, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
TOLERANCE = 1e-12
SAMPLE_FILE = SAMPLES / "light-sources.json"


def make_light(cls, position=(0.0, 0.0, 0.0), *, direction=(1.0, 0.0, 0.0), vertical=(0.0, 0.0, 1.0),
               widths=(1.0, 1.0), rates=(0.0, 0.0), attenuation=(1.0, 0.0, 0.0), radius=0.0,
               diffuse=(0.9, 0.8, 0.7)) -> Light:
    lobe = Lobe(widths[0], widths[1], tuple(direction), tuple(vertical)) if cls == "Spot_Light" else None
    if cls == "Infinite_Light":
        record = Source(ambient=(0.1, 0.1, 0.1), diffuse=diffuse, specular=(1.0, 1.0, 1.0),
                        direction=tuple(direction))
    else:
        record = Source(ambient=(0.1, 0.1, 0.1), diffuse=diffuse, specular=(1.0, 1.0, 1.0), radius=radius,
                        attenuation=tuple(attenuation), horizontal_drop_off_rate=rates[0],
                        vertical_drop_off_rate=rates[1])
    return Light(id="src", pointer="/objects/0", position=tuple(position), directional_class=cls, lobe=lobe,
                 use_full_intensity=False, minimum_colour_intensity=0.0, invisible_behind=False,
                 primary=LightColour(diffuse, 1.0), secondary=None, source=record)


def _columns(points):
    points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    return points[:, 0].copy(), points[:, 1].copy(), points[:, 2].copy()


def _assert_matches(light, got_factor, got_source, exact: ref.ExactSource, scale: float, what):
    if exact.jump_distance < TOLERANCE:
        return
    assert abs(got_factor - exact.factor) <= TOLERANCE * max(1.0, scale), \
        f"{what}: factor {got_factor!r}, exact {exact.factor!r}"
    assert got_source == exact.source, f"{what}: colour {got_source}, exact {exact.source}"


def _attenuation_overflows(light, point, margin: float = 1.0) -> bool:
    """Whether the exact attenuation at the point (within the radius) is beyond the largest binary64 / margin."""
    if light.directional_class == "Infinite_Light":
        return False
    from mpmath import mp, mpf
    with mp.workdps(40):
        d = mp.sqrt(sum((mpf(p) - mpf(q)) ** 2 for p, q in zip(point, light.position)))
        if light.source.radius > 0 and d >= light.source.radius:
            return False
        a, b, c = (mpf(k) for k in light.source.attenuation)
        return 1 / (a + b * d + c * d * d) > mpf(np.finfo(np.float64).max) / margin


def _attenuation_scale(light, point) -> float:
    """The attenuation's size at the point: the factor's error bound scales with it (no cancellation inside)."""
    if light.directional_class == "Infinite_Light":
        return 1.0
    a, b, c = light.source.attenuation
    d = math.dist(point, light.position)
    return 1.0 / (a + b * d + c * d * d)


# ------------------------------------------------------------------------------------------------- strategies

def _normalised(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


unit_vectors = st.tuples(*[st.floats(-1, 1)] * 3).filter(lambda v: math.hypot(*v) > 0.1).map(_normalised)
widths = st.one_of(st.sampled_from([0.0, 1e-4, math.pi / 2, math.pi, 2 * math.pi]), st.floats(0, 2 * math.pi))
rates = st.one_of(st.just(0.0), st.floats(0, 3), st.sampled_from([1 / math.pi, 2 / math.pi]))
factors = st.one_of(st.just(0.0), st.floats(0, 2), st.sampled_from([1.0, 1e-3]))


@st.composite
def source_lights(draw, classes=("Infinite_Light", "Positional_Light", "Spot_Light")):
    cls = draw(st.sampled_from(classes))
    geocentric = draw(st.booleans())
    scale = 6.4e6 if geocentric else 100.0
    position = tuple(draw(st.floats(-scale, scale)) for _ in range(3))
    direction = draw(unit_vectors)
    vertical = draw(unit_vectors.filter(lambda u: _off_parallel(direction, u) > 1e-3))
    attenuation = draw(st.tuples(factors, factors, factors).filter(lambda t: any(t)))
    radius = draw(st.one_of(st.just(0.0), st.floats(0.5, 200)))
    return make_light(cls, position, direction=direction, vertical=vertical,
                      widths=(draw(widths), draw(widths)), rates=(draw(rates), draw(rates)),
                      attenuation=attenuation, radius=radius)


def _off_parallel(a, b) -> float:
    cross = (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
    angle = math.atan2(math.hypot(*cross), sum(x * y for x, y in zip(a, b)))
    return min(angle, math.pi - angle)


@st.composite
def observers(draw, light, count=12):
    """Observer positions around the light: anywhere, near its axis (1e-10 rad off), straight behind, at 1 m."""
    points = []
    lx, ly, lz = light.position
    f = light.lobe.light_direction if light.lobe is not None else (1.0, 0.0, 0.0)
    for _ in range(count):
        distance = draw(st.one_of(st.floats(1e-3, 300), st.just(1.0)))
        kind = draw(st.sampled_from(["any", "axis", "near-axis", "behind"]))
        if kind == "any":
            direction = draw(unit_vectors)
        else:
            off = draw(unit_vectors)
            eps = {"axis": 0.0, "near-axis": 1e-10, "behind": 1e-10}[kind]
            sign = -1.0 if kind == "behind" else 1.0
            direction = _normalised(tuple(sign * fc + eps * oc for fc, oc in zip(f, off)))
        point = (lx + distance * direction[0], ly + distance * direction[1], lz + distance * direction[2])
        assume(point != light.position)
        points.append(point)
    return points


angles = st.one_of(st.floats(-math.pi, math.pi),
                   st.sampled_from([0.0, math.pi / 2, -math.pi / 2, math.pi, -math.pi, 1e-10, -1e-10,
                                    math.nextafter(math.pi / 2, 0), math.nextafter(math.pi / 2, 4)]))


def _valid_pair(h, v) -> bool:
    half = math.pi / 2
    return (abs(h) == half or abs(v) == half or (abs(h) < half and abs(v) < half)
            or (abs(h) > half and abs(v) > half))


# ------------------------------------------------------------------------------------------ against the reference

@PROPERTY
@given(st.data())
def test_observer_factor_matches_the_multi_precision_reference(data):
    light = data.draw(source_lights())
    points = data.draw(observers(light))
    xs, ys, zs = _columns(points)
    beyond = [k for k, point in enumerate(points) if _attenuation_overflows(light, point)]
    if beyond:
        # Factors so small (5e-324) that 1 / (a + b d + c d^2) exceeds binary64: no number to give, an error.
        for evaluate in (sources.observers_reference, lambda *a: sources.observers_fast(*a, chunk=5)):
            with pytest.raises(EvaluationError) as caught:
                evaluate(light, xs, ys, zs)
            assert caught.value.sample_index in beyond or _attenuation_overflows(
                light, points[caught.value.sample_index], margin=4.0)
        return
    reference = sources.observers_reference(light, xs, ys, zs)
    fast = sources.observers_fast(light, xs, ys, zs, chunk=5)
    for k, point in enumerate(points):
        exact = ref.exact_observer(light, point)
        scale = _attenuation_scale(light, point)
        for name, (factor, source, weight) in (("reference", reference), ("fast", fast)):
            assert weight is None
            _assert_matches(light, float(factor[k]), int(source[k]), exact, scale, f"{name} sample {k} {point}")


@PROPERTY
@given(source_lights(), st.lists(st.tuples(angles, angles).filter(lambda p: _valid_pair(*p)), min_size=1,
                                 max_size=16))
def test_angle_profile_matches_the_multi_precision_reference(light, pairs):
    h = np.array([p[0] for p in pairs])
    v = np.array([p[1] for p in pairs])
    factor, source, weight = sources.from_angles(light, h, v)
    assert weight is None
    for k, (hk, vk) in enumerate(pairs):
        exact = ref.exact_angles(light, hk, vk)
        _assert_matches(light, float(factor[k]), int(source[k]), exact, 1.0, f"pair {k} ({hk!r}, {vk!r})")


def test_fast_path_equals_the_reference_on_many_observers_with_threads():
    rng = np.random.default_rng(7)
    light = make_light("Spot_Light", (10.0, -5.0, 30.0), direction=_normalised((0.2, -0.3, -1.0)),
                       widths=(1.1, 0.7), rates=(0.6, 0.9), attenuation=(1.0, 0.02, 0.001), radius=80.0)
    points = rng.uniform(-100, 100, size=(20_000, 3))
    xs, ys, zs = _columns(points)
    want = sources.observers_reference(light, xs, ys, zs)
    got = sources.observers_fast(light, xs, ys, zs, chunk=1000, threads=2)
    assert (got[1] == want[1]).all()
    np.testing.assert_allclose(got[0], want[0], rtol=1e-14, atol=0)
    assert 0 < int((want[1] == numerics.SOURCE_PRIMARY).sum()) < len(points), "the scene must light some points"


# ------------------------------------------------------------------------------------------- the rules, by example

def test_positional_attenuation_and_radius():
    light = make_light("Positional_Light", (1.0, 2.0, 3.0), attenuation=(1.0, 0.5, 0.25), radius=5.0)
    # d = 2: 1 / (1 + 1 + 1); d = 5 exactly (a 3-4-5 triangle) is on the sphere, so outside; just inside is lit.
    points = [(1.0, 2.0, 5.0), (4.0, 6.0, 3.0), (1.0, 2.0, math.nextafter(8.0, 0.0))]
    factor, source, _ = sources.observers_reference(light, *_columns(points))
    assert factor[0] == pytest.approx(1 / 3, rel=1e-15)
    assert factor[1] == 0.0 and source[1] == numerics.SOURCE_NONE
    assert factor[2] > 0.0 and source[2] == numerics.SOURCE_PRIMARY


def test_a_radius_of_zero_is_unbounded():
    light = make_light("Positional_Light", attenuation=(0.0, 0.0, 1.0), radius=0.0)
    factor, source, _ = sources.observers_fast(light, *_columns([(1e6, 0.0, 0.0)]))
    assert factor[0] == pytest.approx(1e-12, rel=1e-15) and source[0] == numerics.SOURCE_PRIMARY


def test_spot_cone_and_drop_off():
    # Looking along +x, vertical +z: the frame is r = (0, -1, 0), u = (0, 0, 1), f = (1, 0, 0).
    light = make_light("Spot_Light", widths=(1.0, 0.6), rates=(0.5, 1.0))
    h_angle = 0.3                    # a horizontal offset inside the 0.5 half-width
    points = [(1.0, 0.0, 0.0),                                   # on the axis
              (math.cos(h_angle), -math.sin(h_angle), 0.0),      # h = 0.3 (r is -y): ρ = 0.6
              (math.cos(0.31), 0.0, math.sin(0.31)),             # v = 0.31 > b = 0.3: outside
              (-1.0, 0.0, 0.0)]                                  # straight behind
    factor, source, _ = sources.observers_reference(light, *_columns(points))
    assert factor[0] == 1.0
    assert factor[1] == pytest.approx(1 - 0.3 * 0.5, rel=1e-14)
    assert factor[2] == 0.0 and source[2] == numerics.SOURCE_NONE
    assert factor[3] == 0.0 and source[3] == numerics.SOURCE_NONE


def test_spot_elliptical_cone_uses_the_normalised_radius():
    # On the diagonal of the frame, |h| and |v| are each below their half-widths, yet ρ > 1: a cone, not a pyramid.
    light = make_light("Spot_Light", widths=(1.0, 1.0))
    t = math.tan(0.4)
    point = (1.0, -t, t)                 # h = v = 0.4 < 0.5; θ = atan(t·√2) ≈ 0.53 > 0.5
    factor, _, _ = sources.observers_fast(light, *_columns([point]))
    assert factor[0] == 0.0
    factor, _, _ = sources.from_angles(light, np.array([0.4]), np.array([0.4]))
    assert factor[0] == 0.0
    factor, _, _ = sources.from_angles(light, np.array([0.34]), np.array([0.34]))
    assert factor[0] == 1.0


def test_spot_near_the_axis_keeps_its_digits():
    light = make_light("Spot_Light", (6.4e6, 1.0e5, -2.0e5), direction=_normalised((1.0, 2.0, 3.0)),
                       vertical=(0.0, 0.0, 1.0), widths=(2e-9, 2e-9))
    exact = ref.exact_observer(light, (6.4e6 + 1.0 * light.lobe.light_direction[0],
                                       1.0e5 + 1.0 * light.lobe.light_direction[1],
                                       -2.0e5 + 1.0 * light.lobe.light_direction[2]))
    point = [(6.4e6 + light.lobe.light_direction[0], 1.0e5 + light.lobe.light_direction[1],
              -2.0e5 + light.lobe.light_direction[2])]
    factor, source, _ = sources.observers_reference(light, *_columns(point))
    assert exact.source == ref.PRIMARY, "the sample is within a 1e-9 rad cone"
    assert int(source[0]) == exact.source and abs(factor[0] - exact.factor) <= TOLERANCE


def test_a_zero_width_makes_the_cone_empty():
    light = make_light("Spot_Light", widths=(0.0, 1.0))
    factor, source, _ = sources.observers_reference(light, *_columns([(1.0, 0.0, 0.0)]))
    assert factor[0] == 0.0 and source[0] == numerics.SOURCE_NONE


def test_full_width_spot_lights_everything_but_straight_behind():
    light = make_light("Spot_Light", widths=(2 * math.pi, 2 * math.pi))
    points = [(0.0, 1.0, 0.0), (-1.0, 0.2, 0.1), (-1.0, 0.0, 0.0)]
    factor, _, _ = sources.observers_reference(light, *_columns(points))
    assert factor[0] == 1.0 and factor[1] == 1.0 and factor[2] == 0.0


def test_angle_samples_ignore_distance():
    light = make_light("Positional_Light", attenuation=(4.0, 0.0, 0.0), radius=1.0)
    factor, source, _ = sources.from_angles(light, np.array([0.0, 2.0]), np.array([0.5, -3.0]))
    assert list(factor) == [1.0, 1.0] and list(source) == [1, 1]


def test_angle_pairs_that_are_no_direction_are_rejected():
    light = make_light("Spot_Light")
    with pytest.raises(EvaluationError, match="no direction"):
        sources.from_angles(light, np.array([0.2]), np.array([2.0]))


def test_infinite_light_lights_every_point_even_at_its_location():
    light = make_light("Infinite_Light", (5.0, 5.0, 5.0), direction=(0.0, 0.0, -1.0))
    points = [(5.0, 5.0, 5.0), (1e7, -1e7, 3.0)]
    for rule in (sources.observers_reference, sources.observers_fast):
        factor, source, _ = rule(light, *_columns(points))
        assert list(factor) == [1.0, 1.0] and list(source) == [1, 1]
    samples = evaluate_light(light, positions=points)
    assert np.isnan(samples.h).all() and np.isnan(samples.v).all()
    assert samples.rgb(0) == light.source.diffuse


@pytest.mark.parametrize("cls", ["Positional_Light", "Spot_Light"])
def test_an_observer_at_the_light_is_an_error(cls):
    light = make_light(cls, (1.0, 2.0, 3.0))
    points = [(0.0, 0.0, 0.0), (1.0, 2.0, 3.0)]
    for rule in (sources.observers_reference, sources.observers_fast):
        with pytest.raises(EvaluationError) as info:
            rule(light, *_columns(points))
        assert info.value.sample_index == 1
    with pytest.raises(EvaluationError):
        evaluate_light(light, positions=points)


def test_plane_angles_are_null_for_positional_and_numbers_for_spot():
    point = [(3.0, 0.5, 0.25)]
    positional = evaluate_light(make_light("Positional_Light"), positions=point)
    assert np.isnan(positional.h[0]) and np.isnan(positional.v[0])
    spot = evaluate_light(make_light("Spot_Light", widths=(3.0, 3.0)), positions=point)
    assert spot.h[0] == pytest.approx(math.atan2(-0.5, 3.0)) and spot.v[0] == pytest.approx(math.atan2(0.25, 3.0))
    assert spot.colour(0) == "primary" and spot.rgb(0) == (0.9, 0.8, 0.7)


def test_the_registry_holds_this_module_for_the_three_classes():
    for cls in ("Infinite_Light", "Positional_Light", "Spot_Light"):
        assert rule_for(cls) is sources


def test_a_point_light_is_not_a_source():
    light = make_light("Positional_Light")
    import dataclasses
    not_a_source = dataclasses.replace(light, directional_class="Light_Rendering_Properties", source=None)
    with pytest.raises(EvaluationError, match="not a light source"):
        sources.observers_reference(not_a_source, *_columns([(1.0, 0.0, 0.0)]))


# ----------------------------------------------------------------------------------------------------- the sample

def test_sample_validates_and_holds_every_class_inside_containers():
    for path in (SAMPLE_FILE, SAMPLE_FILE.with_suffix(".xml")):
        loaded = check_file(path)
        assert loaded.ok, [str(i) for i in loaded.issues]
        assert {i.code for i in loaded.issues} <= {"class-not-modelled"}
        classes = [light.directional_class for light in loaded.lights]
        assert set(classes) == {"Infinite_Light", "Positional_Light", "Spot_Light"}
        assert any(light.pointer.count("/components/") >= 2 for light in loaded.lights), "one nested two deep"
    json_lights = check_file(SAMPLE_FILE).lights
    assert json_lights == check_file(SAMPLE_FILE.with_suffix(".xml")).lights


def test_sample_xml_is_what_the_xml_writer_writes():
    tree = json.loads(SAMPLE_FILE.read_text())
    assert SAMPLE_FILE.with_suffix(".xml").read_bytes() == xml_format.write(tree)


def test_sample_evaluates_from_a_samples_file(tmp_path, cli):
    csv_path = tmp_path / "points.csv"
    csv_path.write_text("x,y,z\n0,21.25,0\n-40,-60,0\n500,500,0\n")
    code, out, err = cli("evaluate", SAMPLE_FILE, "--light", "flood-north", "--light", "lamp-1", "--light", "sun",
                         "--samples", csv_path)
    assert code == 0, err
    lights = {entry["id"]: entry["samples"] for entry in json.loads(out)["lights"]}
    flood, lamp, sun = lights["flood-north"], lights["lamp-1"], lights["sun"]
    # The floodlight's axis meets the ground at (0, 21.25, 0), 31.25 m away: 1 / (1 + 0.0005·31.25²).
    assert flood[0]["intensity"] == pytest.approx(1 / (1 + 0.0005 * 31.25 ** 2), rel=1e-14)
    assert flood[0]["colour"] == "primary" and flood[0]["rgb"] == [0.95, 0.97, 1.0]
    assert lamp[1]["intensity"] == pytest.approx(1 / (1 + 0.05 * 8 + 0.01 * 64), rel=1e-14)
    assert lamp[1]["h"] is None and lamp[1]["v"] is None
    assert lamp[2]["colour"] == "none" and lamp[2]["visible"] is False and lamp[2]["rgb"] is None
    assert [s["intensity"] for s in sun] == [1.0, 1.0, 1.0]


# ------------------------------------------------------------------------------------------------ invalid files

def _rgb(cls, r=0.5, g=0.5, b=0.5):
    return {"class": cls, "fields": {"colour_model": "SE_COLRMOD_RGB", "red": r, "green": g, "blue": b}}


COLOURS = [_rgb("Ambient_Colour"), _rgb("Diffuse_Colour"), _rgb("Specular_Colour")]
POSITIONAL_FIELDS = {"radius": 10.0, "constant_attenuation_factor": 1.0, "linear_attenuation_factor": 0.0,
                     "quadratic_attenuation_factor": 0.0}
LOCATION = {"class": "Location_3D", "fields": {"coordinates": [0.0, 0.0, 5.0]}}


def _vector(vector_type, unit_vector, location=False):
    vector = {"class": "Reference_Vector", "fields": {"vector_type": vector_type, "unit_vector": unit_vector}}
    if location:
        vector["components"] = [copy.deepcopy(LOCATION)]
    return vector


def _lobe(direction=(0.0, 0.0, -1.0), vertical=(1.0, 0.0, 0.0)):
    return {"class": "Lobe_Data", "fields": {"horizontal_width": 1.0, "vertical_width": 1.0}, "components": [
        _vector("SE_REFVEC_LIGHT_DIRECTION", list(direction)), _vector("SE_REFVEC_VERTICAL_AXIS", list(vertical))]}


def infinite():
    return {"class": "Infinite_Light", "id": "sun", "components": [
        _vector("SE_REFVEC_LIGHT_DIRECTION", [0.0, 0.0, -1.0], location=True), *copy.deepcopy(COLOURS)]}


def positional():
    return {"class": "Positional_Light", "id": "lamp", "fields": dict(POSITIONAL_FIELDS),
            "components": [copy.deepcopy(LOCATION), *copy.deepcopy(COLOURS)]}


def spot():
    return {"class": "Spot_Light", "id": "flood",
            "fields": {**POSITIONAL_FIELDS, "horizontal_drop_off_rate": 0.5, "vertical_drop_off_rate": 0.5},
            "components": [copy.deepcopy(LOCATION), _lobe(), *copy.deepcopy(COLOURS)]}


def _edit(make, change):
    obj = make()
    change(obj)
    return obj


def _drop_component(cls):
    return lambda obj: obj["components"].__setitem__(slice(None), [c for c in obj["components"] if c["class"] != cls])


def _add_component(component):
    return lambda obj: obj["components"].append(copy.deepcopy(component))


def _set_field(name, value):
    return lambda obj: obj.setdefault("fields", {}).__setitem__(name, value)


def _drop_field(name):
    return lambda obj: obj["fields"].pop(name)


def _zero_attenuation(obj):
    obj["fields"].update(constant_attenuation_factor=0.0, linear_attenuation_factor=0.0,
                         quadratic_attenuation_factor=0.0)


INVALID = {
    # name: (object, wrapped in a container?, [(code, pointer)])
    "positional-attenuation-zero": (_edit(positional, _zero_attenuation), False, [("attenuation-zero", "/objects/0")]),
    "spot-attenuation-zero": (_edit(spot, _zero_attenuation), True,
                              [("attenuation-zero", "/objects/0/components/0")]),
    "infinite-vector-type": (_edit(infinite, lambda o: o["components"][0]["fields"].__setitem__(
        "vector_type", "SE_REFVEC_VERTICAL_AXIS")), False, [("vector-type", "/objects/0")]),
    "infinite-vector-location-missing": (_edit(infinite, lambda o: o["components"][0].pop("components")), True,
                                         [("vector-location-missing", "/objects/0/components/0/components/0")]),
    "infinite-vector-missing": (_edit(infinite, _drop_component("Reference_Vector")), False,
                                [("component-count", "/objects/0")]),
    "infinite-two-vectors": (_edit(infinite, _add_component(
        _vector("SE_REFVEC_LIGHT_DIRECTION", [1.0, 0.0, 0.0], location=True))), False,
        [("component-count", "/objects/0")]),
    "infinite-vector-not-unit": (_edit(infinite, lambda o: o["components"][0]["fields"].__setitem__(
        "unit_vector", [0.0, 0.0, -2.0])), False, [("vector-not-unit", "/objects/0/components/0/fields/unit_vector")]),
    "infinite-radius-unknown": (_edit(infinite, _set_field("radius", 1.0)), False,
                                [("field-unknown", "/objects/0/fields/radius")]),
    "infinite-boolean-string": (_edit(infinite, _set_field("apply_to_children", "yes")), False,
                                [("field-type", "/objects/0/fields/apply_to_children")]),
    "positional-location-missing": (_edit(positional, _drop_component("Location_3D")), False,
                                    [("component-count", "/objects/0")]),
    "positional-radius-missing": (_edit(positional, _drop_field("radius")), False,
                                  [("field-missing", "/objects/0/fields")]),
    "positional-radius-negative": (_edit(positional, _set_field("radius", -1.0)), False,
                                   [("field-range", "/objects/0/fields/radius")]),
    "positional-linear-negative": (_edit(positional, _set_field("linear_attenuation_factor", -0.5)), False,
                                   [("field-range", "/objects/0/fields/linear_attenuation_factor")]),
    "positional-quadratic-missing": (_edit(positional, _drop_field("quadratic_attenuation_factor")), False,
                                     [("field-missing", "/objects/0/fields")]),
    "positional-drop-off-unknown": (_edit(positional, _set_field("horizontal_drop_off_rate", 0.5)), False,
                                    [("field-unknown", "/objects/0/fields/horizontal_drop_off_rate")]),
    "positional-lobe-unexpected": (_edit(positional, _add_component(_lobe())), False,
                                   [("component-unexpected", "/objects/0")]),
    "spot-lobe-missing": (_edit(spot, _drop_component("Lobe_Data")), True,
                          [("component-count", "/objects/0/components/0")]),
    "spot-drop-off-negative": (_edit(spot, _set_field("vertical_drop_off_rate", -0.1)), False,
                               [("field-range", "/objects/0/fields/vertical_drop_off_rate")]),
    "spot-lobe-parallel": (_edit(spot, lambda o: o["components"].__setitem__(
        1, _lobe(direction=(0.0, 0.0, -1.0), vertical=(0.0, 0.0, 1.0)))), False,
        [("lobe-vectors-parallel", "/objects/0/components/1")]),
    "spot-diffuse-out-of-range": (_edit(spot, lambda o: o["components"][3]["fields"].__setitem__("red", 1.5)),
                                  False, [("field-range", "/objects/0/components/3/fields/red")]),
}
for _make in (infinite, positional, spot):
    for _colour in ("Ambient_Colour", "Diffuse_Colour", "Specular_Colour"):
        _name = _make.__name__
        INVALID[f"{_name}-{_colour.lower()}-missing"] = (_edit(_make, _drop_component(_colour)), False,
                                                         [("component-count", "/objects/0")])
        INVALID[f"{_name}-{_colour.lower()}-twice"] = (_edit(_make, _add_component(_rgb(_colour))), False,
                                                       [("component-count", "/objects/0")])
    INVALID[f"{_make.__name__}-emissive-unexpected"] = (_edit(_make, _add_component(_rgb("Emissive_Colour"))), False,
                                                        [("component-unexpected", "/objects/0")])


def _transmittal(obj, in_container):
    top = {"class": "Aggregate_Geometry", "id": "container", "components": [obj]} if in_container else obj
    return {"format": "sedris-light/1", "name": "case", "srf": "LOCAL_SPACE_RECTANGULAR_3D", "objects": [top]}


@pytest.mark.parametrize("encoding", ["json", "xml"])
@pytest.mark.parametrize("name", sorted(INVALID))
def test_invalid_source_reports_its_code_and_pointer(tmp_path, name, encoding):
    obj, in_container, expected = INVALID[name]
    tree = _transmittal(obj, in_container)
    path = tmp_path / f"{name}.{encoding}"
    path.write_bytes(json.dumps(tree).encode() if encoding == "json" else xml_format.write(tree))
    loaded = check_file(path)
    found = [(issue.code, issue.pointer) for issue in loaded.issues]
    assert not loaded.ok, found
    for code, pointer in expected:
        assert (code, pointer) in found, f"{name}.{encoding}: expected {code} at {pointer}, got {found}"
    assert all(issue.line is not None for issue in loaded.issues), found


@pytest.mark.parametrize("make", [infinite, positional, spot], ids=lambda m: m.__name__)
def test_the_valid_bases_of_the_invalid_cases_are_valid(tmp_path, make):
    """The negative control: each invalid case above differs from a valid file by its one mistake."""
    for in_container in (False, True):
        path = tmp_path / "valid.json"
        path.write_text(json.dumps(_transmittal(make(), in_container)))
        loaded = check_file(path)
        assert loaded.ok and {i.code for i in loaded.issues} <= {"class-not-modelled"}, \
            [str(i) for i in loaded.issues]
        assert [light.directional_class for light in loaded.lights] == [make()["class"]]


def test_an_attenuation_beyond_the_largest_number_is_an_error_not_infinity():
    light = make_light("Positional_Light", attenuation=(0.0, 0.0, 5e-324))
    xs, ys, zs = _columns([(1e9, 0.0, 0.0), (0.0, 0.0, 1.0), (0.0, 0.5, 0.0)])
    for evaluate in (sources.observers_reference, sources.observers_fast):
        with pytest.raises(EvaluationError, match="observer sample 1 .*too small for that distance") as caught:
            evaluate(light, xs, ys, zs)
        assert caught.value.sample_index == 1
    with pytest.raises(EvaluationError) as caught:
        sources.observers_fast(light, xs, ys, zs, chunk=1)
    assert caught.value.sample_index == 1   # counted among all the samples, not within its block
    far = sources.observers_reference(light, xs[:1], ys[:1], zs[:1])[0]
    assert far[0] == 1.0 / (5e-324 * (1e9 * 1e9)) and math.isfinite(far[0])   # far enough: a number again


def test_a_factor_of_zero_adds_nothing_even_where_the_distance_overflows():
    light = make_light("Positional_Light", attenuation=(2.0, 0.0, 0.0))
    xs, ys, zs = _columns([(1e200, 1e200, 0.0), (3.0, 4.0, 0.0)])
    for evaluate in (sources.observers_reference, sources.observers_fast):
        factor, source, _ = evaluate(light, xs, ys, zs)
        assert factor.tolist() == [0.5, 0.5]
    linear = make_light("Positional_Light", attenuation=(1.0, 1.0, 0.0))
    assert sources.observers_reference(linear, *_columns([(1e200, 1e200, 0.0)]))[0].tolist() == [0.0]
