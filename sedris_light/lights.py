"""The resolved view of a transmittal's lights: what evaluation and USD export need, nothing more.

A light of a geographic SRF (SPEC 2.1) is placed and evaluated in WGS 84 geocentric metres, like a GEOCENTRIC_3D one:
:func:`~sedris_light.resolve.to_earth` converts its position and every vector, and keeps what was read (``*_as_read``)
for the ``sedris:*`` attributes and ``import``.

:func:`resolve_lights` (in :mod:`sedris_light.resolve`) turns a validated :class:`~sedris_light.model.Transmittal`
into a list of :class:`Light`; everything downstream (the numerical core, the USD writer, the IES writer) reads
these plain records, never the DRM tree.
"""
from __future__ import annotations

import copyreg
import dataclasses
import io
import marshal
import operator
import pickle
from dataclasses import dataclass
from typing import Any, BinaryIO

Vec3 = tuple[float, float, float]


@dataclass(frozen=True, slots=True)
class LightColour:
    """One light colour: its RGB (each in [0, 1]) before any intensity, and its full intensity."""
    rgb: Vec3
    full_intensity: float


@dataclass(frozen=True, slots=True)
class Lobe:
    """A lobe: full widths in radians, reference vectors normalised on read (and, where the file's differ in the
    last bits, as the file gave them: USD keeps those)."""
    horizontal_width: float
    vertical_width: float
    light_direction: Vec3
    vertical_axis: Vec3
    light_direction_as_read: Vec3 | None = None    # None: the same as light_direction
    vertical_axis_as_read: Vec3 | None = None

    @property
    def read_light_direction(self) -> Vec3:
        return self.light_direction if self.light_direction_as_read is None else self.light_direction_as_read

    @property
    def read_vertical_axis(self) -> Vec3:
        return self.vertical_axis if self.vertical_axis_as_read is None else self.vertical_axis_as_read


@dataclass(frozen=True, slots=True)
class Flashing:
    """On for ``duration`` of every ``period`` seconds, from ``delay`` on."""
    period: float
    delay: float
    duration: float


@dataclass(frozen=True, slots=True)
class Strobing:
    """On for half of every ``period`` seconds, from ``delay`` on; a period of 0 is always on."""
    period: float
    delay: float


@dataclass(frozen=True, slots=True)
class Moving:
    """Moves at ``speed`` m/s along ``direction`` (normalised on read) from ``delay`` on. In a geographic SRF the
    direction is turned into WGS 84 geocentric axes and ``direction_as_read`` keeps it in the SRF's own."""
    speed: float
    delay: float
    direction: Vec3
    direction_as_read: Vec3 | None = None   # None: the same as direction

    @property
    def read_direction(self) -> Vec3:
        return self.direction if self.direction_as_read is None else self.direction_as_read


@dataclass(frozen=True, slots=True)
class Source:
    """A light source's own values (Infinite_Light, Positional_Light, Spot_Light): real emitters."""
    ambient: Vec3
    diffuse: Vec3
    specular: Vec3
    apply_to_children: bool = False
    override_positional_lights: bool = False
    override_infinite_lights: bool = False
    radius: float = 0.0
    #: (constant, linear, quadratic) factors a, b, c of 1/(a + b·d + c·d²); an Infinite_Light has none.
    attenuation: tuple[float, float, float] = (1.0, 0.0, 0.0)
    horizontal_drop_off_rate: float = 0.0
    vertical_drop_off_rate: float = 0.0
    #: An Infinite_Light's LIGHT_DIRECTION (normalised on read); None for the others.
    direction: Vec3 | None = None
    #: That direction in a geographic SRF's own axes (``direction`` is then geocentric); None: the same.
    direction_as_read: Vec3 | None = None

    @property
    def read_direction(self) -> Vec3 | None:
        return self.direction if self.direction_as_read is None else self.direction_as_read


