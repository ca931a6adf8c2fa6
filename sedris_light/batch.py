"""Batch validation: many inputs, in input order, optionally in parallel, never stopped by one bad file.

loader (:func:`expand_inputs`) → checker (:func:`check_one`, which never raises) → result (:class:`Report`) →
reporters (:mod:`sedris_light.report`). The executor is a seam: :func:`run_batch` takes any
``concurrent.futures.Executor`` (a process pool here, a Dask cluster's executor for batches beyond one machine),
and only results travel back — issues, never models — so each worker holds one file's model at a time.
"""
from __future__ import annotations

import fnmatch
import functools
import glob
import os
import signal
import traceback
from concurrent.futures import Executor
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Iterable, Sequence

from .api import DEFAULT_MAX_BYTES, validate_file
from .issues import Issue, make_issue
from .paths import shown
from .workers import ATTEMPTS, run_pool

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
    """One file to check, or an input that found nothing (its issue is then the result).

    ``path`` is the name to open (a file name that is not UTF-8 holds surrogate escapes); results show it with
    :func:`sedris_light.paths.shown`.
    """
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
        """README.md's command line: 3 when a check crashed, else 1 when a file failed, else 0."""
        if any(f.internal_error for f in self.files):
            return 3
        return 1 if any(not f.ok for f in self.files) else 0

    def to_dict(self) -> dict:
        return {"files": [f.to_dict() for f in self.files], "errors": self.errors, "warnings": self.warnings}


def expand_inputs(inputs: Iterable[str | bytes | os.PathLike]) -> list[BatchInput]:
    """Files as given; folders searched recursively for *.json and *.xml; quoted globs expanded.

    A folder's (or glob's) files are sorted by their path as a string. A name that is neither an existing path
    nor a glob stays as given, so that its check reports it missing. A folder inside that cannot be listed is an
    input of its own whose issue says so (``path-unreadable``), in its place in that order. Symbolic links to
    folders are not followed below a folder or a glob's ``**`` (they can make loops); links to files are.
    Names need not be UTF-8 (bytes, or ``str`` from ``surrogateescape``).
    """
    found: list[BatchInput] = []
    for given in inputs:
        given = os.fsdecode(given)
        if os.path.isdir(given):
            entries = _folder_inputs(given)
            if not entries:
                found.append(BatchInput(given, make_issue("no-transmittals", f"folder {shown(given)} holds no "
                                                          "*.json or *.xml file", "")))
            found.extend(entries)
        elif not os.path.exists(given) and _GLOB_CHARS & set(given):
            entries = _glob_inputs(given)
            if not any(e.problem is None for e in entries):
                found.append(BatchInput(given, make_issue("no-transmittals", f"no file matches {shown(given)}",
                                                          "")))
            found.extend(entries)
        else:
            found.append(BatchInput(given))
    return found


def _unreadable(folder: str, exc: OSError) -> BatchInput:
    return BatchInput(folder, make_issue("path-unreadable", f"cannot list the folder {shown(folder)}: "
                                         f"{exc.strerror or exc}; its files are not checked", ""))


def _listing(folder: str, problems: list[BatchInput]) -> list[os.DirEntry]:
    """The entries of ``folder`` ("" is the current one); one that cannot be listed is added to ``problems``."""
    try:
        with os.scandir(folder or ".") as entries:
            return list(entries)
    except (FileNotFoundError, NotADirectoryError):  # gone meanwhile, or a glob's literal part that is no folder
        return []
    except OSError as exc:
        problems.append(_unreadable(folder or ".", exc))
        return []


def _folder_inputs(given: str) -> list[BatchInput]:
    # Paths spelt as pathlib spells them (``./a/`` is ``a``), as the folder form always has.
    root = str(Path(given))
    files: list[BatchInput] = []
    problems: list[BatchInput] = []
    stack = [root]
    while stack:
        folder = stack.pop()
        for entry in _listing(folder, problems):
            path = entry.name if folder == "." else os.path.join(folder, entry.name)
            if _is_real_dir(entry):
                stack.append(path)
            elif os.path.splitext(entry.name)[1].lower() in _SUFFIXES and _is_file(entry):
                files.append(BatchInput(path))
    return sorted(files + problems, key=lambda item: item.path)


