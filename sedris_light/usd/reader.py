"""Import: the lights of a stage that :func:`~sedris_light.usd.writer.write_stage` wrote, back as a transmittal.

The result is a transmittal in its JSON form (a plain dict); the JSON and XML writers turn it into a file. Only the
``sedris:`` attributes and the translations are read: they hold the exact light, while the UsdLux attributes are an
approximation of it (float32 colour and intensity, a cone for the pyramid).

This module reads in the calling process and trusts USD not to crash or run away on the file: for a file from
anywhere use :func:`sedris_light.usd.sandbox.import_stage`, which runs this reader in a child process under memory
and CPU limits and checks the result like any input.

Values are read composed, through ``Usd.Stage``: a light may author every value itself (the flat layout) or inherit
the values it shares with others from a ``class`` prim (the compact layout); both read the same. Where the lights
are: ``/World/<group>/<chunk>/<light>``, a group being a child of ``/World`` with ``sedris:transmittal:srf`` and a
light a grandchild of its group with ``sedris:class``. Every value is type-checked (a string where a double
belongs, a vector of 2 or 4 components, NaN or infinity, a control character in an id, an unknown class): each is
an :class:`~sedris_light.issues.Issue` whose pointer is the property's path (``/World/g/Lights_0000/L.sedris:class``),
and any of them makes the read fail with :class:`UsdImportError` carrying them all. A stage that refers to other
files (sublayers, references, payloads, value clips) is refused: import reads one self-contained file.

What comes back, per light (one Point, in stage order):

- ``id`` = ``sedris:sourceId`` (the Point's id, or its pointer when it had none: then the pointer becomes the id);
  an id that an earlier light already has gets ``#2``, ``#3``... appended (the first free one, within the id
  length limit);
- ``Location_3D`` = the light's translation, plus its group's origin for GEOCENTRIC_3D (added in binary64; the
  writer picks origins for which this restores every coordinate bit for bit), or taken out of the group's ENU
  frame (:mod:`sedris_light.usd.frame_import`);
- ``Light_Rendering_Properties`` with all six fields; a ``Pyramid_Directional_Light`` (with its ``Lobe_Data`` and
  two ``Reference_Vector``) when ``sedris:class`` says so;
- colours: a full intensity of exactly 1 comes back as an ``Inline_Colour`` (whose full intensity is 1 by
  definition); any other as a ``Colour_Index`` whose ``intensity_level`` is the full intensity, into one generated
  ``Colour_Table_Group`` (id ``sedris_light_palette``, one ``Colour_Table`` holding each distinct RGB once, in order
  of first use) appended after the Points. Colours are Emissive RGB. Either way the light validates and evaluates the
  same as the one exported (RGB and full intensity are what evaluation reads).

A stage of several transmittals comes back as one transmittal (:func:`read_stage`) named after them all, or as one
per group (:func:`read_stage_groups`).
"""
from __future__ import annotations

import json
import math
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterator

from pxr import Gf, Pcp, Sdf, Tf, Usd

from ..issues import Issue, make_issue
from ..model import DIRECTIONAL, MAX_NAME_LENGTH, usd_field_attributes
from .animation import TIME_ATTRIBUTES, behaviours_from_attributes, components_of_behaviours
from .errors import UsdImportError, shorten, usd_reason
from . import frames
from .frame_import import group_frame, light_position
from .schema import ATTRIBUTE_TYPES, GEOGRAPHIC_SRFS, SRF_PARAMETER_ATTRIBUTES, SRFS
from .sources import SOURCE_CLASSES, source_from_attributes
from .writer import FORMAT, WORLD

PALETTE_ID = "sedris_light_palette"
PRIMARY = "Primary_Light_Rendering_Behaviour"
SECONDARY = "Secondary_Light_Rendering_Behaviour"
#: The stage suffixes import reads.
SUFFIXES = (".usda", ".usdc", ".usd")
#: Most lights a stage may hold (``max_lights``): counted before anything is composed or built. A time guard (the
#: reader streams, tile by tile): ten times the 1,000,000 lights the tool is measured at (docs/PERFORMANCE.md).
DEFAULT_MAX_LIGHTS = 10_000_000
#: Most issues kept for one stage; the rest are counted.
MAX_ISSUES = 1000


def read_stage(path: str | os.PathLike, *, max_lights: int = DEFAULT_MAX_LIGHTS) -> dict[str, Any]:
    """The lights of the stage at ``path`` as one transmittal dict (its JSON form).

    With several groups (several input transmittals), their Points are concatenated in order and the name is their
    names joined by ``+``. Raises :class:`UsdImportError` (with every bad value as ``issues``).
    """
    plan = StageReader(path, max_lights=max_lights).merged()
    return plan.tree()


def read_stage_groups(path: str | os.PathLike, *, max_lights: int = DEFAULT_MAX_LIGHTS) -> list[dict[str, Any]]:
    """The lights of the stage at ``path`` as one transmittal dict per group, in stage order."""
    return [plan.tree() for plan in StageReader(path, max_lights=max_lights).per_group()]


# -- checked values --------------------------------------------------------------------------------------------------

_VEC3 = (Gf.Vec3d, Gf.Vec3f, Gf.Vec3h)
_VECTORS = {Gf.Vec2d: 2, Gf.Vec2f: 2, Gf.Vec2h: 2, Gf.Vec2i: 2, Gf.Vec3i: 3, Gf.Vec4d: 4, Gf.Vec4f: 4, Gf.Vec4h: 4,
            Gf.Vec4i: 4, Gf.Quatd: 4, Gf.Quatf: 4, Gf.Quath: 4}
# What an id or name cannot hold: what XML cannot hold and USD cannot store (as the JSON reader refuses them).
_BAD_CHARACTER = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ud800-\udfff\ufffe\uffff]")
_MATRICES = {Gf.Matrix2d: "a 2x2 matrix", Gf.Matrix2f: "a 2x2 matrix of floats", Gf.Matrix3d: "a 3x3 matrix",
             Gf.Matrix3f: "a 3x3 matrix of floats", Gf.Matrix4d: "a 4x4 matrix", Gf.Matrix4f: "a 4x4 matrix of floats"}
