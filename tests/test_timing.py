"""Lights in time: flashing, strobing, rotating, moving and twinkling, evaluated at a time t against an independent
multi-precision reference (tests/mp_reference_time.py), and the rules' boundaries (exactly at a delay, at the end of
an on part, a strobing period of 0), in evaluation and in validation."""
from __future__ import annotations

import copy
import dataclasses
import json
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import mp_reference_time as ref
from sedris_light import api, evaluation
from sedris_light.behaviours import timing
from sedris_light.errors import EvaluationError
from sedris_light.evaluation import evaluate_light
from sedris_light.lights import Flashing, Light, LightColour, Lobe, Moving, Strobing

WHITE, RED = (1.0, 1.0, 1.0), (1.0, 0.0, 0.0)
#: The accuracy bound (docs/EVALUATION.md): 1e-12 in intensity, except within 1e-12 rad of a jump in space or 1e-9 s of a switch in time.
TOLERANCE = 1e-12
SWITCH_EXEMPTION = 1e-9
ANGLE_EXEMPTION = 1e-12


def unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


def light(*, lobe=True, direction=(1.0, 0.0, 0.0), vertical=(0.0, 0.0, 1.0), widths=(0.7, 0.35),
          position=(0.0, 0.0, 0.0), full=0.9, minimum=0.2, use_full=False, invisible_behind=False,
          secondary=1.0, extinguishing_range=0.0, **behaviours) -> Light:
    return Light(
        id="L", pointer="/objects/0", position=tuple(position),
        directional_class="Pyramid_Directional_Light" if lobe else "Light_Rendering_Properties",
        lobe=Lobe(widths[0], widths[1], unit(direction), unit(vertical)) if lobe else None,
        use_full_intensity=use_full, minimum_colour_intensity=minimum, invisible_behind=invisible_behind,
        primary=LightColour(WHITE, full), secondary=None if secondary is None else LightColour(RED, secondary),
        light_extinguishing_range=extinguishing_range, **behaviours)


def check_against_reference(subject: Light, observers, t: float) -> int:
    """Assert evaluate_light at t agrees with the reference at every observer outside the exemptions; returns how
    many observers were compared."""
    samples = evaluate_light(subject, positions=np.asarray(observers, dtype=np.float64), t=t)
    assert samples.t == t
    compared = 0
    for k, observer in enumerate(observers):
        exact = ref.exact_observer_at(subject, observer, t)
        if exact.switch_distance < SWITCH_EXEMPTION or exact.jump_distance < ANGLE_EXEMPTION:
            continue
        compared += 1
        got = float(samples.intensity[k])
        assert abs(got - exact.intensity) <= TOLERANCE, (k, observer, t, got, exact)
        assert int(samples.source[k]) == exact.source, (k, observer, t, samples.source[k], exact)
    return compared


# ------------------------------------------------------------------------------------------- the property test

finite = dict(allow_nan=False, allow_infinity=False)


@st.composite
def unit_vectors(draw):
    v = draw(st.tuples(*[st.floats(-1.0, 1.0, **finite)] * 3).filter(lambda v: sum(c * c for c in v) > 0.01))
    return unit(v)


@st.composite
def lights_in_time(draw):
    directional = draw(st.booleans())
    direction = draw(unit_vectors())
    # The vertical axis at least ~0.1 rad from the direction either way (closer is the ill-conditioned case that
    # the accuracy bound leaves out).
    vertical = draw(unit_vectors().filter(
        lambda k: abs(sum(a * b for a, b in zip(k, direction))) < 0.995))
    geocentric = draw(st.booleans())
    if geocentric:
        position = (4.2e6 + draw(st.floats(-1e3, 1e3)), 1.1e6 + draw(st.floats(-1e3, 1e3)),
                    4.7e6 + draw(st.floats(-1e3, 1e3)))
    else:
        position = draw(st.tuples(*[st.floats(-1e3, 1e3, **finite)] * 3))
    behaviours = {}
    if draw(st.booleans()):
        period = draw(st.floats(1e-3, 100.0))
        behaviours["flashing"] = Flashing(period, draw(st.sampled_from([0.0, 0.5]) | st.floats(0.0, 1e3)),
                                          period * draw(st.floats(0.01, 0.99)))
    if draw(st.booleans()):
        behaviours["strobing"] = Strobing(draw(st.just(0.0) | st.floats(1e-3, 100.0)),
                                          draw(st.just(0.0) | st.floats(0.0, 1e3)))
    if draw(st.booleans()):
        behaviours["rotating_period"] = draw(st.sampled_from([1.0, 0.1, 30.0]) | st.floats(1e-2, 1e3))
    if draw(st.booleans()):
        behaviours["moving"] = Moving(draw(st.just(0.0) | st.floats(0.0, 50.0)),
                                      draw(st.just(0.0) | st.floats(0.0, 1e3)), draw(unit_vectors()))
    behaviours["twinkling"] = draw(st.booleans())
    secondary = draw(st.sampled_from([None, 1.0, 0.6]))
    return light(lobe=directional, direction=direction, vertical=vertical,
                 widths=(draw(st.floats(0.05, 3.0)), draw(st.floats(0.05, 3.0))), position=position,
                 full=draw(st.sampled_from([1.0, 0.9])), minimum=draw(st.sampled_from([0.0, 0.2])),
                 use_full=draw(st.booleans()), invisible_behind=draw(st.booleans()), secondary=secondary,
                 extinguishing_range=draw(st.sampled_from([0.0, 0.0, 150.0])), **behaviours)


