"""``sedris-light convert``: the lights of one or many transmittals as one OpenUSD stage."""
from __future__ import annotations

import inspect
from dataclasses import dataclass
from pathlib import Path

import click

from . import firstrun
from .common import STDIN_NAME, Progress, note, on_terminal, phase_line, plural, read_transmittals
from .options import STDIO, AsciiFloat, InputOptions, common_options, input_options, need_input_format

#: A stage with at least this many lights shows the writing and saving phases on a terminal.
PROGRESS_MIN_LIGHTS = 1000


@dataclass(frozen=True)
class ConvertOptions:
    inputs: tuple[str, ...]
    output: str
    samples: str | None                # a samples file, or grid:NxM
    grid: tuple[int, int] | None       # (N, M) when samples is a grid
    ies_tolerance: float | None
    scale_by_candela: bool
    common: InputOptions


def _samples_spec(ctx, param, value):
    from sedris_light.grid import GridSpecError, is_grid_spec, parse_grid
    if value is None or not is_grid_spec(value):
        return value
    try:
        parse_grid(value)
    except GridSpecError as exc:
        raise click.BadParameter(str(exc)) from None
    return value


@click.command()
@click.argument("inputs", nargs=-1, required=True)
@click.option("-o", "--output", required=True, metavar="OUT.usda|OUT.usdc",
              help="The stage to write (its suffix picks the USD format); written atomically.")
@click.option("--samples", callback=_samples_spec, default=None, metavar="FILE.csv|grid:NxM",
              help="Store evaluated samples on each light: a samples CSV (header x,y,z or h,v; obeys --max-bytes), "
                   "or an N x M grid of plane angles 1.5 half-widths either way of the axis (N·M at most "
                   "4,000,000).")
@click.option("--ies-tolerance", type=AsciiFloat(min=0, min_open=True), default=None, metavar="E",
              help="Also write one IES profile per distinct lobe, interpolating within E of the lobe.")
@click.option("--scale-by-candela", is_flag=True,
              help="inputs:intensity = full intensity x candela_value (when candela_value > 0).")
@input_options
def convert(inputs, output, samples, ies_tolerance, scale_by_candela, max_bytes, input_format, strict, quiet):
    """Export the lights of one or many transmittals (or '-' for stdin) as one USD stage.

    Every warning of the inputs is printed to stderr first, worded as validate words it.
    """
    from sedris_light.grid import is_grid_spec, parse_grid
    grid = parse_grid(samples) if samples is not None and is_grid_spec(samples) else None
    options = ConvertOptions(tuple(inputs), output, samples, grid, ies_tolerance, scale_by_candela,
                             common_options(max_bytes, input_format, strict, quiet))
    need_input_format(options.inputs, options.common)
    run_convert(options)
    return 0


def run_convert(options: ConvertOptions) -> None:
    from sedris_light import __version__
    from sedris_light.atomic import check_target
    from sedris_light.usd import LightGroup, write_stage

    check_target(options.output)  # a bad target is found before the inputs are read
    sample_set = None
    if options.samples is not None and options.grid is None:
        from sedris_light.evaluate import read_samples
        sample_set = read_samples(options.samples, options.common.max_bytes)
        sample_set.check()
    with Progress(enabled=on_terminal() and not options.common.quiet) as progress:
        progress.start("reading", len(options.inputs))
        loaded = read_transmittals(options.inputs, options.common, progress)
        groups = [LightGroup(item.transmittal.name or _stem(item.path), item.transmittal.srf, item.lights)
                  for item in loaded]
        count = sum(len(group.lights) for group in groups)
        if sample_set is not None and sample_set.kind == "positions":
            firstrun.announce_kernel(len(sample_set))
        show = progress.enabled and count >= PROGRESS_MIN_LIGHTS
        progress.enabled, progress.threshold = show, 1  # from here on, every phase of a large stage is shown
        arguments = dict(sources=[_source_name(p) for p in options.inputs], version=__version__,
                         samples=_sample_source(options, sample_set), ies_tolerance=options.ies_tolerance,
                         scale_intensity_by_candela=options.scale_by_candela)
        if accepts_progress(write_stage):
            summary = write_stage(groups, options.output, progress=progress.update, **arguments)
        else:
            with phase_line(f"writing {count} {plural(count, 'light')}", show):
                summary = write_stage(groups, options.output, **arguments)
    n = summary.light_count
    ies = f" and {len(summary.ies_files)} IES {plural(len(summary.ies_files), 'profile')}" if summary.ies_files else ""
    note(f"wrote {n} {plural(n, 'light')} to {summary.target}{ies}", options.common)


def accepts_progress(function) -> bool:
    """Whether the USD writer names a ``progress`` parameter (it is being given one; until then it is not passed,
    and a ``**kwargs`` alone is no promise that it would be understood)."""
    try:
        parameter = inspect.signature(function).parameters.get("progress")
    except (TypeError, ValueError):
        return False
    return parameter is not None and parameter.kind in (parameter.KEYWORD_ONLY, parameter.POSITIONAL_OR_KEYWORD)


def _stem(path: str) -> str:
    return "stdin" if path == STDIN_NAME else Path(path).stem


def _source_name(path: str) -> str:
    return STDIN_NAME if path == STDIO else Path(path).name


def _sample_source(options: ConvertOptions, sample_set):
    """The writer's samples callback: the grid or the samples file, evaluated per light."""
    if options.samples is None:
        return None
    from sedris_light.evaluate import evaluate_light, evaluate_set
    from sedris_light.grid import grid_angles
    from sedris_light.usd import LightSamples

    def samples_of(group_index, light_index, light):
        if options.grid is not None:
            result = evaluate_light(light, angles=grid_angles(light, *options.grid))
        else:
            result = evaluate_set(light, sample_set)
        return LightSamples(result.h, result.v, result.intensity, [result.colour(k) for k in range(len(result))])
    return samples_of