_EXPECTED = {"double": "a double", "int": "an int", "bool": "a bool", "token": "a token", "string": "a string",
             "vec3": "a 3-component vector", "matrix3d": "a matrix3d"}


def _describe(value: Any) -> str:
    """What a value read from a stage is, for a message (quoting at most a few dozen characters of it)."""
    kind = type(value)
    if kind is str:
        return f"the text {shorten(json.dumps(value), 40)}"
    if kind is bool:
        return f"the bool {value}"
    if kind is int:
        return f"the integer {shorten(str(value), 40)}"
    if kind is float:
        return f"the number {value!r}"
    if kind in _VEC3:
        return "a 3-component vector"
    if kind in _VECTORS:
        return f"a {_VECTORS[kind]}-component {'quaternion' if kind.__name__.startswith('Quat') else 'vector'}"
    if kind in _MATRICES:
        return _MATRICES[kind]
    if hasattr(value, "__len__") and kind.__module__.startswith("pxr"):
        try:
            return f"an array of {len(value)} values"
        except TypeError:
            pass
    return f"a value of type {shorten(kind.__name__, 40)}"


class _Issues:
    """The issues of one stage: kept up to :data:`MAX_ISSUES`, counted beyond."""

    def __init__(self):
        self.kept: list[Issue] = []
        self.count = 0

    def add(self, code: str, message: str, where: str) -> None:
        self.count += 1
        if len(self.kept) < MAX_ISSUES:
            self.kept.append(make_issue(code, message, where))


class InheritedValues(dict):
    """Composed values that a light takes from weaker specs than its own, shared by the lights that compose the same.

    A default value is the opinion of the strongest spec in the prim's stack that has one (value clips, which would
    change that, are refused). An attribute that the strongest spec does not mention therefore resolves from the
    rest of the stack alone: every light that inherits the same class prims gets the same value. So it is composed
    once per (prim type, rest of the stack) and attribute, and reused: in a compact stage a light then composes only
    its own few attributes (about 5 of some 30 read); a flat stage, whose lights have no weaker specs, still saves
    the lookups of the attributes it lacks. Keys: (type name, *weaker specs); values: {attribute: value}.
    """


_UNREAD = object()


@dataclass(slots=True)
class _Reading:
    """Reads the attributes of one prim, type-checked; every problem goes to ``issues``.

    ``inherited``: where the values from weaker specs are shared (see :class:`InheritedValues`); None composes
    every attribute asked for.
    """
    prim: Usd.Prim
    issues: _Issues
    stage_path: str
    inherited: InheritedValues | None = None
    prim_path: str = ""
    ok: bool = True
    _own_names: frozenset[str] | None = None
    _shared: dict[str, Any] | None = None

    def __post_init__(self):
        if not self.prim_path:  # a tile's light is given the path it has on the composed stage
            self.prim_path = self.prim.GetPath().pathString

    def problem(self, code: str, name: str, message: str) -> None:
        self.ok = False
        self.issues.add(code, message, f"{self.prim_path}.{name}" if name else self.prim_path)

    def raw(self, name: str) -> Any:
        """The composed default value of attribute ``name``, or None when it has none (unauthored or blocked)."""
        if self.inherited is None:
            return self._composed(name)
        if self._own_names is None:
            self._find_own_names()
        if name in self._own_names:
            return self._composed(name)
        value = self._shared.get(name, _UNREAD)
        if value is _UNREAD:
            value = self._shared[name] = self._composed(name)
        return value

    def _find_own_names(self) -> None:
        stack = self.prim.GetPrimStack()
        # With one spec, what the prim authors is all its own, and USD lists it several times faster than the
        # spec's attribute map does (8 against 50 us for a flat light's 30 attributes). Else the strongest spec's
        # property names, as one list (a third of the time of iterating its attribute map; a relationship among
        # them only makes a value read composed, which is always right).
        self._own_names = frozenset(self.prim.GetAuthoredPropertyNames() if len(stack) <= 1
                                    else stack[0].GetInfo("properties"))
        self._shared = self.inherited.setdefault((self.prim.GetTypeName(), *stack[1:]), {})

    def shared(self, key: tuple, names: frozenset[str], compute: Callable[[], Any]) -> Any:
        """``compute()``, which reads only the attributes ``names``, computed once for the lights that compose all
        of them from the same weaker specs (none of ``names`` is the light's own): the same inputs give the same
        result. Only a clean result is kept; a light whose values have a problem computes (and reports) its own.
        The result is shared between lights: callers must not change it."""
        if self.inherited is None:
            return compute()
        if self._own_names is None:
            self._find_own_names()
        if not self._own_names.isdisjoint(names):
            return compute()
        value = self._shared.get(key, _UNREAD)
        if value is _UNREAD:
            ok, self.ok = self.ok, True
            value = compute()
            if self.ok:
                self._shared[key] = value
            self.ok = ok and self.ok
        return value

    def _composed(self, name: str) -> Any:
        attribute = self.prim.GetAttribute(name)
        if not attribute:
            return None
        try:
            return attribute.Get()
        except Tf.ErrorException as exc:
            raise UsdImportError(f"{self.stage_path}: the stage could not be read: the value of "
                                 f"{self.prim_path}.{name} is damaged ({usd_reason(exc)})", path=self.stage_path,
                                 pointer=f"{self.prim_path}.{name}", code="file-unreadable") from None

    def get(self, name: str, kind: str, fallback: Any = None, required: bool = False) -> Any:
        value = self.raw(name)
        if value is None:
            if required:
                self.problem("field-missing", name, f"{name} has no value")
            return fallback
        checked = _CHECKS[kind](value)
        if checked is _WRONG_TYPE:
            self.problem("field-type", name, f"{name} is {_describe(value)}, not {_EXPECTED[kind]}")
            return fallback
        if checked is _NOT_FINITE:
            self.problem("field-range", name, f"{name} is not finite: {_describe_numbers(value)}")
            return fallback
        return checked

    def text(self, name: str, kind: str, fallback: str, what: str) -> str:
        """A string or token that becomes an id or a name: no character XML or USD cannot hold, not too long."""
        value = self.get(name, kind, fallback)
        if value is None:
            return fallback
        match = _BAD_CHARACTER.search(value)
        if match:
            self.problem("character-invalid", name, f"{name} holds U+{ord(match.group()):04X}, a character that "
                         "XML cannot hold and USD cannot store")
        elif len(value) > MAX_NAME_LENGTH:
            self.problem("limit-exceeded", name, f"{name} is {len(value)} characters long, over the limit of "
                         f"{MAX_NAME_LENGTH}")
        elif not value and what == "id":
            self.problem("object-invalid", name, f"{name} is empty; an id must be a non-empty string")
        return value


