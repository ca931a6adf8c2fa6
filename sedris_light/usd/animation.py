"""Lights in time in a stage: the time behaviours' attributes, and the time samples that animate them (Sdf only).

What a client sees (``Usd.Stage`` at a time code; time code = seconds x 24):

- ``inputs:intensity`` (flashing, strobing): held values, the light's intensity while it is on and 0 while it is
  off. Each switch is two samples: the old value :data:`RAMP` seconds before the switch and the new value at it, so
  any time code more than RAMP from a switch reads exactly the on or off value (a float attribute interpolates two
  equal values back to the value itself), and at a switch the new state, as evaluation says.
- ``xformOp:orient`` (rotating): the steady orientation turned about the vertical axis, a sample every
  1/:data:`SAMPLES_PER_TURN` of a turn. USD interpolates quaternions by slerp, which turns at a constant rate about
  one axis between two samples; so does the light, so between samples the interpolated orientation is the exact turn
  (to the quaternions' rounding).
- ``xformOp:translate`` (moving): the light's position relative to its group, sampled at the span's start, where
  the motion starts and at the span's end; linear in between, as the motion is. In the ENU frame both the motion
  and the turn's axis are rotated into it with the steady placement.
- At the default time code (no time given) every attribute reads its steady value: the samples never change an
  attribute's default, as evaluation without a time treats every behaviour as absent.

Light that switches or turns faster than a span's samples can hold (more than ``max_samples`` per attribute):
sampled once a frame instead (exact at each whole time code, not between them); :func:`author_animation` returns a
note saying so. The behaviours' own fields travel in ``sedris:`` attributes (:func:`attributes`), and
:func:`behaviours_from_attributes` / :func:`behaviour_components` read them back.

Everything here is plain ``Sdf``, for a layer with no stage open; a steady light costs nothing (the writer calls in
only for a light whose ``has_time_behaviour`` or ``twinkling`` is set).
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Callable, Iterable, Sequence

from pxr import Sdf

from ..behaviours import timing
from ..lights import Flashing, Light, Moving, Strobing
from .errors import UsdExportError, UsdImportError
from .frames import LocalFrame
from .placement import quaternion_product
from .schema import LIGHT_ATTRIBUTES
from .values import quatd, quatf, vec3d, vec3f

TIME_CODES_PER_SECOND = 24.0
#: The default span ends at the largest delay + period of the stage's lights, but no later than this (seconds).
DEFAULT_SPAN_LIMIT = 600.0
#: A moving light has no period: the default span shows this long (seconds) of its travel after its delay.
MOVING_SPAN = 60.0
#: Seconds before a switch at which the old value is held for the last time (at most 1e-3 s, so that a time code
#: more than 1e-3 s from a switch reads the exact on or off value; well below a frame, 1/24 s).
RAMP = 1e-4
#: Orientation samples per turn of a rotating light: slerp takes the shorter arc, so there must be more than two.
SAMPLES_PER_TURN = 8
#: At most this many time samples per attribute of one light before it is sampled once a frame instead.
MAX_SAMPLES = 100_000

_T = Sdf.ValueTypeNames
_VARYING = Sdf.VariabilityVarying
INTENSITY = "inputs:intensity"
TRANSLATE = "xformOp:translate"
ORIENT = "xformOp:orient"

#: The behaviours' attributes, for the schema plugin's table (:mod:`sedris_light.usd.schema`).
#: The time behaviours' ``sedris:`` attributes, in the order :func:`attributes` authors them (the table is the
#: schema's, derived from the class description).
TIME_ATTRIBUTES = tuple(a for a in LIGHT_ATTRIBUTES if a.name.split(":")[1] in
                        ("flashing", "strobing", "rotating", "moving", "twinkling"))


# ------------------------------------------------------------------------------------------------ attributes

def attributes(light: Light) -> list[tuple[str, Sdf.ValueTypeName, object]]:
    """(name, type, value) of the ``sedris:`` attributes of the light's time behaviours; [] for a steady light.
    The writer authors them as it does the others (custom, varying, a default value)."""
    out: list[tuple[str, Sdf.ValueTypeName, object]] = []
    if light.flashing is not None:
        f = light.flashing
        out += [("sedris:flashing:period", _T.Double, f.period), ("sedris:flashing:delay", _T.Double, f.delay),
                ("sedris:flashing:duration", _T.Double, f.duration)]
    if light.strobing is not None:
        s = light.strobing
        out += [("sedris:strobing:period", _T.Double, s.period), ("sedris:strobing:delay", _T.Double, s.delay)]
    if light.rotating_period is not None:
        out.append(("sedris:rotating:period", _T.Double, light.rotating_period))
    if light.moving is not None:
        m = light.moving
        out += [("sedris:moving:speed", _T.Double, m.speed), ("sedris:moving:delay", _T.Double, m.delay),
                ("sedris:moving:direction", _T.Vector3d, vec3d(m.read_direction))]
    if light.twinkling:
        out.append(("sedris:twinkling", _T.Bool, True))
    return out


def author_attributes(prim_spec: Sdf.PrimSpec, light: Light) -> None:
    """Author :func:`attributes` on ``prim_spec`` (custom, varying, as defaults)."""
    for name, type_name, value in attributes(light):
        Sdf.AttributeSpec(prim_spec, name, type_name, _VARYING, True).default = value


def behaviours_from_attributes(get: Callable[[str], object]) -> dict:
    """The :class:`~sedris_light.lights.Light` fields of the time behaviours, from ``get(name)`` (an attribute's
    value, or None when it is not authored): ``flashing``, ``strobing``, ``rotating_period``, ``moving``,
    ``twinkling``, each only when present. A delay that is not authored is the DRM's default, 0.

    Raises :class:`UsdImportError` for a behaviour with some of its attributes but not a required one.
    """
    values: dict = {}
    flashing = _group(get, "flashing", ("period", "duration"), ("delay",))
    if flashing is not None:
        values["flashing"] = Flashing(flashing["period"], flashing.get("delay", 0.0), flashing["duration"])
    strobing = _group(get, "strobing", ("period",), ("delay",))
    if strobing is not None:
        values["strobing"] = Strobing(strobing["period"], strobing.get("delay", 0.0))
    rotating = _group(get, "rotating", ("period",), ())
    if rotating is not None:
        values["rotating_period"] = rotating["period"]
    moving = _group(get, "moving", ("speed", "direction"), ("delay",))
    if moving is not None:
        values["moving"] = Moving(moving["speed"], moving.get("delay", 0.0), moving["direction"])
    if get("sedris:twinkling"):
        values["twinkling"] = True
    return values


def behaviour_components(get: Callable[[str], object], location: Sequence[float]) -> list[dict]:
    """The time behaviours as DRM objects in the transmittal's JSON form, to append to the Light_Rendering_Properties'
    components on import. The Moving_Light_Behaviour's Reference_Vector gets the Location_3D ``location`` (the
    light's: the DRM requires one, and it is not exported)."""
    return components_of_behaviours(behaviours_from_attributes(get), location)


