"""Tiled stages: a small root layer whose tile prims load their lights by payload, tiles written in parallel.

One layer does not scale: USD's crate writer grows faster than linearly with the specs of a layer, and opening a
layer composes every light in it. A tiled stage (``write_tiled_stage``; ``export_stage`` decides between it and
:func:`~sedris_light.usd.writer.write_stage`) is::

    scene.usdc                               the root: stage metadata, groups, tile prims; no light
      /World                                 Xform (the default prim)
        /<transmittal name>                  Xform, SedrisTransmittalAPI: the group, with its origin or ENU frame
          /Tile_0000                         Xform, kind component, extentsHint, payload @./scene_tiles/<hash>.usdc@
          /Tile_0001 ...
    scene_tiles/<sha256 of the tile>.usdc    one layer per tile: the tile's lights and its own class prims
      /Tile                                  Xform (the layer's default prim, the payload's target)
        /Lights_0000                         Xform: a chunk of at most 1,000 lights, in input order
          /<Point id>                        the light as the single-layer stage writes it
      /_sedris_types                         class: the tile's compact types (outside /Tile; the payload's inherit
                                             arcs reach it, since a payload maps the root namespace to itself)

With every payload loaded a light composes to exactly the values (bit for bit) of the single-layer stage; its path
is ``/World/<group>/<tile>/<chunk>/<light>`` instead of ``/World/<group>/<chunk>/<light>``, with the same name.

- Tiles are spatial: the lights' positions are projected on the stage frame's horizontal plane (a geocentric group:
  the plane tangent to the ellipsoid below the centre of its lights; ENU: the frame's x, y; a local SRF: its x, y)
  and split k-d fashion, each cell along its longer side at the count that leaves whole tiles on both sides, until
  no cell holds more than ``tile_size`` lights. The same positions give the same tiles.
- No tile carries an origin of its own: a light's translate is the single-layer stage's (relative to its group's
  origin, or in the ENU frame), so composed values agree bit for bit and import restores coordinates as before.
- What the whole stage shares is computed in the parent, once, before any tile: the frame, the group origins, the
  animation span, the prim names (unique within a group, in input order, as in one layer) and the IES profiles (one
  file per distinct lobe beside the root, referenced from the tiles as ``../<stem>_ies/lobe_….ies``). The compact
  types are a tile's own (numbered from 0 in each tile), so a tile's bytes depend on its lights alone.
- Tiles are authored in this process (``jobs=1``), in worker processes (:mod:`sedris_light.workers`, spawned, so
  that they hold nothing of this process's memory: USD in a forked process keeps what it frees), or on a Dask cluster (``scheduler``). The parent
  resolves each tile's lights, sends them (each as its fields, :func:`~sedris_light.lights.encode_light`; the
  command line's as the bytes its :class:`LightSpool` holds, never decoded in the parent) and gets the tile
  layer's bytes back; at most a few tiles are in flight at a time.

Atomicity: a tile file is named by the SHA-256 of its bytes and written to a temporary file renamed into place (an
existing file with those bytes is left alone); the root is written last, atomically; so a run never changes a file
that the root on disk references, and at every moment that root references a complete set of tiles. After the root
is in place, the files of the tile folder that no root references are removed (left by an earlier run, or by one
that was killed). A run that fails removes the tiles it added. One writer at a time: a lock file in the tile folder.
"""
from __future__ import annotations

import contextlib
import dataclasses
import errno
import hashlib
import math
import os
import pickle
import stat
import tempfile
import traceback
from array import array
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterable, Iterator, Mapping, Sequence

import numpy as np
from pxr import Sdf, Vt

from .. import atomic
from ..errors import OutputError, SedrisLightError, UsdExportError
from ..lightstream import BATCH, Spool
from ..lights import Light, decode_light, encode_light, pack
from ..paths import shown
from ..workers import connect_dask
from . import photometry, placement
from .animation import TimeReach, author_animation, layer_time_metadata
from .attributes import AttributeMemo, Where, sample_arrays
from .attributes import _radius as _light_radius
from .frames import FRAMES, LocalFrame, enu_frame, enu_rotation, geodetic
from .naming import LIGHTS_PER_CHUNK, UniqueNames, chunk_name
from .writer import (EARTH_FIXED, FORMAT, LAYOUTS, SUFFIXES, WORLD, LightGroup, StageSummary,
                     _as_group, _author_group, _authored_intensity, _common_srf, check_options, _CompactLayout,
                     _FlatLayout, _keep_exact_location, author_layer)
from .values import vec3f

#: ``tiles="auto"`` tiles a stage of more lights than this; one layer holds up to this many well.
AUTO_THRESHOLD = 100_000
#: Lights a tile holds at most with ``tiles="auto"`` (docs/USD.md, "Tiled stages", has the measurement).
DEFAULT_TILE_SIZE = 10_000
#: The prim of a tile layer that its payload targets (the layer's default prim).
TILE_PRIM = "Tile"
#: The name of the tile folder beside a root ``<stem>.<suffix>``.
FOLDER_SUFFIX = "_tiles"
#: The lock file in the tile folder, held while a conversion writes into it.
LOCK_NAME = ".sedris-light.lock"
#: Hex digits of the SHA-256 that name a tile file.
HASH_DIGITS = 32
#: Tiles in flight per worker (sent and not yet answered).
IN_FLIGHT_PER_WORKER = 2

_T = Sdf.ValueTypeNames
_SQRT3 = math.sqrt(3.0)


# -- the interface -----------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class TiledGroup:
    """The lights of one input transmittal, as a tiled stage reads them.

    ``positions``: (N, 3) float64, each light's ``Light.position`` (WGS 84 geocentric metres for an Earth-fixed
    SRF, as the lights were converted; a local SRF's own metres). ``lights(indices)``: the lights at these indices
    (an ascending int64 array), in index order; called in the parent, once for the pass over all lights (unless
    ``source_ids`` and ``time_reach`` make it needless) and once per tile.
    """
    name: str
    srf: str
    positions: np.ndarray
    lights: Callable[[np.ndarray], Iterable[Light]]
    #: A geographic SRF's parameters (recorded on the group, as one layer records them).
    srf_parameters: Mapping = dataclasses.field(default_factory=dict)
    #: Called once with every tile's indices before any tile's lights are asked for (a group on disk sorts its
    #: lights into tiles in one pass, instead of seeking them light by light), or None.
    partition: Callable[[list[np.ndarray]], None] | None = None
    #: Each light's ``source_id`` in order and the lights' :class:`~sedris_light.usd.animation.TimeReach`, when they
    #: were kept as the lights were read (a :class:`LightSpool`'s): then the writer makes no pass over the lights
    #: before the tiles (except for IES profiles, which need each lobe). None: it makes that pass.
    source_ids: Sequence[str] | None = None
    time_reach: TimeReach | None = None
    #: ``lights(indices)`` as each light's bytes (:func:`~sedris_light.lights.encode_light`), or None: a tile's
    #: lights then travel to its worker as the bytes they are kept in, never decoded in the parent.
    packed_lights: Callable[[np.ndarray], Iterable[bytes]] | None = None

    def __len__(self) -> int:
        return len(self.positions)


