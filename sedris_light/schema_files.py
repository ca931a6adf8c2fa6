"""Regenerate the generated files: ``python -m sedris_light.schema_files``.

Writes ``schemas/transmittal.schema.json`` (from the models), ``schemas/report.schema.json`` (the validate
report) and ``docs/ISSUES.md`` (from the issue registry). Tests fail when the committed files are stale.
"""
from __future__ import annotations

import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    from .issues import render_markdown
    from .model import json_schema
    from .report_schema import report_schema
    (ROOT / "schemas" / "transmittal.schema.json").write_text(json.dumps(json_schema(), indent=1) + "\n")
    (ROOT / "schemas" / "report.schema.json").write_text(json.dumps(report_schema(), indent=1) + "\n")
    (ROOT / "docs" / "ISSUES.md").write_text(render_markdown())


if __name__ == "__main__":
    main()
