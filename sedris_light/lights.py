"""The resolved view of a transmittal's lights: what evaluation and USD export need, nothing more.

:func:`resolve_lights` (in :mod:`sedris_light.resolve`) turns a validated :class:`~sedris_light.model.Transmittal`
into a list of :class:`Light`; everything downstream (the numerical core, the USD writer, the IES writer) reads
these plain records, never the DRM tree.
"""
from __future__ import annotations

from dataclasses import dataclass

Vec3 = tuple[float, float, float]


@dataclass(frozen=True, slots=True)
class LightColour:
    """One light colour: its RGB (each in [0, 1]) before any intensity, and its full intensity."""
    rgb: Vec3
    full_intensity: float


@dataclass(frozen=True, slots=True)
class Lobe:
    """A Pyramid_Directional_Light's lobe: full widths in radians, reference vectors normalised on read."""
    horizontal_width: float
    vertical_width: float
    light_direction: Vec3
    vertical_axis: Vec3


@dataclass(frozen=True, slots=True)
class Light:
    """One light point.

    ``lobe`` is None for an omnidirectional light (a Light_Rendering_Properties without a directional behaviour);
    then the pyramid fields keep their DRM defaults and are not used.
    """
    id: str | None
    pointer: str                      # JSON pointer of the Point in its transmittal
    position: Vec3                    # in the transmittal's SRF (metres)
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

    @property
    def source_id(self) -> str:
        """The Point's id, or its pointer when it has none (SPEC 5, ``sedris:sourceId``)."""
        return self.id if self.id is not None else self.pointer