_WRONG_TYPE = object()
_NOT_FINITE = object()


def _double(value):
    if type(value) is not float:
        return _WRONG_TYPE
    return value if math.isfinite(value) else _NOT_FINITE


def _bool(value):
    return value if type(value) is bool else _WRONG_TYPE


def _int(value):
    return value if type(value) is int else _WRONG_TYPE


def _string(value):
    return value if type(value) is str else _WRONG_TYPE


def _vec3(value):
    if type(value) not in _VEC3:
        return _WRONG_TYPE
    x, y, z = float(value[0]), float(value[1]), float(value[2])
    if not (math.isfinite(x) and math.isfinite(y) and math.isfinite(z)):
        return _NOT_FINITE
    return (x, y, z)


def _matrix3d(value):
    """A Gf.Matrix3d as its three rows."""
    if type(value) is not Gf.Matrix3d:
        return _WRONG_TYPE
    rows = tuple(tuple(float(c) for c in value.GetRow(i)) for i in range(3))
    if not all(math.isfinite(c) for row in rows for c in row):
        return _NOT_FINITE
    return rows


_CHECKS: dict[str, Callable[[Any], Any]] = {"double": _double, "bool": _bool, "token": _string, "string": _string,
                                            "vec3": _vec3, "matrix3d": _matrix3d, "int": _int}


def _describe_numbers(value) -> str:
    if type(value) is float:
        return repr(value)
    if type(value) is Gf.Matrix3d:
        return "(" + ", ".join(_describe_numbers(tuple(value.GetRow(i))) for i in range(3)) + ")"
    return "(" + ", ".join(repr(float(v)) for v in value) + ")"


# -- the stage -----------------------------------------------------------------------------------------------------

#: The directional classes import can build back, with the attributes each one requires beyond a light's own: its
#: fields (from the class description) and its lobe.
_LRP = "Light_Rendering_Properties"
_LOBE_ATTRIBUTES = (("sedris:lobe:horizontalWidth", "double"), ("sedris:lobe:verticalWidth", "double"),
                    ("sedris:lobe:lightDirection", "vec3"), ("sedris:lobe:verticalAxis", "vec3"))
_KIND_OF_USD_TYPE = {"double": "double", "bool": "bool", "token": "token", "string": "string", "vector3d": "vec3",
                     "color3d": "vec3", "double3": "vec3"}


def _directional_classes() -> dict[str, tuple[tuple[str, str], ...]]:
    classes: dict[str, tuple[tuple[str, str], ...]] = {_LRP: ()}
    for cls in DIRECTIONAL:
        fields = tuple((name, _KIND_OF_USD_TYPE[ATTRIBUTE_TYPES[name]])
                       for name, owner, _, _ in usd_field_attributes() if owner == cls)
        classes[cls] = fields + _LOBE_ATTRIBUTES
    return classes


_CLASSES = _directional_classes()
#: sedris:<prefix>:<field> -> (class, field), for building a behaviour back from its attributes.
_FIELD_OF_ATTRIBUTE = {name: (owner, field_name) for name, owner, field_name, _ in usd_field_attributes()}
#: DRM light classes the writer may come to export but this reader cannot build back yet.
_NOT_SUPPORTED: tuple[str, ...] = ()
_LRP_FIELDS = (("sedris:lrp:displayType", "token", "SE_PTLTDISPTYP_RASTER"),
               ("sedris:lrp:lightDiameter", "double", 0.0),
               ("sedris:lrp:lightExtinguishingRange", "double", 0.0),
               ("sedris:lrp:randomAreaLight", "bool", False),
               ("sedris:lrp:activeLightValue", "bool", False),
               ("sedris:lrp:candelaValue", "double", 0.0))
_ORIGIN = (0.0, 0.0, 0.0)


@dataclass(slots=True)
class _Group:
    prim_path: str
    name: str
    srf: str
    origin: tuple[float, float, float]
    lights: list[Usd.Prim] = field(default_factory=list)
    frame: frames.LocalFrame | None = None     # an ENU group's frame (its lights' translations are in it)
    tiles: list = field(default_factory=list)  # a tiled stage's tiles (tiled_reader.TileRef), read one at a time
    #: A geographic group's SRF parameters (``sedris:srf:*``); its lights' coordinates are ``sedris:location``.
    srf_parameters: dict = field(default_factory=dict)


