"""Export lights to one OpenUSD stage, through the Sdf layer API.

Two layouts hold the same lights; through ``Usd.Stage`` every light composes to the same prim type, applied schemas
and attribute values in both.

``compact`` (the default): lights of one kind share a class prim that holds everything but their placement::

    /World                                   Xform (the default prim)
      /<transmittal name>                    Xform, SedrisTransmittalAPI (one group per input transmittal)
        /Lights_0000                         Xform (a chunk: at most 1,000 lights)
          /<Point id>                        def, inherits </_sedris_types/<type>>: placement, sourceId, lobe vectors
          ...
        /Lights_0001 ...
    /_sedris_types                           class (outside /World: no client draws it)
      /Pyramid_Directional_Light_0000        class SphereLight, [ShapingAPI,] SedrisLightAPI: the shared values
      /Light_Rendering_Properties_0000 ...

``flat``: the same hierarchy under ``/World`` without ``/_sedris_types``; every light is a ``def SphereLight`` with
its schemas and every attribute of its own.

What a light authors, and which of it is shared, is :mod:`sedris_light.usd.attributes`; this module only places it:

- Every group is chunked, even a small one, so every light sits at the same depth: ``/World/<group>/<chunk>/<light>``.
  Chunk k holds the lights k*1000 .. k*1000+999 in input order. Names are unique within a group (across its
  chunks), made by :mod:`sedris_light.usd.naming`.
- Stage metadata: ``upAxis = "Z"``, ``metersPerUnit = 1``, ``defaultPrim = "World"`` and ``customLayerData`` holding
  ``sedris_light = {format, sources, version, srf}``, and ``intensity = "photometric"`` with ``photometricRadius``
  for the photometric mapping (:mod:`sedris_light.usd.photometry`; a relative stage has neither, as before).
- A GEOCENTRIC_3D group carries ``xformOp:translate`` (double3), the origin of :func:`placement.geocentric_origin`;
  its lights' translations are relative to it. A LOCAL_SPACE_RECTANGULAR_3D group has no transform op.
- The ``enu`` frame (:mod:`sedris_light.usd.frames`): a GEOCENTRIC_3D group has no transform op either; its lights'
  translations and orientations are in the east-north-up frame of one origin for the whole stage (the
  :func:`placement.geocentric_origin` of all its lights, so several inputs keep their relative places), which every
  group records in
  ``sedris:frame`` ("ENU"), ``sedris:frame:origin``, ``sedris:frame:rotation`` and, for people, the origin's
  latitude, longitude and height. A light whose translation does not give its position back exactly also records
  ``sedris:frame:geocentricLocation``. A local input is written as in the default frame, with a note.
- Compact types: lights whose shared part (the prim type, the schemas and every shared value, bit for bit) is equal
  share one type; types are named ``<sedris:class>_<nnnn>``, numbered per class in the order lights first need them,
  so the same input gives the same stage byte for byte. A type's ``customData["sedris_light"]["typeLightCount"]`` is
  the number of lights that inherit it (metadata, not an attribute: a light would inherit an attribute and so differ
  from the flat layout). Samples go on the type with its first light's values; a light authors its own only where
  they differ, so angle samples (the same for a whole type) are written once and observer samples per light.

Why Sdf and not the Usd API: with no stage open on the layer there is no change processing or recomposition per
edit, which makes authoring 100,000 lights several times faster; the tests check that the result is the same as
the Usd API would author. Lights are authored one at a time from the model: the writer keeps no Python objects per
light beyond its name (names must stay unique across a group's chunks).
"""
from __future__ import annotations

import contextlib

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterable, Mapping, Sequence, Union

from pxr import Sdf, Tf, Vt
from pydantic import ValidationError

from .. import atomic
from ..errors import OutputError
from ..lights import Light
from ..model import SRF_PARAMETERS
from ..paths import shown
from . import placement
from .animation import animation_span, author_animation, layer_time_metadata
from .attributes import (AttributeMemo, LightAttributes, Where, author, identical, in_table_order, intensity_of,
                         sample_arrays)
