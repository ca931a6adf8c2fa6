"""Cone_Directional_Light and Blend_Directional_Light evaluation (sedris_light.behaviours.cone / .blend): the DRM's
examples, the rules one by one, where methods fail, the fused kernel against the numpy reference, and both against
an independent 50-digit evaluation (tests/mp_reference_lobes.py).

Property tests run a bounded number of examples; set SEDRIS_LONG_PROPERTIES=1 for a long run.
"""
from __future__ import annotations

import dataclasses
import math
import os
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import mp_reference_lobes as mpl
from sedris_light import numerics as nm
from sedris_light.behaviours import blend, cone
from sedris_light.behaviours import pyramid as pyramid_rule
from sedris_light.errors import EvaluationError, SedrisLightError
from sedris_light.lights import Light, LightColour, Lobe

PROPERTY = settings(max_examples=3000 if os.environ.get("SEDRIS_LONG_PROPERTIES") else 300, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
TOL = 1e-12
HALF_PI = math.pi / 2
WHITE, RED = (1.0, 1.0, 1.0), (1.0, 0.0, 0.0)
NONE, PRIMARY, SECONDARY, BLEND = nm.SOURCE_NONE, nm.SOURCE_PRIMARY, nm.SOURCE_SECONDARY, nm.SOURCE_BLEND


# ----------------------------------------------------------------------------------------------- light builders

def make_light(kind="cone", *, widths=(0.7, 0.7), direction=(1.0, 0.0, 0.0), vertical=(0.0, 0.0, 1.0),
               position=(0.0, 0.0, 0.0), full=1.0, minimum=0.0, use_full=False, invisible_behind=False,
               secondary: float | None = None, extinguishing_range=0.0, has_plane=False, offset=0.0, upper=0.0,
               lower=0.0, primary_rgb=WHITE, secondary_rgb=RED) -> Light:
    return Light(
        id="L", pointer="/objects/0", position=tuple(position),
        directional_class="Cone_Directional_Light" if kind == "cone" else "Blend_Directional_Light",
        lobe=Lobe(widths[0], widths[1], tuple(direction), tuple(vertical)),
        use_full_intensity=use_full, minimum_colour_intensity=minimum, invisible_behind=invisible_behind,
        primary=LightColour(primary_rgb, full),
        secondary=None if secondary is None else LightColour(secondary_rgb, secondary),
        light_extinguishing_range=extinguishing_range, has_plane=has_plane, plane_angular_offset=offset,
        upper_plane_angular_offset=upper, lower_plane_angular_offset=lower)


MODULES = {"cone": cone, "blend": blend}
EXACT_OBSERVER = {"cone": mpl.exact_cone_observer, "blend": mpl.exact_blend_observer}
EXACT_ANGLES = {"cone": mpl.exact_cone_angles, "blend": mpl.exact_blend_angles}


def kind_of(light):
    return "cone" if light.directional_class == "Cone_Directional_Light" else "blend"


def toward(theta, phi=0.0, distance=1.0):
    """An observer of a light at the origin looking along +x with +z up (r = -y, u = +z): at angle theta from the
    axis, azimuth phi from r towards u."""
    return np.array([distance * math.cos(theta), -distance * math.sin(theta) * math.cos(phi),
                     distance * math.sin(theta) * math.sin(phi)])


def both_paths(light, positions, **kw):
    """Kernel and numpy answers for observer positions, which must agree."""
    module = MODULES[kind_of(light)]
    positions = np.atleast_2d(np.asarray(positions, dtype=float))
    fast = module.observers_fast(light, positions, **kw)
    slow = module.observers_reference(light, positions)
    np.testing.assert_array_equal(fast[1], slow[1])
    np.testing.assert_allclose(fast[0], slow[0], rtol=0, atol=1e-15)
    np.testing.assert_allclose(fast[2], slow[2], rtol=0, atol=1e-15)
    return fast


def assert_exact(light, positions, intensity, source, weight=None):
    """Every sample not within 1e-12 rad of a jump agrees with the 50-digit reference."""
    exact = EXACT_OBSERVER[kind_of(light)]
    checked = 0
    for k, observer in enumerate(np.atleast_2d(positions)):
        try:
            want = exact(light, observer)
        except mpl.AtLight:
            continue
        if want.jump_distance <= 1e-12:
            continue
        checked += 1
        assert source[k] == want.source, (k, observer, want, intensity[k], source[k])
        assert abs(intensity[k] - want.intensity) <= TOL, (k, observer, want, intensity[k])
        if weight is not None:
            if math.isnan(want.weight):
                assert math.isnan(weight[k])
            else:
                assert abs(weight[k] - want.weight) <= 1e-12 * max(1.0, 1 / max(1e-300, abs(
                    light.upper_plane_angular_offset - light.lower_plane_angular_offset)))
    return checked


# --------------------------------------------------------------------------------------------- the DRM's cones

def drm_example_2():
    """Colour_Index primary at intensity 0.8, min 0.2, lobe 0.69813 rad (40 degrees, rounded) both ways."""
    return make_light(widths=(0.69813, 0.69813), full=0.8, minimum=0.2)


def drm_example_3():
    """Inline_Colour primary (full 1.0), min 0.5, use_full_intensity, lobe 1.5708 rad (90 degrees, rounded)."""
    return make_light(widths=(1.5708, 1.5708), full=1.0, minimum=0.5, use_full=True)


@pytest.mark.parametrize("phi", [0.0, 0.7, HALF_PI, 2.5, 4.0])
def test_drm_cone_example_2(phi):
    light = drm_example_2()
    fifteen, twenty_five = math.radians(15), math.radians(25)
    # The DRM's 0.35 is the same sum in degrees; 0.69813 rad is 40 degrees to 5 digits.
    want = 0.2 + (0.69813 / 2 - fifteen) / (0.69813 / 2) * (0.8 - 0.2)
    intensity, source, weight = both_paths(light, [toward(fifteen, phi), toward(twenty_five, phi)])
    assert intensity[0] == pytest.approx(want, abs=1e-15) and intensity[0] == pytest.approx(0.35, abs=1e-5)
    assert intensity[1] == 0.2                      # outside, no secondary: the primary at min
    assert list(source) == [PRIMARY, PRIMARY] and list(weight) == [1.0, 1.0]
    if phi == 0.0:
        for h, v in ((fifteen, 0.0), (0.0, -fifteen)):
            got = cone.from_angles(light, [h, 2 * h], [v, 2 * v])
            assert got[0][0] == pytest.approx(want, abs=1e-15) and got[0][1] == 0.2


@pytest.mark.parametrize("phi", [0.0, 1.0, 3.0])
def test_drm_cone_example_3(phi):
    light = drm_example_3()
    intensity, source, _ = both_paths(light, [toward(math.radians(40), phi), toward(math.radians(50), phi)])
    assert list(intensity) == [1.0, 0.5] and list(source) == [PRIMARY, PRIMARY]
    assert list(cone.from_angles(light, [math.radians(40), 0.0], [0.0, math.radians(50)])[0]) == [1.0, 0.5]


@PROPERTY
@given(st.floats(1e-3, math.pi), st.floats(0.0, math.pi), st.floats(0.0, 2 * math.pi), st.floats(0, 1),
       st.floats(0, 1))
def test_circular_cone_is_the_drm_formula(half, theta, phi, full, minimum):
    light = make_light(widths=(2 * half, 2 * half), full=full, minimum=minimum)
    assume(abs(theta - half) > 1e-9 and theta < math.pi - 1e-6)
    intensity, source, _ = both_paths(light, [toward(theta, phi, 3.0)])
    want = minimum + (half - theta) / half * (full - minimum) if theta < half else minimum
    assert abs(intensity[0] - want) <= 1e-12
    assert source[0] == (PRIMARY if theta < half or minimum > 0 else NONE)


# ----------------------------------------------------------------------------------------------- cone rules

def test_elliptical_cone_on_its_axes_and_edges_to_the_ulp():
    light = make_light(widths=(0.8, 0.4), full=0.9, use_full=True, secondary=0.7)
    for half, axis in ((0.4, "h"), (0.2, "v")):
        angles = [np.nextafter(half, 0), half, np.nextafter(half, 4)]
        angles += [-a for a in angles]
        zeros = [0.0] * len(angles)
        h, v = (angles, zeros) if axis == "h" else (zeros, angles)
        intensity, source, weight = cone.from_angles(light, h, v)
        assert list(source) == [PRIMARY, SECONDARY, SECONDARY] * 2
        assert list(intensity) == [0.9, 0.7, 0.7] * 2 and list(weight) == [1.0, 0.0, 0.0] * 2


def test_elliptical_cone_falls_off_with_the_normalised_radius():
    light = make_light(widths=(0.8, 0.4), full=1.0, minimum=0.1)
    # Halfway along each semi-axis, and on the ellipse's diagonal direction at rho = 0.5.
    phi = 0.6
    theta = 0.5 / math.hypot(math.cos(phi) / 0.4, math.sin(phi) / 0.2)
    intensity, _, _ = both_paths(light, [toward(0.2, 0.0), toward(0.1, HALF_PI), toward(theta, phi)])
    assert intensity == pytest.approx([0.55, 0.55, 0.55], abs=1e-15)
    assert cone.from_angles(light, [0.2, 0.0], [0.0, -0.1])[0] == pytest.approx([0.55, 0.55], abs=1e-15)


def test_on_and_near_the_axis_keeps_its_digits():
    light = make_light(widths=(0.3, 0.1), direction=(0.6, -0.48, 0.64), vertical=(0.0, 0.0, 1.0), full=0.9,
                       minimum=0.2, position=(3.0, -7.0, 11.0))
    r, u, f = nm.exact_frame(light.lobe.light_direction, light.lobe.vertical_axis)
    observers = [np.array(light.position) + 7.0 * f]
    for off in (1e-10, 1e-13, 1e-16, 1e-200, 1e-310):
        for t in np.linspace(0, 6, 7):
            observers.append(np.array(light.position) + 7.0 * (f + off * (math.cos(t) * r + math.sin(t) * u)))
    intensity, source, weight = both_paths(light, observers)
    assert (source == PRIMARY).all()
    assert assert_exact(light, observers, intensity, source, weight) == len(observers)
    on_axis = dataclasses.replace(light, position=(0.0, 0.0, 0.0), lobe=Lobe(0.3, 0.1, (1.0, 0.0, 0.0), (0, 0, 1.0)))
    assert both_paths(on_axis, [[5.0, 0.0, 0.0], [1e-300, 0.0, 0.0]])[0] == pytest.approx([0.9, 0.9], abs=2e-16)
    # As angle pairs: on the axis, and 1e-10 rad off it in each plane and between.
    got = cone.from_angles(light, [0.0, 1e-10, 0.0, 1e-10, 5e-324], [0.0, 0.0, -1e-10, 1e-10, 0.0])[0]
    for k, (h, v) in enumerate([(0.0, 0.0), (1e-10, 0.0), (0.0, -1e-10), (1e-10, 1e-10), (5e-324, 0.0)]):
        assert abs(got[k] - mpl.exact_cone_angles(light, h, v).intensity) <= 1e-15


def test_has_plane_splits_the_lobe_at_its_offset():
    light = make_light(widths=(1.0, 1.0), full=0.9, minimum=0.1, secondary=0.6, has_plane=True, offset=0.1)
    o = 0.1
    v = [np.nextafter(o, 4), o, np.nextafter(o, -4), -0.3]
    intensity, source, weight = cone.from_angles(light, [0.0] * 4, v)
    assert list(source) == [PRIMARY, PRIMARY, SECONDARY, SECONDARY]
    assert list(weight) == [1.0, 1.0, 0.0, 0.0]
    # Each section falls off towards min from its own colour's full intensity.
    assert intensity[1] == pytest.approx(0.1 + (1 - 0.1 / 0.5) * 0.8, abs=1e-15)
    assert intensity[3] == pytest.approx(0.1 + (1 - 0.3 / 0.5) * 0.5, abs=1e-15)
    # Observers 1e-10 rad either side of the plane, in several directions, against the reference.
    observers = [toward(math.atan(math.hypot(math.tan(hh), math.tan(o + d))),
                        math.atan2(math.tan(o + d), math.tan(hh))) for hh in (-0.3, 0.0, 0.2)
                 for d in (-1e-10, 1e-10)]
    intensity, source, weight = both_paths(light, observers)
    assert list(source) == [SECONDARY, PRIMARY] * 3
    assert assert_exact(light, observers, intensity, source, weight) == len(observers)


def test_has_plane_without_a_secondary_shows_the_primary_below():
    light = make_light(widths=(1.0, 1.0), full=0.9, minimum=0.1, has_plane=True, offset=0.1)
    intensity, source, weight = cone.from_angles(light, [0.0, 0.0], [0.3, -0.3])
    assert list(source) == [PRIMARY, PRIMARY] and list(weight) == [1.0, 1.0]
    assert intensity[0] == intensity[1] == pytest.approx(0.1 + 0.4 * 0.8, abs=1e-15)


def test_plane_ignored_without_has_plane():
    light = make_light(widths=(1.0, 1.0), secondary=0.6, offset=0.4)
    assert list(cone.from_angles(light, [0.0, 0.0], [0.3, -0.3])[1]) == [PRIMARY, PRIMARY]


@pytest.mark.parametrize("minimum, secondary, want", [(0.3, 0.6, (0.3, SECONDARY, 0.0)),
                                                      (0.0, 0.6, (0.6, SECONDARY, 0.0)),
                                                      (0.3, None, (0.3, PRIMARY, 1.0)),
                                                      (0.0, None, (0.0, NONE, math.nan))])
def test_cone_outside_rules(minimum, secondary, want):
    light = make_light(minimum=minimum, secondary=secondary)
    for intensity, source, weight in (cone.from_angles(light, [0.9, 2.5], [0.0, 2.5]),
                                      both_paths(light, [[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])):
        assert list(intensity) == [want[0]] * 2 and list(source) == [want[1]] * 2
        np.testing.assert_array_equal(weight, [want[2]] * 2)


@pytest.mark.parametrize("invisible", [False, True])
def test_cone_just_behind_the_plane(invisible):
    light = make_light(widths=(6.0, 5.0), minimum=0.1, invisible_behind=invisible)
    observers = np.array([[-1e-15, -1.0, 1.0], [-5e-324, -1.0, 1.0], [0.0, -1.0, 1.0], [1e-15, -1.0, 1.0]])
    intensity, source, weight = both_paths(light, observers)
    if invisible:
        assert list(source) == [NONE, NONE, PRIMARY, PRIMARY] and intensity[0] == intensity[1] == 0.0
        assert np.isnan(weight[:2]).all()
    else:
        assert list(source) == [PRIMARY] * 4
        assert assert_exact(light, observers, intensity, source, weight) == 4    # no jump at z = 0 then
    behind = cone.from_angles(light, [2.0, HALF_PI], [2.5, 3.0])     # behind; in the plane (not behind)
    assert list(behind[1]) == ([NONE, PRIMARY] if invisible else [PRIMARY, PRIMARY])


def test_cone_straight_behind_is_outside_and_its_neighbourhood_exact():
    # Straight behind, the direction of (x, y) is undefined: outside for every valid width, even 2 pi.
    for widths in ((2 * math.pi, 2 * math.pi), (2 * math.pi, 6.0), (6.0, 2 * math.pi)):
        light = make_light(widths=widths, minimum=0.0, secondary=0.4)
        assert list(both_paths(light, [[-1.0, 0.0, 0.0]])[1]) == [SECONDARY]
        assert list(cone.from_angles(light, [math.pi, -math.pi], [math.pi, math.pi])[1]) == [SECONDARY] * 2
    # Just beside it, an elliptical cone of half-widths fl(pi) and 3.1 is inside in a sliver about its long axis
    # (|sin(phi)| below about sqrt(delta / (pi k)), k = ((a/b)^2 - 1)/2, delta the angle from straight behind),
    # where rho depends on the direction of (x, y), which the rounded components have lost: the double-double
    # ones have not. The edge is continuous (min, primary, on both sides), so nothing is exempt.
    light = make_light(widths=(2 * math.pi, 6.2), minimum=0.2, direction=(0.6, -0.48, 0.64),
                       vertical=(0.0, 0.28, 0.96), position=(3.0, -7.0, 11.0))
    r, u, f = nm.exact_frame(light.lobe.light_direction, light.lobe.vertical_axis)
    k = ((math.pi / 3.1) ** 2 - 1) / 2
    observers = []
    for delta in (1e-13, 1e-12, 1e-11, 1e-10, 1e-8, 1e-6):
        for fraction in (0.0, 0.3, 0.6, 0.9, 1.5):
            t = fraction * math.sqrt(delta / (math.pi * k))
            observers.append(np.array(light.position) + 40.0 * (-f + delta * (math.cos(t) * r + math.sin(t) * u)))
    intensity, source, weight = both_paths(light, observers)
    assert (intensity > 0.2 + 1e-14).sum() >= 10
    assert assert_exact(light, observers, intensity, source, weight) == len(observers)


def test_cone_width_zero_is_empty():
    for widths in ((0.0, 1.0), (1.0, 0.0), (0.0, 0.0)):
        light = make_light(widths=widths, minimum=0.0, secondary=0.5)
        intensity, source, _ = both_paths(light, _all_directions())
        assert (source == SECONDARY).all() and (intensity == 0.5).all()
        assert cone.from_angles(light, [0.0], [0.0])[1][0] == SECONDARY


def test_cone_width_pi_is_the_front_half_space():
    light = make_light(widths=(math.pi, math.pi), minimum=0.0, full=1.0)
    observers = _all_directions()
    intensity, source, _ = both_paths(light, observers)
    x, y, z = nm.frame_components(light, observers)
    assert list(source == PRIMARY) == list(z > 0)
    assert assert_exact(light, observers, intensity, source) > 0
    # As angle pairs, theta = pi/2 is the edge: outside.
    assert list(cone.from_angles(light, [HALF_PI, 1.5, 0.0], [0.0, 0.0, -HALF_PI])[1]) == [NONE, PRIMARY, NONE]


def test_cone_width_two_pi_is_everything_but_straight_behind():
    light = make_light(widths=(2 * math.pi, 2 * math.pi), minimum=0.0, secondary=0.4)
    observers = _all_directions()
    intensity, source, _ = both_paths(light, observers)
    x, y, z = nm.frame_components(light, observers)
    assert list(source == SECONDARY) == list((x == 0) & (y == 0) & (z < 0))
    assert assert_exact(light, observers, intensity, source) == len(observers) - 1


def test_cone_geocentric_observers_with_one_metre_offsets():
    light = make_light(position=(4.2e6, 1.1e6, 4.7e6), direction=(0.3, 0.5, -0.812403840463596),
                       widths=(0.2, 0.1), minimum=0.05, has_plane=True, offset=0.01, secondary=0.5)
    far = make_light(position=(1e7, -1e7, 1e7), direction=(0.3, 0.5, -0.812403840463596), widths=(3.0, 2.0),
                     minimum=0.05)
    rng = np.random.default_rng(7)
    for lt in (light, far):
        r, u, f = nm.exact_frame(lt.lobe.light_direction, lt.lobe.vertical_axis)
        spread = rng.uniform(-0.12, 0.12, (200, 2))
        observers = np.array(lt.position) + np.concatenate([
            rng.uniform(-1.0, 1.0, (200, 3)), f + spread[:, :1] * r + spread[:, 1:] * u])
        intensity, source, weight = both_paths(lt, observers)
        assert assert_exact(lt, observers, intensity, source, weight) > 390


def test_vertical_axis_1e_6_rad_from_the_direction_stays_continuous():
    observer = np.array([[1.0, 0.05, 0.02]])
    eps = 1e-6
    values = []
    for phi in (0.3, 0.3 + 1e-9, 0.3 + 2e-9):
        vertical = (math.cos(eps), math.sin(eps) * math.cos(phi), math.sin(eps) * math.sin(phi))
        for kind in ("cone", "blend"):
            light = make_light(kind, vertical=vertical, widths=(0.3, 0.2), minimum=0.1, secondary=0.5,
                               upper=0.03, lower=-0.02)
            intensity, source, weight = both_paths(light, observer)
            assert assert_exact(light, observer, intensity, source, weight) == 1
            values.append(intensity[0])
    assert max(abs(values[k + 2] - values[k]) for k in range(4)) < 1e-7


# ----------------------------------------------------------------------------------------------- blend rules

def approach_slope(**kw):
    """The DRM's approach-slope light: planes at U = 0.027 and L = -0.044 rad."""
    fields = dict(widths=(0.4, 0.3), full=0.9, secondary=0.5, upper=0.027, lower=-0.044, primary_rgb=WHITE,
                  secondary_rgb=RED)
    fields.update(kw)
    return make_light("blend", **fields)


def test_blend_sections_and_weights():
    light = approach_slope()
    v = [0.1, 0.027, 0.0, -0.044, -0.1, np.nextafter(0.027, 0), np.nextafter(-0.044, 0)]
    intensity, source, weight = blend.from_angles(light, [0.05] * len(v), v)
    w_mid = 0.044 / 0.071
    assert list(source[:5]) == [PRIMARY, PRIMARY, BLEND, SECONDARY, SECONDARY] and source[6] == BLEND
    assert weight[:5] == pytest.approx([1.0, 1.0, w_mid, 0.0, 0.0], abs=1e-15)
    assert intensity[:5] == pytest.approx([0.9, 0.9, w_mid * 0.9 + (1 - w_mid) * 0.5, 0.5, 0.5], abs=1e-15)
    # One ulp inside either plane the weight is within rounding of 1 or 0; the source follows the weight.
    assert 1 - weight[5] < 1e-14 and 0 < weight[6] < 1e-14
    assert source[5] == (PRIMARY if weight[5] == 1 else BLEND)
    # The same as observers, in several directions, against the reference.
    observers = [[1.0, -math.tan(hh), math.tan(vv)] for hh in (-0.15, 0.0, 0.1) for vv in (0.1, 0.0, -0.02, -0.1)]
    intensity, source, weight = both_paths(light, observers)
    assert list(source[:4]) == [PRIMARY, BLEND, BLEND, SECONDARY]
    assert assert_exact(light, observers, intensity, source, weight) == len(observers)


def test_blend_outside_is_nothing_and_edges_are_strict():
    light = approach_slope(widths=(0.8, 0.4))
    for half, axis in ((0.4, "h"), (0.2, "v")):
        angles = [np.nextafter(half, 0), half, np.nextafter(half, 4)]
        angles += [-a for a in angles]
        zeros = [0.0] * len(angles)
        h, v = (angles, zeros) if axis == "h" else (zeros, angles)
        intensity, source, weight = blend.from_angles(light, h, v)
        assert list(source != NONE) == [True, False, False] * 2
        assert (intensity[source == NONE] == 0).all() and np.isnan(weight[source == NONE]).all()


def test_blend_planes_equal_switch_at_once():
    light = approach_slope(upper=0.01, lower=0.01)
    intensity, source, weight = blend.from_angles(light, [0.0] * 3, [np.nextafter(0.01, 1), 0.01,
                                                                     np.nextafter(0.01, -1)])
    assert list(weight) == [1.0, 1.0, 0.0] and list(source) == [PRIMARY, PRIMARY, SECONDARY]
    assert list(intensity) == [0.9, 0.9, 0.5]
    observers = [[1.0, 0.0, math.tan(0.01 + d)] for d in (1e-10, -1e-10, 0.05, -0.05)]
    intensity, source, weight = both_paths(light, observers)
    assert list(source) == [PRIMARY, SECONDARY] * 2
    assert assert_exact(light, observers, intensity, source, weight) == 4


def test_blend_without_a_secondary_shows_the_primary():
    light = approach_slope(secondary=None)
    intensity, source, weight = blend.from_angles(light, [0.0] * 3, [0.1, 0.0, -0.1])
    assert list(source) == [PRIMARY] * 3 and list(intensity) == [0.9] * 3
    assert weight == pytest.approx([1.0, 0.044 / 0.071, 0.0], abs=1e-15)
    rgb = blend.blend_rgb(light, weight, intensity)
    assert (rgb == np.array(WHITE)).all()


def test_blend_is_seen_from_behind_in_a_wide_lobe():
    # A blend light has no invisible_behind: the field is ignored.
    light = approach_slope(widths=(5.0, 5.0), upper=0.5, lower=-0.5, invisible_behind=True)
    intensity, source, weight = both_paths(light, [[-1.0, -1.0, 1.0], [-1.0, 1.0, -1.0]])
    assert list(source) == [PRIMARY, SECONDARY]     # v = 3pi/4 and -3pi/4
    assert list(blend.from_angles(light, [2.0], [2.0])[1]) == [PRIMARY]


def test_blend_near_the_poles_of_a_wide_lobe():
    # Along +-u, h = atan2(x, z) has both arguments small; along +-r, v does. Wide lobes reach both.
    light = approach_slope(widths=(3.3, 3.4), upper=0.3, lower=-0.2, direction=(0.6, -0.48, 0.64),
                           vertical=(0.0, 0.28, 0.96), position=(3.0, -7.0, 11.0))
    r, u, f = nm.exact_frame(light.lobe.light_direction, light.lobe.vertical_axis)
    observers = []
    for distance in (1e-3, 1e-6, 1e-9, 1e-11):
        # Beside +-r, v = atan2(y, z) = pi/2 - t: t = 1.52 and 1.67 put v between the planes, where w follows v.
        for t in (0.3, 1.52, 1.67, 1.9, 4.0):
            for pole, side in ((u, r), (-u, r), (r, u), (-r, u)):
                offset = distance * (math.cos(t) * side + math.sin(t) * f)
                observers.append(np.array(light.position) + 40.0 * (pole + offset))
    intensity, source, weight = both_paths(light, observers)
    assert (source == BLEND).sum() >= 8
    assert assert_exact(light, observers, intensity, source, weight) == len(observers)


def test_blend_rgb():
    light = approach_slope(primary_rgb=(1.0, 1.0, 0.0), secondary_rgb=(0.0, 0.0, 1.0), full=0.8, secondary=0.2)
    w = np.array([1.0, 0.0, 0.5, np.nan])
    intensity = w * 0.8 + (1 - w) * 0.2
    rgb = blend.blend_rgb(light, w, intensity)
    assert list(rgb[0]) == [1.0, 1.0, 0.0] and list(rgb[1]) == [0.0, 0.0, 1.0] and np.isnan(rgb[3]).all()
    # The colour times the intensity is the displayed mix.
    np.testing.assert_allclose(rgb[2] * intensity[2], 0.5 * 0.8 * np.array([1, 1, 0]) + 0.5 * 0.2 * np.array(
        [0, 0, 1]), rtol=0, atol=1e-15)
    dark = approach_slope(primary_rgb=(1.0, 1.0, 0.0), secondary_rgb=(0.0, 0.0, 1.0), full=0.0, secondary=0.0)
    np.testing.assert_allclose(blend.blend_rgb(dark, np.array([0.25]), np.array([0.0])), [[0.25, 0.25, 0.75]],
                               atol=1e-15)


# ---------------------------------------------------------------------------------------------- both classes

def _all_directions():
    return np.array([(i, j, k) for i in (-1, 0, 1) for j in (-1, 0, 1) for k in (-1, 0, 1) if (i, j, k) != (0, 0, 0)],
                    dtype=float)


@pytest.mark.parametrize("kind", ["cone", "blend"])
def test_extinguishing_range(kind):
    light = make_light(kind, minimum=0.2, extinguishing_range=10.0, direction=(0.6, 0.0, 0.8))
    observers = [[6.0, 0.0, 8.0], [6.0, 0.0, 8.000001], [3.0, 0.0, 4.0], [12.0, 0.0, 16.0]]
    intensity, source, weight = both_paths(light, observers)
    assert list(source) == [PRIMARY, NONE, PRIMARY, NONE] and intensity[1] == intensity[3] == 0.0
    assert intensity[[0, 2]] == pytest.approx([1.0, 1.0], abs=1e-15) and np.isnan(weight[[1, 3]]).all()
    assert MODULES[kind].from_angles(light, [0.0], [0.0])[1][0] == PRIMARY       # no distance, no range


@pytest.mark.parametrize("kind", ["cone", "blend"])
def test_observer_at_the_light_is_an_error_naming_the_sample(kind):
    module = MODULES[kind]
    light = make_light(kind, position=(1.0, 2.0, 3.0))
    observers = np.array([[0.0, 0.0, 0.0], [1.0, 2.0, 3.0], [1.0, 2.0, 3.0]])
    for evaluate in (module.observers_fast, module.observers_reference):
        with pytest.raises(EvaluationError, match="sample 1 ") as info:
            evaluate(light, observers)
        assert info.value.sample_index == 1 and isinstance(info.value, SedrisLightError)
    many = np.tile([[5.0, 5.0, 5.0]], (pyramid_rule.PARALLEL_MIN_SAMPLES + 10, 1))
    many[pyramid_rule.PARALLEL_MIN_SAMPLES - 1] = (1.0, 2.0, 3.0)
    many[-1] = (1.0, 2.0, 3.0)
    for threads in (1, 2):
        with pytest.raises(EvaluationError) as info:
            module.observers_fast(light, many, threads=threads)
        assert info.value.sample_index == pyramid_rule.PARALLEL_MIN_SAMPLES - 1


@pytest.mark.parametrize("kind", ["cone", "blend"])
@pytest.mark.parametrize("h, v", [(0.3, 2.0), (np.nextafter(math.pi, 4), 0.0), (math.nan, 0.0)])
def test_angle_pairs_that_are_no_direction_are_rejected(kind, h, v):
    with pytest.raises(EvaluationError, match="sample 2 ") as info:
        MODULES[kind].from_angles(make_light(kind), [0.0, 0.1, h], [0.0, 0.1, v])
    assert info.value.sample_index == 2
    with pytest.raises(mpl.NoDirection):
        EXACT_ANGLES[kind](make_light(kind), h, v)


def _random_observers(n, seed=3, scale=10.0):
    rng = np.random.default_rng(seed)
    return rng.standard_normal((n, 3)) * rng.uniform(0.01, scale, (n, 1))


KERNEL_LIGHTS = {
    "cone-narrow": make_light(widths=(0.7, 0.35), minimum=0.2, has_plane=True, offset=0.05, secondary=0.6),
    "cone-circle": make_light(widths=(0.7, 0.7), minimum=0.0, secondary=0.5, direction=(0.0, 0.6, 0.8)),
    "cone-wide": make_light(widths=(2.5, 5.0), minimum=0.1, secondary=0.5, invisible_behind=True,
                            vertical=(0.3, 0.4, 0.5), has_plane=True, offset=-0.4),
    "cone-full": make_light(widths=(2 * math.pi, 6.0), use_full=True, minimum=0.3, secondary=0.8),
    "cone-tiny": make_light(widths=(1e-3, 2.0), minimum=0.1, extinguishing_range=8.0, position=(1.0, -2.0, 3.0)),
    "blend-narrow": approach_slope(),
    "blend-wide": approach_slope(widths=(3.3, 5.0), upper=0.7, lower=-1.2, vertical=(0.3, 0.4, 0.5)),
    "blend-equal": approach_slope(widths=(1.0, 2 * math.pi), upper=-0.1, lower=-0.1, secondary=None,
                                  extinguishing_range=5.0),
}


@pytest.mark.parametrize("name", sorted(KERNEL_LIGHTS))
def test_kernel_matches_numpy_reference_on_random_data(name):
    light = KERNEL_LIGHTS[name]
    module = MODULES[kind_of(light)]
    observers = _random_observers(20_003)
    fast = module.observers_fast(light, observers)
    slow = module.observers_reference(light, observers)
    np.testing.assert_array_equal(fast[1], slow[1])
    np.testing.assert_allclose(fast[0], slow[0], rtol=0, atol=1e-15)
    np.testing.assert_allclose(fast[2], slow[2], rtol=0, atol=1e-15)
    assert len(np.unique(fast[1])) >= 2


@pytest.mark.parametrize("chunk", [1, 7, 8, 13, 64, 4096])
@pytest.mark.parametrize("name", ["cone-narrow", "blend-narrow"])
def test_chunk_boundaries(chunk, name):
    light = KERNEL_LIGHTS[name]
    module = MODULES[kind_of(light)]
    observers = _random_observers(3 * 64 + 5, seed=11, scale=2.0)
    observers[::3] = [1.0, 0.0, 0.0] + 0.1 * observers[::3]      # some inside the lobe
    want = module.observers_reference(light, observers, chunk=5)
    got = module.observers_fast(light, observers, chunk=chunk)
    for g, w in zip(got, want):
        np.testing.assert_allclose(g, w, rtol=0, atol=1e-15)


@pytest.mark.parametrize("name", ["cone-narrow", "blend-narrow"])
def test_parallel_path_is_the_serial_path_and_buffers_are_reused(name):
    light = KERNEL_LIGHTS[name]
    module = MODULES[kind_of(light)]
    observers = _random_observers(pyramid_rule.PARALLEL_MIN_SAMPLES + 4099, seed=5)
    x, y, z = (np.ascontiguousarray(observers[:, k]) for k in range(3))
    serial = module.observers_fast(light, x, y, z, threads=1)
    n = x.shape[0]
    out = (np.empty(n), np.empty(n, np.uint8), np.empty(n))
    parallel = module.observers_fast(light, x, y, z, threads=2, out=out)
    assert all(p is o for p, o in zip(parallel, out))
    for s, p in zip(serial, parallel):
        np.testing.assert_array_equal(s, p)
    with pytest.raises(EvaluationError):
        module.observers_fast(light, x, y, z, out=(np.empty(3), np.empty(3, np.uint8), np.empty(3)))
    with pytest.raises(EvaluationError):
        module.observers_fast(light, x[:5], y[:4], z[:5])


def test_importing_does_not_import_numba():
    code = ("import sys, sedris_light.behaviours.cone, sedris_light.behaviours.blend; "
            "assert 'numba' not in sys.modules")
    subprocess.run([sys.executable, "-c", code], check=True, cwd=os.path.dirname(os.path.dirname(__file__)))


# ----------------------------------------------------------------------------------------------- properties

unit_interval = st.floats(0.0, 1.0)
widths_ = st.one_of(st.floats(2e-3, 2 * math.pi), st.sampled_from([0.0, math.pi, 2 * math.pi, np.nextafter(math.pi, 4),
                                                                   2e-3, 3.0]))


@st.composite
def unit_vectors(draw):
    v = np.array(draw(st.lists(st.floats(-1, 1), min_size=3, max_size=3)))
    assume(np.linalg.norm(v) > 0.1)
    return tuple(v / np.linalg.norm(v))


@st.composite
def lights(draw, kind):
    direction = draw(unit_vectors())
    vertical = draw(unit_vectors())
    # The accuracy bound holds for vertical axes at least 1e-3 rad from the direction and its opposite.
    assume(np.linalg.norm(np.cross(direction, vertical)) > math.sin(1e-3))
    geocentric = draw(st.booleans())
    position = tuple(draw(st.lists(st.floats(-6.4e6, 6.4e6) if geocentric else st.floats(-100, 100),
                                   min_size=3, max_size=3)))
    widths = (draw(widths_), draw(widths_))
    b = widths[1] / 2
    # Blend planes within the lobe, lower below upper; coincident, or at least 1e-3 rad apart (the bound on the
    # weight's slope, see blend's docstring).
    lower = draw(st.floats(-min(b, math.pi), min(b, math.pi)))
    gap = draw(st.one_of(st.just(0.0), st.floats(1e-3, 2 * math.pi)))
    upper = min(lower + gap, math.pi)
    return make_light(kind, widths=widths, direction=direction, vertical=vertical, position=position,
                      full=draw(unit_interval), minimum=draw(st.one_of(st.just(0.0), unit_interval)),
                      use_full=draw(st.booleans()), invisible_behind=draw(st.booleans()),
                      secondary=draw(st.one_of(st.none(), unit_interval)),
                      extinguishing_range=draw(st.one_of(st.just(0.0), st.floats(0.1, 1000))),
                      has_plane=draw(st.booleans()), offset=draw(st.floats(-math.pi, math.pi)), upper=upper,
                      lower=lower)


@st.composite
def observers_of(draw, light, count=16):
    """Observers around a light: random directions, some near the axis, near the lobe's edge and near a plane,
    at distances of mm to km."""
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    r, u, f = nm.exact_frame(light.lobe.light_direction, light.lobe.vertical_axis)
    directions = rng.standard_normal((count, 3))
    near = count // 4
    offsets = rng.standard_normal((near, 2)) * 10.0 ** rng.uniform(-12, 0, (near, 1))
    directions[:near] = f + offsets[:, :1] * r + offsets[:, 1:] * u
    a, b = light.lobe.horizontal_width / 2, light.lobe.vertical_width / 2
    phi = rng.uniform(0, 2 * math.pi, near)
    if kind_of(light) == "cone" and a > 0 and b > 0:
        theta = np.minimum(math.pi, (1 + rng.choice([-1, 1], near) * 10.0 ** rng.uniform(-11, -3, near))
                           / np.hypot(np.cos(phi) / a, np.sin(phi) / b))
        directions[near:2 * near] = (np.cos(theta)[:, None] * f + np.sin(theta)[:, None]
                                     * (np.cos(phi)[:, None] * r + np.sin(phi)[:, None] * u))
    # Near a plane v = offset (the cone's, or either of the blend's): (y, z) along the plane's direction.
    plane = (light.plane_angular_offset if kind_of(light) == "cone"
             else rng.choice([light.upper_plane_angular_offset, light.lower_plane_angular_offset]))
    v = plane + rng.choice([-1, 1], near) * 10.0 ** rng.uniform(-11, -3, near)
    along = rng.uniform(-2, 2, near)
    directions[2 * near:3 * near] = (along[:, None] * r + np.sin(v)[:, None] * u + np.cos(v)[:, None] * f)
    distances = 10.0 ** rng.uniform(-3, 3, (count, 1))
    return np.array(light.position) + directions / np.linalg.norm(directions, axis=1, keepdims=True) * distances


def _fast_equals_reference(module, light, observers):
    fast = module.observers_fast(light, observers)
    slow = module.observers_reference(light, observers)
    # The kernel and numpy's atan2 and hypot may differ in the last ulp: a sample that close to a jump may
    # fall either way (within 1e-12 rad of one, exactly on the edge of a lobe a half-turn wide, say, or straight
    # behind a cone two half-turns wide, where several drawn samples may lie: either side is right). Everywhere
    # else they agree on the colour, and to a few ulps of the angles, which a narrow lobe or two blend planes
    # close together magnify (by 1/a, 1/(U - L)): both are held to the exact reference below.
    differ = fast[1] != slow[1]
    exact = EXACT_OBSERVER[kind_of(light)]
    near_jump = np.zeros(len(differ), bool)
    for k, observer in enumerate(np.atleast_2d(observers)):
        try:
            near_jump[k] = exact(light, observer).jump_distance <= 1e-12
        except mpl.AtLight:
            near_jump[k] = True
    assert not (differ & ~near_jump).any(), np.flatnonzero(differ & ~near_jump)
    keep = ~differ & ~near_jump
    scales = [light.lobe.horizontal_width / 2, light.lobe.vertical_width / 2]
    if light.directional_class == "Blend_Directional_Light":
        scales.append(light.upper_plane_angular_offset - light.lower_plane_angular_offset)
    smallest = min([s for s in scales if s > 0] or [1.0])
    np.testing.assert_allclose(fast[0][keep], slow[0][keep], rtol=0, atol=2e-15 + 4e-16 / smallest)
    return fast, slow


@PROPERTY
@given(st.data())
def test_cone_observers_against_multi_precision(data):
    light = data.draw(lights("cone"))
    observers = data.draw(observers_of(light))
    fast, slow = _fast_equals_reference(cone, light, observers)
    assert_exact(light, observers, *fast)
    assert_exact(light, observers, *slow)


@PROPERTY
@given(st.data())
def test_blend_observers_against_multi_precision(data):
    light = data.draw(lights("blend"))
    observers = data.draw(observers_of(light))
    fast, slow = _fast_equals_reference(blend, light, observers)
    assert_exact(light, observers, *fast)
    assert_exact(light, observers, *slow)


angles = st.floats(-math.pi, math.pi)
special_angles = st.sampled_from([0.0, HALF_PI, -HALF_PI, math.pi, -math.pi, 1e-10, -1e-300, 1.0])


@PROPERTY
@given(st.sampled_from(["cone", "blend"]).flatmap(lights),
       st.lists(st.tuples(st.one_of(angles, special_angles), st.one_of(angles, special_angles)), min_size=1,
                max_size=16))
def test_angle_pairs_against_multi_precision(light, pairs):
    kind = kind_of(light)
    valid = []
    for h, v in pairs:
        try:
            valid.append((h, v, EXACT_ANGLES[kind](light, h, v)))
        except mpl.NoDirection:
            with pytest.raises(EvaluationError):
                MODULES[kind].from_angles(light, [h], [v])
    if not valid:
        return
    intensity, source, weight = MODULES[kind].from_angles(light, [p[0] for p in valid], [p[1] for p in valid])
    for k, (h, v, exact) in enumerate(valid):
        if exact.jump_distance <= 1e-12:
            continue
        assert source[k] == exact.source, (h, v, exact, intensity[k])
        assert abs(intensity[k] - exact.intensity) <= TOL, (h, v, exact, intensity[k])
        assert (math.isnan(weight[k]) and math.isnan(exact.weight)) or abs(weight[k] - exact.weight) <= 1e-12