def components_of_behaviours(values: dict, location: Sequence[float]) -> list[dict]:
    """:func:`behaviour_components` from what :func:`behaviours_from_attributes` gave (new dicts on every call)."""
    out: list[dict] = []
    if "flashing" in values:
        f = values["flashing"]
        out.append({"class": "Flashing_Light_Behaviour",
                    "fields": {"period": f.period, "delay": f.delay, "duration": f.duration}})
    if "strobing" in values:
        s = values["strobing"]
        out.append({"class": "Strobing_Light_Behaviour", "fields": {"period": s.period, "delay": s.delay}})
    if "rotating_period" in values:
        out.append({"class": "Rotating_Light_Behaviour", "fields": {"period": values["rotating_period"]}})
    if "moving" in values:
        m = values["moving"]
        out.append({"class": "Moving_Light_Behaviour", "fields": {"speed": m.speed, "delay": m.delay},
                    "components": [{"class": "Reference_Vector",
                                    "fields": {"vector_type": "SE_REFVEC_MOVEMENT_DIRECTION",
                                               "unit_vector": list(m.direction)},
                                    "components": [{"class": "Location_3D",
                                                    "fields": {"coordinates": [float(c) for c in location]}}]}]})
    if values.get("twinkling"):
        out.append({"class": "Twinkling_Light_Behaviour"})
    return out