from .errors import UsdExportError, usd_reason
from .frames import (ENU_TOKEN, FRAME, FRAME_HEIGHT, FRAME_LATITUDE, FRAME_LONGITUDE, FRAME_ORIGIN, FRAME_ROTATION,
                     FRAMES, GEOCENTRIC_LOCATION, LocalFrame, enu_frame)
from .naming import LIGHTS_PER_CHUNK, TYPES_ROOT, UniqueNames, chunk_name, type_name
from . import photometry
from .schema import EARTH_FIXED_SRFS, GEOGRAPHIC_SRFS, SRF_PARAMETER_ATTRIBUTES, SRFS, TRANSMITTAL_API
from .values import matrix3d, vec3d

FORMAT = "sedris-light/1"
SUFFIXES = (".usda", ".usdc")
WORLD = "World"
GEOCENTRIC = "GEOCENTRIC_3D"
#: The SRFs placed on the Earth: converted to WGS 84 geocentric (a geographic one) and placed as GEOCENTRIC_3D is.
EARTH_FIXED = frozenset(EARTH_FIXED_SRFS)
#: The layouts :func:`write_stage` writes; the first is the default.
LAYOUTS = ("compact", "flat")


@dataclass(frozen=True, slots=True)
class LightGroup:
    """The lights of one input transmittal: its ``name``, its ``srf`` and its resolved lights in input order, and a
    geographic SRF's parameters (recorded on the group, for import)."""
    name: str
    srf: str
    lights: Sequence[Light]
    srf_parameters: Mapping = field(default_factory=dict)


@dataclass(frozen=True, slots=True)
class LightSamples:
    """Evaluated samples of one light, as plain arrays of equal length (lists, tuples or numpy arrays).

    ``horizontal_angle`` and ``vertical_angle`` in radians (NaN where the evaluation has none, as for an
    omnidirectional light's observer samples); ``colour_source`` each one of ``primary``, ``secondary``, ``blend``,
    ``none``; ``primary_weight`` the primary's weight (a Blend light's samples need it; NaN where nothing is seen).
    """
    horizontal_angle: Sequence[float]
    vertical_angle: Sequence[float]
    intensity: Sequence[float]
    colour_source: Sequence[str]
    primary_weight: Sequence[float] | None = None


#: Samples for :func:`write_stage`: a mapping from (group index, light index) to samples, or a function of
#: (group index, light index, light) that returns the samples of that light or None.
SamplesSource = Union[Mapping[tuple[int, int], LightSamples], Callable[[int, int, Light], "LightSamples | None"]]

#: A progress callback: ``(stage, done, total)`` with stage ``"writing"`` (done = lights authored so far, after each
#: chunk) or ``"saving"`` (0 of 1 before the layer is saved, 1 of 1 after).
Progress = Callable[[str, int, int], None]


@dataclass(frozen=True, slots=True)
class StageSummary:
    """What :func:`write_stage` wrote. ``type_count``: the class prims of a compact stage (0 for flat)."""
    target: Path
    light_count: int
    group_paths: tuple[str, ...]
    ies_files: tuple[Path, ...] = field(default=())
    layout: str = LAYOUTS[0]
    type_count: int = 0
    #: What the writer had to approximate (a behaviour too fast to sample exactly), one line each.
    notes: tuple[str, ...] = ()
    #: The animated span (seconds), or None when the stage is not animated.
    time_span: tuple[float, float] | None = None
    #: The frame asked for (one of :data:`~sedris_light.usd.frames.FRAMES`).
    frame: str = FRAMES[0]
    #: The intensity mapping (one of :data:`~sedris_light.usd.photometry.MAPPINGS`).
    intensity: str = photometry.MAPPINGS[0]


GroupLike = Union[LightGroup, tuple[str, str, Sequence[Light]]]