#: Times from 0 to 1e6 s, a third of them above 1e5 s (where 2π·frac(t/P) would have lost digits), some small.
times = st.floats(0.0, 1e6) | st.floats(1e5, 1e6) | st.floats(0.0, 20.0)


@st.composite
def observers_near(draw, subject: Light, t: float):
    """Observers around where the light stands at t (1 m to 200 m away), some close to its turned axis."""
    moved = timing.light_at(subject, t)
    centre = np.array(moved.position)
    axis = np.array(moved.lobe.light_direction) if moved.lobe is not None else np.array((1.0, 0.0, 0.0))
    points = []
    for _ in range(draw(st.integers(4, 10))):
        distance = draw(st.floats(1.0, 200.0))
        if draw(st.booleans()):
            off = np.array(draw(st.tuples(*[st.floats(-0.6, 0.6)] * 3)))
            d = axis + off
        else:
            d = np.array(draw(unit_vectors()))
        d = d / np.linalg.norm(d)
        points.append(tuple(float(c) for c in centre + distance * d))
    return points


@settings(max_examples=250, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(st.data())
def test_evaluation_at_a_time_matches_the_multiprecision_reference(data):
    subject = data.draw(lights_in_time())
    t = data.draw(times)
    observers = data.draw(observers_near(subject, t))
    check_against_reference(subject, observers, t)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(lights_in_time(), times)
def test_the_compiled_path_at_a_time_matches_the_reference(subject, t):
    # evaluate_light switches to the fused kernel for many samples; the time behaviours must reach it the same.
    rng = np.random.default_rng(abs(hash((t, subject.position))) % 2**32)
    centre = np.array(timing.light_at(subject, t).position)
    directions = rng.standard_normal((64, 3))
    directions /= np.linalg.norm(directions, axis=1)[:, None]
    observers = centre + directions * rng.uniform(1.0, 100.0, (64, 1))
    original = evaluation.COMPILED_MIN_SAMPLES
    evaluation.COMPILED_MIN_SAMPLES = 1
    try:
        check_against_reference(subject, [tuple(p) for p in observers], t)
    finally:
        evaluation.COMPILED_MIN_SAMPLES = original


# ------------------------------------------------------------------------------------- flashing and strobing

def below(x):
    return math.nextafter(x, -math.inf)


FLASHING = Flashing(period=1.0, delay=2.5, duration=0.25)


@pytest.mark.parametrize("t, on", [
    (0.0, False), (below(2.5), False),           # before the delay: off
    (2.5, True),                                 # exactly at the delay: on
    (below(2.75), True), (2.75, False),          # at delay + duration: off (the on part is half-open)
    (below(3.5), False), (3.5, True),            # the next period
    (2.5 + 400000.0, True), (2.75 + 400000.0, False), (below(2.75 + 400000.0), True),
])
def test_flashing_switches_exactly_at_its_delay_and_duration(t, on):
    subject = light(flashing=FLASHING)
    assert timing.is_on(subject, t) is on
    samples = evaluate_light(subject, angles=[[0.0, 0.0]], t=t)
    assert (float(samples.intensity[0]) > 0.0) is on
    assert samples.colour(0) == ("primary" if on else "none")
    assert (samples.rgb(0) is None) is not on
    assert ref.exact_on(subject, t)[0] is on


@pytest.mark.parametrize("t, on", [(0.0, True), (below(1.0), True), (1.0, False), (below(2.0), False), (2.0, True),
                                   (1e6, True), (1e6 + 1.0, False)])
def test_strobing_is_on_for_the_first_half_of_each_period(t, on):
    subject = light(lobe=False, strobing=Strobing(period=2.0, delay=0.0))
    assert timing.is_on(subject, t) is on
    assert (float(evaluate_light(subject, angles=[[0.0, 0.0]], t=t).intensity[0]) > 0.0) is on


@pytest.mark.parametrize("delay, t, on", [(0.0, 0.0, True), (0.0, 1e6, True), (3.0, below(3.0), False),
                                          (3.0, 3.0, True), (3.0, 987654.321, True)])
def test_a_strobing_period_of_zero_is_steady_from_its_delay(delay, t, on):
    subject = light(lobe=False, strobing=Strobing(period=0.0, delay=delay))
    assert timing.is_on(subject, t) is on
    assert ref.exact_on(subject, t)[0] is on


def test_flashing_and_strobing_together_are_on_only_when_both_are():
    subject = light(flashing=Flashing(1.0, 0.0, 0.5), strobing=Strobing(1.5, 0.0))
    for t in np.arange(0.0, 6.0, 0.05) + 0.01:
        both = timing.is_on(light(flashing=subject.flashing), t) and timing.is_on(light(strobing=subject.strobing), t)
        assert timing.is_on(subject, t) is both
        assert ref.exact_on(subject, t)[0] is both


def test_without_a_time_every_behaviour_is_absent():
    subject = light(flashing=FLASHING, rotating_period=4.0, moving=Moving(10.0, 0.0, (0.0, 0.0, -1.0)),
                    twinkling=True)
    steady = light()
    observers = [[10.0, 0.5, 0.2], [0.0, 10.0, 0.0], [-5.0, 1.0, 1.0]]
    a = evaluate_light(subject, positions=observers)
    b = evaluate_light(steady, positions=observers)
    assert a.t is None
    assert a.intensity.tolist() == b.intensity.tolist() and a.source.tolist() == b.source.tolist()
    # At t = 1.0 the flasher (delay 2.5) is off.
    assert evaluate_light(subject, positions=observers, t=1.0).intensity.tolist() == [0.0, 0.0, 0.0]


def test_twinkling_is_evaluated_as_steady():
    observers = [[10.0, 0.5, 0.2], [3.0, -1.0, 0.0]]
    for t in (0.0, 0.37, 12345.678):
        a = evaluate_light(light(twinkling=True), positions=observers, t=t)
        b = evaluate_light(light(), positions=observers)
        assert a.intensity.tolist() == b.intensity.tolist()


def test_a_time_that_is_not_finite_is_refused():
    for bad in (math.nan, math.inf):
        with pytest.raises(EvaluationError, match="not a finite number"):
            evaluate_light(light(flashing=FLASHING), angles=[[0.0, 0.0]], t=bad)


# ------------------------------------------------------------------------------------------------ rotation

def test_rotation_is_counter_clockwise_seen_from_the_tip_of_the_vertical_axis():
    # +X about +Z: after a quarter period the lobe points along +Y (right-handed), not -Y.
    subject = light(direction=(1.0, 0.0, 0.0), vertical=(0.0, 0.0, 1.0), rotating_period=4.0, minimum=0.0,
                    secondary=None)
    for t in (1.0, 1.0 + 4.0 * 25000):             # a whole number of turns later, the same (fmod is exact)
        s = evaluate_light(subject, positions=[[0.0, 10.0, 0.0], [0.0, -10.0, 0.0], [10.0, 0.0, 0.0]], t=t)
        assert abs(s.intensity[0] - 0.9) < 1e-15 and s.intensity[1:].tolist() == [0.0, 0.0]
        assert abs(s.h[0]) < 1e-15 and abs(s.v[0]) < 1e-15
    turned = timing.light_at(subject, 1.0).lobe
    assert turned.vertical_axis == subject.lobe.vertical_axis
    assert max(abs(a - b) for a, b in zip(turned.light_direction, (0.0, 1.0, 0.0))) < 1e-16
    # A vertical axis pointing down turns the other way.
    flipped = light(direction=(1.0, 0.0, 0.0), vertical=(0.0, 0.0, -1.0), rotating_period=4.0)
    assert timing.light_at(flipped, 1.0).lobe.light_direction[1] < -0.999


def test_rotation_at_a_large_time_keeps_its_digits():
    # 2π·frac(t/P) with t/P rounded near 1e6 is ~1e-10 rad off; 2π·fmod(t, P)/P is within an ulp or two.
    subject = light(direction=(0.8, 0.0, 0.6), vertical=(0.0, 0.0, 1.0), rotating_period=0.1)
    for t in (100000.025, 999999.987654321, 123456.7891):
        angle = timing.rotation_angle(0.1, t)
        exact = ref.exact_angle(0.1, t)
        assert abs(angle - float(exact)) < 1e-14, t
        turned = timing.light_at(subject, t).lobe.light_direction
        expected = ref.exact_turned(subject.lobe.light_direction, subject.lobe.vertical_axis, exact)
        assert max(abs(a - float(b)) for a, b in zip(turned, expected)) < 1e-15


def test_a_rotating_omnidirectional_light_has_nothing_to_turn():
    subject = light(lobe=False, rotating_period=3.0)
    assert timing.light_at(subject, 1.0) == subject


def test_plane_angle_samples_are_in_the_turning_frame():
    # An angle pair is relative to the light's own frame, which turns with the lobe: the turn changes nothing.
    subject = light(rotating_period=7.0)
    pairs = [[0.0, 0.0], [0.2, 0.1], [0.5, 0.0]]
    assert evaluate_light(subject, angles=pairs, t=2.0).intensity.tolist() == \
        evaluate_light(subject, angles=pairs).intensity.tolist()


# ------------------------------------------------------------------------------------------------ motion

def test_moving_starts_exactly_at_its_delay():
    subject = light(position=(1.0, 2.0, 3.0), moving=Moving(2.0, 5.0, (0.0, 1.0, 0.0)))
    assert timing.position_at(subject, 0.0) == (1.0, 2.0, 3.0)
    assert timing.position_at(subject, 5.0) == (1.0, 2.0, 3.0)
    assert timing.position_at(subject, 7.5) == (1.0, 7.0, 3.0)
    assert timing.position_at(subject, 5.0 + 1e6) == (1.0, 2.0 + 2e6, 3.0)


def test_an_observer_close_to_a_light_that_has_travelled_far_keeps_its_digits():
    # After 1e6 s at 3.3 m/s the light is ~3e6 m from where it started; rounding its position to binary64 first
    # would move it by up to ~2e-10 m, 2e-10 rad seen from 1 m: far beyond 1e-12 in intensity.
    subject = light(widths=(1.0, 1.0), minimum=0.1, position=(4.2e6, 1.1e6, 4.7e6),
                    moving=Moving(3.3, 0.7, unit((0.3, -0.5, 0.8))))
    t = 987654.321
    hi, lo = timing.moved_position(subject, t)
    assert any(lo)
    rng = np.random.default_rng(7)
    offsets = rng.uniform(-0.3, 0.3, (200, 3))
    offsets[:, 0] = rng.uniform(0.5, 1.5, 200)
    observers = [tuple(float(a + b) for a, b in zip(hi, o)) for o in offsets]
    assert check_against_reference(subject, observers, t) > 150


def test_an_observer_at_the_moved_light_is_named():
    subject = light(moving=Moving(1.0, 0.0, (1.0, 0.0, 0.0)))
    with pytest.raises(EvaluationError, match=r"observer sample 1 .*at the light's position \(4\.0, 0\.0, 0\.0\)"
                                              r" at t = 4\.0 s") as caught:
        evaluate_light(subject, positions=[[1.0, 1.0, 0.0], [4.0, 0.0, 0.0]], t=4.0)
    assert caught.value.sample_index == 1


def test_range_follows_the_moving_light():
    subject = light(lobe=False, extinguishing_range=100.0, moving=Moving(10.0, 0.0, (1.0, 0.0, 0.0)))
    observer = [[1050.0, 0.0, 0.0]]
    assert evaluate_light(subject, positions=observer, t=0.0).intensity.tolist() == [0.0]
    assert evaluate_light(subject, positions=observer, t=100.0).intensity.tolist() == [0.9]


# ------------------------------------------------------------------------------------------------ steps

def test_on_off_steps_follow_is_on_between_switches():
    subject = light(flashing=Flashing(0.7, 0.3, 0.2), strobing=Strobing(1.1, 0.05))
    steps = timing.on_off_steps(subject, 0.0, 20.0)
    assert steps[0][0] == 0.0
    assert all(a[1] != b[1] for a, b in zip(steps, steps[1:]))
    bounds = [s for s, _ in steps] + [20.0]
    for (start, on), end in zip(steps, bounds[1:]):
        for t in np.linspace(start, end, 7)[1:-1]:
            assert timing.is_on(subject, float(t)) is on
    assert len(steps) <= timing.switch_count(subject, 0.0, 20.0) + 1


def test_on_off_steps_of_a_steady_light_and_of_a_late_start():
    assert timing.on_off_steps(light(), 0.0, 10.0) == [(0.0, True)]
    assert timing.on_off_steps(light(strobing=Strobing(0.0, 4.0)), 0.0, 10.0) == [(0.0, False), (4.0, True)]
    assert timing.on_off_steps(light(flashing=Flashing(2.0, 0.0, 1.0)), 100000.5, 100001.75) == \
        [(100000.5, True), (100001.0, False)]


# ------------------------------------------------------------------------------------ the rules, at their edges

def needs_codes(*codes):
    """The rules' issue codes join the registry in the lead's validation commit; until then these tests skip."""
    from sedris_light.issues import CODES
    missing = [c for c in codes if c not in CODES]
    return pytest.mark.skipif(bool(missing), reason=f"issue codes not registered yet: {', '.join(missing)}")


def _with_behaviours(seed_tree, *behaviours):
    tree = copy.deepcopy(seed_tree)
    lrp = tree["objects"][0]["components"][1]
    assert lrp["class"] == "Light_Rendering_Properties"
    lrp["components"].extend(copy.deepcopy(list(behaviours)))
    return tree


def _issues(tree):
    loaded = api.check_bytes(json.dumps(tree).encode("utf-8"), "t.json")
    return loaded, [(i.code, i.severity, i.pointer) for i in loaded.issues]


LRP = "/objects/0/components/1"


@needs_codes("flashing-duration")
def test_flashing_duration_must_be_less_than_its_period(seed_tree):
    flashing = {"class": "Flashing_Light_Behaviour", "fields": {"period": 1.5, "delay": 0.0, "duration": 1.5}}
    loaded, issues = _issues(_with_behaviours(seed_tree, flashing))
    assert not loaded.ok
    assert [code for code, severity, _ in issues if severity == "error"] == ["flashing-duration"]
    flashing["fields"]["duration"] = below(1.5)
    loaded, issues = _issues(_with_behaviours(seed_tree, flashing))
    assert loaded.ok and issues == []
    assert loaded.lights[0].flashing == Flashing(1.5, 0.0, below(1.5))


@pytest.mark.parametrize("field, value", [("period", 0.0), ("duration", 0.0), ("delay", -1e-300)])
def test_flashing_fields_out_of_range_are_errors_at_the_field(seed_tree, field, value):
    flashing = {"class": "Flashing_Light_Behaviour", "fields": {"period": 1.0, "delay": 0.0, "duration": 0.5}}
    flashing["fields"][field] = value
    loaded, issues = _issues(_with_behaviours(seed_tree, flashing))
    assert not loaded.ok
    assert f"{LRP}/components/1/fields/{field}" in [p for _, severity, p in issues if severity == "error"]


@needs_codes("strobing-period-zero")
def test_a_strobing_period_of_zero_is_a_warning_and_a_steady_light(seed_tree):
    strobing = {"class": "Strobing_Light_Behaviour", "fields": {"period": 0.0}}
    loaded, issues = _issues(_with_behaviours(seed_tree, strobing))
    assert loaded.ok
    assert issues == [("strobing-period-zero", "warning", f"{LRP}/components/1/fields/period")]
    subject = loaded.lights[0]
    assert subject.strobing == Strobing(0.0, 0.0)
    assert all(timing.is_on(subject, t) for t in (0.0, 0.25, 1e5 + 0.5))


@needs_codes("rotating-omnidirectional")
def test_a_rotating_omnidirectional_light_is_a_warning(seed_tree):
    tree = _with_behaviours(seed_tree, {"class": "Rotating_Light_Behaviour", "fields": {"period": 3.0}})
    del tree["objects"][0]["components"][1]["components"][0]          # no directional behaviour left
    loaded, issues = _issues(tree)
    assert loaded.ok
    assert [(c, s) for c, s, _ in issues] == [("rotating-omnidirectional", "warning")]


def _moving(vector_type="SE_REFVEC_MOVEMENT_DIRECTION", location=True):
    vector = {"class": "Reference_Vector", "fields": {"vector_type": vector_type, "unit_vector": [0.0, 0.6, 0.8]}}
    if location:
        vector["components"] = [{"class": "Location_3D", "fields": {"coordinates": [0.0, 0.0, 0.0]}}]
    return {"class": "Moving_Light_Behaviour", "fields": {"speed": 2.0, "delay": 1.0}, "components": [vector]}


def test_a_moving_light_reads_its_direction(seed_tree):
    loaded, issues = _issues(_with_behaviours(seed_tree, _moving()))
    assert loaded.ok and issues == []
    moving = loaded.lights[0].moving
    assert (moving.speed, moving.delay) == (2.0, 1.0)
    assert max(abs(a - b) for a, b in zip(moving.direction, (0.0, 0.6, 0.8))) < 1e-16


@pytest.mark.parametrize("behaviour, code", [(_moving("SE_REFVEC_LIGHT_DIRECTION"), "vector-type"),
                                             (_moving(location=False), "vector-location-missing")])
@needs_codes("vector-type", "vector-location-missing")
def test_a_moving_light_needs_a_located_movement_direction(seed_tree, behaviour, code):
    loaded, issues = _issues(_with_behaviours(seed_tree, behaviour))
    assert not loaded.ok
    assert code in [c for c, severity, _ in issues if severity == "error"]


def test_the_time_samples_validate_and_carry_their_behaviours():
    from conftest import SAMPLES
    for name in ("approach-flashers", "runway-strobes", "rotating-beacon"):
        for suffix in (".json", ".xml"):
            loaded = api.check_file(SAMPLES / f"{name}{suffix}")
            assert loaded.ok and [i for i in loaded.issues if i.severity == "error"] == [], (name, loaded.issues)
            assert all(l.has_time_behaviour for l in loaded.lights)
    delays = [l.flashing.delay for l in api.load(SAMPLES / "approach-flashers.json").lights]
    assert delays == sorted(delays) and len(set(delays)) == len(delays) == 10
    assert all(l.strobing is not None for l in api.load(SAMPLES / "runway-strobes.json").lights)
    assert all(l.rotating_period is not None and l.lobe is not None
               for l in api.load(SAMPLES / "rotating-beacon.json").lights)


# ------------------------------------------------------------------------------- the other lobes, when present

@pytest.mark.parametrize("class_name", ["Pyramid_Directional_Light", "Cone_Directional_Light",
                                        "Blend_Directional_Light"])
def test_every_lobe_at_a_time_is_the_light_as_it_stands_then(class_name):
    # Not exactness (tests/mp_reference_time.py covers the pyramid and the omnidirectional light): that a time
    # reaches each class's rule the same way, turned, moved and switched.
    from sedris_light.behaviours import registered
    if class_name not in registered():
        pytest.skip(f"no evaluation rule for {class_name} in this tree")
    subject = dataclasses.replace(
        light(widths=(1.2, 0.8), secondary=0.5), directional_class=class_name, has_plane=True,
        plane_angular_offset=0.05, upper_plane_angular_offset=0.1, lower_plane_angular_offset=-0.1,
        flashing=Flashing(2.0, 0.5, 1.5), rotating_period=9.0, moving=Moving(1.5, 1.0, unit((0.2, 0.3, 0.1))))
    rng = np.random.default_rng(11)
    for t in (0.25, 1.7, 3.2, 100000.9):
        standing = dataclasses.replace(timing.light_at(subject, t), flashing=None, rotating_period=None, moving=None)
        directions = rng.standard_normal((300, 3))
        directions[:150] = np.array(standing.lobe.light_direction) + 0.3 * directions[:150]
        directions /= np.linalg.norm(directions, axis=1)[:, None]
        observers = np.array(standing.position) + directions * rng.uniform(10.0, 100.0, (300, 1))
        got = evaluate_light(subject, positions=observers, t=t)
        expected = evaluate_light(standing, positions=observers)
        if timing.is_on(subject, t):
            assert np.abs(got.intensity - expected.intensity).max() <= 1e-12
            assert got.source.tolist() == expected.source.tolist()
            assert np.allclose(got.primary_weight, expected.primary_weight, atol=1e-12, equal_nan=True)
        else:
            assert not got.intensity.any() and not got.source.any()
