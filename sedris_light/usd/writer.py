"""Export lights to one OpenUSD stage (SPEC 5), through the Sdf layer API.

Stage layout (``/World`` is the default prim; every prim is a ``def``)::

    /World                                   Xform
      /<transmittal name>                    Xform, SedrisTransmittalAPI (one group per input transmittal)
        /Lights_0000                         Xform (a chunk: at most 1,000 lights)
          /<Point id>                        SphereLight, [ShapingAPI,] SedrisLightAPI
          ...
        /Lights_0001 ...

- Every group is chunked, even a small one, so every light sits at the same depth: ``/World/<group>/<chunk>/<light>``.
  Chunk k holds the lights k*1000 .. k*1000+999 in input order. Names are unique within a group (across its
  chunks), made by :mod:`sedris_light.usd.naming`.
- Stage metadata: ``upAxis = "Z"``, ``metersPerUnit = 1``, ``defaultPrim = "World"`` and ``customLayerData`` holding
  ``sedris_light = {format, sources, version, srf}``.
- A GEOCENTRIC_3D group carries ``xformOp:translate`` (double3), the origin of :func:`placement.geocentric_origin`;
  its lights' translations are relative to it. A LOCAL_SPACE_RECTANGULAR_3D group has no transform op.
- A light: ``inputs:radius = 0``, ``treatAsPoint = 1``, ``inputs:color`` = the primary RGB, ``inputs:intensity`` =
  the primary full intensity (times ``candela_value`` when ``scale_intensity_by_candela`` and it is positive),
  ``xformOp:translate`` (double3) and ``xformOp:orient`` (quatd, identity for an omnidirectional light) in that
  order, so local -Z is the light direction f and local +Y the vertical axis u. A directional light also has
  ShapingAPI's ``inputs:shaping:cone:angle`` and ``:softness`` (see :mod:`placement`) and, with IES, ``:ies:file``.
- ``sedris:*`` attributes (:mod:`sedris_light.usd.schema`), authored explicitly on every light: class, sourceId,
  primary colour and full intensity, the six ``lrp`` fields; for a directional light also the four ``lobe`` and
  three ``pyramid`` fields (an omnidirectional light has no Pyramid_Directional_Light, so it has none); the two
  ``secondary`` fields when the light has a secondary colour; the four ``samples`` arrays when samples are given.

Why Sdf and not the Usd API: with no stage open on the layer there is no change processing or recomposition per
edit, which makes authoring 100,000 lights several times faster; the tests check that the result is the same as
the Usd API would author.
"""
from __future__ import annotations

import contextlib

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterable, Mapping, Sequence, Union

from pxr import Gf, Sdf, Tf, Vt

from .. import atomic
from ..errors import OutputError
from ..lights import Light
from . import placement
from .errors import UsdExportError, usd_reason
from .naming import LIGHTS_PER_CHUNK, UniqueNames, chunk_name
from .schema import COLOUR_SOURCES, LIGHT_API, SRFS, TRANSMITTAL_API

FORMAT = "sedris-light/1"
SUFFIXES = (".usda", ".usdc")
WORLD = "World"
GEOCENTRIC = "GEOCENTRIC_3D"


@dataclass(frozen=True, slots=True)
class LightGroup:
    """The lights of one input transmittal: its ``name``, its ``srf`` and its resolved lights in input order."""
    name: str
    srf: str
    lights: Sequence[Light]


@dataclass(frozen=True, slots=True)
class LightSamples:
    """Evaluated samples of one light, as plain arrays of equal length (lists, tuples or numpy arrays).

    ``horizontal_angle`` and ``vertical_angle`` in radians (NaN where the evaluation has none, as for an
    omnidirectional light's observer samples); ``colour_source`` each one of ``primary``, ``secondary``, ``none``.
    """
    horizontal_angle: Sequence[float]
    vertical_angle: Sequence[float]
    intensity: Sequence[float]
    colour_source: Sequence[str]