def write_stage(groups: Iterable[GroupLike], target: str | os.PathLike, *, sources: Sequence[str], version: str,
                samples: SamplesSource | None = None, ies_tolerance: float | None = None,
                ies_folder: str | os.PathLike | None = None,
                scale_intensity_by_candela: bool = False, layout: str = LAYOUTS[0],
                progress: Progress | None = None, force: bool = False,
                time_span: tuple[float, float] | None = None, animation: bool = True,
                frame: str = FRAMES[0], intensity: str = photometry.MAPPINGS[0]) -> StageSummary:
    """Write the lights of ``groups`` (one per input transmittal) to the stage ``target`` (.usda or .usdc).

    ``groups``: :class:`LightGroup` objects or ``(name, srf, lights)`` tuples, all of one SRF.
    ``sources``: the input file names for ``customLayerData``; ``version``: the tool's version string.
    ``samples``: see :data:`SamplesSource`; lights without samples get no ``sedris:samples:*`` attributes.
    ``ies_tolerance``: when given, write one IES profile per distinct lobe (:mod:`sedris_light.usd.ies`) into
    ``ies_folder`` (default ``<target stem>_ies`` beside the target) and reference it from the lights. The
    profiles are written to a temporary folder first and moved into place just before the stage is, so the stage
    never references a missing file, and a failed run leaves no profile behind.
    ``intensity``: ``"photometric"`` (a light point with a candela_value shows that many candela by UsdLux's rule)
    or ``"relative"`` (``inputs:intensity`` the full intensity, radius 0: the first releases' stages); see
    :mod:`sedris_light.usd.photometry`.
    ``scale_intensity_by_candela``: with the relative mapping, ``inputs:intensity`` = full intensity x candela_value
    when candela_value > 0 (the photometric mapping refuses it: it gives the candela already).
    ``layout``: ``"compact"`` (lights of one kind inherit a shared class prim) or ``"flat"`` (every value on every
    light); the module describes both.
    ``progress``: see :data:`Progress`.
    ``force``: replace a read-only target (and read-only profiles), which are refused otherwise.
    ``time_span``: (start, end) seconds of the animation of the lights' time behaviours (default: from 0 to the
    largest delay + period, at most 600 s); ``animation``: False writes no time samples
    (:mod:`sedris_light.usd.animation` says what a client sees).
    ``frame``: ``"geocentric"`` (GEOCENTRIC_3D lights relative to their group's origin, in Earth-centred axes) or
    ``"enu"`` (in the east-north-up frame of that origin; a local input is written as it is, with a note).

    The write is atomic: the stage goes to a temporary file beside ``target``, renamed into place at the end. Raises
    :class:`~sedris_light.errors.OutputError` for a bad target (other suffix, a folder, a missing folder) and
    :class:`UsdExportError` for lights that cannot form one stage (mixed or unknown SRFs, malformed samples).
    """
    target_path = check_options(target, layout=layout, frame=frame, intensity=intensity,
                                scale_intensity_by_candela=scale_intensity_by_candela, force=force)
    suffix = target_path.suffix.lower()
    group_list = [_as_group(g) for g in groups]
    srf = _common_srf(group_list)

    with contextlib.ExitStack() as staged:
        ies_files: tuple[Path, ...] = ()
        ies_assets: dict[tuple[int, int], str] = {}
        commit_profiles = None
        if ies_tolerance is not None:
            from .ies import staged_ies_profiles
            folder = Path(ies_folder) if ies_folder is not None else target_path.parent / f"{target_path.stem}_ies"
            profiles, commit_profiles = staged.enter_context(
                staged_ies_profiles(group_list, ies_tolerance, folder, force=force))
            ies_files = tuple(profiles.files)
            relative: dict[Path, str] = {}  # one relative path per profile file, not one per light
            for key, path in profiles.by_light.items():
                asset = relative.get(path)
                if asset is None:
                    asset = relative[path] = _relative_asset(path, target_path.parent)
                ies_assets[key] = asset

        layer = Sdf.Layer.CreateAnonymous(suffix)
        written = author_layer(layer, group_list, srf=srf, sources=sources, version=version,
                               samples=_samples_lookup(samples), ies_assets=ies_assets,
                               scale_intensity_by_candela=scale_intensity_by_candela, layout=layout,
                               progress=progress, time_span=time_span, animation=animation, frame=frame,
                               intensity=intensity)
        if progress is not None:
            progress("saving", 0, 1)
        atomic.write_with(target_path, lambda tmp: _export(layer, tmp, target_path), force=force,
                          before_replace=commit_profiles)
        if progress is not None:
            progress("saving", 1, 1)
    return StageSummary(target=target_path, light_count=sum(len(g.lights) for g in group_list),
                        group_paths=tuple(written.group_paths), ies_files=ies_files, layout=layout,
                        type_count=written.type_count, notes=tuple(written.notes), time_span=written.time_span,
                        frame=frame, intensity=intensity)