@dataclass(frozen=True, slots=True)
class Light:
    """One light point.

    ``lobe`` is None for an omnidirectional light (a Light_Rendering_Properties without a directional behaviour);
    then the behaviour's fields keep their DRM defaults and are not used. A light source (``source`` not None) is
    a record of the same shape: ``directional_class`` is its class, ``primary`` its diffuse colour at 1.0, and
    ``lobe`` a Spot_Light's lobe.
    """
    id: str | None
    pointer: str                      # JSON pointer of the Point in its transmittal
    position: Vec3                    # in the transmittal's SRF (metres); WGS 84 geocentric for a geographic SRF
    directional_class: str            # the directional behaviour's class, or "Light_Rendering_Properties"
    lobe: Lobe | None
    use_full_intensity: bool
    minimum_colour_intensity: float
    invisible_behind: bool
    primary: LightColour
    secondary: LightColour | None
    display_type: str = "SE_PTLTDISPTYP_RASTER"
    light_diameter: float = 0.0
    light_extinguishing_range: float = 0.0
    random_area_light: bool = False
    active_light_value: bool = False
    candela_value: float = 0.0
    # Cone_Directional_Light only (DRM defaults otherwise)
    has_plane: bool = False
    plane_angular_offset: float = 0.0
    # Blend_Directional_Light only
    upper_plane_angular_offset: float = 0.0
    lower_plane_angular_offset: float = 0.0
    # Time behaviours (absent: None / False)
    flashing: Flashing | None = None
    strobing: Strobing | None = None
    rotating_period: float | None = None
    moving: Moving | None = None
    twinkling: bool = False
    source: Source | None = None
    #: A geographic SRF's coordinates as read (``position`` and the vectors are then WGS 84 geocentric, and
    #: ``lobe``'s vectors as read keep the SRF's own); None for the SRFs that are read as they are.
    location_as_read: Vec3 | None = None

    @property
    def is_source(self) -> bool:
        return self.source is not None

    @property
    def has_time_behaviour(self) -> bool:
        return (self.flashing is not None or self.strobing is not None or self.rotating_period is not None
                or self.moving is not None)

    @property
    def source_id(self) -> str:
        """The object's id, or its pointer when it has none (``sedris:sourceId``)."""
        return self.id if self.id is not None else self.pointer


# -- light records in pickles ----------------------------------------------------------------------------------------

def field_values(cls) -> operator.attrgetter:
    """A getter of a record's field values, in order, as a tuple (``cls(*values)`` makes the record again)."""
    return operator.attrgetter(*(f.name for f in dataclasses.fields(cls)))


def _reducer(cls):
    values = field_values(cls)
    return lambda obj: (cls, values(obj))


_PICKLE_TABLE = copyreg.dispatch_table.copy()
for _cls in (Light, LightColour, Lobe, Flashing, Strobing, Moving, Source):
    _PICKLE_TABLE[_cls] = _reducer(_cls)


def pickler(file: BinaryIO) -> pickle.Pickler:
    """A pickler to ``file`` that writes the light records as their fields in order: about twice as fast as the
    dataclasses' own pickling (which sets each field of a frozen record through its state), and a little smaller."""
    writer = pickle.Pickler(file, pickle.HIGHEST_PROTOCOL)
    writer.dispatch_table = _PICKLE_TABLE
    return writer


def pack(obj: Any) -> bytes:
    """``obj`` pickled by :func:`pickler` (``pickle.loads`` reads it)."""
    buffer = io.BytesIO()
    pickler(buffer).dump(obj)
    return buffer.getvalue()


# -- one light record as bytes ---------------------------------------------------------------------------------------

#: Each Light field's position among its fields (what :func:`light_fields` and ``Light(*values)`` go by).
LIGHT_FIELD_INDEX = {f.name: index for index, f in enumerate(dataclasses.fields(Light))}

_AS_FIELDS, _AS_PICKLE = b"m", b"p"
_LIGHT_VALUES = field_values(Light)
_RECORDS = {"primary": LightColour, "secondary": LightColour, "lobe": Lobe, "flashing": Flashing,
            "strobing": Strobing, "moving": Moving, "source": Source}
#: The Light fields that hold a record (or None), by position: each travels as the tuple of its own fields.
_RECORD_FIELDS = tuple((index, _RECORDS[f.name], field_values(_RECORDS[f.name]))
                       for index, f in enumerate(dataclasses.fields(Light)) if f.name in _RECORDS)


def light_fields(light: Light) -> list:
    """A light record's fields in order, each record among them as the tuple of its own fields."""
    values = list(_LIGHT_VALUES(light))
    for index, _, record in _RECORD_FIELDS:
        value = values[index]
        if value is not None:
            values[index] = record(value)
    return values


def encode_light(light: Light) -> bytes:
    """One light record as bytes (:func:`decode_light` makes it again, equal): its fields in order, nested records as
    tuples of theirs, marshalled; a record marshal cannot hold as it is (a value of another type than the plain
    ones, such as a numpy float) is pickled instead. Between processes of this program only, as a pickle is, never
    for files from elsewhere. Half the time of pickling the record, and less to read back (a tile's lights go to
    a worker this way, and the command line's spool keeps them so)."""
    try:
        values = tuple(light_fields(light))
        data = marshal.dumps(values, 4)
        # marshal writes any object with a buffer (a numpy float, an array) as its bytes: such a record is refused
        # by reading it back (it is then not equal; nor is one with a NaN, which only costs the pickle).
        if marshal.loads(data) == values:
            return _AS_FIELDS + data
    except (ValueError, TypeError, AttributeError):
        pass
    return _AS_PICKLE + pack(light)


def decode_light(data: bytes) -> Light:
    """The light record :func:`encode_light` gave ``data`` for."""
    if data[:1] != _AS_FIELDS:
        return pickle.loads(memoryview(data)[1:])
    values = list(marshal.loads(memoryview(data)[1:]))
    for index, cls, _ in _RECORD_FIELDS:
        value = values[index]
        if value is not None:
            values[index] = cls(*value)
    return Light(*values)
