"""Errors of the USD export and import (all :class:`~sedris_light.errors.SedrisLightError`, so the CLI reports them)."""
from __future__ import annotations

from ..errors import SedrisLightError


class UsdExportError(SedrisLightError):
    """Lights that cannot go into one stage as asked: mixed SRFs, an unknown SRF, malformed samples."""


class UsdImportError(SedrisLightError):
    """A USD file that cannot be read back as lights (unreadable, or not a stage that sedris-light wrote)."""