def _is_real_dir(entry: os.DirEntry) -> bool:
    try:
        return entry.is_dir(follow_symlinks=False)
    except OSError:
        return False


def _is_file(entry: os.DirEntry) -> bool:
    try:
        return entry.is_file()
    except OSError:
        return False


def _glob_inputs(pattern: str) -> list[BatchInput]:
    """glob.glob(pattern, recursive=True), files only, but ``**`` does not go into links to folders (where
    glob.glob follows a link to a parent folder for ever) and a folder it cannot list is reported."""
    problems: list[BatchInput] = []
    if pattern.startswith(os.sep):
        bases, parts = [os.sep], pattern.lstrip(os.sep).split(os.sep)
    else:
        bases, parts = [""], pattern.split(os.sep)
    parts = [part for part in parts if part]
    for position, part in enumerate(parts):
        last = position == len(parts) - 1
        matched: list[str] = []
        if part == "**":
            for base in bases:
                matched.extend(_below(base, problems, files_too=last))
        elif glob.has_magic(part):
            for base in bases:
                for entry in _listing(base, problems):
                    if entry.name.startswith(".") and not part.startswith("."):
                        continue  # as glob: a wildcard does not match a hidden name
                    if fnmatch.fnmatchcase(entry.name, part) and (last or _is_dir(entry)):
                        matched.append(os.path.join(base, entry.name))
        else:
            matched = [os.path.join(base, part) for base in bases]
        bases = list(dict.fromkeys(matched))
    files = [BatchInput(path) for path in bases if os.path.isfile(path)]
    unique_problems = list({p.path: p for p in problems}.values())
    return sorted(files + unique_problems, key=lambda item: item.path)


def _is_dir(entry: os.DirEntry) -> bool:
    try:
        return entry.is_dir()
    except OSError:
        return False


def _below(base: str, problems: list[BatchInput], *, files_too: bool) -> list[str]:
    """What ``**`` matches under ``base``: the folder itself and every folder below (not hidden, not through a
    link), and with ``files_too`` every name in them."""
    found = [base]
    stack = [base]
    while stack:
        folder = stack.pop()
        for entry in _listing(folder, problems):
            if entry.name.startswith("."):
                continue
            path = os.path.join(folder, entry.name)
            if _is_real_dir(entry):
                found.append(path)
                stack.append(path)
            elif files_too:
                found.append(path)
    return found


def check_one(item: BatchInput, options: ValidateOptions) -> FileResult:
    """The result for one input; an unexpected exception becomes that file's internal-error issue."""
    if item.problem is not None:
        return summarise(shown(item.path), [item.problem], options)
    try:
        found = validate_file(item.path, options.max_bytes, limit=options.max_issues, accept=_acceptor(options))
    except Exception as exc:  # a bug in the checker must not stop the batch
        message = f"internal error while checking this file: {type(exc).__name__}: {exc}"
        if options.verbose:
            message += "\n" + traceback.format_exc()
        return _internal_error(item, message, options)
    return _result(shown(item.path), found.issues, found.errors, found.warnings, found.total, options)


def check_one_in_chunks(item: BatchInput, options: ValidateOptions, jobs: int) -> FileResult:
    """:func:`check_one` of one large JSON file, its lights checked in chunks by ``jobs`` worker processes when
    that gives the same result (:mod:`sedris_light.chunks`); otherwise (and on any failure) in this process."""
    from .chunks import validate_file_in_chunks
    try:
        found = validate_file_in_chunks(item.path, options.max_bytes, jobs=jobs, limit=options.max_issues,
                                        accept=_acceptor(options))
    except Exception:   # the chunks are only a faster way to the one process's result
        found = None
    if found is None:
        return check_one(item, options)
    return _result(shown(item.path), found.issues, found.errors, found.warnings, found.total, options)


def check_stream_input(stream, label: str, encoding: str | None, options: ValidateOptions) -> FileResult:
    """The result for a stream (stdin), read as a stream as :func:`check_one` reads a file."""
    from .api import validate_stream
    found = validate_stream(stream, label, encoding, options.max_bytes, limit=options.max_issues,
                            accept=_acceptor(options))
    return _result(label, found.issues, found.errors, found.warnings, found.total, options)


