"""Batch validation: many inputs, in input order, optionally in parallel, never stopped by one bad file.

loader (:func:`expand_inputs`) → checker (:func:`check_one`, which never raises) → result (:class:`Report`) →
reporters (:mod:`sedris_light.report`). The executor is a seam: :func:`run_batch` takes any
``concurrent.futures.Executor`` (a process pool here, a Dask cluster's executor for batches beyond one machine),
and only results travel back — issues, never models — so each worker holds one file's model at a time.
"""
from __future__ import annotations

import contextlib
import glob
import os
import threading
import traceback
from concurrent.futures import Executor, InvalidStateError, ProcessPoolExecutor
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Iterable, Sequence

from .api import DEFAULT_MAX_BYTES, check_file
from .issues import Issue, make_issue

_GLOB_CHARS = frozenset("*?[")
_SUFFIXES = (".json", ".xml")


@dataclass(frozen=True)
class ValidateOptions:
    strict: bool = False
    max_issues: int | None = None
    ignore: frozenset[str] = frozenset()
    only: frozenset[str] = frozenset()
    max_bytes: int = DEFAULT_MAX_BYTES
    verbose: bool = False


@dataclass(frozen=True)
class BatchInput:
    """One file to check, or an input that found nothing (its issue is then the result)."""
    path: str
    problem: Issue | None = None


@dataclass(frozen=True)
class FileResult:
    path: str
    ok: bool
    issues: tuple[Issue, ...]
    issues_left_out: int = 0
    errors: int = 0          # counted before --max-issues leaves some out
    warnings: int = 0
    internal_error: bool = False

    def to_dict(self) -> dict:
        return {"path": self.path, "ok": self.ok, "issues": [i.to_dict() for i in self.issues],
                "issues_left_out": self.issues_left_out}


@dataclass
class Report:
    files: list[FileResult] = field(default_factory=list)

    @property
    def errors(self) -> int:
        return sum(f.errors for f in self.files)

    @property
    def warnings(self) -> int:
        return sum(f.warnings for f in self.files)

    @property
    def exit_code(self) -> int:
        """SPEC 6: 3 when a check crashed, else 1 when a file failed, else 0."""
        if any(f.internal_error for f in self.files):
            return 3
        return 1 if any(not f.ok for f in self.files) else 0

    def to_dict(self) -> dict:
        return {"files": [f.to_dict() for f in self.files], "errors": self.errors, "warnings": self.warnings}


def expand_inputs(inputs: Iterable[str]) -> list[BatchInput]:
    """Files as given; folders searched recursively for *.json and *.xml; quoted globs expanded.

    A folder's (or glob's) files are sorted by their path as a string. A name that is neither an existing path
    nor a glob stays as given, so that its check reports it missing.
    """
    found: list[BatchInput] = []
    for given in inputs:
        if os.path.isdir(given):
            files = sorted(str(p) for p in Path(given).rglob("*")
                           if p.suffix.lower() in _SUFFIXES and p.is_file())
            if not files:
                found.append(BatchInput(given, make_issue("no-transmittals", f"folder {given} holds no *.json or "
                                                          "*.xml file", "")))
            found.extend(BatchInput(f) for f in files)
        elif not os.path.exists(given) and _GLOB_CHARS & set(given):
            files = sorted(p for p in glob.glob(given, recursive=True) if os.path.isfile(p))
            if not files:
                found.append(BatchInput(given, make_issue("no-transmittals", f"no file matches {given}", "")))
            found.extend(BatchInput(f) for f in files)
        else:
            found.append(BatchInput(given))
    return found


