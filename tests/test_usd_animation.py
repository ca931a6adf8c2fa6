"""Lights in time in a USD stage (sedris_light.usd.animation): a client that reads the stage at a time code sees what
evaluation says at that time — the intensity switching, the orientation turning, the translation moving — and at the
default time code the steady light. The stage is built here as the writer builds it (SphereLight, xformOp:translate
double3, xformOp:orient quatd, local -Z along the light direction, +Y along u) and opened with Usd.Stage."""
from __future__ import annotations

import copy
import json
import math

import numpy as np
import pytest
from pxr import Gf, Sdf, Usd

import mp_reference_time as ref
from conftest import SAMPLES
from sedris_light.numerics import fast_frame
from sedris_light import api
from sedris_light.behaviours import timing
from sedris_light.evaluation import evaluate_light
from sedris_light.lights import Flashing, Light, LightColour, Lobe, Moving, Strobing
from sedris_light.usd import animation, placement
from sedris_light.usd.errors import UsdExportError, UsdImportError
from test_usd_helpers import validation_errors

T = Sdf.ValueTypeNames
VARYING = Sdf.VariabilityVarying
TPS = animation.TIME_CODES_PER_SECOND
#: A client reading more than this far (seconds) from a switch sees exactly the on or off value.
SWITCH_MARGIN = 1e-3
#: The orientation a client reads is within this angle (radians) of the exact turn.
TURN_TOLERANCE = 1e-6


def unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


def make_light(i=0, *, lobe=True, direction=(0.6, 0.48, 0.64), vertical=(0.0, 0.0, 1.0), position=(10.0, 20.0, 3.0),
               full=0.9, **behaviours) -> Light:
    return Light(id=f"L{i}", pointer=f"/objects/{i}", position=tuple(position),
                 directional_class="Pyramid_Directional_Light" if lobe else "Light_Rendering_Properties",
                 lobe=Lobe(0.7, 0.35, unit(direction), unit(vertical)) if lobe else None,
                 use_full_intensity=False, minimum_colour_intensity=0.2, invisible_behind=False,
                 primary=LightColour((1.0, 1.0, 1.0), full), secondary=LightColour((1.0, 0.0, 0.0), 1.0),
                 **behaviours)


def build_stage(lights, *, time_span=None, origin=(0.0, 0.0, 0.0), orient_type=T.Quatd, compact=False,
                max_samples=animation.MAX_SAMPLES):
    """A layer laid out as the writer lays it out, animated by sedris_light.usd.animation; returns (stage, notes,
    light prim paths, span). With ``compact``, the steady intensity sits on a class prim the lights inherit."""
    layer = Sdf.Layer.CreateAnonymous(".usda")
    layer.defaultPrim = "World"
    layer.pseudoRoot.SetInfo("upAxis", "Z")
    layer.pseudoRoot.SetInfo("metersPerUnit", 1.0)
    world = Sdf.PrimSpec(layer, "World", Sdf.SpecifierDef, "Xform")
    group = Sdf.PrimSpec(world, "group", Sdf.SpecifierDef, "Xform")
    if any(origin):
        Sdf.AttributeSpec(group, "xformOp:translate", T.Double3, VARYING, False).default = Gf.Vec3d(*origin)
        Sdf.AttributeSpec(group, "xformOpOrder", T.TokenArray, Sdf.VariabilityUniform, False).default = \
            ["xformOp:translate"]
    chunk = Sdf.PrimSpec(group, "Lights_0000", Sdf.SpecifierDef, "Xform")
    span = animation.animation_span(lights, time_span)
    if span is not None:
        animation.layer_time_metadata(layer, span)
    shared = None
    if compact:
        classes = Sdf.PrimSpec(layer, "_classes", Sdf.SpecifierClass, "")
        shared = Sdf.PrimSpec(classes, "light", Sdf.SpecifierClass, "SphereLight")
        Sdf.AttributeSpec(shared, "inputs:intensity", T.Float, VARYING, False).default = lights[0].primary.full_intensity
    notes, paths = [], []
    for i, light in enumerate(lights):
        prim = Sdf.PrimSpec(chunk, f"L{i}", Sdf.SpecifierDef, "SphereLight")
        paths.append(prim.path)
        intensity = light.primary.full_intensity
        if shared is not None:
            prim.inheritPathList.Prepend(shared.path)
        else:
            Sdf.AttributeSpec(prim, "inputs:intensity", T.Float, VARYING, False).default = intensity
        Sdf.AttributeSpec(prim, "inputs:radius", T.Float, VARYING, False).default = 0.0
        translate = tuple(p - o for p, o in zip(light.position, origin))
        Sdf.AttributeSpec(prim, "xformOp:translate", T.Double3, VARYING, False).default = Gf.Vec3d(*translate)
        quat = (placement.orientation_quaternion(light.lobe.light_direction, light.lobe.vertical_axis)
                if light.lobe is not None else placement.IDENTITY_QUATERNION)
        value = Gf.Quatd(*quat) if orient_type == T.Quatd else Gf.Quatf(quat[0], Gf.Vec3f(*quat[1:]))
        Sdf.AttributeSpec(prim, "xformOp:orient", orient_type, VARYING, False).default = value
        Sdf.AttributeSpec(prim, "xformOpOrder", T.TokenArray, Sdf.VariabilityUniform, False).default = \
            ["xformOp:translate", "xformOp:orient"]
        animation.author_attributes(prim, light)
        if span is not None and light.has_time_behaviour:
            notes += animation.author_animation(prim, light, span, intensity, translate, value,
                                                max_samples=max_samples)
    return Usd.Stage.Open(layer), notes, paths, span