class LightSpool(Spool):
    """The spool of one transmittal's lights that a stage is written from (the command line appends each light as it
    is checked).

    Each light is kept as bytes of its own (:func:`~sedris_light.lights.encode_light`), so that sorting the lights
    into tiles and sending a tile's lights to a worker move their bytes and never decode them in the parent;
    iterating or indexing gives the lights. What a tiled stage needs of every light before any tile (positions,
    source ids, the animation's reach) is kept as the lights come, so that no pass over a million lights is made
    for it (docs/PERFORMANCE.md, "Scale").
    """

    def __init__(self, batch: int = BATCH, folder: str | os.PathLike | None = None):
        super().__init__(batch, folder)
        self._forget()

    def _forget(self) -> None:
        self._positions = array("d")
        self.source_ids: list[str] = []
        self.time_reach = TimeReach()

    def append(self, light: Light) -> None:
        super().append(_noted(light, self._positions, self.source_ids, self.time_reach))

    def extend(self, part: "LightPart") -> None:
        """Append the lights of a part (read in a worker), as their bytes."""
        self._positions.extend(part.positions)
        self.source_ids.extend(part.source_ids)
        self.time_reach.merge(part.time_reach)
        for item in part.packed:
            super().append(item)

    @property
    def positions(self) -> np.ndarray:
        """(N, 3) float64: each light's ``position`` (a copy)."""
        return np.array(self._positions, dtype=np.float64).reshape(-1, 3)

    def __iter__(self) -> Iterator[Light]:
        return map(decode_light, self.packed())

    def __getitem__(self, index: int) -> Light:
        return decode_light(self.packed_at(index))

    def packed(self) -> Iterator[bytes]:
        """Each light's bytes (:func:`~sedris_light.lights.encode_light`), in order."""
        return super().__iter__()

    def packed_at(self, index: int) -> bytes:
        return super().__getitem__(index)

    def clear(self) -> None:
        super().clear()
        self._forget()


class LightPart:
    """Lights kept as a :class:`LightSpool` keeps them, in memory: a worker's share of one transmittal's lights
    (``sedris_light.chunks.stream_lights_in_chunks``), appended to the spool in file order."""

    def __init__(self):
        self.clear()

    def append(self, light: Light) -> None:
        self.packed.append(_noted(light, self.positions, self.source_ids, self.time_reach))

    def clear(self) -> None:
        self.packed: list[bytes] = []
        self.positions = array("d")
        self.source_ids: list[str] = []
        self.time_reach = TimeReach()


def _noted(light: Light, positions: array, source_ids: list[str], time_reach: TimeReach) -> bytes:
    """The light's bytes, once what a spool keeps of every light beside them has been noted."""
    positions.extend(light.position)
    source_ids.append(light.source_id)
    time_reach.add(light)
    return encode_light(light)


def tiled_group(group) -> TiledGroup:
    """A :class:`TiledGroup` of lights in memory (a :class:`~sedris_light.usd.writer.LightGroup` or a
    ``(name, srf, lights)`` tuple)."""
    group = _as_group(group)
    lights = group.lights
    if isinstance(lights, Spool):
        return _spooled_group(group)
    positions = np.array([light.position for light in lights], dtype=np.float64).reshape(-1, 3)
    return TiledGroup(group.name, group.srf, positions, lambda indices: (lights[int(i)] for i in indices),
                      group.srf_parameters)


#: Lights a tile's spool holds in memory before it writes them out (a spool per tile is open at once).
TILE_SPOOL_BATCH = 64


def _spooled_group(group: LightGroup) -> TiledGroup:
    """A :class:`TiledGroup` of lights on disk (a :class:`~sedris_light.lightstream.Spool`, as the command line
    reads them): its positions (kept by a :class:`LightSpool`, else in one pass); once the tiles are known, one
    pass sorts the lights (a LightSpool's as their bytes) into one spool per tile, so that each tile reads its own
    lights in order and memory holds a few batches."""
    spool = group.lights
    kept = isinstance(spool, LightSpool)
    if kept:
        positions, items = spool.positions, spool.packed
    else:
        positions = np.empty((len(spool), 3), dtype=np.float64)
        for k, light in enumerate(spool):
            positions[k] = light.position
        items = spool.__iter__
    by_first: dict[int, Spool] = {}

    def partition(cells: list[np.ndarray]) -> None:
        owner = np.empty(len(spool), dtype=np.int64)
        spools = []
        for k, cell in enumerate(cells):
            owner[cell] = k
            spools.append(Spool(batch=TILE_SPOOL_BATCH))
            if len(cell):
                by_first[int(cell[0])] = spools[-1]
        for k, item in zip(owner.tolist(), items()):
            spools[k].append(item)

    def held(indices: np.ndarray, packed: bool) -> Iterator:
        if len(indices) == len(spool):
            yield from (spool.packed() if packed else spool)
            return
        own = by_first.pop(int(indices[0]), None) if len(indices) else None
        if own is None or len(own) != len(indices):
            at = spool.packed_at if packed else spool.__getitem__
            yield from (at(int(i)) for i in indices)
            return
        try:
            yield from (own if packed or not kept else map(decode_light, own))
        finally:
            own.close()

    return TiledGroup(group.name, group.srf, positions, lambda indices: held(indices, False), group.srf_parameters,
                      partition, source_ids=spool.source_ids if kept else None,
                      time_reach=spool.time_reach if kept else None,
                      packed_lights=(lambda indices: held(indices, True)) if kept else None)