def _group(get, behaviour: str, required: tuple[str, ...], optional: tuple[str, ...]) -> dict | None:
    found = {}
    for field in required + optional:
        value = get(f"sedris:{behaviour}:{field}")
        if value is not None:
            found[field] = tuple(float(c) for c in value) if field == "direction" else float(value)
    if not found:
        return None
    missing = [f"sedris:{behaviour}:{f}" for f in required if f not in found]
    if missing:
        present = ", ".join(f"sedris:{behaviour}:{f}" for f in found)
        raise UsdImportError(f"the light has {present} but not {', '.join(missing)}")
    return found


# ------------------------------------------------------------------------------------------------ the span

_NUMBER = re.compile(r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?")


def parse_time_span(text: str) -> tuple[float, float]:
    """``START:END`` in seconds (``--time-span``). Raises ValueError with a one-line message (a malformed command
    line) for anything else: not two numbers, not finite, or END not after START."""
    parts = text.split(":")
    if len(parts) != 2 or not all(_NUMBER.fullmatch(p.strip()) for p in parts):
        raise ValueError(f"{text!r} is not a time span: give START:END in seconds, e.g. 0:30")
    start, end = (float(p) for p in parts)
    if not (math.isfinite(start) and math.isfinite(end)):
        raise ValueError(f"{text!r} is not a time span: START and END must be finite numbers of seconds")
    if not end > start:
        raise ValueError(f"{text!r} is not a time span: END must be later than START")
    return start, end


def animation_span(lights: Iterable[Light], time_span: tuple[float, float] | None = None) \
        -> tuple[float, float] | None:
    """The span (start, end) in seconds to animate ``lights`` over, or None when none of them changes in time (no
    time behaviour, or only ones that change nothing: a strobe of period 0 without a delay, a still mover).

    ``time_span`` (from :func:`parse_time_span`) is used as given. By default: from 0 to the largest delay + period
    of the lights (a rotating light's period; a moving light's delay + :data:`MOVING_SPAN`), at most
    :data:`DEFAULT_SPAN_LIMIT` seconds.
    """
    reach = TimeReach()
    for light in lights:
        reach.add(light)
    return reach.span(time_span)


@dataclass(slots=True)
class TimeReach:
    """What :func:`animation_span` needs of a set of lights, gathered one light at a time (as a stream is read)."""
    #: Whether any light changes in time.
    changing: bool = False
    #: The largest delay + period of the lights that change.
    end: float = 0.0

    def add(self, light: Light) -> None:
        if not light.has_time_behaviour:
            return
        for delay, period in _reaches(light):
            self.changing = True
            self.end = max(self.end, delay + period)

    def merge(self, other: "TimeReach") -> None:
        """Add what ``other`` gathered (as if its lights had been added here)."""
        self.changing |= other.changing
        self.end = max(self.end, other.end)

    def span(self, time_span: tuple[float, float] | None = None) -> tuple[float, float] | None:
        """:func:`animation_span` of the lights added."""
        if not self.changing or (time_span is None and self.end <= 0.0):
            return None
        if time_span is not None:
            start, stop = float(time_span[0]), float(time_span[1])
            if not (math.isfinite(start) and math.isfinite(stop) and stop > start):
                raise ValueError(f"time span {time_span!r}: END must be a finite time later than START")
            return start, stop
        return 0.0, min(self.end, DEFAULT_SPAN_LIMIT)


def _reaches(light: Light) -> list[tuple[float, float]]:
    """(delay, period) of each behaviour of the light that changes something."""
    out = []
    if light.flashing is not None:
        out.append((light.flashing.delay, light.flashing.period))
    strobing = light.strobing
    if strobing is not None and (strobing.period > 0.0 or strobing.delay > 0.0):
        out.append((strobing.delay, strobing.period))
    if light.rotating_period is not None and light.lobe is not None:
        out.append((0.0, light.rotating_period))
    if light.moving is not None and light.moving.speed > 0.0:
        out.append((light.moving.delay, MOVING_SPAN))
    return out


def layer_time_metadata(layer: Sdf.Layer, span: tuple[float, float]) -> None:
    """startTimeCode, endTimeCode, timeCodesPerSecond and framesPerSecond (24) for ``span`` in seconds."""
    start, end = span
    layer.timeCodesPerSecond = TIME_CODES_PER_SECOND
    layer.framesPerSecond = TIME_CODES_PER_SECOND
    layer.startTimeCode = start * TIME_CODES_PER_SECOND
    layer.endTimeCode = end * TIME_CODES_PER_SECOND


def time_code(t: float) -> float:
    return t * TIME_CODES_PER_SECOND


# ------------------------------------------------------------------------------------------------ time samples

Quat = tuple[float, float, float, float]


def author_animation(prim_spec: Sdf.PrimSpec, light: Light, span: tuple[float, float], base_intensity: float,
                     base_translate: Sequence[float], base_orient, *, max_samples: int = MAX_SAMPLES,
                     frame: LocalFrame | None = None) -> list[str]:
    """Author the time samples that animate ``light`` over ``span`` (seconds) on its light prim ``prim_spec``.

    ``base_intensity``, ``base_translate`` and ``base_orient`` are the steady values the writer authored as the
    attributes' defaults (``inputs:intensity``; ``xformOp:translate``, relative to the light's group;
    ``xformOp:orient``, a Gf quaternion or (w, x, y, z)). Defaults are left alone. An attribute the prim does not
    hold yet (a compact layout's class may hold ``inputs:intensity``) is created with the type the writer uses;
    one it holds keeps its type (quatd or quatf). ``frame``: the local frame (:mod:`sedris_light.usd.frames`) the
    steady values are in, or None for the transmittal's own axes; the turn's axis and the motion go through it too.

    Returns notes (one line each) for a behaviour sampled once a frame because it changes too fast for
    ``max_samples`` samples over the span; raises :class:`UsdExportError` when even that is too many.
    """
    notes: list[str] = []
    start, end = span
    if light.flashing is not None or light.strobing is not None:
        _author_intensity(prim_spec, light, start, end, float(base_intensity), max_samples, notes)
    if light.rotating_period is not None and light.lobe is not None:
        _author_orient(prim_spec, light, start, end, base_orient, max_samples, notes, frame)
    if light.moving is not None and light.moving.speed > 0.0 and light.moving.delay < end:
        _author_translate(prim_spec, light, start, end, base_translate, frame)
    return notes


def _attribute(prim_spec: Sdf.PrimSpec, name: str, type_name: Sdf.ValueTypeName) -> Sdf.AttributeSpec:
    spec = prim_spec.layer.GetAttributeAtPath(prim_spec.path.AppendProperty(name))
    if spec is None:
        spec = Sdf.AttributeSpec(prim_spec, name, type_name, _VARYING, False)
    return spec


def _frames(start: float, end: float) -> list[float]:
    first, last = math.ceil(time_code(start)), math.floor(time_code(end))
    return [k / TIME_CODES_PER_SECOND for k in range(first, last + 1)]


def _frame_count(start: float, end: float) -> int:
    return max(0, math.floor(time_code(end)) - math.ceil(time_code(start)) + 1)


def _too_many(light: Light, what: str, count: int, max_samples: int) -> UsdExportError:
    return UsdExportError(f"light {light.source_id!r}: its {what} over the time span needs {count} time samples, "
                          f"more than {max_samples}, even once a frame; give a shorter --time-span",
                          pointer=light.pointer)


def _author_intensity(prim_spec, light, start, end, on_value, max_samples, notes) -> None:
    if 2 * timing.switch_count(light, start, end) + 1 <= max_samples:
        steps = timing.on_off_steps(light, start, end)
    else:
        frames = _frame_count(start, end)
        if 2 * frames > max_samples:
            raise _too_many(light, "flashing or strobing", 2 * frames, max_samples)
        steps = []
        for t in _frames(start, end) or [start]:
            on = timing.is_on(light, t)
            if not steps or steps[-1][1] != on:
                steps.append((t, on))
        notes.append(f"light {light.source_id!r} switches on and off more often than {max_samples // 2} times "
                     "over the time span: its intensity is sampled once a frame (exact at whole time codes only)")
    if len(steps) == 1 and steps[0][1]:
        return                           # on over the whole span: the steady default says it
    path = _attribute(prim_spec, INTENSITY, _T.Float).path
    layer = prim_spec.layer
    values = (0.0, on_value)
    for k, (t, on) in enumerate(steps):
        if k > 0:
            previous = steps[k - 1][0]
            layer.SetTimeSample(path, time_code(t - min(RAMP, (t - previous) / 2.0)), values[not on])
        layer.SetTimeSample(path, time_code(t), values[on])


def _as_tuple(q) -> Quat:
    if hasattr(q, "GetReal"):
        i = q.GetImaginary()
        return (float(q.GetReal()), float(i[0]), float(i[1]), float(i[2]))
    w, x, y, z = q
    return (float(w), float(x), float(y), float(z))


def orientation_at(light: Light, t: float, base_orient, frame: LocalFrame | None = None) -> Quat:
    """The orientation quaternion (w, x, y, z) of a rotating light at time t: its steady orientation turned about
    the vertical axis (in the group's frame: rotated into ``frame`` when there is one) by the rotation angle."""
    half = 0.5 * timing.rotation_angle(light.rotating_period, t)
    kx, ky, kz = timing.unit(light.lobe.vertical_axis)
    if frame is not None:
        # q_R q_turn(k) q = q_turn(R k) q_R q: the steady orientation is already q_R q.
        kx, ky, kz = timing.unit(frame.rotate((kx, ky, kz)))
    s = math.sin(half)
    return quaternion_product((math.cos(half), kx * s, ky * s, kz * s), _as_tuple(base_orient))


def rotation_sample_times(period: float, start: float, end: float) -> list[float]:
    """start, every 1/SAMPLES_PER_TURN of a turn strictly between, and end."""
    step = period / SAMPLES_PER_TURN
    first = math.floor(start / step) + 1
    last = math.ceil(end / step) - 1
    inner = [k * step for k in range(first, last + 1)]
    return [start] + [t for t in inner if start < t < end] + [end]


def _author_orient(prim_spec, light, start, end, base_orient, max_samples, notes, frame=None) -> None:
    period = light.rotating_period
    count = int(SAMPLES_PER_TURN * (end - start) / period) + 2
    if count <= max_samples:
        times = rotation_sample_times(period, start, end)
    else:
        frames = _frame_count(start, end)
        if frames + 2 > max_samples:
            raise _too_many(light, "rotation", frames + 2, max_samples)
        times = sorted({start, *_frames(start, end), end})
        notes.append(f"light {light.source_id!r} turns more than {max_samples // SAMPLES_PER_TURN} times over the "
                     "time span: its orientation is sampled once a frame (exact at whole time codes only)")
    spec = _attribute(prim_spec, ORIENT, _T.Quatd)
    to_usd = quatf if spec.typeName == _T.Quatf else quatd
    layer = prim_spec.layer
    path = spec.path
    previous = None
    for t in times:
        q = orientation_at(light, t, base_orient, frame)
        # q and -q are one rotation; keeping neighbours on one side keeps every slerp on the short arc it means.
        if previous is not None and sum(a * b for a, b in zip(q, previous)) < 0.0:
            q = (-q[0], -q[1], -q[2], -q[3])
        previous = q
        layer.SetTimeSample(path, time_code(t), to_usd(q))


def translation_at(light: Light, t: float, base_translate: Sequence[float]) -> tuple[float, float, float]:
    """``base_translate`` moved by the light's displacement at t (the sum rounded once per axis)."""
    high, low = timing.displacement(light.moving, t)
    out = []
    for b, h, lo in zip(base_translate, high, low):
        s, e = timing.two_sum(float(b), h)
        out.append(s + (e + lo))
    return (out[0], out[1], out[2])


def translation_in_frame(light: Light, t: float, frame: LocalFrame) -> tuple[float, float, float]:
    """A moving light's translation at t in ``frame``: its position plus the displacement (a double-double), taken
    into the frame exactly and rounded once, as its steady translation is."""
    high, low = timing.displacement(light.moving, t)
    return frame.to_local(light.position, high, low)


def _author_translate(prim_spec, light, start, end, base_translate, frame=None) -> None:
    times = [start]
    if start < light.moving.delay < end:
        times.append(light.moving.delay)
    times.append(end)
    spec = _attribute(prim_spec, TRANSLATE, _T.Double3)
    vec = vec3f if spec.typeName == _T.Float3 else vec3d
    layer = prim_spec.layer
    for t in times:
        value = translation_at(light, t, base_translate) if frame is None else translation_in_frame(light, t, frame)
        layer.SetTimeSample(spec.path, time_code(t), vec(value))