#: Samples for :func:`write_stage`: a mapping from (group index, light index) to samples, or a function of
#: (group index, light index, light) that returns the samples of that light or None.
SamplesSource = Union[Mapping[tuple[int, int], LightSamples], Callable[[int, int, Light], "LightSamples | None"]]


@dataclass(frozen=True, slots=True)
class StageSummary:
    """What :func:`write_stage` wrote."""
    target: Path
    light_count: int
    group_paths: tuple[str, ...]
    ies_files: tuple[Path, ...] = field(default=())


GroupLike = Union[LightGroup, tuple[str, str, Sequence[Light]]]


def write_stage(groups: Iterable[GroupLike], target: str | os.PathLike, *, sources: Sequence[str], version: str,
                samples: SamplesSource | None = None, ies_tolerance: float | None = None,
                ies_folder: str | os.PathLike | None = None,
                scale_intensity_by_candela: bool = False, force: bool = False) -> StageSummary:
    """Write the lights of ``groups`` (one per input transmittal) to the stage ``target`` (.usda or .usdc).

    ``groups``: :class:`LightGroup` objects or ``(name, srf, lights)`` tuples, all of one SRF.
    ``sources``: the input file names for ``customLayerData``; ``version``: the tool's version string.
    ``samples``: see :data:`SamplesSource`; lights without samples get no ``sedris:samples:*`` attributes.
    ``ies_tolerance``: when given, write one IES profile per distinct lobe (:mod:`sedris_light.usd.ies`) into
    ``ies_folder`` (default ``<target stem>_ies`` beside the target) and reference it from the lights. The
    profiles are written to a temporary folder first and moved into place just before the stage is, so the stage
    never references a missing file, and a failed run leaves no profile behind.
    ``scale_intensity_by_candela``: ``inputs:intensity`` = full intensity x candela_value when candela_value > 0.
    ``force``: replace a read-only target (and read-only profiles), which are refused otherwise.

    The write is atomic: the stage goes to a temporary file beside ``target``, renamed into place at the end. Raises
    :class:`~sedris_light.errors.OutputError` for a bad target (other suffix, a folder, a missing folder) and
    :class:`UsdExportError` for lights that cannot form one stage (mixed or unknown SRFs, malformed samples).
    """
    target_path = Path(target)
    suffix = target_path.suffix.lower()
    if suffix not in SUFFIXES:
        raise OutputError(f"cannot write {target_path}: a stage's name must end in .usda or .usdc",
                          path=str(target_path))
    atomic.check_target(target_path, force=force)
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
            ies_assets = {key: _relative_asset(path, target_path.parent) for key, path in profiles.by_light.items()}

        layer = Sdf.Layer.CreateAnonymous(suffix)
        group_paths = author_layer(layer, group_list, srf=srf, sources=sources, version=version,
                                   samples=_samples_lookup(samples), ies_assets=ies_assets,
                                   scale_intensity_by_candela=scale_intensity_by_candela)
        atomic.write_with(target_path, lambda tmp: _export(layer, tmp, target_path), force=force,
                          before_replace=commit_profiles)
    return StageSummary(target=target_path, light_count=sum(len(g.lights) for g in group_list),
                        group_paths=tuple(group_paths), ies_files=ies_files)


def author_layer(layer: Sdf.Layer, groups: Sequence[LightGroup], *, srf: str | None, sources: Sequence[str],
                 version: str, samples: Callable[[int, int, Light], LightSamples | None] | None = None,
                 ies_assets: Mapping[tuple[int, int], str] | None = None,
                 scale_intensity_by_candela: bool = False) -> list[str]:
    """Author the whole stage into ``layer`` (which must be empty and have no stage open on it).

    ``ies_assets`` maps (group index, light index) to the asset path of the light's IES profile.
    Returns the groups' prim paths.
    """
    layer.defaultPrim = WORLD
    # upAxis and metersPerUnit are pseudo-root metadata fields, authored as UsdGeom.SetStageUpAxis would.
    layer.pseudoRoot.SetInfo("upAxis", "Z")
    layer.pseudoRoot.SetInfo("metersPerUnit", 1.0)
    layer_data = {"format": FORMAT, "sources": Vt.StringArray([str(s) for s in sources]), "version": str(version)}
    if srf is not None:
        layer_data["srf"] = srf
    layer.customLayerData = {"sedris_light": layer_data}

    world = Sdf.PrimSpec(layer, WORLD, Sdf.SpecifierDef, "Xform")
    group_names = UniqueNames()
    paths = []
    for group_index, group in enumerate(groups):
        origin = group_origin(group)
        group_spec = _author_group(world, group_names.claim(group.name), group, origin)
        paths.append(str(group_spec.path))
        _author_lights(group_spec, group_index, group, origin, samples, ies_assets or {},
                       scale_intensity_by_candela)
    return paths