def _acceptor(options: ValidateOptions):
    """--only and --ignore as a test of a code (None when neither is given)."""
    if not options.only and not options.ignore:
        return None
    return lambda code: (not options.only or code in options.only) and code not in options.ignore


def _internal_error(item: BatchInput, message: str, options: ValidateOptions) -> FileResult:
    return replace(summarise(shown(item.path), [make_issue("internal-error", message, "")], options),
                   internal_error=True)


def _worker_died(options: ValidateOptions, item: BatchInput, exitcode: int | None) -> FileResult:
    if exitcode is None:
        how = "the process checking it died, and no process could be started to try again"
    else:
        if exitcode < 0:
            try:
                ended = f"was killed by {signal.Signals(-exitcode).name}"
            except ValueError:
                ended = f"was killed by signal {-exitcode}"
        else:
            ended = f"ended with exit code {exitcode}"
        how = f"the process checking it {ended}, {ATTEMPTS} times (the last in a fresh process)"
    hint = " (out of memory?)" if exitcode == -signal.SIGKILL else ""
    return _internal_error(item, f"internal error while checking this file: {how}{hint}", options)


def summarise(path: str, issues: Sequence[Issue], options: ValidateOptions) -> FileResult:
    """Apply --only/--ignore, --strict and --max-issues to one file's issues."""
    kept = [i for i in issues if (not options.only or i.code in options.only) and i.code not in options.ignore]
    errors = sum(1 for i in kept if i.severity == "error")
    warnings = sum(1 for i in kept if i.severity == "warning")
    return _result(path, kept, errors, warnings, len(kept), options)


def _result(path: str, kept: Sequence[Issue], errors: int, warnings: int, total: int,
            options: ValidateOptions) -> FileResult:
    """--strict and --max-issues on issues already filtered (``total`` of them, ``kept`` the first ones)."""
    ok = errors == 0 and not (options.strict and warnings)
    shown = kept if options.max_issues is None else kept[:options.max_issues]
    return FileResult(path, ok, tuple(shown), total - len(shown), errors, warnings)


def pool_size(jobs: int | None, n_files: int) -> int:
    """Worker processes for ``n_files``: ``jobs`` (default: the CPU count) but never more than there are files."""
    wanted = (os.cpu_count() or 1) if jobs is None else jobs
    return max(1, min(wanted, n_files))


def default_jobs(n_files: int) -> int:
    return pool_size(None, n_files)


def run_batch(items: Sequence[BatchInput], options: ValidateOptions, *, jobs: int | None = None,
              executor: Executor | None = None, progress=None) -> Report:
    """Check every input, results in input order whatever the executor.

    ``executor``: any concurrent.futures.Executor; otherwise worker processes (:mod:`sedris_light.workers`) are
    started only when there are several files and ``jobs`` > 1, at most one a file (one file and ``jobs`` > 1:
    :func:`check_one_in_chunks`). A worker killed on a file
    (the OOM killer) costs only that file, an internal-error issue after it was tried once more; when no process
    can be started the files are checked in this one. ``progress``: called with each result as it arrives (in
    order).
    """
    report = Report()
    if executor is not None:
        futures = [executor.submit(check_one, item, options) for item in items]
        _collect(report, (f.result() for f in futures), progress)
        return report
    if jobs is not None and jobs > 1 and len(items) == 1 and items[0].problem is None:
        _collect(report, [check_one_in_chunks(items[0], options, jobs)], progress)
        return report
    size = pool_size(jobs, len(items))
    if size <= 1:
        _collect(report, (check_one(item, options) for item in items), progress)
        return report
    chunk = max(1, min(64, len(items) // (4 * size)))
    results = run_pool(items, functools.partial(check_one, options=options),
                       functools.partial(_worker_died, options), size=size, chunk=chunk)
    try:
        _collect(report, results, progress)
    finally:
        results.close()  # the workers stopped now (Ctrl-C: at once), not whenever the generator is collected
    return report


def _collect(report: Report, results: Iterable[FileResult], progress) -> None:
    for result in results:
        report.files.append(result)
        if progress is not None:
            progress(result)