class StageReader:
    """One stage opened for import: its groups and their light prims, found and counted, nothing built yet.

    :meth:`merged` and :meth:`per_group` give the transmittals to build; each one's :meth:`Plan.objects` reads and
    checks its lights one at a time, so that a caller can write them out without holding them all.
    """

    def __init__(self, path: str | os.PathLike, *, max_lights: int = DEFAULT_MAX_LIGHTS, name: str | None = None):
        self.file = str(path)
        #: How messages name the file (``name``, else ``path``).
        self.path = str(path) if name is None else name
        self.max_lights = max_lights
        self.issues = _Issues()
        self.light_count = 0
        try:
            self.stage = self._open()
            self.groups = self._find_groups()
        except Tf.ErrorException as exc:  # a failure past the open: metadata, composition, a prim's opinions
            raise self.unreadable(usd_reason(exc)) from None
        self.raise_issues()

    def unreadable(self, reason: str) -> UsdImportError:
        return UsdImportError(f"{self.path}: the stage could not be read: {reason}", path=self.path,
                              code="file-unreadable")

    def raise_issues(self) -> None:
        if self.issues.kept:
            first = self.issues.kept[0]
            more = f" (and {self.issues.count - 1} more)" if self.issues.count > 1 else ""
            raise UsdImportError(f"{self.path}: {first.pointer}: {first.message}{more}", path=self.path,
                                 pointer=first.pointer, code=first.code, issues=self.issues.kept,
                                 issue_count=self.issues.count)

    # -- opening

    def _open(self) -> Usd.Stage:
        path, file = self.path, Path(self.file)
        if not file.is_file():
            raise UsdImportError(f"{path}: no such file" if not file.exists() else f"{path}: not a regular file",
                                 path=path, code="file-not-found" if not file.exists() else "file-unreadable")
        if file.suffix.lower() not in SUFFIXES:
            raise UsdImportError(f"{path}: not a USD stage (import reads {', '.join(SUFFIXES)} files)", path=path,
                                 code="format-unknown")
        self._guard_text(file)
        try:
            # OpenAsAnonymous, not FindOrOpen: a layer cached by an earlier call would hide a rewritten file.
            layer = Sdf.Layer.OpenAsAnonymous(self.file)
        except Tf.ErrorException as exc:
            raise UsdImportError(f"{path}: not a readable USD file ({usd_reason(exc)})", path=path,
                                 code="file-unreadable") from None
        if layer is None:
            raise UsdImportError(f"{path}: not a readable USD file", path=path, code="file-unreadable")
        data = layer.customLayerData.get("sedris_light")
        if not isinstance(data, dict) or data.get("format") != FORMAT:
            raise UsdImportError(f"{path}: not a stage written by sedris-light (customLayerData has no "
                                 f"sedris_light format {FORMAT!r})", path=path, code="format-invalid")
        # Only this one file: a sublayer, reference or payload could name any file (a device, a FIFO, a file the
        # user never meant to read); an internal arc (an empty asset path) stays within the layer. A tiled root's
        # payloads into its own tile folder are the one exception (tiled_reader says what is allowed).
        from . import tiled_reader
        self.tiles: dict = {}
        if tiled_reader.is_tiled(layer):
            self.tiles = tiled_reader.tile_refs(layer, file, path, WORLD, self._guard_tile)
        others = [] if self.tiles else sorted({asset for asset in layer.GetCompositionAssetDependencies() if asset})
        if others:
            # A long path is cut at its start: its end names the file.
            listed = ", ".join(a if len(a) <= 60 else "\u2026" + a[-59:] for a in others[:3]) + \
                (", \u2026" if len(others) > 3 else "")
            raise UsdImportError(f"{path}: the stage refers to other files ({listed}); import reads one "
                                 "self-contained stage", path=path, code="file-unreadable")
        self._count_lights(layer)
        return Usd.Stage.Open(layer, Usd.Stage.LoadNone)

    def _guard_tile(self, file: Path, shown: str) -> None:
        self._guard_text(file, shown)

    def _guard_text(self, file: Path, shown: str | None = None) -> None:
        """Refuse a text layer whose brackets nest deeper than USD's parser can take (see :mod:`.text_guard`)."""
        shown = self.path if shown is None else shown
        from .text_guard import MAX_NESTING, is_text_layer, too_deep
        try:
            with open(file, "rb") as fh:
                head = fh.read(8)
                if not is_text_layer(head):
                    return
                line = too_deep(head + fh.read())
        except OSError as exc:
            raise UsdImportError(f"{shown}: cannot read it: {exc.strerror}", path=self.path,
                                 code="file-unreadable") from None
        if line is not None:
            raise UsdImportError(f"{shown}: the stage could not be read: line {line} nests brackets more than "
                                 f"{MAX_NESTING} levels deep, more than USD's text parser can take", path=self.path,
                                 line=line, code="nesting-too-deep")

    def _count_lights(self, layer: Sdf.Layer) -> None:
        """Refuse a stage of more than ``max_lights`` prims where lights go (``/World/*/*/*``), counted by their
        composed names, before the stage composes them: a few kB of inherits can make millions of prims, whose
        composition alone would take minutes and GBs."""
        cache = Pcp.Cache(Pcp.LayerStackIdentifier(layer), usd=True)

        def names(path: Sdf.Path) -> list[str]:
            index, _ = cache.ComputePrimIndex(path)
            return list(index.ComputePrimChildNames()[0]) if index.IsValid() else []

        count = sum(tile.light_count for tile in self.tiles.values())
        if count > self.max_lights:
            raise self.too_many()
        world = Sdf.Path(f"/{WORLD}")
        for group in names(world):
            group_path = world.AppendChild(group)
            for chunk in names(group_path):
                chunk_path = group_path.AppendChild(chunk)
                if str(chunk_path) in self.tiles:  # counted in its own layer (unloaded, it has no children here)
                    continue
                count += len(names(chunk_path))
                if count > self.max_lights:
                    raise self.too_many()

    def lights_of(self, group: _Group) -> Iterator[tuple[Usd.Prim, str, int | None]]:
        """The group's light prims, each with the path messages name it by (its own: "", or a tile's light's path
        on the composed stage) and its index in the transmittal when its tile records it. A tiled group's tiles
        are opened one at a time, each let go before the next."""
        for prim in group.lights:
            yield prim, "", None
        if group.tiles:
            from .tiled_reader import tile_lights
            for tile in group.tiles:
                yield from tile_lights(tile, self.path, self._guard_tile, self._refuse_clips)

    def too_many(self) -> UsdImportError:
        return UsdImportError(f"{self.path}: the stage holds more than {self.max_lights:,} lights, the limit (raise "
                              "it with --max-lights)", path=self.path, code="limit-exceeded")

    def _refuse_clips(self, prim: Usd.Prim) -> None:
        if prim.HasAuthoredMetadata("clips") or prim.HasAuthoredMetadata("clipSets"):
            raise UsdImportError(f"{self.path}: {prim.GetPath()} has value clips (values in other files); import "
                                 "reads one self-contained stage", path=self.path, pointer=str(prim.GetPath()),
                                 code="file-unreadable")

    # -- finding the lights

    def _find_groups(self) -> list[_Group]:
        world = self.stage.GetPrimAtPath(f"/{WORLD}")
        if not world:
            raise UsdImportError(f"{self.path}: the stage has no /{WORLD} prim", path=self.path,
                                 code="format-invalid")
        self._refuse_clips(world)
        groups = []
        for group_prim in world.GetChildren():
            if not group_prim.HasAttribute("sedris:transmittal:srf"):
                continue
            self._refuse_clips(group_prim)
            reading = _Reading(group_prim, self.issues, self.path)
            srf = reading.get("sedris:transmittal:srf", "token", required=True)
            if srf is not None and srf not in SRFS:
                reading.problem("srf-invalid", "sedris:transmittal:srf",
                                f"sedris:transmittal:srf is {shorten(json.dumps(srf), 60)}; it must be "
                                f"one of {', '.join(SRFS)}")
            name = reading.text("sedris:transmittal:name", "string", group_prim.GetName(), "name")
            origin = reading.get("xformOp:translate", "vec3", _ORIGIN)
            group = _Group(reading.prim_path, name, srf or SRFS[0], origin, frame=group_frame(reading, srf),
                           srf_parameters=_srf_parameters(reading, srf))
            for chunk in group_prim.GetAllChildren():
                tile = self.tiles.get(str(chunk.GetPath()))
                if tile is not None:
                    group.tiles.append(tile)
                    self.light_count += tile.light_count
                    continue
                if not chunk.IsActive() or not chunk.IsDefined() or chunk.IsAbstract():
                    continue  # what GetChildren() leaves out (it also leaves out an unloaded tile)
                self._refuse_clips(chunk)
                # Counted by name before any prim object is made: a few kB of stage can compose millions of prims.
                self.light_count += len(chunk.GetChildrenNames())
                if self.light_count > self.max_lights:
                    raise self.too_many()
                for light in chunk.GetChildren():
                    if light.HasAttribute("sedris:class"):
                        group.lights.append(light)
            groups.append(group)
        self.light_count = sum(len(g.lights) + sum(t.light_count for t in g.tiles) for g in groups)
        if not groups:
            raise UsdImportError(f"{self.path}: the stage holds no sedris-light group under /{WORLD}",
                                 path=self.path, code="format-invalid")
        return groups

    # -- what to build

    def merged(self) -> "Plan":
        groups = self.groups
        srfs = {(g.srf, tuple(sorted(g.srf_parameters.items()))) for g in groups}
        if len(srfs) > 1:  # one transmittal is in one SRF: several Earth-fixed inputs share a stage, not a file
            shown = ", ".join(sorted(srf + (f" {dict(parameters)}" if parameters else "") for srf, parameters in srfs))
            raise UsdImportError(f"{self.path}: the stage holds transmittals in several SRFs ({shown}), which one "
                                 "transmittal cannot hold; import reads a stage of one SRF", path=self.path,
                                 code="srf-invalid")
        name = groups[0].name if len(groups) == 1 else "+".join(g.name for g in groups)
        if len(name) > MAX_NAME_LENGTH:
            name = name[:MAX_NAME_LENGTH - 1] + "\u2026"
        return Plan(self, name, groups[0].srf, groups, groups[0].srf_parameters)

    def per_group(self) -> list["Plan"]:
        return [Plan(self, g.name, g.srf, [g], g.srf_parameters) for g in self.groups]


