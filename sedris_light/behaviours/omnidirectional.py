"""A Light_Rendering_Properties without a directional behaviour: its primary colour at full intensity everywhere
(within its extinguishing range)."""
from __future__ import annotations

from .pyramid import from_angles, observers_fast, observers_reference  # noqa: F401  (numerics treats lobe None)
