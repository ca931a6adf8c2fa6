"""docs/EVALUATION.md evaluation: the numerical core (sedris_light.numerics), rule by rule, where methods fail, and against an
independent 50-digit evaluation (tests/mp_reference.py).

Property tests run a bounded number of examples; set SEDRIS_LONG_PROPERTIES=1 for a long run.
"""
from __future__ import annotations

import math
import os
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import mp_reference as mpr
from sedris_light import numerics as nm
from sedris_light.behaviours import pyramid
from sedris_light.errors import EvaluationError, SedrisLightError
from sedris_light.lights import Light, LightColour, Lobe

PROPERTY = settings(max_examples=5000 if os.environ.get("SEDRIS_LONG_PROPERTIES") else 200, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
TOL = 1e-12
HALF_PI = math.pi / 2
WHITE, RED = (1.0, 1.0, 1.0), (1.0, 0.0, 0.0)


# ----------------------------------------------------------------------------------------------- light builders

def make_light(*, widths=(1.04, 1.04), direction=(1.0, 0.0, 0.0), vertical=(0.0, 0.0, 1.0), position=(0.0, 0.0, 0.0),
               full=0.9, minimum=0.0, use_full=False, invisible_behind=False, secondary: float | None = 1.0,
               extinguishing_range=0.0, omni=False, light_id="L") -> Light:
    return Light(
        id=light_id, pointer="/objects/0", position=tuple(position),
        directional_class="Light_Rendering_Properties" if omni else "Pyramid_Directional_Light",
        lobe=None if omni else Lobe(widths[0], widths[1], tuple(direction), tuple(vertical)),
        use_full_intensity=use_full, minimum_colour_intensity=minimum, invisible_behind=invisible_behind,
        primary=LightColour(WHITE, full), secondary=None if secondary is None else LightColour(RED, secondary),
        light_extinguishing_range=extinguishing_range)


def seed_example_1() -> Light:
    """The seed's first example: Colour_Index primary (white, 0.9), inline red secondary, min 0, widths 1.04."""
    return make_light()


def seed_example_2() -> Light:
    """The seed's second example: inline primary (1.0), min 0.2, use_full_intensity, widths 0.354, no secondary."""
    return make_light(widths=(0.354, 0.354), full=1.0, minimum=0.2, use_full=True, secondary=None)


def horizontal_observer(h: float, distance: float = 1.0):
    """An observer at plane angle h (v = 0) of a light at the origin looking along +x with +z up (r = -y)."""
    return np.array([[distance * math.cos(h), -distance * math.sin(h), 0.0]])


def both_paths(light, positions, **kw):
    """Kernel and plain-numpy answers, which must agree."""
    fast = pyramid.observer_intensity(light, positions, **kw)
    slow = pyramid.observer_intensity_numpy(light, positions)
    np.testing.assert_array_equal(fast[1], slow[1])
    np.testing.assert_allclose(fast[0], slow[0], rtol=0, atol=1e-15)
    return fast


# --------------------------------------------------------------------------------------------------- the seed

def test_seed_example_1_inside_falls_off_linearly():
    light = seed_example_1()
    expected = 0.9 * (0.52 - 0.177) / 0.52
    intensity, source = pyramid.angle_intensity(light, [0.177], [0.0])
    assert intensity[0] == pytest.approx(expected, abs=1e-15) and source[0] == nm.SOURCE_PRIMARY
    assert repr(float(intensity[0])).startswith("0.59365384615384")
    intensity, source = both_paths(light, horizontal_observer(0.177))
    assert intensity[0] == pytest.approx(expected, abs=1e-15) and source[0] == nm.SOURCE_PRIMARY


def test_seed_example_1_outside_shows_secondary_at_its_full_intensity():
    light = seed_example_1()
    for intensity, source in (pyramid.angle_intensity(light, [0.6195], [0.0]),
                              both_paths(light, horizontal_observer(0.6195))):
        assert intensity[0] == 1.0 and source[0] == nm.SOURCE_SECONDARY


def test_seed_example_2_full_on_axis_minimum_on_the_edge():
    light = seed_example_2()
    intensity, source = pyramid.angle_intensity(light, [0.0, 0.177, -0.177, 0.0], [0.0, 0.0, 0.0, 0.177])
    assert list(intensity) == [1.0, 0.2, 0.2, 0.2]
    assert list(source) == [nm.SOURCE_PRIMARY] * 4       # no secondary: the primary at min outside
    intensity, source = both_paths(light, np.array([[1.0, 0.0, 0.0], [5.0, 0.0, 0.0]]))
    assert list(intensity) == [1.0, 1.0]


# ---------------------------------------------------------------------------------------------------- frame

def test_frame_of_the_seed():
    r, u, f = nm.exact_frame((1.0, 0.0, 0.0), (0.0, 0.0, 1.0))
    assert list(r) == [0.0, -1.0, 0.0] and list(u) == [0.0, 0.0, 1.0] and list(f) == [1.0, 0.0, 0.0]


@PROPERTY
@given(st.lists(st.floats(-1, 1), min_size=3, max_size=3), st.lists(st.floats(-1, 1), min_size=3, max_size=3))
def test_frame_is_the_exact_frame_correctly_rounded(direction, vertical):
    assume(np.linalg.norm(direction) > 1e-3 and np.linalg.norm(vertical) > 1e-3)
    d, vv = np.array(direction), np.array(vertical)
    assume(np.linalg.norm(np.cross(d, vv)) > 1e-6 * np.linalg.norm(d) * np.linalg.norm(vv))
    ours = nm.exact_frame(direction, vertical)
    exact = mpr.exact_frame(direction, vertical)
    for got, want in zip(ours, exact):
        for g, w in zip(got, want):
            # The reference carries 50 digits relative to the vector: a component below 1e-45 is noise there.
            assert abs(g - float(w)) <= 0.5 * math.ulp(float(w)) + 1e-45


def test_frame_nearly_parallel_vertical_axis_is_still_accurate():
    eps = 1e-6
    vertical = (math.cos(eps), math.sin(eps), 0.0)
    r, u, f = nm.exact_frame((1.0, 0.0, 0.0), vertical)
    er, eu, ef = mpr.exact_frame((1.0, 0.0, 0.0), vertical)
    assert np.allclose(r, [float(c) for c in er], rtol=0, atol=1e-16)
    assert np.allclose(u, [float(c) for c in eu], rtol=0, atol=1e-16)


@pytest.mark.parametrize("direction, vertical", [((0.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
                                                 ((1.0, 0.0, 0.0), (2.0, 0.0, 0.0)),
                                                 ((1.0, 0.0, 0.0), (-1.0, 0.0, 0.0)),
                                                 ((1.0, 0.0, math.nan), (0.0, 0.0, 1.0))])
def test_no_frame_is_an_evaluation_error(direction, vertical):
    with pytest.raises(EvaluationError):
        nm.exact_frame(direction, vertical)


# ----------------------------------------------------------------------------------------------- plane angles

def test_plane_angles_are_atan2_of_the_frame_components():
    light = seed_example_1()
    h, v = nm.plane_angles(light, np.array([[1.0, -1.0, 0.0], [1.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]))
    assert h == pytest.approx([math.pi / 4, 0.0, math.pi, 0.0], abs=1e-16)
    assert v == pytest.approx([0.0, math.pi / 4, math.pi, HALF_PI], abs=1e-16)


def test_minus_zero_counts_as_zero():
    # w = (-0, -1, -0) makes every component of z = w.f and y = w.u a sum of -0.0: atan2(-0.0, -0.0) would be -pi.
    light = make_light(invisible_behind=True, minimum=0.3, secondary=None, widths=(4.0, 4.0))
    observer = np.array([[-0.0, -1.0, -0.0]])
    x, y, z = nm.frame_components(light, observer)
    assert math.copysign(1, z[0]) == 1 and math.copysign(1, y[0]) == 1
    h, v = nm.plane_angles(light, observer)
    assert h[0] == HALF_PI and v[0] == 0.0
    intensity, source = both_paths(light, observer)
    assert source[0] == nm.SOURCE_PRIMARY       # in the plane, not behind; |h| = pi/2 < 2 and |v| = 0 < 2


def test_plane_angles_near_the_axis_keep_their_digits():
    light = make_light(direction=(1.0, 2.0, 3.0), vertical=(0.0, 0.0, 1.0))
    r, u, f = nm.exact_frame((1.0, 2.0, 3.0), (0.0, 0.0, 1.0))
    for off in (1e-10, 1e-13, 1e-16):
        observer = 100.0 * (f + off * r + off * u)
        h, v = nm.plane_angles(light, observer[None, :])
        exact = mpr.exact_observer(light, observer)
        assert abs(h[0] - exact.h) < 1e-15 and abs(v[0] - exact.v) < 1e-15


@pytest.mark.parametrize("distance", [1e-3, 1e-6, 1e-9, 1e-12])
def test_plane_angles_near_the_poles_keep_their_digits(distance):
    # Near the u axis h = atan2(x, z) has x and z both small: plain dot products would leave them a few ulps of |w|
    # off, which is eps/distance rad of h.
    light = make_light(direction=(0.6, -0.48, 0.64), vertical=(0.0, 0.28, 0.96), widths=(1.0, 4.0), minimum=0.1,
                       secondary=None, position=(3.0, -7.0, 11.0))
    r, u, f = nm.exact_frame(light.lobe.light_direction, light.lobe.vertical_axis)
    for t in (0.3, 1.9, 4.0):
        offset = distance * (math.cos(t) * r + math.sin(t) * f)
        for pole in (u, -u, r):
            observer = np.array(light.position) + 40.0 * (pole + offset)
            h, v = nm.plane_angles(light, observer[None, :])
            exact = mpr.exact_observer(light, observer)
            assert abs(math.remainder(h[0] - exact.h, 2 * math.pi)) <= 1e-15
            assert abs(math.remainder(v[0] - exact.v, 2 * math.pi)) <= 1e-15
            intensity, _ = both_paths(light, observer[None, :])
            if exact.jump_distance > 1e-12:
                assert abs(intensity[0] - exact.intensity) <= TOL


def test_omnidirectional_light_has_no_angles():
    light = make_light(omni=True)
    h, v = nm.plane_angles(light, np.array([[1.0, 2.0, 3.0]]))
    assert np.isnan(h).all() and np.isnan(v).all()
    with pytest.raises(EvaluationError):
        nm.frame_components(light, np.array([[1.0, 2.0, 3.0]]))


# ----------------------------------------------------------------------------------------------- docs/EVALUATION.md rules

def test_inside_is_strict_exactly_on_and_one_ulp_either_side_of_an_edge():
    light = make_light(widths=(0.8, 0.4), minimum=0.0, secondary=0.7, use_full=True)
    for half, other in ((0.4, "h"), (0.2, "v")):
        below, above = np.nextafter(half, 0), np.nextafter(half, 4)
        angles = [below, half, above, -below, -half, -above]
        zeros = [0.0] * len(angles)
        h, v = (angles, zeros) if other == "h" else (zeros, angles)
        intensity, source = pyramid.angle_intensity(light, h, v)
        assert list(source) == [1, 2, 2, 1, 2, 2]
        assert list(intensity) == [0.9, 0.7, 0.7, 0.9, 0.7, 0.7]


def test_observers_one_ulp_of_angle_either_side_of_an_edge_stay_close_to_exact():
    # As positions the edge is decided by a comparison of tangents: it may differ from the exact angle test only
    # within a few ulps of angle of the edge, which docs/EVALUATION.md exempts. Away from that the answer must be exact.
    light = make_light(widths=(0.8, 0.4), minimum=0.25, secondary=None)   # no jump at the edge: continuous
    for h in (0.4, np.nextafter(0.4, 0), np.nextafter(0.4, 1), 0.4 - 1e-12, 0.4 + 1e-12):
        observer = horizontal_observer(h)
        intensity, _ = both_paths(light, observer)
        assert abs(intensity[0] - mpr.exact_observer(light, observer[0]).intensity) <= TOL


def test_inside_formula_and_use_full_intensity():
    light = make_light(widths=(1.0, 0.5), full=0.8, minimum=0.2, secondary=None)
    intensity, _ = pyramid.angle_intensity(light, [0.1, 0.0, 0.3], [0.0, 0.2, 0.1])
    expected = [0.2 + (1 - max(0.1 / 0.5, 0 / 0.25)) * 0.6, 0.2 + (1 - 0.2 / 0.25) * 0.6,
                0.2 + (1 - max(0.3 / 0.5, 0.1 / 0.25)) * 0.6]
    assert intensity == pytest.approx(expected, abs=1e-15)
    full_light = make_light(widths=(1.0, 0.5), full=0.8, minimum=0.2, use_full=True, secondary=None)
    assert list(pyramid.angle_intensity(full_light, [0.1, 0.0, 0.3], [0.0, 0.2, 0.1])[0]) == [0.8] * 3


def test_minimum_above_full_rises_away_from_the_axis():
    light = make_light(widths=(1.0, 1.0), full=0.3, minimum=0.8, secondary=None)
    intensity, _ = pyramid.angle_intensity(light, [0.0, 0.25, 0.49, 0.6], [0.0, 0.0, 0.0, 0.0])
    assert intensity == pytest.approx([0.3, 0.8 + 0.5 * (0.3 - 0.8), 0.8 + 0.02 * (0.3 - 0.8), 0.8], abs=1e-15)


def test_active_light_value_does_not_gate_evaluation():
    import dataclasses
    light = make_light(minimum=0.2, secondary=None)
    for active in (False, True):
        switched = dataclasses.replace(light, active_light_value=active)
        assert both_paths(switched, horizontal_observer(0.1))[1][0] == nm.SOURCE_PRIMARY
        assert pyramid.angle_intensity(switched, [0.1], [0.0])[1][0] == nm.SOURCE_PRIMARY


@pytest.mark.parametrize("minimum, secondary, want", [(0.3, 0.6, (0.3, 2)), (0.0, 0.6, (0.6, 2)),
                                                      (0.3, None, (0.3, 1)), (0.0, None, (0.0, 0))])
def test_outside_rules(minimum, secondary, want):
    light = make_light(minimum=minimum, secondary=secondary)
    for intensity, source in (pyramid.angle_intensity(light, [0.9, 2.5], [0.0, 2.5]),
                              both_paths(light, np.array([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]]))):
        assert list(intensity) == [want[0]] * 2 and list(source) == [want[1]] * 2


@pytest.mark.parametrize("invisible", [False, True])
def test_just_behind_the_plane(invisible):
    light = make_light(widths=(6.0, 6.0), minimum=0.1, secondary=None, invisible_behind=invisible)
    # The light looks along +x (r = -y, u = +z): elevations below its plane of 1e-15 rad and of one subnormal,
    # exactly in it, and above it; |h| = |v| just above pi/2, inside the lobe.
    observers = np.array([[-1e-15, -1.0, 1.0], [-5e-324, -1.0, 1.0], [0.0, -1.0, 1.0], [1e-15, -1.0, 1.0]])
    intensity, source = both_paths(light, observers)
    _, _, z = nm.frame_components(light, observers)
    assert list(z < 0) == [True, True, False, False]
    if invisible:
        assert list(source) == [0, 0, 1, 1] and intensity[0] == intensity[1] == 0.0
    else:
        assert list(source) == [1, 1, 1, 1]
    for k, observer in enumerate(observers):
        exact = mpr.exact_observer(light, observer)
        assert exact.source == source[k]
        assert abs(exact.intensity - intensity[k]) <= TOL


def test_behind_but_inside_a_wide_lobe_is_visible_without_invisible_behind():
    light = make_light(widths=(5.0, 5.0), minimum=0.0, secondary=None, full=1.0)
    intensity, source = both_paths(light, np.array([[-1.0, -1.0, 1.0]]))     # z < 0, |h| = |v| = 3pi/4 < 2.5
    assert source[0] == nm.SOURCE_PRIMARY
    assert intensity[0] == pytest.approx(1 - (3 * math.pi / 4) / 2.5, abs=1e-15)


def test_extinguishing_range():
    light = make_light(minimum=0.2, secondary=None, extinguishing_range=10.0)
    observers = np.array([[10.0, 0.0, 0.0], [np.nextafter(10.0, 11), 0.0, 0.0], [6.0, 0.0, 8.0], [6.0, 0.0, 8.000001],
                          [-20.0, 0.0, 0.0]])
    intensity, source = both_paths(light, observers)
    assert list(source) == [1, 0, 1, 0, 0] and intensity[1] == intensity[3] == intensity[4] == 0.0
    # No distance for angle samples: the range does not apply.
    assert pyramid.angle_intensity(light, [0.0], [0.0])[1][0] == nm.SOURCE_PRIMARY
    # A range of 0 means no limit.
    assert both_paths(make_light(minimum=0.2, secondary=None), np.array([[1e300, 0.0, 0.0]]))[1][0] == 1


def test_omnidirectional_light_is_primary_at_full_everywhere():
    light = make_light(omni=True, full=0.7, minimum=0.3, invisible_behind=True, extinguishing_range=5.0)
    observers = np.array([[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, -3.0, 1.0], [0.0, 0.0, 6.0]])
    intensity, source = both_paths(light, observers)
    assert list(intensity) == [0.7, 0.7, 0.7, 0.0] and list(source) == [1, 1, 1, 0]
    intensity, source = pyramid.angle_intensity(light, [0.0, 3.0], [0.0, 3.0])
    assert list(intensity) == [0.7, 0.7] and list(source) == [1, 1]


@pytest.mark.parametrize("omni", [False, True])
def test_observer_at_the_light_is_an_error_naming_the_sample(omni):
    light = make_light(position=(1.0, 2.0, 3.0), omni=omni)
    observers = np.array([[0.0, 0.0, 0.0], [1.0, 2.0, 3.0], [1.0, 2.0, 3.0]])
    for evaluate in (pyramid.observer_intensity, pyramid.observer_intensity_numpy, nm.plane_angles):
        with pytest.raises(EvaluationError, match="sample 1 ") as info:
            evaluate(light, observers)
        assert info.value.sample_index == 1 and isinstance(info.value, SedrisLightError)
    # Far into a large array, on a chunk boundary, and on the parallel path.
    many = np.tile([[5.0, 5.0, 5.0]], (pyramid.PARALLEL_MIN_SAMPLES + 10, 1))
    many[pyramid.PARALLEL_MIN_SAMPLES - 1] = (1.0, 2.0, 3.0)
    many[-1] = (1.0, 2.0, 3.0)
    for threads in (1, 2):
        with pytest.raises(EvaluationError) as info:
            pyramid.observer_intensity(light, many, threads=threads)
        assert info.value.sample_index == pyramid.PARALLEL_MIN_SAMPLES - 1


def test_angle_pairs_in_the_plane_are_not_behind():
    light = make_light(widths=(6.2, 6.2), minimum=0.1, secondary=None, invisible_behind=True)
    h = [HALF_PI, -HALF_PI, 0.0, HALF_PI, 2.0, HALF_PI]
    v = [0.0, HALF_PI, -HALF_PI, 2.5, HALF_PI, -3.0]
    intensity, source = pyramid.angle_intensity(light, h, v)
    assert list(source) == [1] * 6
    assert not nm.check_angle_pairs(h, v).any()
    assert list(pyramid.angle_intensity(light, [2.0, math.pi], [3.0, -math.pi])[1]) == [0, 0]    # behind: hidden
    assert list(nm.check_angle_pairs([2.0, math.pi], [3.0, -math.pi])) == [True, True]


@pytest.mark.parametrize("h, v", [(0.3, 2.0), (-2.0, 0.1), (np.nextafter(HALF_PI, 0), np.nextafter(HALF_PI, 2)),
                                  (np.nextafter(math.pi, 4), 0.0), (0.0, -np.nextafter(math.pi, 4)), (math.nan, 0.0),
                                  (0.0, math.inf), (7.0, 7.0)])
def test_angle_pairs_that_are_no_direction_are_rejected(h, v):
    with pytest.raises(EvaluationError, match="sample 2 ") as info:
        pyramid.angle_intensity(seed_example_1(), [0.0, 0.1, h], [0.0, 0.1, v])
    assert info.value.sample_index == 2 and "np.float64" not in str(info.value)
    with pytest.raises(mpr.NoDirection):
        mpr.exact_angles(seed_example_1(), h, v)


def test_angle_pairs_at_plus_minus_pi_are_accepted():
    intensity, source = pyramid.angle_intensity(make_light(widths=(2 * math.pi, 2 * math.pi)), [math.pi, -math.pi],
                                           [math.pi, 3.0])
    assert list(source) == [2, 2]         # |h| = fl(pi) is not below a = fl(pi): outside, the secondary


# ----------------------------------------------------------------------------------------------- special widths

def _all_directions():
    """Observers along the 26 directions of a cube's faces, edges and corners, plus the apex's neighbours."""
    grid = np.array([(i, j, k) for i in (-1, 0, 1) for j in (-1, 0, 1) for k in (-1, 0, 1) if (i, j, k) != (0, 0, 0)],
                    dtype=float)
    return grid


def test_width_zero_is_an_empty_lobe():
    light = make_light(widths=(0.0, 1.0), minimum=0.0, secondary=0.5)
    intensity, source = both_paths(light, _all_directions())
    assert (source == nm.SOURCE_SECONDARY).all() and (intensity == 0.5).all()
    assert pyramid.angle_intensity(light, [0.0], [0.0])[1][0] == nm.SOURCE_SECONDARY


def test_width_pi_is_the_front_half_space():
    light = make_light(widths=(math.pi, math.pi), minimum=0.0, secondary=None, full=1.0)
    observers = _all_directions()
    intensity, source = both_paths(light, observers)
    x, y, z = nm.frame_components(light, observers)
    assert list(source == 1) == list(z > 0)   # in the plane |h| or |v| is fl(pi/2) = a: outside
    for k, observer in enumerate(observers):
        assert abs(intensity[k] - mpr.exact_observer(light, observer).intensity) <= TOL
    # The double a = fl(pi)/2 = fl(pi/2): an angle pair at exactly pi/2 lies on the edge.
    assert list(pyramid.angle_intensity(light, [HALF_PI, 1.5], [0.0, 1.5])[1]) == [0, 1]


def test_width_two_pi_is_everything_but_straight_behind():
    light = make_light(widths=(2 * math.pi, 2 * math.pi), minimum=0.0, secondary=0.4, full=1.0)
    observers = _all_directions()
    intensity, source = both_paths(light, observers)
    x, y, z = nm.frame_components(light, observers)
    straight_behind = (x == 0) | (y == 0)
    straight_behind &= z < 0                  # x = 0 behind gives |h| = pi, not below fl(pi)
    assert list(source == 2) == list(straight_behind)
    for k, observer in enumerate(observers):
        exact = mpr.exact_observer(light, observer)
        assert exact.source == source[k] and abs(intensity[k] - exact.intensity) <= TOL
    # 1e-10 rad beside straight behind is inside, with intensity 1 - (pi - 1e-10)/pi.
    observer = np.array([[-1.0, -1e-10, 1e-10]])
    intensity, source = both_paths(light, observer)
    assert source[0] == 1 and abs(intensity[0] - mpr.exact_observer(light, observer[0]).intensity) <= TOL


def test_wide_horizontal_narrow_vertical_and_the_poles():
    # Along +-u (x = z = 0) h = atan2(0, 0) = 0: with a vertical half-width above pi/2 that direction is inside.
    light = make_light(widths=(0.5, 3.5), minimum=0.0, secondary=None, full=1.0)
    intensity, source = both_paths(light, np.array([[0.0, 0.0, 1.0], [0.0, 0.0, -1.0], [0.0, 1.0, 1e-300]]))
    assert list(source) == [1, 1, 0]
    assert intensity[0] == pytest.approx(1 - HALF_PI / 1.75, abs=1e-15)


# ----------------------------------------------------------------------------------------------- where methods fail

def test_observers_1e_10_rad_off_the_axis():
    light = make_light(direction=(0.6, -0.48, 0.64), vertical=(0.0, 0.0, 1.0), widths=(0.3, 0.2), minimum=0.1)
    r, u, f = nm.exact_frame(light.lobe.light_direction, light.lobe.vertical_axis)
    observers = np.array([7.0 * (f + 1e-10 * (math.cos(t) * r + math.sin(t) * u)) for t in np.linspace(0, 6, 13)])
    intensity, _ = both_paths(light, observers)
    for k, observer in enumerate(observers):
        assert abs(intensity[k] - mpr.exact_observer(light, observer).intensity) <= TOL


def test_geocentric_observers_with_one_metre_offsets():
    light = make_light(position=(4.2e6, 1.1e6, 4.7e6), direction=(0.3, 0.5, -0.812403840463596), widths=(0.2, 0.1),
                       vertical=(0.0, 0.0, 1.0), minimum=0.05, secondary=None)
    rng = np.random.default_rng(7)
    r, u, f = nm.exact_frame(light.lobe.light_direction, light.lobe.vertical_axis)
    around = rng.uniform(-1.0, 1.0, (200, 3))
    in_lobe = f + rng.uniform(-0.1, 0.1, (200, 1)) * r + rng.uniform(-0.05, 0.05, (200, 1)) * u
    observers = np.array(light.position) + np.concatenate([around, in_lobe])
    moved = make_light(position=(1e7, -1e7, 1e7), direction=(0.3, 0.5, -0.812403840463596), widths=(3.0, 2.0),
                       vertical=(0.0, 0.0, 1.0), minimum=0.05, secondary=None)
    far = np.array(moved.position) + rng.uniform(-1.0, 1.0, (200, 3))
    for lt, obs in ((light, observers), (moved, far)):
        intensity, source = both_paths(lt, obs)
        assert (source == nm.SOURCE_PRIMARY).all()
        for k, observer in enumerate(obs):
            assert abs(intensity[k] - mpr.exact_observer(lt, observer).intensity) <= TOL


def test_vertical_axis_1e_6_rad_from_the_direction_stays_continuous():
    # 1e-6 rad from the direction the roll of the lobe is ill-conditioned (a warning in validation): moving the
    # axis by 1e-9 rad about the direction rolls the lobe by 1e-9 rad. The answer must move as little.
    observer = np.array([[1.0, 0.05, 0.02]])
    eps = 1e-6
    values = []
    for phi in (0.3, 0.3 + 1e-9, 0.3 + 2e-9):
        vertical = (math.cos(eps), math.sin(eps) * math.cos(phi), math.sin(eps) * math.sin(phi))
        light = make_light(vertical=vertical, widths=(0.3, 0.2), minimum=0.1, secondary=None)
        intensity, _ = both_paths(light, observer)
        assert abs(intensity[0] - mpr.exact_observer(light, observer[0]).intensity) <= TOL
        values.append(intensity[0])
    assert abs(values[1] - values[0]) < 1e-7 and abs(values[2] - values[1]) < 1e-7
    assert values[0] != values[2]


# ----------------------------------------------------------------------------------------------- the kernel

def _random_observers(n, seed=3, scale=10.0):
    rng = np.random.default_rng(seed)
    return rng.standard_normal((n, 3)) * rng.uniform(0.01, scale, (n, 1))


@pytest.mark.parametrize("light", [
    make_light(widths=(0.7, 0.35), minimum=0.2, secondary=None),
    make_light(widths=(0.7, 0.7), minimum=0.0, secondary=0.5, direction=(0.0, 0.6, 0.8)),
    make_light(widths=(2.5, 4.0), minimum=0.1, secondary=0.5, invisible_behind=True, vertical=(0.3, 0.4, 0.5)),
    make_light(widths=(6.0, 1.0), use_full=True, secondary=None),
    make_light(widths=(1.0, 2 * math.pi), extinguishing_range=8.0, position=(1.0, -2.0, 3.0)),
    make_light(omni=True, extinguishing_range=3.0),
], ids=["pyramid", "square", "wide", "use-full", "range", "omni"])
def test_kernel_matches_numpy_reference_on_random_data(light):
    observers = _random_observers(20_003)
    fast_i, fast_s = pyramid.observer_intensity(light, observers)
    slow_i, slow_s = pyramid.observer_intensity_numpy(light, observers)
    np.testing.assert_array_equal(fast_s, slow_s)
    np.testing.assert_allclose(fast_i, slow_i, rtol=0, atol=1e-15)


@pytest.mark.parametrize("chunk", [1, 7, 8, 13, 64, 4096])
def test_chunk_boundaries(chunk):
    light = make_light(widths=(1.4, 0.9), minimum=0.2, secondary=0.6)
    observers = _random_observers(3 * 64 + 5, seed=11, scale=2.0)
    want = pyramid.observer_intensity_numpy(light, observers, chunk=5)
    got = pyramid.observer_intensity(light, observers, chunk=chunk)
    np.testing.assert_array_equal(got[1], want[1])
    np.testing.assert_allclose(got[0], want[0], rtol=0, atol=1e-15)


def test_parallel_path_is_the_serial_path():
    light = make_light(widths=(0.7, 0.35), minimum=0.2, secondary=0.6)
    observers = _random_observers(pyramid.PARALLEL_MIN_SAMPLES + 4099, seed=5)
    x, y, z = (np.ascontiguousarray(observers[:, k]) for k in range(3))
    serial = pyramid.observer_intensity(light, x, y, z, threads=1)
    parallel = pyramid.observer_intensity(light, x, y, z, threads=2)
    np.testing.assert_array_equal(serial[0], parallel[0])
    np.testing.assert_array_equal(serial[1], parallel[1])


def test_input_forms_and_output_buffers():
    light = make_light(widths=(0.7, 0.35), minimum=0.2, secondary=0.6)
    observers = _random_observers(1000)
    from_matrix = pyramid.observer_intensity(light, observers)                      # strided columns
    columns = [np.ascontiguousarray(observers[:, k]) for k in range(3)]
    out_i, out_s = np.empty(1000), np.empty(1000, np.uint8)
    got = pyramid.observer_intensity(light, *columns, out_intensity=out_i, out_source=out_s)
    assert got[0] is out_i and got[1] is out_s
    np.testing.assert_array_equal(from_matrix[0], out_i)
    np.testing.assert_array_equal(from_matrix[1], out_s)
    with pytest.raises(EvaluationError):
        pyramid.observer_intensity(light, observers[:, :2])
    with pytest.raises(EvaluationError):
        pyramid.observer_intensity(light, columns[0], columns[1])
    with pytest.raises(EvaluationError):
        pyramid.observer_intensity(light, observers, out_intensity=np.empty(3))
    with pytest.raises(EvaluationError):
        pyramid.observer_intensity(light, observers, out_source=np.empty(2000, np.uint8)[::2])
    assert pyramid.observer_intensity(light, np.empty((0, 3)))[0].shape == (0,)


def test_atan_estimate_is_within_its_bound():
    pyramid._compiled()
    t = np.concatenate([np.linspace(0, 1, 200_001), 1 / np.linspace(1e-6, 1, 200_001), [1e300]])
    estimate = np.array([pyramid._atan_estimate(float(v)) for v in t[::50]])
    assert np.max(np.abs(estimate - np.arctan(t[::50]))) <= pyramid.ATAN_ESTIMATE_BOUND
    assert pyramid.ATAN_ESTIMATE_BOUND < pyramid._ATAN_ESTIMATE_MARGIN


def test_importing_does_not_import_numba():
    code = "import sys, sedris_light.numerics, sedris_light.evaluate; assert 'numba' not in sys.modules"
    subprocess.run([sys.executable, "-c", code], check=True, cwd=os.path.dirname(os.path.dirname(__file__)))


# ----------------------------------------------------------------------------------------------- properties

unit_interval = st.floats(0.0, 1.0)
half_widths = st.one_of(st.floats(1e-3, 2 * math.pi), st.sampled_from([0.0, math.pi, 2 * math.pi, math.pi / 2,
                                                                       np.nextafter(math.pi, 4), 1e-3]))


@st.composite
def unit_vectors(draw):
    v = np.array(draw(st.lists(st.floats(-1, 1), min_size=3, max_size=3)))
    assume(np.linalg.norm(v) > 0.1)
    return tuple(v / np.linalg.norm(v))


@st.composite
def lights(draw):
    direction = draw(unit_vectors())
    vertical = draw(unit_vectors())
    # docs/EVALUATION.md's bound holds for vertical axes at least 1e-3 rad from the direction and its opposite.
    assume(np.linalg.norm(np.cross(direction, vertical)) > math.sin(1e-3))
    geocentric = draw(st.booleans())
    position = tuple(draw(st.lists(st.floats(-6.4e6, 6.4e6) if geocentric else st.floats(-100, 100),
                                   min_size=3, max_size=3)))
    has_secondary = draw(st.booleans())
    return make_light(widths=(draw(half_widths), draw(half_widths)), direction=direction, vertical=vertical,
                      position=position, full=draw(unit_interval),
                      minimum=draw(st.one_of(st.just(0.0), unit_interval)), use_full=draw(st.booleans()),
                      invisible_behind=draw(st.booleans()),
                      secondary=draw(unit_interval) if has_secondary else None,
                      extinguishing_range=draw(st.one_of(st.just(0.0), st.floats(0.1, 1000))),
                      omni=draw(st.integers(0, 9)) == 0)


@st.composite
def observers_of(draw, light, count=16):
    """Observers around a light: random directions, and some close to its axis, at distances of mm to km."""
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    directions = rng.standard_normal((count, 3))
    if light.lobe is not None:
        r, u, f = nm.exact_frame(light.lobe.light_direction, light.lobe.vertical_axis)
        near = count // 4
        offsets = rng.standard_normal((near, 2)) * 10.0 ** rng.uniform(-12, 0, (near, 1))
        directions[:near] = f + offsets[:, :1] * r + offsets[:, 1:] * u
    distances = 10.0 ** rng.uniform(-3, 3, (count, 1))
    return np.array(light.position) + directions / np.linalg.norm(directions, axis=1, keepdims=True) * distances


def _check_against_exact(light, observers, intensity, source):
    for k, observer in enumerate(observers):
        try:
            exact = mpr.exact_observer(light, observer)
        except mpr.AtLight:
            continue
        if exact.jump_distance <= 1e-12:
            continue
        assert source[k] == exact.source, (k, observer, exact)
        assert abs(intensity[k] - exact.intensity) <= TOL, (k, observer, exact, intensity[k])


@PROPERTY
@given(st.data())
def test_kernel_against_multi_precision(data):
    light = data.draw(lights())
    observers = data.draw(observers_of(light))
    intensity, source = pyramid.observer_intensity(light, observers)
    _check_against_exact(light, observers, intensity, source)


@PROPERTY
@given(st.data())
def test_numpy_reference_against_multi_precision(data):
    light = data.draw(lights())
    observers = data.draw(observers_of(light))
    intensity, source = pyramid.observer_intensity_numpy(light, observers)
    _check_against_exact(light, observers, intensity, source)


@PROPERTY
@given(st.data())
def test_plane_angles_against_multi_precision(data):
    light = data.draw(lights())
    assume(light.lobe is not None)
    observers = data.draw(observers_of(light))
    h, v = nm.plane_angles(light, observers)
    for k, observer in enumerate(observers):
        exact = mpr.exact_observer(light, observer)
        if exact.h is None or exact.jump_distance <= 1e-12:
            continue
        # Differences of 2pi at the cut atan2 = +-pi are no error: compare on the circle. A few ulps of |w| in
        # the components are up to 1e-14 rad at the edge of numerics.POLE_ZONE; nearer a pole they are redone.
        assert abs(math.remainder(h[k] - exact.h, 2 * math.pi)) <= 2e-14
        assert abs(math.remainder(v[k] - exact.v, 2 * math.pi)) <= 2e-14


angles = st.floats(-math.pi, math.pi)


@PROPERTY
@given(lights(), st.lists(st.tuples(angles, angles), min_size=1, max_size=16))
def test_angle_pairs_against_multi_precision(light, pairs):
    valid = []
    for h, v in pairs:
        try:
            valid.append((h, v, mpr.exact_angles(light, h, v)))
        except mpr.NoDirection:
            with pytest.raises(EvaluationError):
                pyramid.angle_intensity(light, [h], [v])
    if not valid:
        return
    intensity, source = pyramid.angle_intensity(light, [p[0] for p in valid], [p[1] for p in valid])
    for k, (_, _, exact) in enumerate(valid):
        if exact.jump_distance <= 1e-12:
            continue
        assert source[k] == exact.source
        assert abs(intensity[k] - exact.intensity) <= TOL