def check_options(target, *, layout: str, frame: str, intensity: str, scale_intensity_by_candela: bool,
                  force: bool) -> Path:
    """The options every stage writer shares, checked before anything is read or written; the target as a Path."""
    if layout not in LAYOUTS:
        raise ValueError(f"unknown layout {layout!r}; expected one of {', '.join(LAYOUTS)}")
    if frame not in FRAMES:
        raise ValueError(f"unknown frame {frame!r}; expected one of {', '.join(FRAMES)}")
    _check_intensity(intensity, scale_intensity_by_candela)
    target_path = Path(target)
    if target_path.suffix.lower() not in SUFFIXES:
        raise OutputError(f"cannot write {shown(target_path)}: a stage's name must end in .usda or .usdc",
                          path=shown(target_path))
    atomic.check_target(target_path, force=force)
    return target_path


def _check_intensity(intensity: str, scale_intensity_by_candela: bool) -> None:
    if intensity not in photometry.MAPPINGS:
        raise ValueError(f"unknown intensity mapping {intensity!r}; expected one of {', '.join(photometry.MAPPINGS)}")
    if scale_intensity_by_candela and intensity != photometry.RELATIVE:
        raise ValueError("scaling the intensity by candela_value belongs to the relative mapping; the photometric "
                         "mapping gives every light its candela already")


@dataclass(frozen=True, slots=True)
class AuthoredLayer:
    """What :func:`author_layer` authored: the groups' prim paths, the number of compact types, the animation's
    notes and span."""
    group_paths: list[str]
    type_count: int
    notes: list[str] = field(default_factory=list)
    time_span: tuple[float, float] | None = None


def author_layer(layer: Sdf.Layer, groups: Sequence[LightGroup], *, srf: str | None, sources: Sequence[str],
                 version: str, samples: Callable[[int, int, Light], LightSamples | None] | None = None,
                 ies_assets: Mapping[tuple[int, int], str] | None = None,
                 scale_intensity_by_candela: bool = False, layout: str = LAYOUTS[0],
                 progress: Progress | None = None, time_span: tuple[float, float] | None = None,
                 animation: bool = True, frame: str = FRAMES[0],
                 intensity: str = photometry.MAPPINGS[0]) -> AuthoredLayer:
    """Author the whole stage into ``layer`` (which must be empty and have no stage open on it).

    ``ies_assets`` maps (group index, light index) to the asset path of the light's IES profile.
    """
    _check_intensity(intensity, scale_intensity_by_candela)
    photometric = intensity == photometry.PHOTOMETRIC
    enu = frame == "enu"
    layer.defaultPrim = WORLD
    # upAxis and metersPerUnit are pseudo-root metadata fields, authored as UsdGeom.SetStageUpAxis would.
    layer.pseudoRoot.SetInfo("upAxis", "Z")
    layer.pseudoRoot.SetInfo("metersPerUnit", 1.0)
    # A file name need not be UTF-8 and USD strings must be: such a name is kept as messages show it (\xNN).
    layer_data = {"format": FORMAT, "sources": Vt.StringArray([shown(s) for s in sources]), "version": str(version)}
    if srf is not None:
        layer_data["srf"] = srf
    if enu and srf in EARTH_FIXED:
        layer_data["frame"] = ENU_TOKEN
    if photometric:
        layer_data.update(photometry.layer_data())
    layer.customLayerData = {"sedris_light": layer_data}

    span = animation_span((light for g in groups for light in g.lights), time_span) if animation else None
    if span is not None:
        layer_time_metadata(layer, span)
    notes: list[str] = []
    if enu and srf is not None and srf not in EARTH_FIXED:
        notes.append(f"the input is {srf}, a local frame already: its lights are written in it as they are (the "
                     "enu frame places GEOCENTRIC_3D lights)")
    world = Sdf.PrimSpec(layer, WORLD, Sdf.SpecifierDef, "Xform")
    placer = _CompactLayout(layer) if layout == "compact" else _FlatLayout()
    counter = _Counter(sum(len(g.lights) for g in groups), progress)
    group_names = UniqueNames()
    paths = []
    # One frame for the whole stage, at the centre of all its lights: sites from several inputs keep their places
    # relative to each other (a frame per group would put every site at the stage's origin).
    stage_frame = None
    if enu and srf in EARTH_FIXED:
        stage_frame = enu_frame(placement.geocentric_origin(light.position for g in groups for light in g.lights))
    for group_index, group in enumerate(groups):
        local = stage_frame if group.srf in EARTH_FIXED else None
        # In the ENU frame the lights are placed by the frame alone; the group's own origin is not needed.
        origin = local.origin if local is not None else group_origin(group)
        group_spec = _author_group(world, group_names.claim(group.name), group, origin, local)
        paths.append(str(group_spec.path))
        _author_lights(group_spec, group_index, group, origin, samples, ies_assets or {},
                       scale_intensity_by_candela, placer, counter, span, notes, local, photometric)
    placer.finish()
    if photometric:
        # One line for the stage, however many lights: a database may hold 100,000 of them without a candela_value.
        without = sum(1 for g in groups for light in g.lights
                      if light.source is None and not photometry.has_photometric_value(light))
        if without:
            notes.append(f"{without} light {'point' if without == 1 else 'points'} without a candela_value (0) "
                         f"{'keeps' if without == 1 else 'keep'} the relative intensity (inputs:intensity the full "
                         "intensity, radius 0): there is no candela to show")
    return AuthoredLayer(paths, placer.type_count, notes, span)


