"""The JSON Schema of ``validate --format json`` (README.md's command line), kept beside the code that makes the report."""
from __future__ import annotations

from .issues import CODES


def report_schema() -> dict:
    nullable_int = {"type": ["integer", "null"], "minimum": 1}
    issue = {
        "type": "object", "additionalProperties": False,
        "required": ["code", "severity", "message", "pointer", "line", "column", "xpath"],
        "properties": {
            "code": {"enum": sorted(CODES)},
            "severity": {"enum": ["error", "warning", "info"]},
            "message": {"type": "string"},
            "pointer": {"type": "string", "pattern": "^(/.*)?$"},
            "line": nullable_int, "column": nullable_int,
            "xpath": {
                "type": ["string", "null"], "pattern": "^/",
                "description": "Where the issue is in an XML input, e.g. "
                               "/Transmittal/Point[2]/Location_3D/@coordinates: a field, id or associations is its "
                               "attribute (@name), an object its element. A step has a position [n] (1-based, among "
                               "the siblings of the same name) only when its parent has more than one child of that "
                               "name. Null for a JSON input and for an XML file that does not parse. Line and column "
                               "are those of the element's '<' or of the attribute's name (1-based, in characters)."},
        },
    }
    file_result = {
        "type": "object", "additionalProperties": False,
        "required": ["path", "ok", "issues", "issues_left_out"],
        "properties": {"path": {"type": "string"}, "ok": {"type": "boolean"},
                       "issues": {"type": "array", "items": {"$ref": "#/$defs/issue"}},
                       "issues_left_out": {"type": "integer", "minimum": 0}},
    }
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": "https://sedris-light.invalid/schemas/report.schema.json",
        "title": "sedris-light validate report (--format json)",
        "type": "object", "additionalProperties": False, "required": ["files", "errors", "warnings"],
        "properties": {"files": {"type": "array", "items": {"$ref": "#/$defs/file"}},
                       "errors": {"type": "integer", "minimum": 0},
                       "warnings": {"type": "integer", "minimum": 0}},
        "$defs": {"issue": issue, "file": file_result},
    }