# -- groups --------------------------------------------------------------------------------------------------------

_T = Sdf.ValueTypeNames
_VARYING = Sdf.VariabilityVarying
_UNIFORM = Sdf.VariabilityUniform
_TRANSLATE = "xformOp:translate"
_ORIENT = "xformOp:orient"
_TRANSLATE_ONLY = Vt.TokenArray([_TRANSLATE])
_TRANSLATE_ORIENT = Vt.TokenArray([_TRANSLATE, _ORIENT])


def _author_group(world: Sdf.PrimSpec, name: str, group: LightGroup,
                  origin: tuple[float, float, float]) -> Sdf.PrimSpec:
    spec = Sdf.PrimSpec(world, name, Sdf.SpecifierDef, "Xform")
    spec.SetInfo("apiSchemas", Sdf.TokenListOp.Create(prependedItems=[TRANSMITTAL_API]))
    Sdf.AttributeSpec(spec, "sedris:transmittal:name", _T.String, _VARYING, True).default = group.name
    Sdf.AttributeSpec(spec, "sedris:transmittal:srf", _T.Token, _VARYING, True).default = group.srf
    if group.srf == GEOCENTRIC:
        Sdf.AttributeSpec(spec, _TRANSLATE, _T.Double3, _VARYING, False).default = origin
        Sdf.AttributeSpec(spec, "xformOpOrder", _T.TokenArray, _UNIFORM, False).default = _TRANSLATE_ONLY
    return spec


def group_origin(group: LightGroup) -> tuple[float, float, float]:
    """The translation a group's prim carries: the geocentric origin, or 0 for a local SRF."""
    if group.srf == GEOCENTRIC:
        return placement.geocentric_origin(light.position for light in group.lights)
    return (0.0, 0.0, 0.0)


# -- lights --------------------------------------------------------------------------------------------------------

_DIRECTIONAL_SCHEMAS = Sdf.TokenListOp.Create(prependedItems=["ShapingAPI", LIGHT_API])
_OMNI_SCHEMAS = Sdf.TokenListOp.Create(prependedItems=[LIGHT_API])