@dataclass(frozen=True, slots=True)
class TiledStageSummary(StageSummary):
    """:class:`~sedris_light.usd.writer.StageSummary` of a tiled stage: its tile folder, the tile files it
    references, and what the run did to the folder."""
    tile_folder: Path | None = None
    tile_files: tuple[Path, ...] = ()
    tile_size: int = 0
    #: Tile files this run wrote (the others held the same bytes already).
    tiles_written: int = 0
    #: Files of the tile folder that no root referenced any more, removed after the root was in place.
    tiles_removed: int = 0


TILES_CHOICES = ("auto", "none")


def parse_tiles(value: str | int) -> str | int:
    """``auto``, ``none`` or a number of lights N >= 1 (``--tiles``); ValueError with a one-line message."""
    if isinstance(value, bool):
        raise ValueError(f"{value!r} is not a tiling: give auto, none or a number of lights per tile")
    if isinstance(value, int):
        if value < 1:
            raise ValueError(f"{value} lights per tile: a tile holds at least 1 light")
        return value
    text = str(value).strip()
    if text.lower() in TILES_CHOICES:
        return text.lower()
    if text.isascii() and text.isdigit():
        return parse_tiles(int(text))
    raise ValueError(f"{value!r} is not a tiling: give auto, none or a number of lights per tile (e.g. 10000)")


def tile_size_for(tiles: str | int, light_count: int) -> int | None:
    """How many lights a tile holds at most for ``tiles`` (``auto``, ``none`` or N) and a stage of
    ``light_count`` lights; None for one layer. ``auto`` tiles only above :data:`AUTO_THRESHOLD` lights."""
    tiles = parse_tiles(tiles)
    if tiles == "none":
        return None
    if tiles == "auto":
        return DEFAULT_TILE_SIZE if light_count > AUTO_THRESHOLD else None
    return tiles


def tile_folder_of(target: str | os.PathLike) -> Path:
    """The folder of a root's tile layers: ``<stem>_tiles`` beside it."""
    target = Path(target)
    return target.parent / f"{target.stem}{FOLDER_SUFFIX}"


def export_stage(groups: Sequence, target: str | os.PathLike, *, tiles: str | int = "auto", jobs: int | None = None,
                 scheduler: str | None = None, connect_timeout: float = 10.0, progress=None,
                 **write_stage_options) -> StageSummary:
    """Write ``groups`` as one stage: one layer (:func:`~sedris_light.usd.writer.write_stage`) or tiled
    (:func:`write_tiled_stage`), as ``tiles`` says (see :func:`tile_size_for`). The one place the command line
    and the library decide it.

    ``groups``: :class:`TiledGroup`, :class:`~sedris_light.usd.writer.LightGroup` or ``(name, srf, lights)``.
    After a one-layer write over a tiled stage, its tile folder (no longer referenced) is cleaned up.
    """
    count = sum(len(g) if isinstance(g, TiledGroup) else len(_as_group(g).lights) for g in groups)
    size = tile_size_for(tiles, count)
    if size is not None:
        return write_tiled_stage([g if isinstance(g, TiledGroup) else tiled_group(g) for g in groups], target,
                                 tile_size=size, jobs=jobs, scheduler=scheduler, connect_timeout=connect_timeout,
                                 progress=progress, **write_stage_options)
    one_layer = [LightGroup(g.name, g.srf, list(g.lights(np.arange(len(g), dtype=np.int64))), g.srf_parameters)
                 if isinstance(g, TiledGroup) else g for g in groups]
    from . import write_stage as one_layer_writer  # the package's, looked up now (a caller may wrap it)
    summary = one_layer_writer(one_layer, target, progress=progress, **write_stage_options)
    folder = tile_folder_of(target)
    try:
        tiled_before = stat.S_ISDIR(os.lstat(folder).st_mode)
    except OSError:  # none (or a name too long to be one: the stage's own name may take all 255 bytes)
        tiled_before = False
    if tiled_before:
        with _locked(folder, target):
            _remove_orphans(folder, Path(target), set())
        _remove_folder(folder)  # when no root uses it any more
    return summary


# -- tiling --------------------------------------------------------------------------------------------------------

def plane_coordinates(positions: np.ndarray, srf: str, frame: LocalFrame | None) -> np.ndarray:
    """(N, 2): the lights' coordinates in the stage frame's horizontal plane (only for splitting into tiles)."""
    positions = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
    if frame is not None:
        rows = np.array(frame.rotation[:2], dtype=np.float64)
        return (positions - np.array(frame.origin)) @ rows.T
    if srf in EARTH_FIXED and len(positions):
        lo, hi = positions.min(axis=0), positions.max(axis=0)
        centre = lo + (hi - lo) / 2
        latitude, longitude, _ = geodetic(tuple(float(c) for c in centre))
        rows = np.array(enu_rotation(latitude, longitude)[:2], dtype=np.float64)
        return (positions - centre) @ rows.T
    return positions[:, :2].copy()