def _location(r: "_Reading", group: _Group) -> tuple[float, float, float]:
    """A light's Location_3D coordinates: a geographic group's as read (``sedris:location``, in its SRF), else its
    placement taken back to its SRF (translation and origin, or the ENU frame)."""
    if group.srf in GEOGRAPHIC_SRFS:
        location = r.get("sedris:location", "vec3", required=True)
        return tuple(location) if location is not None else _ORIGIN
    return light_position(r, group.origin, group.frame)


def _srf_parameters(reading: "_Reading", srf: str | None) -> dict:
    """A geographic group's SRF parameters, from ``sedris:srf:*`` (checked later, as any transmittal's are)."""
    if srf not in GEOGRAPHIC_SRFS:
        return {}
    found = {}
    for parameter, attribute, type_name in SRF_PARAMETER_ATTRIBUTES:
        value = reading.get(attribute, type_name)
        if value is not None:
            found[parameter] = value
    return found


def _palette_id(ids: list[str]) -> str:
    """The generated palette's id: PALETTE_ID, or with ``_2``, ``_3``... when a light has it."""
    palette_id, taken, n = PALETTE_ID, set(ids), 2
    while palette_id in taken:
        palette_id = f"{PALETTE_ID}_{n}"
        n += 1
    return palette_id


def _unique(ids: list[str], order) -> None:
    """Make ``ids`` unique in place, in the order ``order`` gives (each id's place; None: as they stand): a repeat
    gets ``#n`` appended, the first n that no light has."""
    sequence = range(len(ids)) if order is None else order.argsort(kind="stable").tolist()
    taken = set(ids)
    seen: set[str] = set()
    next_suffix: dict[str, int] = {}
    for i in sequence:
        ident = ids[i]
        if ident not in seen:
            seen.add(ident)
            continue
        n = next_suffix.get(ident, 2)
        while True:
            suffix = f"#{n}"
            candidate = ident[:MAX_NAME_LENGTH - len(suffix)] + suffix
            n += 1
            if candidate not in taken:
                break
        next_suffix[ident] = n
        taken.add(candidate)
        seen.add(candidate)
        ids[i] = candidate


@dataclass(slots=True)
class _Colour:
    rgb: tuple[float, float, float]
    full_intensity: float


