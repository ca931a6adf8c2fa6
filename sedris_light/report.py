"""Two reporters of the same batch result: text for people, JSON (SPEC 6) for pipelines."""
from __future__ import annotations

import json

from .batch import Report
from .issues import format_issue


def render_json(report: Report) -> str:
    return json.dumps(report.to_dict(), indent=2, ensure_ascii=False) + "\n"


def render_text(report: Report) -> str:
    """One line per issue (``file:line:column pointer — severity: message [code]``)."""
    lines = []
    for result in report.files:
        lines.extend(format_issue(result.path, issue) for issue in result.issues)
        if result.issues_left_out:
            lines.append(f"{result.path}: … and {result.issues_left_out} more issue(s) left out (--max-issues)")
    return "".join(line + "\n" for line in lines)


def summary_line(report: Report) -> str:
    """Black-style: ``97 valid, 2 with warnings, 1 with errors``."""
    with_errors = sum(1 for f in report.files if f.errors)
    with_warnings = sum(1 for f in report.files if not f.errors and f.warnings)
    valid = len(report.files) - with_errors - with_warnings
    parts = [f"{valid} valid"]
    if with_warnings:
        parts.append(f"{with_warnings} with warnings")
    if with_errors:
        parts.append(f"{with_errors} with errors")
    crashed = sum(1 for f in report.files if f.internal_error)
    if crashed:
        parts.append(f"{crashed} internal errors")
    return ", ".join(parts)
