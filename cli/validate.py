"""``sedris-light validate``: check many transmittals, in input order, optionally in parallel or on Dask."""
from __future__ import annotations

import fnmatch
import re
import sys
from dataclasses import dataclass
from pathlib import PurePath

import click

from sedris_light.report import REPORTERS

from .common import STDIN_NAME, Progress
from .options import (STDIO, AsciiFloat, AsciiInt, InputOptions, input_format_option, max_bytes_option,
                      need_input_format, split_codes)

#: The schemes of a Dask scheduler's address (host:port alone means tcp://).
SCHEDULER_SCHEMES = ("tcp", "tls", "ws", "wss")
DEFAULT_CONNECT_TIMEOUT = 10.0
# distributed's in-process address: inproc://HOST/PID/N
_INPROC = re.compile(r"inproc://[^/\s]+/[0-9]+/[0-9]+")


@dataclass(frozen=True)
class ValidateCommand:
    inputs: tuple[str, ...]
    check: object                      # sedris_light.batch.ValidateOptions (imported when the command runs)
    output_format: str
    jobs: int | None
    exclude: tuple[str, ...]
    scheduler: str | None
    connect_timeout: float
    input_format: str | None


def scheduler_address(ctx, param, value: str | None) -> str | None:
    """A Dask scheduler's address, ``[SCHEME://]HOST:PORT``, checked before any connection is tried."""
    if value is None:
        return None
    if _INPROC.fullmatch(value):  # a cluster inside this very process (a library caller's, or a test's)
        return value
    scheme, sep, rest = value.partition("://")
    if not sep:
        scheme, rest = "tcp", value
    if scheme not in SCHEDULER_SCHEMES:
        raise click.BadParameter(f"{value!r} is not a scheduler address: the scheme must be one of "
                                 f"{', '.join(s + '://' for s in SCHEDULER_SCHEMES)}")
    host, colon, port = rest.rpartition(":")
    if not colon or not host or not re.fullmatch(r"[0-9]{1,5}", port) or not 0 < int(port) < 65536 \
            or re.search(r"[/\s]", host) or (host.startswith("[") != host.endswith("]")):
        raise click.BadParameter(f"{value!r} is not a scheduler address: write [tcp://]HOST:PORT, e.g. "
                                 f"tcp://scheduler.example:8786")
    return f"{scheme}://{rest}"


@click.command()
@click.argument("inputs", nargs=-1, required=True)
@click.option("--format", "output_format", type=click.Choice(list(REPORTERS)), default="text", show_default=True,
              help="text for people, json for pipelines (the shape schemas/report.schema.json describes).")
@click.option("--jobs", "-j", type=AsciiInt(min=1), default=None, metavar="N",
              help="Worker processes (default: the CPU count when there are several files); with one large JSON "
              "file, N > 1 checks it in N chunks of lights.")
@click.option("--strict", is_flag=True, help="Warnings fail too.")
@click.option("--max-issues", type=AsciiInt(min=0), default=None, metavar="N", help="Show at most N issues per file.")
@click.option("--ignore", multiple=True, callback=split_codes, metavar="CODE[,CODE…]",
              help="Leave out these issue codes (repeatable).")
@click.option("--only", multiple=True, callback=split_codes, metavar="CODE[,CODE…]",
              help="Report only these issue codes (repeatable).")
@click.option("--exclude", multiple=True, metavar="GLOB",
              help="Leave out files whose path or name matches GLOB, e.g. '*.draft.json' or '*/old/*' (repeatable).")
@click.option("--scheduler", default=None, callback=scheduler_address, metavar="ADDRESS",
              help="Run the batch on a Dask distributed scheduler at [tcp://]HOST:PORT (needs sedris-light[dask]).")
@click.option("--connect-timeout", type=AsciiFloat(min=0, min_open=True), default=DEFAULT_CONNECT_TIMEOUT,
              show_default=True, metavar="SECONDS", help="Give up on an unreachable --scheduler after this long.")
@click.option("--verbose", "-v", is_flag=True, help="Tracebacks for internal errors.")
@input_format_option
@max_bytes_option
def validate(inputs, output_format, jobs, strict, max_issues, ignore, only, exclude, scheduler, connect_timeout,
             verbose, input_format, max_bytes):
    """Check transmittals: files, folders (every *.json and *.xml below them), quoted globs, or '-' for stdin.

    Results come in input order, a folder's files sorted by path; one file's crash is that file's internal-error
    issue and the batch goes on.
    """
    from sedris_light.batch import ValidateOptions

    need_input_format(inputs, InputOptions(input_format=input_format))
    command = ValidateCommand(
        inputs=tuple(inputs),
        check=ValidateOptions(strict=strict, max_issues=max_issues, ignore=ignore, only=only, max_bytes=max_bytes,
                              verbose=verbose),
        output_format=output_format, jobs=jobs, exclude=tuple(exclude), scheduler=scheduler,
        connect_timeout=connect_timeout, input_format=input_format)
    report = run_validate(command)
    click.echo(REPORTERS[command.output_format](report), nl=False)
    if command.output_format == "text":
        from sedris_light.report import summary_line
        click.echo(summary_line(report), err=True)
    return report.exit_code


def run_validate(command: ValidateCommand):
    from sedris_light.batch import Report, run_batch

    items = expand(command.inputs, command.exclude)
    stdin_at = next((k for k, item in enumerate(items) if item is STDIO), None)
    files = [item for item in items if item is not STDIO]
    stdin_result = None
    if stdin_at is not None:  # read in this process, before any worker starts
        from sedris_light.batch import check_stream_input
        stdin_result = check_stream_input(sys.stdin.buffer, STDIN_NAME, command.input_format, command.check)
    with Progress() as progress:
        progress.start("validating", len(items))
        if stdin_result is not None:
            progress.step()
        if command.scheduler:
            report = _run_on_dask(command, files, progress.step)
        else:
            report = run_batch(files, command.check, jobs=command.jobs, progress=progress.step)
    if stdin_result is not None:
        report = Report(report.files[:stdin_at] + [stdin_result] + report.files[stdin_at:])
    return report


def expand(inputs, exclude) -> list:
    """The files to check, each input expanded (batch.expand_inputs) and then filtered by the --exclude globs; an
    input that is left with no file is reported as holding none. ``-`` stays as it is (stdin)."""
    from sedris_light.batch import BatchInput, expand_inputs
    from sedris_light.issues import make_issue

    found: list = []
    for given in inputs:
        if given == STDIO:
            found.append(STDIO)
            continue
        items = expand_inputs([given])
        kept = [item for item in items if item.problem is not None or not excluded(item.path, exclude)]
        if items and not kept:
            kept = [BatchInput(given, make_issue("no-transmittals", f"every file of {given} is left out by "
                                                 "--exclude", ""))]
        found.extend(kept)
    return found


def excluded(path: str, globs) -> bool:
    """Whether a --exclude glob matches the file's name, its whole path as found (``*/drafts/*``, where ``*`` also
    crosses folders), or the end of its path, folder by folder (``drafts/*``)."""
    pure = PurePath(path)
    return any(fnmatch.fnmatchcase(pure.name, glob) or fnmatch.fnmatchcase(pure.as_posix(), glob)
               or (glob and pure.match(glob)) for glob in globs)


def _run_on_dask(command: ValidateCommand, files, advance):
    from sedris_light.batch import run_batch
    from sedris_light.workers import connect_dask
    client = connect_dask(command.scheduler, command.connect_timeout)
    with client:
        return run_batch(files, command.check, executor=client.get_executor(), progress=advance)
