"""The one root exception of sedris-light.

Everything the library raises on purpose derives from :class:`SedrisLightError`; the CLI catches that root and
turns it into a located message and exit code 1. Anything else reaching the CLI is a bug (exit 3).
"""
from __future__ import annotations


class SedrisLightError(Exception):
    """Root of every error the library raises for a user's mistake (bad input, bad option, unwritable output)."""

    def __init__(self, message: str, *, path: str | None = None, pointer: str | None = None,
                 line: int | None = None, column: int | None = None, code: str | None = None):
        super().__init__(message)
        self.message = message
        self.path = path
        self.pointer = pointer
        self.line = line
        self.column = column
        self.code = code

    def located(self) -> str:
        """``file:line:column pointer — message``, leaving out what is unknown."""
        if self.path and self.message.startswith(self.path):
            return self.message  # the message is already located
        where = self.path or ""
        if self.line is not None:
            where += f":{self.line}"
            if self.column is not None:
                where += f":{self.column}"
        if self.pointer is not None:
            where += f" {self.pointer or '(document)'}"
        return f"{where} — {self.message}" if where else self.message


class InvalidTransmittal(SedrisLightError):
    """A transmittal that has errors; ``issues`` holds every problem found."""

    def __init__(self, path: str, issues: list):
        errors = [i for i in issues if i.severity == "error"]
        first = errors[0] if errors else issues[0]
        super().__init__(first.message, path=path, pointer=first.pointer, line=first.line,
                         column=first.column, code=first.code)
        self.issues = issues

    def located(self) -> str:
        from .issues import format_issue
        return "\n".join(format_issue(self.path, i) for i in self.issues if i.severity == "error")


class OutputError(SedrisLightError):
    """An output that cannot be written (missing or read-only folder, full disk, not a regular file)."""


class EvaluationError(SedrisLightError):
    """A sample that has no answer (an observer at the light, an angle pair that is no direction)."""
