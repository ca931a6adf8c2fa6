"""OpenUSD export and import of light points (docs/USD.md).

- :func:`write_stage` writes groups of lights (one per input transmittal) to a .usda/.usdc stage;
- :func:`read_stage` reads such a stage back into a transmittal (docs/FORMAT.md's JSON form);
- :func:`write_ies` writes LM-63-2002 profiles of lobes (optional, for renderers).

The hierarchy, the intensity and colour mapping and the geocentric origin are documented in :mod:`.writer`,
:mod:`.placement` and :mod:`.reader`.
"""
from ..atomic import signals_held

# Ctrl-C is held while pxr loads: its C++ module loader would swallow the KeyboardInterrupt (printing a traceback)
# and the command would run on; held, it is delivered once the import is done and the run stops cleanly.
with signals_held():
    from .errors import UsdExportError, UsdImportError
    from .ies import write_ies
    from .reader import read_stage, read_stage_groups
    from .writer import LightGroup, LightSamples, StageSummary, write_stage

__all__ = ["LightGroup", "LightSamples", "StageSummary", "UsdExportError", "UsdImportError", "read_stage",
           "read_stage_groups", "write_ies", "write_stage"]