class Plan:
    """One transmittal to build from some groups of a stage."""

    def __init__(self, reader: StageReader, name: str, srf: str, groups: list[_Group],
                 srf_parameters: dict | None = None):
        self.reader = reader
        self.name = name
        self.srf = srf
        self.srf_parameters = dict(srf_parameters or {})
        self.groups = groups
        #: For each object of :meth:`objects`, in order: the prim it came from ("" for the palette).
        self.prims: list[str] = []
        #: For each palette entry: the property of the first light that used it.
        self.palette_sources: list[str] = []
        self.inherited = InheritedValues()
        #: Whether :meth:`objects` gave the palette first (asked for, and possible: a tiled stage's palette is
        #: complete before its first light is given).
        self.table_first = False

    def header(self) -> dict[str, Any]:
        header = {"format": FORMAT, "name": self.name, "srf": self.srf}
        if self.srf_parameters:
            header["srf_parameters"] = self.srf_parameters
        return header

    def tree(self) -> dict[str, Any]:
        return {**self.header(), "objects": list(self.objects())}

    def objects(self, table_first: bool = False) -> Iterator[dict[str, Any]]:
        """The Points, then the palette when one is used; raises :class:`UsdImportError` at the end (after the last
        object) when any value of the stage is bad. ``table_first``: give the palette before the Points when it is
        known by then (a tiled stage's; :attr:`table_first` says so), so that a checker of the stream meets the
        table before the lights that use it (the sandbox asks for it; the transmittal's order is the other).

        The Points come in the order of the transmittal the stage was written from: stage order, but for a tiled
        stage's lights, which its tiles hold by place and each tile records the input order of
        (:mod:`.tiled_reader`); they are built tile by tile, set aside on disk, and given in that order."""
        reader = self.reader
        self.prims = []
        self.palette_sources = []
        self.table_first = False
        try:
            if any(group.tiles for group in self.groups):
                palette = yield from self._tiled(table_first)
            else:
                ids = self._ids()
                palette = _Palette(_palette_id(ids))
                index = 0
                for group in self.groups:
                    for prim, shown, _ in reader.lights_of(group):
                        point = self._point(prim, group, ids[index], palette, shown)
                        index += 1
                        if point is not None:
                            self.prims.append(shown or str(prim.GetPath()))
                            yield point
            reader.raise_issues()
            if palette.entries and not self.table_first:
                self.prims.append("")
                self.palette_sources = palette.sources
                yield palette.table_group()
        except Tf.ErrorException as exc:
            raise reader.unreadable(usd_reason(exc)) from None

    def _lights(self) -> Iterator[tuple[_Group, Usd.Prim, str, int | None]]:
        """(group, prim, shown path, input index within the group or None) of every light, in stage order, with a
        fresh share of inherited values for each tile (a tile's types are its own)."""
        for group in self.groups:
            tile = None
            for prim, shown, index in self.reader.lights_of(group):
                if shown and not shown.startswith(tile or "\0"):
                    tile, self.inherited = shown.rsplit("/", 2)[0] + "/", InheritedValues()
                yield group, prim, shown, index

    def _tiled(self, table_first: bool) -> Iterator[dict[str, Any]]:
        """The objects of a tiled stage, in the transmittal's order, from one pass over its tiles (each composed
        once): each light built in stage order with its id as read and a palette numbered as met, set aside on
        disk; then the ids made unique and the palette numbered in the transmittal's order, as a single layer's
        import has them, and each light read back in that order with its id and colour indices put right. Issues
        come as two passes would give them: every id's, then every light's. Returns the palette."""
        import marshal
        import tempfile
        from array import array

        import numpy as np
        reader = self.reader
        earlier, id_issues, light_issues = reader.issues, _Issues(), _Issues()
        reader.issues = light_issues
        ids: list[str] = []
        places: list[int | None] = []
        shown_of: list[str | None] = []
        offsets, sizes = array("q"), array("q")
        used = array("l")            # per light, the met palette's numbers of its primary and secondary (0: none)
        met = _Palette(PALETTE_ID)   # numbered in stage order
        start, current = 0, None
        with tempfile.TemporaryFile(prefix="sedris-light-import-") as spill:
            for group, prim, shown, index in self._lights():
                if group is not current:  # a group's indices count from 0; the output puts them after the last's
                    start, current = len(ids), group
                point_id = self._source_id(prim, shown, id_issues)
                ids.append(point_id)
                places.append(None if index is None else start + index)
                point = self._point(prim, group, point_id, met, shown)
                numbers = [0, 0]
                if point is None:
                    offsets.append(-1)
                    sizes.append(0)
                    shown_of.append(None)
                else:
                    if point["class"] == "Point":
                        for slot, component in enumerate(point["components"][2:4]):
                            if component["class"] == "Colour_Index":
                                numbers[slot] = component["fields"]["index"]
                    # marshal: set aside and read back within this process, at a fraction of JSON's cost (as
                    # bytes of a known size: marshal.load of a file reads it piece by piece).
                    data = marshal.dumps(point)
                    offsets.append(spill.tell())
                    sizes.append(len(data))
                    spill.write(data)
                    shown_of.append(shown or str(prim.GetPath()))
                used.extend(numbers)
            merged = _Issues()
            for part in (earlier, id_issues, light_issues):
                merged.count += part.count
                merged.kept += part.kept[:max(0, MAX_ISSUES - len(merged.kept))]
            reader.issues = merged
            reader.raise_issues()

            order = None
            if None not in places and sorted(places) == list(range(len(ids))):
                order = np.array(places, dtype=np.int64)
            _unique(ids, order)
            sequence = order.argsort(kind="stable").tolist() if order is not None else range(len(ids))
            # The palette numbered in the transmittal's order, as a single layer's import numbers it.
            palette = _Palette(_palette_id(ids))
            rgb_of = list(met.entries)
            final: dict[int, int] = {}
            for position in sequence:
                for slot, mapping in ((0, "primary"), (1, "secondary")):
                    number = used[2 * position + slot]
                    if number and number not in final:
                        final[number] = len(final) + 1
                        palette.entries[rgb_of[number - 1]] = final[number]
                        palette.sources.append(f"{shown_of[position]}.sedris:{mapping}:colour")
            if table_first and palette.entries:   # every light is built: the palette is complete
                self.table_first = True
                self.prims.append("")
                self.palette_sources = palette.sources
                yield palette.table_group()
            for position in sequence:
                if offsets[position] < 0:
                    continue
                spill.seek(offsets[position])
                point = marshal.loads(spill.read(sizes[position]))
                point["id"] = ids[position]
                if point["class"] == "Point":
                    for component in point["components"][2:4]:
                        if component["class"] == "Colour_Index":
                            component["associations"] = [palette.palette_id]
                            component["fields"]["index"] = final[component["fields"]["index"]]
                self.prims.append(shown_of[position])
                shown_of[position] = None
                yield point
        return palette

    def _ids(self) -> list[str]:
        """Every light's id, made unique: a repeat gets ``#n`` appended, the first n that no light has."""
        ids = [self._source_id(prim, shown, self.reader.issues) for _, prim, shown, _ in self._lights()]
        _unique(ids, None)
        return ids

    def _source_id(self, prim: Usd.Prim, shown: str, issues: "_Issues") -> str:
        """A light's id as its prim says (``sedris:sourceId``, else the prim's name), its problems to ``issues``."""
        return _Reading(prim, issues, self.reader.path, prim_path=shown).text("sedris:sourceId", "string",
                                                                            prim.GetName(), "id")

    def _point(self, prim: Usd.Prim, group: _Group, point_id: str, palette: "_Palette",
               shown: str = "") -> dict[str, Any] | None:
        reader = self.reader
        reader._refuse_clips(prim)
        r = _Reading(prim, reader.issues, reader.path, self.inherited, prim_path=shown)
        directional_class = r.get("sedris:class", "token", required=True)
        if directional_class in SOURCE_CLASSES:
            return self._source(prim, group, point_id, r)
        if directional_class is not None and directional_class not in _CLASSES:
            shown = shorten(json.dumps(directional_class), 60)
            if directional_class in _NOT_SUPPORTED:
                r.problem("class-not-supported", "sedris:class", f"sedris:class is {shown}, which import cannot "
                          "read back yet")
            else:
                r.problem("class-unknown", "sedris:class", f"sedris:class is {shown}, not a light class sedris-light "
                          "writes (docs/USD.md lists them)")
        position = _location(r, group)
        primary, secondary = r.shared(("colours",), _COLOUR_ATTRIBUTES, lambda: _colours(r))
        lrp = r.shared(("lrp",), _LRP_ATTRIBUTES,
                       lambda: {name: r.get(name, kind, fallback) for name, kind, fallback in _LRP_FIELDS})
        directional = {name: r.get(name, kind, required=True) for name, kind in _CLASSES.get(directional_class, ())}
        behaviours = r.shared(("behaviours",), _TIME_ATTRIBUTES,
                              lambda: self._guarded(r, lambda: behaviours_from_attributes(_typed(r))))
        if not r.ok:
            return None
        lrp_object = _lrp(lrp, directional_class, directional)
        if behaviours:
            lrp_object.setdefault("components", []).extend(components_of_behaviours(behaviours, position))
        components = [{"class": "Location_3D", "fields": {"coordinates": list(position)}},
                      lrp_object,
                      palette.colour(primary, PRIMARY, f"{r.prim_path}.sedris:primary:colour")]
        if secondary is not None:
            components.append(palette.colour(secondary, SECONDARY, f"{r.prim_path}.sedris:secondary:colour"))
        return {"class": "Point", "id": point_id, "components": components}


    def _source(self, prim: Usd.Prim, group: _Group, source_id: str, r: "_Reading") -> dict[str, Any] | None:
        """A light source, back as its DRM object (its id made unique like a Point's)."""
        position = _location(r, group)
        obj = self._guarded(r, lambda: source_from_attributes(_typed(r), position))
        if not r.ok or obj is None:
            return None
        obj["id"] = source_id
        return obj

    @staticmethod
    def _guarded(r: "_Reading", build: Callable[[], Any]) -> Any:
        """``build()``, with what it finds missing or malformed reported as the prim's issue (never raised)."""
        try:
            return build()
        except UsdImportError as exc:
            r.problem("field-missing", "", str(exc.message))
        except (TypeError, ValueError) as exc:
            r.problem("field-type", "", f"a value of this prim is malformed ({shorten(str(exc), 120)})")
        return None