def _author_lights(group_spec: Sdf.PrimSpec, group_index: int, group: LightGroup,
                   origin: tuple[float, float, float],
                   samples: Callable[[int, int, Light], LightSamples | None] | None,
                   ies_assets: Mapping[tuple[int, int], str], scale_intensity_by_candela: bool) -> None:
    lights = group.lights
    ox, oy, oz = origin
    names = UniqueNames()
    chunk_count = -(-len(lights) // LIGHTS_PER_CHUNK)

    # Locals: this loop runs once per light and its cost is mostly Python overhead around the Sdf calls.
    AttributeSpec = Sdf.AttributeSpec
    PrimSpec = Sdf.PrimSpec
    Def = Sdf.SpecifierDef
    T_Float, T_Bool, T_Color3f, T_Double3, T_Quatd, T_TokenArray = \
        _T.Float, _T.Bool, _T.Color3f, _T.Double3, _T.Quatd, _T.TokenArray
    T_Token, T_String, T_Double, T_Vector3d, T_Color3d, T_Asset = \
        _T.Token, _T.String, _T.Double, _T.Vector3d, _T.Color3d, _T.Asset
    VARYING, UNIFORM = _VARYING, _UNIFORM
    cone_angle = placement.cone_angle_degrees
    softness_of = placement.cone_softness
    orientation = placement.orientation_quaternion
    identity = placement.IDENTITY_QUATERNION
    order = _TRANSLATE_ORIENT
    Quatd = Gf.Quatd

    for chunk_index in range(chunk_count):
        chunk = PrimSpec(group_spec, chunk_name(chunk_index, chunk_count), Def, "Xform")
        start = chunk_index * LIGHTS_PER_CHUNK
        for light_index in range(start, min(start + LIGHTS_PER_CHUNK, len(lights))):
            light = lights[light_index]
            lobe = light.lobe
            primary = light.primary
            prim = PrimSpec(chunk, names.claim(light.source_id), Def, "SphereLight")
            prim.SetInfo("apiSchemas", _DIRECTIONAL_SCHEMAS if lobe is not None else _OMNI_SCHEMAS)

            intensity = primary.full_intensity
            if scale_intensity_by_candela and light.candela_value > 0.0:
                intensity *= light.candela_value
            AttributeSpec(prim, "inputs:color", T_Color3f, VARYING, False).default = primary.rgb
            AttributeSpec(prim, "inputs:intensity", T_Float, VARYING, False).default = intensity
            AttributeSpec(prim, "inputs:radius", T_Float, VARYING, False).default = 0.0
            AttributeSpec(prim, "treatAsPoint", T_Bool, VARYING, False).default = True
            x, y, z = light.position
            AttributeSpec(prim, _TRANSLATE, T_Double3, VARYING, False).default = (x - ox, y - oy, z - oz)
            if lobe is not None:
                quat = orientation(lobe.light_direction, lobe.vertical_axis)
            else:
                quat = identity
            AttributeSpec(prim, _ORIENT, T_Quatd, VARYING, False).default = Quatd(quat[0], quat[1], quat[2], quat[3])
            AttributeSpec(prim, "xformOpOrder", T_TokenArray, UNIFORM, False).default = order

            AttributeSpec(prim, "sedris:class", T_Token, VARYING, True).default = light.directional_class
            AttributeSpec(prim, "sedris:sourceId", T_String, VARYING, True).default = light.source_id
            if lobe is not None:
                AttributeSpec(prim, "inputs:shaping:cone:angle", T_Float, VARYING, False).default = \
                    cone_angle(lobe.horizontal_width, lobe.vertical_width)
                AttributeSpec(prim, "inputs:shaping:cone:softness", T_Float, VARYING, False).default = \
                    softness_of(light.use_full_intensity, light.minimum_colour_intensity, primary.full_intensity)
                asset = ies_assets.get((group_index, light_index))
                if asset is not None:
                    AttributeSpec(prim, "inputs:shaping:ies:file", T_Asset, VARYING, False).default = \
                        Sdf.AssetPath(asset)
                AttributeSpec(prim, "sedris:lobe:horizontalWidth", T_Double, VARYING, True).default = \
                    lobe.horizontal_width
                AttributeSpec(prim, "sedris:lobe:verticalWidth", T_Double, VARYING, True).default = \
                    lobe.vertical_width
                AttributeSpec(prim, "sedris:lobe:lightDirection", T_Vector3d, VARYING, True).default = \
                    lobe.light_direction
                AttributeSpec(prim, "sedris:lobe:verticalAxis", T_Vector3d, VARYING, True).default = \
                    lobe.vertical_axis
                AttributeSpec(prim, "sedris:pyramid:useFullIntensity", T_Bool, VARYING, True).default = \
                    light.use_full_intensity
                AttributeSpec(prim, "sedris:pyramid:minimumColourIntensity", T_Double, VARYING, True).default = \
                    light.minimum_colour_intensity
                AttributeSpec(prim, "sedris:pyramid:invisibleBehind", T_Bool, VARYING, True).default = \
                    light.invisible_behind
            AttributeSpec(prim, "sedris:primary:colour", T_Color3d, VARYING, True).default = primary.rgb
            AttributeSpec(prim, "sedris:primary:fullIntensity", T_Double, VARYING, True).default = \
                primary.full_intensity
            secondary = light.secondary
            if secondary is not None:
                AttributeSpec(prim, "sedris:secondary:colour", T_Color3d, VARYING, True).default = secondary.rgb
                AttributeSpec(prim, "sedris:secondary:fullIntensity", T_Double, VARYING, True).default = \
                    secondary.full_intensity
            AttributeSpec(prim, "sedris:lrp:displayType", T_Token, VARYING, True).default = light.display_type
            AttributeSpec(prim, "sedris:lrp:candelaValue", T_Double, VARYING, True).default = light.candela_value
            AttributeSpec(prim, "sedris:lrp:lightDiameter", T_Double, VARYING, True).default = light.light_diameter
            AttributeSpec(prim, "sedris:lrp:lightExtinguishingRange", T_Double, VARYING, True).default = \
                light.light_extinguishing_range
            AttributeSpec(prim, "sedris:lrp:randomAreaLight", T_Bool, VARYING, True).default = \
                light.random_area_light
            AttributeSpec(prim, "sedris:lrp:activeLightValue", T_Bool, VARYING, True).default = \
                light.active_light_value
            if samples is not None:
                light_samples = samples(group_index, light_index, light)
                if light_samples is not None:
                    _author_samples(prim, light_samples, light)


def _author_samples(prim: Sdf.PrimSpec, samples: LightSamples, light: Light) -> None:
    import numpy as np

    arrays = []
    for label, values in (("horizontal_angle", samples.horizontal_angle), ("vertical_angle", samples.vertical_angle),
                          ("intensity", samples.intensity)):
        try:
            array = np.asarray(values, dtype=np.float64).reshape(-1)
        except (TypeError, ValueError):
            raise UsdExportError(f"light {light.source_id!r}: samples {label} is not an array of numbers",
                                 pointer=light.pointer) from None
        arrays.append(array)
    sources = [str(s) for s in samples.colour_source]
    lengths = {len(a) for a in arrays} | {len(sources)}
    if len(lengths) != 1:
        raise UsdExportError(f"light {light.source_id!r}: sample arrays differ in length ({sorted(lengths)})",
                             pointer=light.pointer)
    unknown = sorted(set(sources) - set(COLOUR_SOURCES))
    if unknown:
        raise UsdExportError(f"light {light.source_id!r}: unknown colour source(s) {unknown}; "
                             f"expected one of {', '.join(COLOUR_SOURCES)}", pointer=light.pointer)
    h, v, intensity = arrays
    Sdf.AttributeSpec(prim, "sedris:samples:horizontalAngle", _T.DoubleArray, _VARYING, True).default = \
        Vt.DoubleArray.FromNumpy(h)
    Sdf.AttributeSpec(prim, "sedris:samples:verticalAngle", _T.DoubleArray, _VARYING, True).default = \
        Vt.DoubleArray.FromNumpy(v)
    Sdf.AttributeSpec(prim, "sedris:samples:intensity", _T.DoubleArray, _VARYING, True).default = \
        Vt.DoubleArray.FromNumpy(intensity)
    Sdf.AttributeSpec(prim, "sedris:samples:colourSource", _T.TokenArray, _VARYING, True).default = \
        Vt.TokenArray(sources)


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
    srfs = []
    for group in groups:
        if group.srf not in SRFS:
            raise UsdExportError(f"transmittal {group.name!r}: unknown SRF {group.srf!r}; "
                                 f"expected one of {', '.join(SRFS)}")
        if group.srf not in srfs:
            srfs.append(group.srf)
    if len(srfs) > 1:
        names = {srf: next(g.name for g in groups if g.srf == srf) for srf in srfs}
        raise UsdExportError("one stage never mixes SRFs: " +
                             ", ".join(f"{names[s]!r} is {s}" for s in srfs) +
                             "; convert them to separate stages")
    return srfs[0] if srfs else None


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