def time_codes(span, count=1500, seed=3):
    """Whole time codes over the span (at most ``count`` of them, evenly spread) and ``count`` fractional ones."""
    start, end = (s * TPS for s in span)
    rng = np.random.default_rng(seed)
    whole = np.arange(math.ceil(start), math.floor(end) + 1, dtype=np.float64)
    whole = whole[::max(1, len(whole) // count)]
    codes = np.concatenate([whole, rng.uniform(start, end, count), np.linspace(start, end, 51)])
    return sorted(set(codes.tolist()))


def rotate_vector(q: Gf.Quatd, v):
    return Gf.Rotation(q).TransformDir(Gf.Vec3d(*v))


def angle_between(a, b) -> float:
    a, b = np.array(a, dtype=np.float64), np.array(b, dtype=np.float64)
    return math.atan2(np.linalg.norm(np.cross(a, b)), float(np.dot(a, b)))


# ------------------------------------------------------------------------------------------------ intensity

FLASHERS = [make_light(i, flashing=Flashing(0.5, 0.04 * i, 0.04)) for i in range(4)]
STROBES = [make_light(10, strobing=Strobing(2.0, 0.3)), make_light(11, lobe=False, strobing=Strobing(0.7, 0.0),
                                                                  flashing=Flashing(1.1, 0.2, 0.6))]


@pytest.mark.parametrize("lights", [FLASHERS, STROBES], ids=["flashing", "strobing+flashing"])
def test_a_client_reads_the_intensity_evaluation_gives_at_each_time_code(lights):
    stage, notes, paths, span = build_stage(lights, time_span=(0.0, 9.5))
    assert notes == []
    for light, path in zip(lights, paths):
        attribute = stage.GetAttributeAtPath(path.AppendProperty("inputs:intensity"))
        on_value = attribute.Get()
        assert on_value == pytest.approx(light.primary.full_intensity, rel=1e-7)
        compared = 0
        for code in time_codes(span, 500):
            t = code / TPS
            on, switch_distance = ref.exact_on(light, t)
            if switch_distance <= SWITCH_MARGIN:
                continue
            compared += 1
            assert attribute.Get(code) == (on_value if on else 0.0), (light.id, code, t)
            seen = evaluate_light(light, angles=[[0.0, 0.0]], t=t)
            assert (float(seen.intensity[0]) > 0.0) is on
        assert compared > 700


def test_at_a_switch_the_new_state_is_read():
    light = make_light(flashing=Flashing(1.0, 0.5, 0.25))
    stage, _, (path,), _ = build_stage([light], time_span=(0.0, 3.0))
    attribute = stage.GetAttributeAtPath(path.AppendProperty("inputs:intensity"))
    on_value = attribute.Get()
    for t, on in ((0.5, True), (0.75, False), (1.5, True), (1.75, False), (0.5 - 2e-4, False), (0.75 - 2e-4, True)):
        assert attribute.Get(t * TPS) == (on_value if on else 0.0), t
    # The whole ramp lies within RAMP before each switch.
    times = attribute.GetTimeSamples()
    assert min(b - a for a, b in zip(times, times[1:])) == pytest.approx(animation.RAMP * TPS)


def test_a_light_off_for_the_whole_span_reads_off_and_one_on_throughout_is_left_steady():
    late = make_light(0, flashing=Flashing(1.0, 50.0, 0.5))
    steady_strobe = make_light(1, strobing=Strobing(0.0, 0.0))
    stage, _, paths, _ = build_stage([late, steady_strobe], time_span=(0.0, 10.0))
    late_attr = stage.GetAttributeAtPath(paths[0].AppendProperty("inputs:intensity"))
    assert [late_attr.Get(c) for c in (0.0, 100.0, 240.0)] == [0.0, 0.0, 0.0]
    assert late_attr.Get() == pytest.approx(0.9, rel=1e-7)
    strobe_attr = stage.GetAttributeAtPath(paths[1].AppendProperty("inputs:intensity"))
    assert strobe_attr.GetNumTimeSamples() == 0


def test_the_default_time_code_reads_the_steady_light():
    light = make_light(flashing=Flashing(1.0, 0.0, 0.5), rotating_period=4.0,
                       moving=Moving(2.0, 1.0, (1.0, 0.0, 0.0)))
    stage, _, (path,), _ = build_stage([light], time_span=(0.0, 8.0))
    prim = stage.GetPrimAtPath(path)
    assert prim.GetAttribute("inputs:intensity").Get() == pytest.approx(0.9, rel=1e-7)
    assert tuple(prim.GetAttribute("xformOp:translate").Get()) == light.position
    q = placement.orientation_quaternion(light.lobe.light_direction, light.lobe.vertical_axis)
    assert prim.GetAttribute("xformOp:orient").Get() == Gf.Quatd(*q)
    # ... while at a time code each is animated.
    assert prim.GetAttribute("inputs:intensity").Get(0.75 * TPS) == 0.0
    assert prim.GetAttribute("xformOp:translate").Get(3.0 * TPS)[0] == light.position[0] + 4.0


def test_a_class_holding_the_steady_intensity_is_overridden_only_in_time():
    lights = [make_light(i, flashing=Flashing(1.0, 0.25 * i, 0.5)) for i in range(3)]
    stage, _, paths, span = build_stage(lights, time_span=(0.0, 4.0), compact=True)
    for light, path in zip(lights, paths):
        attribute = stage.GetAttributeAtPath(path.AppendProperty("inputs:intensity"))
        assert attribute.Get() == pytest.approx(0.9, rel=1e-7)          # the class's default
        for code in time_codes(span, 300):
            on, distance = ref.exact_on(light, code / TPS)
            if distance > SWITCH_MARGIN:
                assert attribute.Get(code) == (attribute.Get() if on else 0.0)


# ------------------------------------------------------------------------------------------------ orientation

@pytest.mark.parametrize("orient_type", [T.Quatd, T.Quatf], ids=["quatd", "quatf"])
@pytest.mark.parametrize("period, span", [(5.0, (0.0, 12.0)), (0.7, (100000.0, 100003.5)), (1e3, (0.0, 30.0))])
def test_a_client_reads_the_turned_orientation_at_each_time_code(orient_type, period, span):
    lights = [make_light(0, rotating_period=period),
              make_light(1, direction=(1.0, 0.0, 0.02), vertical=(0.1, -0.2, 1.0), rotating_period=period),
              make_light(2, direction=(-0.3, 0.9, -0.1), vertical=(0.0, 0.0, -1.0), rotating_period=period)]
    stage, notes, paths, span = build_stage(lights, time_span=span, orient_type=orient_type)
    assert notes == []
    worst = 0.0
    for light, path in zip(lights, paths):
        attribute = stage.GetAttributeAtPath(path.AppendProperty("xformOp:orient"))
        assert attribute.GetTypeName() == orient_type
        for code in time_codes(span, 150):
            t = code / TPS
            q = Gf.Quatd(attribute.Get(code))
            f = rotate_vector(q, (0.0, 0.0, -1.0))
            u = rotate_vector(q, (0.0, 1.0, 0.0))
            # Against the independent reference: the direction turned about the vertical axis by 2π·frac(t/P).
            exact = ref.exact_turned(light.lobe.light_direction, light.lobe.vertical_axis,
                                     ref.exact_angle(period, t))
            exact_f = unit([float(c) for c in exact])
            _, exact_u, _ = fast_frame(exact_f, light.lobe.vertical_axis)
            worst = max(worst, angle_between(f, exact_f), angle_between(u, exact_u))
    assert worst <= TURN_TOLERANCE


def test_what_the_orientation_shows_is_what_evaluation_sees():
    # An observer placed along the axis a client reads at a time code sees the lobe's centre (h = v = 0).
    light = make_light(rotating_period=3.0, direction=(1.0, 0.0, 0.05))
    stage, _, (path,), span = build_stage([light], time_span=(0.0, 6.0))
    attribute = stage.GetAttributeAtPath(path.AppendProperty("xformOp:orient"))
    for code in time_codes(span, 100):
        axis = rotate_vector(attribute.Get(code), (0.0, 0.0, -1.0))
        observer = np.array(light.position) + 50.0 * np.array(axis)
        seen = evaluate_light(light, positions=[observer], t=code / TPS)
        assert abs(seen.h[0]) <= TURN_TOLERANCE and abs(seen.v[0]) <= TURN_TOLERANCE


def test_the_samples_turn_counter_clockwise_about_the_vertical_axis():
    light = make_light(direction=(1.0, 0.0, 0.0), vertical=(0.0, 0.0, 1.0), rotating_period=4.0)
    stage, _, (path,), _ = build_stage([light], time_span=(0.0, 4.0))
    attribute = stage.GetAttributeAtPath(path.AppendProperty("xformOp:orient"))
    quarter = rotate_vector(attribute.Get(1.0 * TPS), (0.0, 0.0, -1.0))
    assert max(abs(a - b) for a, b in zip(quarter, (0.0, 1.0, 0.0))) < 1e-12


def test_an_omnidirectional_rotating_light_is_not_turned():
    light = make_light(lobe=False, rotating_period=2.0)
    stage, _, (path, other), _ = build_stage([light, make_light(1, rotating_period=2.0)])
    assert stage.GetAttributeAtPath(path.AppendProperty("xformOp:orient")).GetNumTimeSamples() == 0
    assert stage.GetAttributeAtPath(other.AppendProperty("xformOp:orient")).GetNumTimeSamples() > 8


# ------------------------------------------------------------------------------------------------ translation

@pytest.mark.parametrize("origin, span", [((0.0, 0.0, 0.0), (0.0, 30.0)), ((4.2e6, 1.1e6, 4.7e6), (0.0, 30.0)),
                                          ((0.0, 0.0, 0.0), (200000.0, 200100.0))])
def test_a_client_reads_the_moved_position_at_each_time_code(origin, span):
    lights = [make_light(0, position=tuple(o + d for o, d in zip(origin, (10.0, 20.0, 3.0))),
                         moving=Moving(3.3, 4.0, unit((0.3, -0.5, 0.8)))),
              make_light(1, lobe=False, position=tuple(o + d for o, d in zip(origin, (-5.0, 1.0, 0.0))),
                         moving=Moving(0.25, 0.0, (0.0, 1.0, 0.0)))]
    stage, _, paths, span = build_stage(lights, time_span=span, origin=origin)
    for light, path in zip(lights, paths):
        attribute = stage.GetAttributeAtPath(path.AppendProperty("xformOp:translate"))
        assert attribute.GetNumTimeSamples() <= 3
        for code in time_codes(span, 300):
            t = code / TPS
            got = [o + c for o, c in zip(origin, attribute.Get(code))]
            exact = ref.exact_position(light, t)
            scale = max(1.0, max(abs(float(c)) for c in exact))
            assert max(abs(g - float(e)) for g, e in zip(got, exact)) <= 4e-16 * scale * 8, (code, got)
            assert max(abs(g - p) for g, p in zip(got, timing.position_at(light, t))) <= 4e-16 * scale * 8


def test_a_light_that_starts_moving_after_the_span_is_not_animated():
    light = make_light(moving=Moving(3.0, 100.0, (1.0, 0.0, 0.0)))
    stage, _, (path,), _ = build_stage([light], time_span=(0.0, 50.0))
    assert stage.GetAttributeAtPath(path.AppendProperty("xformOp:translate")).GetNumTimeSamples() == 0


# ------------------------------------------------------------------------------------------------ too fast

def test_a_light_too_fast_for_the_sample_budget_is_sampled_once_a_frame():
    light = make_light(flashing=Flashing(0.013, 0.0, 0.005), rotating_period=0.09)
    stage, notes, (path,), span = build_stage([light], time_span=(0.0, 60.0), max_samples=5000)
    assert len(notes) == 2 and all("once a frame" in n for n in notes)
    prim = stage.GetPrimAtPath(path)
    intensity, orient = prim.GetAttribute("inputs:intensity"), prim.GetAttribute("xformOp:orient")
    assert intensity.GetNumTimeSamples() <= 5000 and orient.GetNumTimeSamples() <= 5000
    for frame in range(0, 60 * 24 + 1, 7):
        t = frame / TPS
        on, distance = ref.exact_on(light, t)
        if distance > 1e-9:
            assert intensity.Get(frame) == (intensity.Get() if on else 0.0)
        exact = timing.light_at(light, t).lobe.light_direction
        assert angle_between(rotate_vector(orient.Get(frame), (0.0, 0.0, -1.0)), exact) <= TURN_TOLERANCE


def test_a_span_too_long_even_once_a_frame_is_refused():
    light = make_light(flashing=Flashing(0.01, 0.0, 0.005))
    with pytest.raises(UsdExportError, match=r"'L0'.*shorter --time-span"):
        build_stage([light], time_span=(0.0, 1e6), max_samples=100_000)


# ------------------------------------------------------------------------------------------------ the span

def test_the_default_span_runs_to_the_largest_delay_plus_period_at_most_600_s():
    assert animation.animation_span([make_light()]) is None
    assert animation.animation_span([make_light(twinkling=True)]) is None
    assert animation.animation_span([make_light(strobing=Strobing(0.0, 0.0))]) is None
    assert animation.animation_span([make_light(strobing=Strobing(0.0, 2.5))]) == (0.0, 2.5)
    assert animation.animation_span(FLASHERS) == (0.0, 0.12 + 0.5)
    assert animation.animation_span([make_light(rotating_period=5.0), make_light(strobing=Strobing(2.0, 1.5))]) == \
        (0.0, 5.0)
    assert animation.animation_span([make_light(rotating_period=5.0, lobe=False)]) is None
    assert animation.animation_span([make_light(moving=Moving(1.0, 10.0, (1.0, 0.0, 0.0)))]) == \
        (0.0, 10.0 + animation.MOVING_SPAN)
    assert animation.animation_span([make_light(flashing=Flashing(900.0, 0.0, 1.0))]) == (0.0, 600.0)
    assert animation.animation_span([make_light(flashing=Flashing(1.0, 0.0, 0.5))], (100000.0, 100030.0)) == \
        (100000.0, 100030.0)
    assert animation.animation_span([make_light()], (0.0, 10.0)) is None


def test_layer_time_metadata():
    layer = Sdf.Layer.CreateAnonymous(".usda")
    animation.layer_time_metadata(layer, (1.5, 20.0))
    assert (layer.startTimeCode, layer.endTimeCode, layer.timeCodesPerSecond, layer.framesPerSecond) == \
        (36.0, 480.0, 24.0, 24.0)


@pytest.mark.parametrize("text, span", [("0:30", (0.0, 30.0)), ("1.5:2", (1.5, 2.0)), ("-5:1e5", (-5.0, 1e5)),
                                        (" 0 : 10 ", (0.0, 10.0))])
def test_parse_time_span(text, span):
    assert animation.parse_time_span(text) == span


@pytest.mark.parametrize("text", ["", "30", "0:", ":5", "0:30:60", "5:5", "10:0", "0:inf", "nan:1", "0:1e999",
                                  "0:1_0", "a:b", "0,30"])
def test_parse_time_span_refuses(text):
    with pytest.raises(ValueError, match="not a time span"):
        animation.parse_time_span(text)


# ------------------------------------------------------------------------------------------------ attributes

BEHAVING = make_light(flashing=Flashing(0.5, 0.25, 0.125), strobing=Strobing(2.0, 0.0), rotating_period=30.0,
                      moving=Moving(12.5, 3.0, unit((0.0, 0.6, 0.8))), twinkling=True)


def test_the_behaviours_attributes_and_back():
    stage, _, (path,), _ = build_stage([BEHAVING], time_span=(0.0, 1.0))
    prim = stage.GetPrimAtPath(path)
    names = [name for name, _, _ in animation.attributes(BEHAVING)]
    assert names == [a.name for a in animation.TIME_ATTRIBUTES]
    for name, type_name, value in animation.attributes(BEHAVING):
        attribute = prim.GetAttribute(name)
        assert attribute.IsCustom() and attribute.GetTypeName() == type_name
        assert attribute.Get() == value
    back = animation.behaviours_from_attributes(lambda name: prim.GetAttribute(name).Get()
                                                if prim.HasAttribute(name) else None)
    assert back == {"flashing": BEHAVING.flashing, "strobing": BEHAVING.strobing, "rotating_period": 30.0,
                    "moving": BEHAVING.moving, "twinkling": True}
    assert animation.attributes(make_light()) == []
    assert animation.behaviours_from_attributes(lambda name: None) == {}


def test_a_half_written_behaviour_is_refused_on_import():
    values = {"sedris:flashing:delay": 1.0, "sedris:flashing:period": 2.0}
    with pytest.raises(UsdImportError, match="sedris:flashing:duration"):
        animation.behaviours_from_attributes(values.get)
    assert animation.behaviours_from_attributes({"sedris:strobing:period": 2.0}.get) == \
        {"strobing": Strobing(2.0, 0.0)}


def test_the_behaviour_components_validate_and_read_back_as_the_same_light(seed_tree):
    values = {name: value for name, _, value in animation.attributes(BEHAVING)}
    tree = copy.deepcopy(seed_tree)
    point = tree["objects"][0]
    lrp = point["components"][1]
    lrp["components"] += animation.behaviour_components(values.get, point["components"][0]["fields"]["coordinates"])
    loaded = api.check_bytes(json.dumps(tree).encode("utf-8"), "imported.json")
    assert [i for i in loaded.issues if i.severity == "error"] == []
    light = loaded.lights[0]
    assert (light.flashing, light.strobing, light.rotating_period, light.moving, light.twinkling) == \
        (BEHAVING.flashing, BEHAVING.strobing, BEHAVING.rotating_period, BEHAVING.moving, True)


def test_steady_lights_get_nothing():
    lights = [make_light(i) for i in range(50)]
    stage, notes, paths, span = build_stage(lights)
    assert span is None and notes == []
    layer = stage.GetRootLayer()
    assert not layer.HasTimeCodesPerSecond() and not layer.HasStartTimeCode()
    assert all(layer.ListTimeSamplesForPath(p.AppendProperty(n)) == [] for p in paths
               for n in ("inputs:intensity", "xformOp:orient", "xformOp:translate"))


# ------------------------------------------------------------------------------------------------ the samples

@pytest.mark.parametrize("name", ["approach-flashers", "runway-strobes", "rotating-beacon"])
def test_the_time_samples_animate_to_a_valid_stage(tmp_path, name):
    lights = api.load(SAMPLES / f"{name}.json").lights
    stage, notes, paths, span = build_stage(lights)
    assert notes == [] and span is not None and span[0] == 0.0
    target = tmp_path / f"{name}.usda"
    stage.GetRootLayer().Export(str(target))
    assert validation_errors(target) == []
    reopened = Usd.Stage.Open(str(target))
    assert reopened.GetTimeCodesPerSecond() == 24.0
    assert reopened.GetEndTimeCode() == span[1] * 24.0
    for light, path in zip(lights, paths):
        prim = reopened.GetPrimAtPath(path)
        for code in time_codes(span, 100):
            t = code / TPS
            if light.rotating_period is not None:
                f = rotate_vector(prim.GetAttribute("xformOp:orient").Get(code), (0.0, 0.0, -1.0))
                assert angle_between(f, timing.light_at(light, t).lobe.light_direction) <= TURN_TOLERANCE
            else:
                on, distance = ref.exact_on(light, t)
                if distance > SWITCH_MARGIN:
                    value = prim.GetAttribute("inputs:intensity").Get(code)
                    assert value == (prim.GetAttribute("inputs:intensity").Get() if on else 0.0)