# -- groups --------------------------------------------------------------------------------------------------------

_T = Sdf.ValueTypeNames
_VARYING = Sdf.VariabilityVarying
_UNIFORM = Sdf.VariabilityUniform
_TRANSLATE = "xformOp:translate"
_TRANSLATE_ONLY = Vt.TokenArray([_TRANSLATE])
#: A geographic light's coordinates as read (SPEC 5).
LOCATION = "sedris:location"


def _author_group(world: Sdf.PrimSpec, name: str, group: LightGroup, origin: tuple[float, float, float],
                  local: LocalFrame | None = None) -> Sdf.PrimSpec:
    spec = Sdf.PrimSpec(world, name, Sdf.SpecifierDef, "Xform")
    spec.SetInfo("apiSchemas", Sdf.TokenListOp.Create(prependedItems=[TRANSMITTAL_API]))
    Sdf.AttributeSpec(spec, "sedris:transmittal:name", _T.String, _VARYING, True).default = group.name
    Sdf.AttributeSpec(spec, "sedris:transmittal:srf", _T.Token, _VARYING, True).default = group.srf
    if local is not None:
        # No transform: the site is the stage's origin. The frame is recorded exactly, for import.
        latitude, longitude, height = local.site()
        for attribute, value_type, value in (
                (FRAME, _T.Token, ENU_TOKEN),
                (FRAME_ORIGIN, _T.Double3, vec3d(local.origin)),
                (FRAME_ROTATION, _T.Matrix3d, matrix3d(local.rotation)),
                (FRAME_LATITUDE, _T.Double, latitude), (FRAME_LONGITUDE, _T.Double, longitude),
                (FRAME_HEIGHT, _T.Double, height)):
            Sdf.AttributeSpec(spec, attribute, value_type, _VARYING, True).default = value
    elif group.srf in EARTH_FIXED:
        Sdf.AttributeSpec(spec, _TRANSLATE, _T.Double3, _VARYING, False).default = origin
        Sdf.AttributeSpec(spec, "xformOpOrder", _T.TokenArray, _UNIFORM, False).default = _TRANSLATE_ONLY
    if group.srf in GEOGRAPHIC_SRFS:
        # The SRF and its parameters, for import to write the transmittal back in them (SPEC 5).
        Sdf.AttributeSpec(spec, "sedris:srf", _T.Token, _VARYING, True).default = group.srf
        for parameter, attribute, kind in SRF_PARAMETER_ATTRIBUTES:
            if parameter in group.srf_parameters:
                value = group.srf_parameters[parameter]
                Sdf.AttributeSpec(spec, attribute, getattr(_T, kind.capitalize()), _VARYING, True).default = \
                    int(value) if kind == "int" else float(value) if kind == "double" else str(value)
    return spec


