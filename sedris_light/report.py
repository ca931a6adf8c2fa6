"""Reporters of a batch result: text for people, JSON (schemas/report.schema.json) for pipelines.

:data:`REPORTERS` is the registry the command line's ``--format`` takes its choices from; :func:`issue_line` is the
one wording of an issue, used by the text report and by every command that prints its inputs' warnings.
"""
from __future__ import annotations

import json
from typing import TYPE_CHECKING, Callable

from .issues import Issue, format_issue

if TYPE_CHECKING:  # the batch module pulls in the whole reading stack; the CLI imports this one at start-up
    from .batch import Report


def issue_line(path: str | None, issue: Issue) -> str:
    """One line a person can read: ``file:line:column pointer — severity: message [code]``.

    An issue about the file as a whole (missing, unreadable, empty, too large) has the empty pointer and no line;
    it is shown without a pointer, since ``""`` there reads as noise rather than as "the whole document".
    """
    line = format_issue(path, issue)
    where = path or "<input>"
    empty_pointer = f'{where} "" — '
    if issue.pointer == "" and issue.line is None and line.startswith(empty_pointer):
        line = f"{where} — " + line[len(empty_pointer):]
    return line


def render_json(report: Report) -> str:
    return json.dumps(report.to_dict(), indent=2, ensure_ascii=False) + "\n"


def render_text(report: Report) -> str:
    """One line per issue (see :func:`issue_line`)."""
    lines = []
    for result in report.files:
        lines.extend(issue_line(result.path, issue) for issue in result.issues)
        if result.issues_left_out:
            lines.append(f"{result.path}: … and {result.issues_left_out} more issue(s) left out (--max-issues)")
    return "".join(line + "\n" for line in lines)


#: ``--format`` name → reporter (a batch report in, the text for stdout out).
REPORTERS: dict[str, Callable[[Report], str]] = {"text": render_text, "json": render_json}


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