def _colours(r: "_Reading") -> tuple[_Colour, _Colour | None]:
    """The primary colour and the secondary (None when the light has none)."""
    primary = _Colour(r.get("sedris:primary:colour", "vec3", required=True),
                      r.get("sedris:primary:fullIntensity", "double", required=True))
    secondary = None
    rgb = r.raw("sedris:secondary:colour")
    intensity = r.raw("sedris:secondary:fullIntensity")
    if rgb is not None or intensity is not None:  # both without a value (a schema's declaration only): none
        secondary = _Colour(r.get("sedris:secondary:colour", "vec3", required=True),
                            r.get("sedris:secondary:fullIntensity", "double", required=True))
    return primary, secondary


#: What each shared piece of a light reads (:meth:`_Reading.shared`).
_COLOUR_ATTRIBUTES = frozenset(("sedris:primary:colour", "sedris:primary:fullIntensity", "sedris:secondary:colour",
                                "sedris:secondary:fullIntensity"))
_LRP_ATTRIBUTES = frozenset(name for name, _, _ in _LRP_FIELDS)
_TIME_ATTRIBUTES = frozenset(a.name for a in TIME_ATTRIBUTES)


def _typed(r: "_Reading") -> Callable[[str], Any]:
    """A getter of type-checked values for the builders of sources and behaviours (None where a value is missing
    or of the wrong type, which is then the prim's issue)."""
    def get(name: str) -> Any:
        kind = _KIND_OF_USD_TYPE.get(ATTRIBUTE_TYPES.get(name, ""), None)
        if name == "xformOp:translate":
            kind = "vec3"
        return r.get(name, kind) if kind is not None else r.raw(name)
    return get


# -- building the transmittal --------------------------------------------------------------------------------------

class _Palette:
    """The generated Colour_Table_Group: each distinct RGB once, indices 1-based in order of first use."""

    def __init__(self, palette_id: str):
        self.palette_id = palette_id
        self.entries: dict[tuple[float, float, float], int] = {}
        self.sources: list[str] = []

    def colour(self, colour: _Colour, mapping: str, source: str) -> dict[str, Any]:
        if colour.full_intensity == 1.0:
            return {"class": "Inline_Colour", "fields": {"colour_mapping": [mapping]},
                    "components": [_primitive_colour(colour.rgb)]}
        index = self.entries.get(colour.rgb)
        if index is None:
            index = self.entries[colour.rgb] = len(self.entries) + 1
            self.sources.append(source)
        return {"class": "Colour_Index", "associations": [self.palette_id],
                "fields": {"colour_mapping": [mapping], "index": index,
                           "intensity_level": colour.full_intensity}}

    def table_group(self) -> dict[str, Any]:
        return {"class": "Colour_Table_Group", "id": self.palette_id,
                "fields": {"primary_table_index": 1, "table_size": len(self.entries)},
                "components": [{"class": "Colour_Table",
                                "components": [_primitive_colour(rgb) for rgb in self.entries]}]}


