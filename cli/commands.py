"""The sub-commands. Each is: parse options → one frozen options object → a library call → output + exit code."""
from __future__ import annotations

import sys

import click

from sedris_light.api import DEFAULT_MAX_BYTES
from sedris_light.issues import CODES

FORMATS = click.Choice(["text", "json"])


def _codes(ctx, param, values):
    unknown = [v for v in values if v not in CODES]
    if unknown:
        raise click.BadParameter(f"unknown issue code(s): {', '.join(unknown)} (see docs/ISSUES.md)")
    return frozenset(values)


max_bytes_option = click.option(
    "--max-bytes", type=click.IntRange(min=1), default=DEFAULT_MAX_BYTES, show_default=True,
    help="Refuse inputs larger than this many bytes, before reading them.")


@click.command()
@click.argument("inputs", nargs=-1, required=True)
@click.option("--format", "output_format", type=FORMATS, default="text", show_default=True,
              help="text for people, json for pipelines (SPEC 6 shape).")
@click.option("--jobs", "-j", type=click.IntRange(min=1), default=None,
              help="Worker processes (default: the CPU count when there are several files).")
@click.option("--strict", is_flag=True, help="Warnings fail too.")
@click.option("--max-issues", type=click.IntRange(min=0), default=None, help="Show at most N issues per file.")
@click.option("--ignore", multiple=True, callback=_codes, metavar="CODE", help="Leave out this issue code.")
@click.option("--only", multiple=True, callback=_codes, metavar="CODE", help="Report only these issue codes.")
@click.option("--scheduler", default=None, metavar="ADDRESS",
              help="Run the batch on a Dask distributed scheduler (needs sedris-light[dask]).")
@click.option("--verbose", "-v", is_flag=True, help="Tracebacks for internal errors.")
@max_bytes_option
def validate(inputs, output_format, jobs, strict, max_issues, ignore, only, scheduler, verbose, max_bytes):
    """Check transmittals: files, folders (searched for *.json and *.xml) and quoted globs."""
    from sedris_light.batch import ValidateOptions, expand_inputs, run_batch
    from sedris_light.report import render_json, render_text, summary_line

    options = ValidateOptions(strict=strict, max_issues=max_issues, ignore=ignore, only=only,
                              max_bytes=max_bytes, verbose=verbose)
    items = expand_inputs(inputs)
    with _progress(len(items)) as advance:
        if scheduler:
            report = _run_on_dask(scheduler, items, options, advance)
        else:
            report = run_batch(items, options, jobs=jobs, progress=advance)
    if output_format == "json":
        click.echo(render_json(report), nl=False)
    else:
        click.echo(render_text(report), nl=False)
        click.echo(summary_line(report), err=True)
    return report.exit_code


def _run_on_dask(address, items, options, advance):
    from sedris_light.batch import run_batch
    from sedris_light.errors import SedrisLightError
    try:
        from distributed import Client
    except ImportError:
        raise SedrisLightError("--scheduler needs Dask distributed: pip install 'sedris-light[dask]'") from None
    try:
        client = Client(address, timeout=10)
    except OSError as exc:
        raise SedrisLightError(f"cannot reach the Dask scheduler at {address}: {exc}") from None
    with client:
        return run_batch(items, options, executor=client.get_executor(), progress=advance)


class _progress:
    """A progress bar on stderr for long batches when stderr is a terminal; nothing otherwise."""

    def __init__(self, total: int):
        self.total = total
        self.bar = None

    def __enter__(self):
        if self.total >= 20 and sys.stderr.isatty():
            self.bar = click.progressbar(length=self.total, label="validating", file=sys.stderr)
            self.bar.__enter__()
        return self.advance

    def advance(self, _result) -> None:
        if self.bar is not None:
            self.bar.update(1)

    def __exit__(self, *exc):
        if self.bar is not None:
            self.bar.__exit__(*exc)
        return False


@click.command()
@click.argument("kind", type=click.Choice(["json", "xsd"]))
def schema(kind):
    """Print the input schema: the JSON Schema or the XSD (the files in schemas/)."""
    import sedris_light_schemas
    name = "transmittal.schema.json" if kind == "json" else "transmittal.xsd"
    click.echo(sedris_light_schemas.text(name), nl=False)
    return 0


def register(group: click.Group) -> None:
    group.add_command(validate)
    group.add_command(schema)
    try:
        from . import commands_more
    except ImportError:  # pragma: no cover - while the other commands are being written
        return
    commands_more.register(group)