def group_origin(group: LightGroup) -> tuple[float, float, float]:
    """The translation a group's prim carries: the geocentric origin, or 0 for a local SRF."""
    if group.srf in EARTH_FIXED:
        return placement.geocentric_origin(light.position for light in group.lights)
    return (0.0, 0.0, 0.0)


# -- lights --------------------------------------------------------------------------------------------------------

class _Counter:
    """Counts authored lights for the progress callback, which hears of every chunk."""

    def __init__(self, total: int, progress: Progress | None):
        self.total, self.done, self._progress = total, 0, progress
        if progress is not None:
            progress("writing", 0, total)

    def add(self, count: int) -> None:
        self.done += count
        if self._progress is not None:
            self._progress("writing", self.done, self.total)


def _author_lights(group_spec: Sdf.PrimSpec, group_index: int, group: LightGroup,
                   origin: tuple[float, float, float],
                   samples: Callable[[int, int, Light], LightSamples | None] | None,
                   ies_assets: Mapping[tuple[int, int], str], scale_intensity_by_candela: bool,
                   placer: "_FlatLayout | _CompactLayout", counter: _Counter,
                   span: tuple[float, float] | None = None, notes: list[str] | None = None,
                   local: LocalFrame | None = None, photometric: bool = False) -> None:
    lights = group.lights
    names = UniqueNames()
    chunk_count = -(-len(lights) // LIGHTS_PER_CHUNK)
    # the usual case: one for every light
    plain = Where(origin, None, None, scale_intensity_by_candela, local, photometric)
    memo = AttributeMemo()
    place = placer.light
    for chunk_index in range(chunk_count):
        chunk = Sdf.PrimSpec(group_spec, chunk_name(chunk_index, chunk_count), Sdf.SpecifierDef, "Xform")
        start = chunk_index * LIGHTS_PER_CHUNK
        stop = min(start + LIGHTS_PER_CHUNK, len(lights))
        for light_index in range(start, stop):
            light = lights[light_index]
            where = plain
            asset = ies_assets.get((group_index, light_index)) if ies_assets else None
            light_samples = samples(group_index, light_index, light) if samples is not None else None
            if asset is not None or light_samples is not None:
                where = Where(origin, asset,
                              sample_arrays(light_samples, light) if light_samples is not None else None,
                              scale_intensity_by_candela, local, photometric)
            attributes = memo.attributes(light, where)
            path = place(chunk, names.claim(light.source_id), light, attributes)
            if local is not None:
                _keep_exact_location(group_spec.layer, path, light, local, attributes)
            if span is not None and light.has_time_behaviour:
                # Time samples go on the light's own prim, whichever layout (a compact class holds defaults only).
                own = dict((a.name, v) for a, v in attributes.own)
                notes += author_animation(group_spec.layer.GetPrimAtPath(path), light, span,
                                          _authored_intensity(light, where), own["xformOp:translate"],
                                          own["xformOp:orient"], frame=local)
        counter.add(stop - start)


def _keep_exact_location(layer: Sdf.Layer, path: Sdf.Path, light: Light, local: LocalFrame,
                         attributes: LightAttributes) -> None:
    """Record the light's geocentric position on its prim when its translation does not give it back exactly (the
    check is the reader's own function). Authored on the light itself in both layouts: it is a light's own value,
    and rare, so it must not make a compact type of its own."""
    translate = next(value for attribute, value in attributes.own if attribute.name == _TRANSLATE)
    if not local.restores(light.position, translate):
        spec = Sdf.AttributeSpec(layer.GetPrimAtPath(path), GEOCENTRIC_LOCATION, _T.Double3, _VARYING, True)
        spec.default = vec3d(light.position)


def _authored_intensity(light: Light, where: Where) -> float:
    return intensity_of(light, where)


class _FlatLayout:
    """Every light a ``def`` of its prim type with its schemas and all its values."""
    type_count = 0

    def __init__(self):
        self._schemas: dict[tuple[str, ...], Sdf.TokenListOp] = {}

    def light(self, chunk: Sdf.PrimSpec, name: str, light: Light, attributes: LightAttributes) -> None:
        prim = Sdf.PrimSpec(chunk, name, Sdf.SpecifierDef, attributes.prim_type)
        prim.SetInfo("apiSchemas", _schema_list(self._schemas, attributes.api_schemas))
        author(prim, in_table_order(attributes))
        if light.location_as_read is not None:
            _location_spec(prim).default = vec3d(light.location_as_read)
        return prim.path

    def finish(self) -> None:
        pass


@dataclass(slots=True)
class _Type:
    spec: Sdf.PrimSpec
    typical: tuple                          # the values the class holds for the typical attributes
    template: Sdf.Path                      # a light of this type, in the layout's scratch layer
    own: tuple[Sdf.AttributeSpec, ...]      # its own attributes, in the order of LightAttributes.own
    light_count: int = 0
    #: The template with sedris:location besides (a geographic SRF's light), made when the first such light comes.
    located: "_Type | None" = None
    location: Sdf.AttributeSpec | None = None


class _CompactLayout:
    """Lights that inherit a class prim per distinct shared part, made when the first light of it comes.

    A light is authored by setting its own values on a template light of its type (a ``def`` that inherits the type,
    with the own attributes and nothing else) in a scratch layer, and copying that prim into place with one
    ``Sdf.CopySpec``: the same specs as creating them one by one from Python, in about a fifth less time.
    """

    def __init__(self, layer: Sdf.Layer):
        self._layer = layer
        self._scratch = Sdf.Layer.CreateAnonymous(".usda")
        self._root: Sdf.PrimSpec | None = None
        self._types: dict[bytes, _Type] = {}
        self._numbers: dict[str, int] = {}
        self._schemas: dict[tuple[str, ...], Sdf.TokenListOp] = {}
        self._chunk: Sdf.PrimSpec | None = None
        self._chunk_path = Sdf.Path.emptyPath

    @property
    def type_count(self) -> int:
        return len(self._types)

    def light(self, chunk: Sdf.PrimSpec, name: str, light: Light, attributes: LightAttributes) -> None:
        key = attributes.type_key()
        kind = self._types.get(key)
        if kind is None:
            kind = self._types[key] = self._new_type(light, attributes)
        kind.light_count += 1
        template = kind
        if light.location_as_read is not None:
            # A light's own value (it never splits a type), copied with the template like the other own values.
            if kind.located is None:
                kind.located = self._located(kind, attributes)
            template = kind.located
            template.location.default = vec3d(light.location_as_read)
        for spec, (attribute, value) in zip(template.own, attributes.own):
            convert = attribute.to_usd
            spec.default = value if convert is None else convert(value)
        if chunk is not self._chunk:
            self._chunk, self._chunk_path = chunk, chunk.path
        path = self._chunk_path.AppendChild(name)
        Sdf.CopySpec(self._scratch, template.template, self._layer, path)
        if attributes.typical:
            differing = tuple(item for item, held in zip(attributes.typical, kind.typical)
                              if not identical(item[1], held))
            if differing:
                author(self._layer.GetPrimAtPath(path), differing)
        return path

    def _new_type(self, light: Light, attributes: LightAttributes) -> _Type:
        if self._root is None:
            self._root = Sdf.PrimSpec(self._layer, TYPES_ROOT, Sdf.SpecifierClass)
        base = light.directional_class
        number = self._numbers.get(base, 0)
        self._numbers[base] = number + 1
        spec = Sdf.PrimSpec(self._root, type_name(base, number), Sdf.SpecifierClass, attributes.prim_type)
        spec.SetInfo("apiSchemas", _schema_list(self._schemas, attributes.api_schemas))
        author(spec, attributes.shared)
        author(spec, attributes.typical)
        return self._template(f"T{len(self._types)}", spec, tuple(value for _, value in attributes.typical),
                              attributes)

    def _located(self, kind: _Type, attributes: LightAttributes) -> _Type:
        located = self._template(f"{kind.template.name}_located", kind.spec, kind.typical, attributes)
        located.location = _location_spec(self._scratch.GetPrimAtPath(located.template))
        return located

    def _template(self, name: str, spec: Sdf.PrimSpec, typical: tuple, attributes: LightAttributes) -> _Type:
        """A light of class ``spec`` in the scratch layer: a ``def`` that inherits it, with the own attributes."""
        template = Sdf.PrimSpec(self._scratch, name, Sdf.SpecifierDef)
        template.SetInfo("inheritPaths", Sdf.PathListOp.Create(prependedItems=[spec.path]))
        own = tuple(Sdf.AttributeSpec(template, a.name, a.type_name, a.variability, a.custom)
                    for a, _ in attributes.own)
        return _Type(spec, typical, template.path, own)

    def finish(self) -> None:
        for kind in self._types.values():
            kind.spec.SetInfo("customData", {"sedris_light": {"typeLightCount": kind.light_count}})


def _location_spec(prim: Sdf.PrimSpec) -> Sdf.AttributeSpec:
    return Sdf.AttributeSpec(prim, LOCATION, _T.Double3, _VARYING, True)


def _schema_list(cache: dict[tuple[str, ...], Sdf.TokenListOp], schemas: tuple[str, ...]) -> Sdf.TokenListOp:
    listop = cache.get(schemas)
    if listop is None:
        listop = cache[schemas] = Sdf.TokenListOp.Create(prependedItems=list(schemas))
    return listop


# -- helpers -------------------------------------------------------------------------------------------------------

def _as_group(group: GroupLike) -> LightGroup:
    if isinstance(group, LightGroup):
        return group
    try:
        name, srf, lights = group
    except (TypeError, ValueError):
        raise TypeError("a group is a LightGroup or a (name, srf, lights) tuple") from None
    return LightGroup(str(name), str(srf), lights)


def _common_srf(groups: Sequence[LightGroup]) -> str | None:
    """The stage's SRF: its groups' one SRF, or GEOCENTRIC_3D for Earth-fixed groups of several (all placed in WGS 84
    geocentric terms); a local group never shares a stage with an Earth-fixed one."""
    srfs = []
    for group in groups:
        if group.srf not in SRFS:
            raise UsdExportError(f"transmittal {group.name!r}: unknown SRF {group.srf!r}; "
                                 f"expected one of {', '.join(SRFS)}")
        if group.srf not in srfs:
            srfs.append(group.srf)
        _check_parameters(group)
    if len(srfs) > 1 and not EARTH_FIXED.issuperset(srfs):
        names = {srf: next(g.name for g in groups if g.srf == srf) for srf in srfs}
        raise UsdExportError("a local transmittal never shares a stage with Earth-fixed ones: " +
                             ", ".join(f"{names[s]!r} is {s}" for s in srfs) +
                             "; convert them to separate stages")
    if len(srfs) > 1:
        return GEOCENTRIC
    return srfs[0] if srfs else None


def _check_parameters(group: LightGroup) -> None:
    """A group's SRF parameters as its SRF needs them (its lights were placed with them; import writes them back)."""
    model = SRF_PARAMETERS[group.srf]
    try:
        model.model_validate(dict(group.srf_parameters))
    except ValidationError as exc:
        problems = "; ".join(f"{'.'.join(map(str, e['loc'])) or 'srf_parameters'}: {e['msg']}"
                             for e in exc.errors(include_url=False))
        raise UsdExportError(f"transmittal {group.name!r}: {group.srf} parameters: {problems}") from None


def _samples_lookup(samples: SamplesSource | None) -> Callable[[int, int, Light], LightSamples | None] | None:
    if samples is None:
        return None
    if callable(samples):
        return samples
    return lambda group_index, light_index, light: samples.get((group_index, light_index))


def _relative_asset(path: Path, stage_folder: Path) -> str:
    relative = os.path.relpath(Path(path).resolve(), Path(stage_folder).resolve())
    relative = relative.replace(os.sep, "/")
    return relative if relative.startswith("../") else "./" + relative


def _export(layer: Sdf.Layer, tmp: Path, target: Path) -> None:
    # tmp keeps the target's suffix, so Export picks the same file format (.usda text or .usdc crate).
    try:
        ok = layer.Export(str(tmp))
    except Tf.ErrorException as exc:
        reason = usd_reason(exc, "the USD library could not save the layer")
        raise OutputError(f"cannot write {target}: {reason}", path=str(target)) from None
    if not ok:
        raise OutputError(f"cannot write {target}: the USD library could not save the layer", path=str(target))