def _primitive_colour(rgb: tuple[float, float, float]) -> dict[str, Any]:
    return {"class": "Primitive_Colour", "components": [
        {"class": "Emissive_Colour",
         "fields": {"colour_model": "SE_COLRMOD_RGB", "red": rgb[0], "green": rgb[1], "blue": rgb[2]}}]}


def _lrp(v: dict[str, Any], directional_class: str, d: dict[str, Any]) -> dict[str, Any]:
    lrp: dict[str, Any] = {"class": "Light_Rendering_Properties", "fields": {
        "display_type": v["sedris:lrp:displayType"],
        "light_diameter": v["sedris:lrp:lightDiameter"],
        "light_extinguishing_range": v["sedris:lrp:lightExtinguishingRange"],
        "random_area_light": v["sedris:lrp:randomAreaLight"],
        "active_light_value": v["sedris:lrp:activeLightValue"],
        "candela_value": v["sedris:lrp:candelaValue"],
    }}
    if directional_class != _LRP and directional_class in _CLASSES:
        fields = {_FIELD_OF_ATTRIBUTE[name][1]: d[name] for name, _ in _CLASSES[directional_class]
                  if name in _FIELD_OF_ATTRIBUTE}
        lrp["components"] = [{
            "class": directional_class,
            "fields": fields,
            "components": [{
                "class": "Lobe_Data",
                "fields": {"horizontal_width": d["sedris:lobe:horizontalWidth"],
                           "vertical_width": d["sedris:lobe:verticalWidth"]},
                "components": [
                    {"class": "Reference_Vector", "fields": {
                        "vector_type": "SE_REFVEC_LIGHT_DIRECTION",
                        "unit_vector": list(d["sedris:lobe:lightDirection"])}},
                    {"class": "Reference_Vector", "fields": {
                        "vector_type": "SE_REFVEC_VERTICAL_AXIS",
                        "unit_vector": list(d["sedris:lobe:verticalAxis"])}},
                ]}]}]
    return lrp


#: Where a field of the built tree comes from, for locating the checker's issues on the stage:
#: (class, field) -> attribute; colours are resolved by their mapping (see :func:`stage_property`).
_ATTRIBUTE_OF_FIELD = {
    ("Point", "id"): "sedris:sourceId",
    ("Location_3D", "coordinates"): "xformOp:translate",
    ("Light_Rendering_Properties", "display_type"): "sedris:lrp:displayType",
    ("Light_Rendering_Properties", "light_diameter"): "sedris:lrp:lightDiameter",
    ("Light_Rendering_Properties", "light_extinguishing_range"): "sedris:lrp:lightExtinguishingRange",
    ("Light_Rendering_Properties", "random_area_light"): "sedris:lrp:randomAreaLight",
    ("Light_Rendering_Properties", "active_light_value"): "sedris:lrp:activeLightValue",
    ("Light_Rendering_Properties", "candela_value"): "sedris:lrp:candelaValue",
    **{owner_and_field: name for name, owner_and_field in _FIELD_OF_ATTRIBUTE.items()},
    ("Lobe_Data", "horizontal_width"): "sedris:lobe:horizontalWidth",
    ("Lobe_Data", "vertical_width"): "sedris:lobe:verticalWidth",
}


def stage_property(tree: dict, pointer: str, prims: list[str], palette_sources: list[str]) -> str | None:
    """The stage property (``/World/g/Lights_0000/L.sedris:lobe:verticalWidth``) that the tree's ``pointer`` was
    built from, the prim when no one attribute is, or None when the pointer is not within an object.

    ``prims`` and ``palette_sources`` are :attr:`Plan.prims` and :attr:`Plan.palette_sources` of the build.
    """
    from ..issues import pointer_tokens
    tokens = pointer_tokens(pointer)
    if len(tokens) < 2 or tokens[0] != "objects" or not tokens[1].isdigit() or int(tokens[1]) >= len(prims):
        return None
    prim = prims[int(tokens[1])]
    if not prim:  # the palette: /objects/P/components/0/components/K/... is entry K, first used by a light
        entry = tokens[5] if len(tokens) > 5 and tokens[2:5] == ["components", "0", "components"] else ""
        return palette_sources[int(entry)] if entry.isdigit() and int(entry) < len(palette_sources) else None
    node: Any = tree["objects"][int(tokens[1])]
    owners = [node]  # the objects along the pointer, outermost first
    rest = tokens[2:]
    for position, token in enumerate(rest):
        if token == "fields" and isinstance(node, dict) and position + 1 < len(rest):
            return _property_of_field(prim, owners, rest[position + 1])
        if isinstance(node, list) and token.isdigit() and int(token) < len(node):
            node = node[int(token)]
        elif isinstance(node, dict) and token in node:
            node = node[token]
        else:
            break
        if isinstance(node, dict) and "class" in node:
            owners.append(node)
    return prim


def _property_of_field(prim: str, owners: list[dict], name: str) -> str:
    owner = owners[-1]
    cls = owner.get("class")
    attribute = _ATTRIBUTE_OF_FIELD.get((cls, name))
    if attribute is None and cls == "Reference_Vector":
        vector_type = owner.get("fields", {}).get("vector_type")
        attribute = {"SE_REFVEC_LIGHT_DIRECTION": "sedris:lobe:lightDirection",
                     "SE_REFVEC_VERTICAL_AXIS": "sedris:lobe:verticalAxis"}.get(vector_type)
    if attribute is None:
        colour = next((o for o in owners if o.get("class") in ("Inline_Colour", "Colour_Index")), None)
        if colour is not None:
            which = "secondary" if colour.get("fields", {}).get("colour_mapping") == [SECONDARY] else "primary"
            attribute = f"sedris:{which}:fullIntensity" if name == "intensity_level" else f"sedris:{which}:colour"
    return f"{prim}.{attribute}" if attribute else prim
