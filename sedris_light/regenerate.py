"""Regenerate every generated file: ``python schemas/regenerate.py`` (``--check`` only compares).

The files and what they are made from:

* ``schemas/transmittal.schema.json`` — the class description (:mod:`sedris_light.model`);
* ``schemas/transmittal.xsd`` — the class description, by ``schemas/make_xsd.py``;
* ``schemas/report.schema.json`` — the validate report (:mod:`sedris_light.report_schema`);
* ``schemas/usd/plugInfo.json``, ``schemas/usd/generatedSchema.usda`` — the codeless USD schema
  (:mod:`sedris_light.usd.schema`);
* ``docs/ISSUES.md`` — the issue registry (:mod:`sedris_light.issues`);
* ``docs/CLASSES.md`` — the class description's tables;
* ``tests/cases/`` — the folder-driven validation cases, by ``tests/cases/make_cases.py``.

:func:`render_all` gives every file's bytes without writing anything; the tests compare those with the committed
files, in memory.
"""
from __future__ import annotations

import importlib.util
import json
import os
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _load(path: Path, name: str):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def render_all(include_cases: bool = True) -> dict[str, bytes]:
    """Every generated file by its path relative to the repository, as the generators make it."""
    from .classes_doc import render_classes_markdown
    from .issues import render_markdown
    from .model import json_schema
    from .report_schema import report_schema
    from .usd.schema import render_generated_schema, render_plug_info
    files = {
        "schemas/transmittal.schema.json": (json.dumps(json_schema(), indent=1) + "\n").encode(),
        "schemas/report.schema.json": (json.dumps(report_schema(), indent=1) + "\n").encode(),
        "schemas/transmittal.xsd": _load(ROOT / "schemas" / "make_xsd.py", "_make_xsd").render(),
        "schemas/usd/plugInfo.json": render_plug_info().encode(),
        "schemas/usd/generatedSchema.usda": render_generated_schema().encode(),
        "docs/ISSUES.md": render_markdown().encode(),
        "docs/CLASSES.md": render_classes_markdown().encode(),
    }
    if include_cases:
        cases = _load(ROOT / "tests" / "cases" / "make_cases.py", "_make_cases")
        files.update({f"tests/cases/{name}": data for name, data in cases.render().items()})
    return files


def stale(files: dict[str, bytes] | None = None) -> list[str]:
    """The generated files whose committed copy differs from what the generators make."""
    files = render_all() if files is None else files
    return sorted(name for name, data in files.items()
                  if not (ROOT / name).is_file() or (ROOT / name).read_bytes() != data)


def _write(path: Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
    try:
        with os.fdopen(fd, "wb") as out:
            out.write(data)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def regenerate() -> list[str]:
    """Write every stale generated file (and remove case files no longer made); returns the paths written."""
    files = render_all()
    changed = stale(files)
    cases = _load(ROOT / "tests" / "cases" / "make_cases.py", "_make_cases")
    cases.write_all()
    for name in changed:
        _write(ROOT / name, files[name])
    return changed