def split_tiles(plane: np.ndarray, tile_size: int) -> list[np.ndarray]:
    """The tiles of points with plane coordinates ``plane`` (N, 2): index arrays (ascending), none larger than
    ``tile_size``, in a fixed order (the k-d tree's, depth first, lower half first).

    A cell of n > tile_size points needs m = ceil(n / tile_size) tiles; it is cut along the longer side of its
    bounding box so that the lower part holds floor(m / 2) tiles' worth of points (n floor(m/2) / m of them, taken
    in the order of that coordinate, ties by index). So tiles are about equal, and there are about n / tile_size.
    """
    if tile_size < 1:
        raise ValueError("a tile holds at least 1 light")
    plane = np.asarray(plane, dtype=np.float64).reshape(-1, 2)
    out: list[np.ndarray] = []
    stack = [np.arange(len(plane), dtype=np.int64)]
    while stack:
        cell = stack.pop()
        n = len(cell)
        if n == 0:
            continue
        if n <= tile_size:
            out.append(np.sort(cell))
            continue
        m = -(-n // tile_size)
        lower = (n * (m // 2)) // m
        points = plane[cell]
        extent = points.max(axis=0) - points.min(axis=0)
        axis = 0 if extent[0] >= extent[1] else 1
        order = np.argsort(points[:, axis], kind="stable")  # cell is ascending, so ties keep index order
        stack.append(cell[order[lower:]])   # popped second
        stack.append(cell[order[:lower]])
    return out


def stage_origin(positions: np.ndarray) -> tuple[float, float, float]:
    """:func:`~sedris_light.usd.placement.geocentric_origin` of an (N, 3) array, with numpy (the same numbers:
    only minima, maxima and one subtraction per axis)."""
    positions = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
    if not len(positions):
        return (0.0, 0.0, 0.0)
    lows, highs = positions.min(axis=0), positions.max(axis=0)
    return placement.geocentric_origin([tuple(float(v) for v in lows), tuple(float(v) for v in highs)])


# -- what travels to a worker (packed: sedris_light.lights.pack) ------------------------------------------------

@dataclass(frozen=True)
class _Context:
    """What every tile of a stage shares (sent once per worker)."""
    suffix: str
    layout: str
    version: str
    span: tuple[float, float] | None
    #: The ENU frame (origin, rotation rows), or None.
    frame: tuple | None
    scale_intensity_by_candela: bool
    photometric: bool
    #: sedris:class-independent lobe parameters -> the asset path of their IES profile, relative to the tile folder.
    ies_assets: Mapping[Any, str]
    #: The samples callable ``(group index, light index, light)``, or None (a mapping's entries travel per tile).
    samples: Callable | None


@dataclass(frozen=True)
class _Job:
    """One tile: its group, its lights (with their names and their indices in the group)."""
    group_index: int
    srf: str
    origin: tuple[float, float, float]
    lights: list
    names: list
    indices: list
    samples: dict | None = None
    #: ``lights`` are each light's bytes (:func:`~sedris_light.lights.encode_light`, decoded by the worker), not
    #: Light records.
    packed: bool = False


@dataclass(frozen=True)
class TileResult:
    """A tile authored: the layer's bytes and what the root and the summary need of it."""
    data: bytes
    light_count: int
    type_count: int
    #: (min, max) of its boundable lights in the tile prim's space (float64), or None when it has none.
    extent: tuple | None
    notes: tuple[str, ...]
    without_candela: int


def author_tile(context: _Context, job: _Job) -> TileResult:
    """Author one tile layer and return its bytes (``.usda`` text or ``.usdc`` crate, by the stage's suffix)."""
    layer = Sdf.Layer.CreateAnonymous(context.suffix)
    layer.defaultPrim = TILE_PRIM
    layer.pseudoRoot.SetInfo("upAxis", "Z")
    layer.pseudoRoot.SetInfo("metersPerUnit", 1.0)
    # Each light's index in its transmittal: import gives the lights back in that order (a tile holds them by place).
    layer.customLayerData = {"sedris_light": {"format": FORMAT, "version": str(context.version), "role": "tile",
                                              "lightIndices": Vt.Int64Array(job.indices)}}
    span = context.span
    if span is not None:
        layer_time_metadata(layer, span)
    tile = Sdf.PrimSpec(layer, TILE_PRIM, Sdf.SpecifierDef, "Xform")
    placer = _CompactLayout(layer) if context.layout == "compact" else _FlatLayout()
    local = None
    if context.frame is not None and job.srf in EARTH_FIXED:
        local = LocalFrame(*context.frame)
    origin = local.origin if local is not None else job.origin
    photometric = context.photometric
    scale = context.scale_intensity_by_candela
    plain = Where(origin, None, None, scale, local, photometric)
    memo = AttributeMemo()
    samples = context.samples
    tile_samples = job.samples
    ies_assets = context.ies_assets
    notes: list[str] = []
    points: list[tuple] = []
    radii: list[float] = []
    without = 0
    lights = [decode_light(raw) for raw in job.lights] if job.packed else job.lights
    names, indices = job.names, job.indices
    chunk_count = -(-len(lights) // LIGHTS_PER_CHUNK)
    for chunk_index in range(chunk_count):
        chunk = Sdf.PrimSpec(tile, chunk_name(chunk_index, chunk_count), Sdf.SpecifierDef, "Xform")
        start = chunk_index * LIGHTS_PER_CHUNK
        for k in range(start, min(start + LIGHTS_PER_CHUNK, len(lights))):
            light = lights[k]
            where = plain
            asset = None
            if ies_assets and light.lobe is not None and light.source is None:
                from .ies import ProfileParameters
                asset = ies_assets.get(ProfileParameters.of(light))
            light_samples = None
            if tile_samples is not None:
                light_samples = tile_samples.get(k)
            elif samples is not None:
                light_samples = samples(job.group_index, indices[k], light)
            if asset is not None or light_samples is not None:
                where = Where(origin, asset, sample_arrays(light_samples, light) if light_samples is not None
                              else None, scale, local, photometric)
            attributes = memo.attributes(light, where)
            path = placer.light(chunk, names[k], light, attributes)
            if local is not None:
                _keep_exact_location(layer, path, light, local, attributes)
            if span is not None and light.has_time_behaviour:
                own = dict((a.name, v) for a, v in attributes.own)
                notes += author_animation(layer.GetPrimAtPath(path), light, span, _authored_intensity(light, where),
                                          own["xformOp:translate"], own["xformOp:orient"], frame=local)
            if photometric and light.source is None and not photometry.has_photometric_value(light):
                without += 1
            if attributes.prim_type != "DistantLight":
                # The box that holds the light's sphere, turned any way (sqrt(3) r), wherever it is in time.
                first = attributes.own[0]
                points.append(first[1] if first[0].name == "xformOp:translate" else
                              dict((a.name, v) for a, v in attributes.own)["xformOp:translate"])
                radius = _light_radius(light, where)
                radii.append(radius)
                if light.moving is not None and span is not None:
                    for point in _moved(layer, path):
                        points.append(point)
                        radii.append(radius)
    placer.finish()
    extent = None
    if points:
        at, reach = np.array(points, dtype=np.float64), np.array(radii, dtype=np.float64)[:, None] * _SQRT3
        extent = (tuple(float(v) for v in (at - reach).min(axis=0)), tuple(float(v) for v in (at + reach).max(axis=0)))
    return TileResult(_layer_bytes(layer, context.suffix), len(lights), placer.type_count, extent, tuple(notes),
                      without)


def _moved(layer: Sdf.Layer, path: Sdf.Path) -> list[tuple]:
    """Every translation a moving light's time samples take it to."""
    translate = path.AppendProperty("xformOp:translate")
    return [tuple(layer.QueryTimeSample(translate, time)) for time in layer.ListTimeSamplesForPath(translate)]


def _layer_bytes(layer: Sdf.Layer, suffix: str) -> bytes:
    if suffix == ".usda":
        return layer.ExportToString().encode("utf-8")
    folder = tempfile.mkdtemp(prefix="sedris-light-tile-")
    try:
        path = os.path.join(folder, "tile" + suffix)
        if not layer.Export(path):
            raise OutputError("the USD library could not save a tile layer")
        with open(path, "rb") as fh:
            return fh.read()
    finally:
        with contextlib.suppress(OSError):
            for name in os.listdir(folder):
                os.unlink(os.path.join(folder, name))
            os.rmdir(folder)


# Results that cross a process boundary: ("ok", TileResult) or ("error", class name, message, pointer) or
# ("bug", traceback); ("died", why) is made by the parent for a tile whose worker died on it.

def _work(context: "_Context | bytes", job: "_Job | bytes"):
    """:func:`author_tile` with its failures as results (a worker must not raise); ``context`` and ``job`` as
    objects (in this process) or packed (in a worker)."""
    try:
        if not isinstance(context, _Context):
            context = _unpacked_context(context)
        if not isinstance(job, _Job):
            job = pickle.loads(job)
        return ("ok", author_tile(context, job))
    except SedrisLightError as exc:
        return ("error", type(exc).__name__, exc.message, exc.pointer)
    except Exception:  # noqa: BLE001 - reported in the parent, with the traceback
        return ("bug", traceback.format_exc())


_CONTEXTS: dict[bytes, _Context] = {}


def _unpacked_context(context_bytes: bytes) -> _Context:
    # A worker serves many tiles of one stage: the shared part is unpickled once.
    key = hashlib.sha256(context_bytes).digest()
    context = _CONTEXTS.get(key)
    if context is None:
        _CONTEXTS.clear()
        context = _CONTEXTS[key] = pickle.loads(context_bytes)
    return context


def _result(outcome, where: str) -> TileResult:
    kind = outcome[0]
    if kind == "ok":
        return outcome[1]
    if kind == "error":
        _, name, message, pointer = outcome
        error = OutputError if name == "OutputError" else UsdExportError
        raise error(message, pointer=pointer)
    if kind == "died":
        raise OutputError(f"cannot write {where}: {outcome[1]}")
    raise RuntimeError(f"authoring a tile failed:\n{outcome[1]}")


# -- the parent ----------------------------------------------------------------------------------------------------

@dataclass
class _Tile:
    group_index: int
    name: str
    indices: np.ndarray
    file: Path | None = None
    result_extent: tuple | None = None


def write_tiled_stage(groups: Sequence[TiledGroup], target: str | os.PathLike, *, tile_size: int, jobs: int | None = 1,
                      scheduler: str | None = None, connect_timeout: float = 10.0, progress=None,
                      sources: Sequence[str] = (), version: str = "", samples=None,
                      ies_tolerance: float | None = None, ies_folder: str | os.PathLike | None = None,
                      scale_intensity_by_candela: bool = False, layout: str = LAYOUTS[0], force: bool = False,
                      time_span: tuple[float, float] | None = None, animation: bool = True,
                      frame: str = FRAMES[0], intensity: str = photometry.MAPPINGS[0]) -> TiledStageSummary:
    """Write ``groups`` as a tiled stage at ``target`` (the root, .usda or .usdc) with its tile layers in
    :func:`tile_folder_of` ``target`` (the module says how); at most ``tile_size`` lights a tile.

    ``jobs``: worker processes (1: in this process; None: the CPU count). ``scheduler``: a Dask distributed
    scheduler's address (``tcp://host:port``; needs the ``[dask]`` extra), which then authors the tiles instead;
    ``connect_timeout`` (seconds) bounds the connection. ``progress``: called ``("preparing", done, total)`` over
    the pass over the lights, ``("tiles", done, total)`` after each tile, ``("saving", 0|1, 1)`` around the root.
    The other options are :func:`~sedris_light.usd.writer.write_stage`'s, with the same meaning.
    """
    if not (isinstance(tile_size, int) and tile_size >= 1):
        raise ValueError(f"tile_size must be a positive integer, not {tile_size!r}")
    target_path = check_options(target, layout=layout, frame=frame, intensity=intensity,
                                scale_intensity_by_candela=scale_intensity_by_candela, force=force)
    suffix = target_path.suffix.lower()
    groups = list(groups)
    for group in groups:
        if not isinstance(group, TiledGroup):
            raise TypeError("write_tiled_stage takes TiledGroup objects (tiled_group() makes one of lights in memory)")
        if np.asarray(group.positions).ndim != 2 or np.asarray(group.positions).shape[1:] != (3,):
            raise ValueError(f"group {group.name!r}: positions must be an (N, 3) array")
    srf = _common_srf(groups)
    folder = tile_folder_of(target_path)
    enu = frame == "enu"

    stage_frame = None
    if enu and srf in EARTH_FIXED:
        stage_frame = enu_frame(stage_origin(np.concatenate([np.asarray(g.positions, np.float64) for g in groups])))
    origins = [stage_frame.origin if stage_frame is not None and g.srf in EARTH_FIXED
               else (stage_origin(g.positions) if g.srf in EARTH_FIXED else (0.0, 0.0, 0.0)) for g in groups]

    # What the whole stage needs of every light: names, the animation's reach, the distinct lobes of the IES
    # profiles; from what a LightSpool kept as it was read, else in a pass over the group's lights.
    total = sum(len(g) for g in groups)
    names: list[list[str]] = []
    lobes: dict = {}
    reach = TimeReach()
    seen = 0
    if progress is not None:
        progress("preparing", 0, total)
    for group in groups:
        claim = UniqueNames().claim
        kept = group.source_ids is not None and group.time_reach is not None and ies_tolerance is None
        if kept:
            group_names = [claim(source_id) for source_id in group.source_ids]
            reach.merge(group.time_reach)
            seen += len(group_names)
        else:
            group_names = []
            for light in group.lights(np.arange(len(group), dtype=np.int64)):
                group_names.append(claim(light.source_id))
                if ies_tolerance is not None and light.lobe is not None and light.source is None:
                    from .ies import ProfileParameters
                    lobes.setdefault(ProfileParameters.of(light), light)
                reach.add(light)
                seen += 1
                if progress is not None and seen % LIGHTS_PER_CHUNK == 0:
                    progress("preparing", seen, total)
        names.append(group_names)
        if len(group_names) != len(group):
            raise ValueError(f"group {group.name!r}: lights() gave {len(group_names)} lights for "
                             f"{len(group)} positions")
    span = reach.span(time_span) if animation else None
    if progress is not None:
        progress("preparing", total, total)

    tiles: list[_Tile] = []
    for group_index, group in enumerate(groups):
        plane = plane_coordinates(group.positions, group.srf, stage_frame if group.srf in EARTH_FIXED else None)
        cells = split_tiles(plane, tile_size)
        if group.partition is not None:
            group.partition(cells)
        width = max(4, len(str(max(len(cells) - 1, 0))))
        tiles += [_Tile(group_index, f"Tile_{k:0{width}d}", cell) for k, cell in enumerate(cells)]

    with contextlib.ExitStack() as staged:
        ies_files: tuple[Path, ...] = ()
        ies_assets: dict = {}
        commit_profiles = None
        if ies_tolerance is not None:
            from .ies import ProfileParameters, StagedProfiles
            ies_path = Path(ies_folder) if ies_folder is not None else \
                target_path.parent / f"{target_path.stem}_ies"
            representatives = list(lobes.values())
            profiles = staged.enter_context(StagedProfiles(representatives, ies_tolerance, ies_path, force=force))
            commit_profiles = profiles.commit
            ies_files = tuple(dict.fromkeys(p for p in profiles.paths if p is not None))
            for light, path in zip(representatives, profiles.paths):
                relative = os.path.relpath(Path(path).resolve(), folder.resolve()).replace(os.sep, "/")
                ies_assets[ProfileParameters.of(light)] = relative if relative.startswith("../") else "./" + relative

        created_folder = _make_folder(folder, target_path)
        lock = staged.enter_context(_locked(folder, target_path))
        context = _Context(suffix, layout, str(version), span,
                           (stage_frame.origin, stage_frame.rotation) if stage_frame is not None else None,
                           scale_intensity_by_candela, intensity == photometry.PHOTOMETRIC, ies_assets,
                           samples if callable(samples) else None)
        writer = _TileWriter(folder, suffix, force)
        try:
            results = _author_tiles(context, groups, origins, names, tiles, samples, jobs, scheduler,
                                    connect_timeout, target_path)
            done = 0
            notes: list[str] = []
            type_count = without = 0
            if progress is not None:
                progress("tiles", 0, len(tiles))
            for tile, result in zip(tiles, results):
                tile.file = writer.write(result.data)
                tile.result_extent = result.extent
                notes += result.notes
                type_count += result.type_count
                without += result.without_candela
                done += 1
                if progress is not None:
                    progress("tiles", done, len(tiles))
            writer.sync()

            layer = Sdf.Layer.CreateAnonymous(suffix)
            # The stage's metadata and /World exactly as one layer has them (no lights: they are the tiles').
            authored = author_layer(layer, [], srf=srf, sources=sources, version=version,
                                    scale_intensity_by_candela=scale_intensity_by_candela, layout=layout,
                                    time_span=None, animation=False, frame=frame, intensity=intensity)
            notes = list(authored.notes) + notes
            if span is not None:
                layer_time_metadata(layer, span)
            data = dict(layer.customLayerData["sedris_light"])
            data["tiles"] = {"folder": folder.name, "count": len(tiles), "lightsPerTile": tile_size,
                             "lights": total}
            layer.customLayerData = {"sedris_light": data}
            group_paths = _author_root(layer, groups, origins, stage_frame, tiles, folder)
            if progress is not None:
                progress("saving", 0, 1)
            atomic.write_with(target_path, lambda tmp: _export(layer, tmp, target_path), force=force,
                              before_replace=commit_profiles)
            if progress is not None:
                progress("saving", 1, 1)
        except BaseException:
            with atomic.signals_held():
                writer.undo()
                if created_folder:
                    lock.release()
                    _remove_folder(folder)
            raise
        referenced = {t.file.name for t in tiles}
        removed = _remove_orphans(folder, target_path, referenced)
    if photometric_note := _without_note(without, intensity):
        notes.append(photometric_note)
    return TiledStageSummary(
        target=target_path, light_count=total, group_paths=tuple(group_paths), ies_files=ies_files, layout=layout,
        type_count=type_count, notes=tuple(notes), time_span=span, frame=frame, intensity=intensity,
        tile_folder=folder, tile_files=tuple(dict.fromkeys(t.file for t in tiles)), tile_size=tile_size,
        tiles_written=writer.written, tiles_removed=removed)


def _without_note(without: int, intensity: str) -> str | None:
    if intensity != photometry.PHOTOMETRIC or not without:
        return None
    return (f"{without} light {'point' if without == 1 else 'points'} without a candela_value (0) "
            f"{'keeps' if without == 1 else 'keep'} the relative intensity (inputs:intensity the full "
            "intensity, radius 0): there is no candela to show")


def _jobs_of(groups, origins, names, tiles, samples, encode: bool = False) -> Iterator[tuple[str, "_Job"]]:
    """Each tile's job, made when it is asked for (so that only the tiles in flight are in memory); ``encode``: with
    its lights as bytes (a job for another process: :func:`~sedris_light.lights.encode_light` is half the time of
    pickling the records with the job)."""
    mapping = samples if samples is not None and not callable(samples) else None
    for tile in tiles:
        group = groups[tile.group_index]
        indices = tile.indices
        packed = group.packed_lights is not None
        if packed:
            lights = list(group.packed_lights(indices))
        elif encode:
            lights, packed = [encode_light(light) for light in group.lights(indices)], True
        else:
            lights = list(group.lights(indices))
        if len(lights) != len(indices):
            raise ValueError(f"group {group.name!r}: lights() gave {len(lights)} lights for {len(indices)} indices")
        group_names = names[tile.group_index]
        tile_samples = None
        if mapping is not None:
            tile_samples = {k: s for k, i in enumerate(indices.tolist())
                            if (s := mapping.get((tile.group_index, i))) is not None}
        yield tile.name, _Job(tile.group_index, group.srf, origins[tile.group_index], lights,
                              [group_names[i] for i in indices.tolist()], indices.tolist(), tile_samples, packed)


class _LazyJobs(Sequence):
    """The jobs as a sequence for :func:`sedris_light.workers.run_pool`, which asks for each one when it hands it
    to a worker (and again only if that worker dies on it)."""

    def __init__(self, groups, origins, names, tiles, samples):
        self._args = (groups, origins, names, tiles, samples)
        self._tiles = tiles

    def __len__(self) -> int:
        return len(self._tiles)

    def __getitem__(self, index):
        groups, origins, names, tiles, samples = self._args
        name, job = next(_jobs_of(groups, origins, names, [tiles[index]], samples, encode=True))
        return name, pack(job)


def default_jobs() -> int:
    """The worker processes ``--jobs`` means when it is not given: the CPUs this process may run on."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def _author_tiles(context: _Context, groups, origins, names, tiles, samples, jobs, scheduler, connect_timeout,
                  target: Path) -> Iterator[TileResult]:
    size = min(jobs or default_jobs(), len(tiles))
    if scheduler is None and size <= 1:
        for _, job in _jobs_of(groups, origins, names, tiles, samples):
            yield _result(_work(context, job), shown(target))
        return
    context_bytes = _context_bytes(context)
    if scheduler is not None:
        packed = ((name, pack(job)) for name, job in _jobs_of(groups, origins, names, tiles, samples, encode=True))
        yield from _on_dask(context_bytes, packed, len(tiles), scheduler, connect_timeout, target)
        return
    import functools
    import multiprocessing
    from ..workers import run_pool
    # Spawned, not forked: a worker holds nothing of this process (not its lights, not its heap), and USD in a
    # forked process (even a fork of a fork server that had only imported it) keeps what it frees of each layer
    # (measured: 12-16 MB a tile of 5,000 lights, 1.6 GB a worker after 50 tiles of 10,000; spawned: flat).
    spawned = multiprocessing.get_context("spawn")
    items = _LazyJobs(groups, origins, names, tiles, samples)
    # ahead=1: a worker has its next tile's lights before it finishes a tile, instead of waiting while this process
    # writes the tile it sent and packs the next one.
    results = run_pool(items, functools.partial(_pool_item, context_bytes), _pool_death, size=size, chunk=1,
                       ahead=1, context=spawned)
    try:
        for outcome in results:
            yield _result(outcome, shown(target))
    finally:
        results.close()


def _pool_item(context_bytes: bytes, item):
    return _work(context_bytes, item[1])


def _pool_death(item, exitcode) -> tuple:
    import signal
    name = item[0]
    if exitcode is None:
        how = "its worker process died and no process could be started to try again"
    elif exitcode < 0:
        try:
            how = f"its worker process was killed by {signal.Signals(-exitcode).name}"
        except ValueError:
            how = f"its worker process was killed by signal {-exitcode}"
        how += " twice (the second time in a fresh process)" + (" (out of memory?)" if exitcode == -9 else "")
    else:
        how = f"its worker process ended with exit code {exitcode}, twice"
    return ("died", f"tile {name}: {how}")


def _context_bytes(context: _Context) -> bytes:
    try:
        return pickle.dumps(context, 5)
    except (pickle.PicklingError, TypeError, AttributeError) as exc:
        try:
            import cloudpickle  # distributed's, when installed: it pickles closures and lambdas
        except ImportError:
            raise TypeError("the samples callable cannot be sent to worker processes (it does not pickle: "
                            f"{exc}); give a module-level function or object, or jobs=1") from None
        return cloudpickle.dumps(context)


def _on_dask(context_bytes: bytes, jobs: Iterator[tuple[str, bytes]], count: int, scheduler: str,
             connect_timeout: float, target: Path) -> Iterator[TileResult]:
    client = connect_dask(scheduler, connect_timeout)
    from distributed import wait
    with client:
        [shared] = client.scatter([context_bytes], broadcast=True)
        run = hashlib.sha256(os.urandom(16)).hexdigest()[:12]
        threads = max(1, sum(client.nthreads().values()))
        window = IN_FLIGHT_PER_WORKER * threads
        pending: dict[int, Any] = {}
        finished: dict[int, Any] = {}
        following = submitted = 0
        try:
            while following < count:
                while submitted < count and len(pending) + len(finished) < window:
                    name, job = next(jobs)
                    # pure=False: two identical tiles are two tasks (the result is keyed by the tile, not its value)
                    pending[submitted] = client.submit(_work, shared, job, pure=False, key=f"sedris-light-tile-{run}-{submitted}")
                    submitted += 1
                wait(list(pending.values()), return_when="FIRST_COMPLETED")
                for index in [i for i, f in pending.items() if f.done()]:
                    future = pending.pop(index)
                    try:
                        finished[index] = future.result()
                    except Exception as exc:  # noqa: BLE001 - a worker lost more often than allowed, a cancel
                        finished[index] = ("died", f"tile {index}: the Dask cluster could not author it "
                                           f"({type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''})")
                while following in finished:
                    yield _result(finished.pop(following), shown(target))
                    following += 1
        finally:
            for future in pending.values():
                future.cancel()


# -- the root ------------------------------------------------------------------------------------------------------

def _author_root(layer: Sdf.Layer, groups, origins, stage_frame, tiles: list[_Tile], folder: Path) -> list[str]:
    world = layer.GetPrimAtPath(f"/{WORLD}")
    # A model hierarchy (group above component), so that clients use the tiles' extentsHint with nothing loaded.
    world.SetInfo("kind", "group")
    group_names = UniqueNames()
    specs = []
    for group_index, group in enumerate(groups):
        local = stage_frame if group.srf in EARTH_FIXED else None
        spec = _author_group(world, group_names.claim(group.name), group, origins[group_index], local)
        spec.SetInfo("kind", "group")
        specs.append(spec)
    for tile in tiles:
        spec = Sdf.PrimSpec(specs[tile.group_index], tile.name, Sdf.SpecifierDef, "Xform")
        spec.SetInfo("kind", "component")
        asset = f"./{folder.name}/{tile.file.name}"
        spec.SetInfo("payload", Sdf.PayloadListOp.Create(prependedItems=[Sdf.Payload(asset, f"/{TILE_PRIM}")]))
        if tile.result_extent is not None:
            lo, hi = tile.result_extent
            hint = Sdf.AttributeSpec(spec, "extentsHint", _T.Float3Array, Sdf.VariabilityVarying, False)
            hint.default = Vt.Vec3fArray([_float3(lo, -math.inf), _float3(hi, math.inf)])
    return [str(spec.path) for spec in specs]


def _float3(values, towards: float):
    """float32 components rounded outwards (towards -inf for a minimum, +inf for a maximum), so the hint holds
    every light."""
    out = []
    for v in values:
        f = np.float32(v)
        if (towards < 0 and float(f) > v) or (towards > 0 and float(f) < v):
            f = np.nextafter(f, np.float32(towards))
        out.append(float(f))
    return vec3f(out)


def _export(layer: Sdf.Layer, tmp: Path, target: Path) -> None:
    # The writer's, looked up at call time: one save for both kinds of stage, and a test that replaces it sees
    # the root's save too.
    from .writer import _export as export
    export(layer, tmp, target)


# -- the folder ----------------------------------------------------------------------------------------------------

def _make_folder(folder: Path, target: Path) -> bool:
    """Create the tile folder if it is missing; True when this run made it."""
    name = shown(folder)
    try:
        st = os.lstat(folder)
    except FileNotFoundError:
        try:
            os.mkdir(folder)
        except OSError as exc:
            raise OutputError(f"cannot write {shown(target)}: cannot create its tile folder {name}: "
                              f"{atomic.os_reason(exc)}", path=shown(target)) from None
        return True
    if not stat.S_ISDIR(st.st_mode):
        raise OutputError(f"cannot write {shown(target)}: its tile folder {name} exists and is not a folder",
                          path=shown(target))
    return False


class _Lock:
    def __init__(self, fd: int, path: Path):
        self.fd, self.path = fd, path

    def release(self) -> None:
        if self.fd is not None:
            import fcntl
            with contextlib.suppress(OSError):
                fcntl.flock(self.fd, fcntl.LOCK_UN)
            os.close(self.fd)
            self.fd = None


@contextlib.contextmanager
def _locked(folder: Path, target: Path) -> Iterator[_Lock]:
    """Hold the tile folder's lock file (one conversion writes into a folder at a time); a second one is refused
    at once rather than left waiting. The file stays (removing it would let a third process lock a new file while
    a second still holds the old one)."""
    import fcntl
    path = folder / LOCK_NAME
    try:
        fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
    except OSError as exc:
        raise OutputError(f"cannot write {shown(target)}: cannot lock its tile folder {shown(folder)}: "
                          f"{atomic.os_reason(exc)}", path=shown(target)) from None
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError as exc:
        os.close(fd)
        if exc.errno in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
            raise OutputError(f"cannot write {shown(target)}: another conversion is writing into its tile folder "
                              f"{shown(folder)} now", path=shown(target)) from None
        raise OutputError(f"cannot write {shown(target)}: cannot lock its tile folder {shown(folder)}: "
                          f"{atomic.os_reason(exc)}", path=shown(target)) from None
    lock = _Lock(fd, path)
    try:
        yield lock
    finally:
        lock.release()


class _TileWriter:
    """Writes tile files by the hash of their bytes, atomically; remembers what it added, to undo a failed run."""

    def __init__(self, folder: Path, suffix: str, force: bool):
        self.folder, self.suffix, self.force = folder, suffix, force
        self.added: list[Path] = []
        self.written = 0

    def write(self, data: bytes) -> Path:
        path = self.folder / (hashlib.sha256(data).hexdigest()[:HASH_DIGITS] + self.suffix)
        if _holds(path, data):
            return path
        existed = os.path.lexists(path)
        atomic.write_bytes(path, data, force=self.force)
        if not existed:
            self.added.append(path)
        self.written += 1
        return path

    def sync(self) -> None:
        """The tiles' names on disk before the root that refers to them (a crash of the machine, not only of the
        process, then still finds them)."""
        with contextlib.suppress(OSError):
            fd = os.open(self.folder, os.O_RDONLY | os.O_DIRECTORY)
            try:
                os.fsync(fd)
            finally:
                os.close(fd)

    def undo(self) -> None:
        for path in self.added:
            with contextlib.suppress(OSError):
                path.unlink()
        self.added = []


def _holds(path: Path, data: bytes) -> bool:
    try:
        st = os.lstat(path)
        if not stat.S_ISREG(st.st_mode) or st.st_size != len(data):
            return False
        with open(path, "rb") as fh:
            return fh.read() == data
    except OSError:
        return False


def _remove_folder(folder: Path) -> None:
    """Remove the tile folder when nothing but its lock file is left in it."""
    with contextlib.suppress(OSError):
        if {entry.name for entry in os.scandir(folder)} <= {LOCK_NAME}:
            with contextlib.suppress(FileNotFoundError):
                (folder / LOCK_NAME).unlink()
            folder.rmdir()


def _remove_orphans(folder: Path, target: Path, referenced: set[str]) -> int:
    """Remove what no root references from the tile folder (the caller holds its lock): tiles of earlier runs,
    temporary files of killed ones. A root of the same stem with the other suffix shares the folder: its tiles are
    kept. Returns how many files were removed."""
    keep = set(referenced) | {LOCK_NAME}
    for suffix in SUFFIXES:
        sibling = target.with_suffix(suffix)
        if sibling.name != target.name:
            keep |= _tiles_of_root(sibling, folder)
    removed = 0
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return 0
    for entry in entries:
        if entry.name in keep:
            continue
        try:
            if entry.is_file(follow_symlinks=False) or entry.is_symlink():
                os.unlink(entry.path)
                removed += 1
        except OSError:
            pass
    return removed


def _tiles_of_root(root: Path, folder: Path) -> set[str]:
    """The names of the tile files of ``folder`` that the stage ``root`` refers to (none when it is no tiled
    stage); only its metadata is read first, so a large one-layer stage is not parsed."""
    if not root.is_file():
        return set()
    try:
        head = Sdf.Layer.OpenAsAnonymous(str(root), True)
        data = head.customLayerData.get("sedris_light") if head is not None else None
        if not isinstance(data, dict) or not isinstance(data.get("tiles"), dict):
            return set()
        layer = Sdf.Layer.OpenAsAnonymous(str(root))
    except Exception:  # noqa: BLE001 - a damaged sibling keeps nothing, but stops nothing either
        return set()
    names = set()
    for asset in layer.GetCompositionAssetDependencies():
        parts = asset.replace("\\", "/").split("/")
        if len(parts) >= 2 and parts[-2] == folder.name:
            names.add(parts[-1])
    return names