def check_one(item: BatchInput, options: ValidateOptions) -> FileResult:
    """The result for one input; an unexpected exception becomes that file's internal-error issue."""
    if item.problem is not None:
        return summarise(item.path, [item.problem], options)
    try:
        issues = check_file(item.path, options.max_bytes).issues
    except Exception as exc:  # a bug in the checker must not stop the batch
        message = f"internal error while checking this file: {type(exc).__name__}: {exc}"
        if options.verbose:
            message += "\n" + traceback.format_exc()
        return replace(summarise(item.path, [make_issue("internal-error", message, "")], options),
                       internal_error=True)
    return summarise(item.path, issues, options)


def summarise(path: str, issues: Sequence[Issue], options: ValidateOptions) -> FileResult:
    """Apply --only/--ignore, --strict and --max-issues to one file's issues."""
    kept = [i for i in issues if (not options.only or i.code in options.only) and i.code not in options.ignore]
    errors = sum(1 for i in kept if i.severity == "error")
    warnings = sum(1 for i in kept if i.severity == "warning")
    ok = errors == 0 and not (options.strict and warnings)
    shown = kept if options.max_issues is None else kept[:options.max_issues]
    return FileResult(path, ok, tuple(shown), len(kept) - len(shown), errors, warnings)


def _check_for_pool(args: tuple[BatchInput, ValidateOptions]) -> FileResult:
    return check_one(*args)


def default_jobs(n_files: int) -> int:
    return 1 if n_files < 2 else max(1, min(os.cpu_count() or 1, n_files))


def _worker_signals() -> None:
    """In a pool worker: Ctrl-C is the parent's to handle (it stops the workers), and SIGTERM simply ends the
    worker (not the command line's handler, inherited through fork, which would print a traceback)."""
    import signal
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


def run_batch(items: Sequence[BatchInput], options: ValidateOptions, *, jobs: int | None = None,
              executor: Executor | None = None, progress=None) -> Report:
    """Check every input, results in input order whatever the executor.

    ``executor``: any concurrent.futures.Executor; otherwise a process pool is started only when there are
    several files and ``jobs`` > 1. ``progress``: called with each result as it arrives (in order).
    """
    report = Report()
    jobs = default_jobs(len(items)) if jobs is None else jobs
    if executor is None and (jobs <= 1 or len(items) < 2):
        results: Iterable[FileResult] = (check_one(item, options) for item in items)
        _collect(report, results, progress)
        return report
    own = executor is None
    pool = executor or ProcessPoolExecutor(max_workers=jobs, initializer=_worker_signals)
    try:
        chunk = max(1, min(64, len(items) // (4 * max(jobs, 1)) or 1))
        if isinstance(pool, ProcessPoolExecutor):
            results = pool.map(_check_for_pool, ((item, options) for item in items), chunksize=chunk)
        else:
            results = (f.result() for f in [pool.submit(check_one, item, options) for item in items])
        _collect(report, results, progress)
    except KeyboardInterrupt:
        if own:  # Ctrl-C: stop the workers now, not after the files they hold (that took up to 15 s)
            workers = getattr(pool, "_processes", None) or {}  # pid -> Process (no public way before 3.14)
            with _cancelled_futures_quiet():
                for process in list(workers.values()):
                    process.terminate()
                pool.shutdown(wait=True, cancel_futures=True)
            own = False
        raise
    finally:
        if own:
            pool.shutdown(wait=True, cancel_futures=True)
    return report


@contextlib.contextmanager
def _cancelled_futures_quiet():
    """While a broken pool is shut down, drop the InvalidStateError its manager thread may raise.

    With the workers gone, the manager fails every pending future; on Python 3.11 failing one that pool.map had
    already cancelled raises InvalidStateError in that thread, which would print a traceback (a few runs in ten).
    """
    previous = threading.excepthook

    def hook(args):
        if not isinstance(args.exc_value, InvalidStateError):
            previous(args)
    threading.excepthook = hook
    try:
        yield
    finally:
        threading.excepthook = previous


def _collect(report: Report, results: Iterable[FileResult], progress) -> None:
    for result in results:
        report.files.append(result)
        if progress is not None:
            progress(result)
