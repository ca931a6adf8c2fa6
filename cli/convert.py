"""``sedris-light convert``: the lights of one or many transmittals as one OpenUSD stage."""
from __future__ import annotations

import contextlib
from dataclasses import dataclass, field
from pathlib import Path

import click

from sedris_light.paths import shown

from . import firstrun
from .common import STDIN_NAME, Progress, note, on_terminal, plural, read_all_lights
from .options import (STDIO, AsciiFloat, AsciiInt, InputOptions, common_options, force_option, input_options,
                      need_input_format)
from .validate import DEFAULT_CONNECT_TIMEOUT, scheduler_address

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
    layout: str = "compact"
    time_span: tuple[float, float] | None = None
    animation: bool = True
    force: bool = False
    frame: str = "geocentric"
    intensity: str = "photometric"
    tiles: str | int = "auto"
    jobs: int | None = None
    scheduler: str | None = None
    connect_timeout: float = 10.0


def _time_span(ctx, param, value):
    if value is None:
        return None
    from sedris_light.usd.animation import parse_time_span
    try:
        return parse_time_span(value)
    except ValueError as exc:
        raise click.BadParameter(str(exc)) from None


def _tiles(ctx, param, value):
    from sedris_light.usd.tiles import parse_tiles
    try:
        return parse_tiles(value)
    except ValueError as exc:
        raise click.BadParameter(str(exc)) from None


def _samples_spec(ctx, param, value):
    from sedris_light.errors import GridSpecError
    from sedris_light.grid import is_grid_spec, parse_grid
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
@click.option("--intensity", type=click.Choice(("photometric", "relative")), default="photometric",
              show_default=True,
              help="photometric: a light with a candela_value shows it on its axis (candela_value x full intensity "
                   "cd, by UsdLux's rule: a 0.1 m sphere of that many cd / (pi r^2) nits); relative: "
                   "inputs:intensity the full intensity (0-1), radius 0, as the first releases wrote it.")
@click.option("--scale-by-candela", is_flag=True,
              help="With --intensity relative: inputs:intensity = full intensity x candela_value (when "
                   "candela_value > 0).")
@click.option("--layout", type=click.Choice(("compact", "flat")), default="compact", show_default=True,
              help="compact: lights of one kind inherit a shared class prim and author only their placement, id and "
                   "lobe vectors; flat: every value on every light.")
@click.option("--time-span", callback=_time_span, default=None, metavar="START:END",
              help="Animate the time behaviours (flashing, strobing, rotating, moving) from START to END seconds "
                   "(default: 0 to the largest delay + period of the lights, at most 600 s).")
@click.option("--no-animation", is_flag=True, help="Write no time samples (the behaviours' attributes still).")
@click.option("--frame", type=click.Choice(("geocentric", "enu")), default="geocentric", show_default=True,
              help="Where GEOCENTRIC_3D lights are placed: geocentric: Earth-centred axes, relative to a "
                   "double-precision origin near them; enu: the east-north-up frame of that origin (WGS 84; the "
                   "site at the stage's origin, Z up), recorded so that import restores the coordinates exactly. "
                   "A local input is written in its own frame either way.")
@click.option("--tiles", callback=_tiles, default="auto", show_default=True, metavar="auto|none|N",
              help="A tiled stage: a small root whose tiles (at most N lights each, in OUT's folder <stem>_tiles) "
                   "load by payload; auto tiles a stage of more than 100,000 lights (10,000 a tile), none writes "
                   "one layer.")
@click.option("--jobs", "-j", type=AsciiInt(min=1), default=None, metavar="N",
              help="Worker processes reading a large JSON input and writing the tiles (default: the CPU count).")
@click.option("--scheduler", default=None, callback=scheduler_address, metavar="ADDRESS",
              help="Write the tiles on a Dask distributed scheduler at [tcp://]HOST:PORT (needs sedris-light[dask]).")
@click.option("--connect-timeout", type=AsciiFloat(min=0, min_open=True), default=DEFAULT_CONNECT_TIMEOUT,
              show_default=True, metavar="SECONDS", help="Give up on an unreachable --scheduler after this long.")
@force_option
@input_options
def convert(inputs, output, samples, ies_tolerance, intensity, scale_by_candela, layout, time_span, no_animation,
            frame, tiles, jobs, scheduler, connect_timeout, force, max_bytes, input_format, strict, quiet):
    """Export the lights of one or many transmittals (or '-' for stdin) as one USD stage.

    Every warning of the inputs is printed to stderr first, worded as validate words it.
    """
    from sedris_light.grid import is_grid_spec, parse_grid
    grid = parse_grid(samples) if samples is not None and is_grid_spec(samples) else None
    if no_animation and time_span is not None:
        raise click.UsageError("--time-span and --no-animation contradict each other")
    if scale_by_candela and intensity != "relative":
        raise click.UsageError("--scale-by-candela scales the relative mapping: give --intensity relative with it "
                               "(the photometric mapping, the default, shows each light's candela already)")
    options = ConvertOptions(tuple(inputs), output, samples, grid, ies_tolerance, scale_by_candela,
                             common_options(max_bytes, input_format, strict, quiet), layout, time_span,
                             not no_animation, force, frame, intensity, tiles, jobs, scheduler, connect_timeout)
    need_input_format(options.inputs, options.common)
    run_convert(options)
    return 0


def run_convert(options: ConvertOptions) -> None:
    from sedris_light import __version__
    from sedris_light.atomic import check_target
    from sedris_light.usd import LightGroup
    from sedris_light.usd.tiles import LightSpool, export_stage

    check_target(options.output, force=options.force)  # a bad target is found before the inputs are read
    sample_set = None
    if options.samples is not None and options.grid is None:
        from sedris_light.evaluate import read_samples
        sample_set = read_samples(options.samples, options.common.max_bytes)
        sample_set.check()
    with Progress(enabled=on_terminal() and not options.common.quiet) as progress, contextlib.ExitStack() as held:
        progress.start("reading", len(options.inputs))
        # Each input's lights go to a spool on disk as they are checked: the stage is written from there.
        spools = [held.enter_context(LightSpool()) for _ in options.inputs]
        read = read_all_lights(options.inputs, options.common, lambda k: spools[k].append, progress,
                               on_restart_of=lambda k: spools[k].clear,
                               in_chunks_of=lambda k: _in_chunks(spools[k], options.jobs))
        groups = [LightGroup(item.name or _stem(item.path), item.srf, spool, item.srf_parameters)
                  for item, spool in zip(read, spools)]
        count = sum(len(group.lights) for group in groups)
        if sample_set is not None and sample_set.kind == "positions":
            firstrun.announce_kernel(len(sample_set))
        show = progress.enabled and count >= PROGRESS_MIN_LIGHTS
        progress.enabled, progress.threshold = show, 1  # from here on, every phase of a large stage is shown
        arguments = dict(sources=[_source_name(p) for p in options.inputs], version=__version__,
                         samples=_sample_source(options, sample_set, groups), ies_tolerance=options.ies_tolerance,
                         scale_intensity_by_candela=options.scale_by_candela, layout=options.layout,
                         time_span=options.time_span, animation=options.animation, force=options.force,
                         frame=options.frame, intensity=options.intensity)
        summary = export_stage(groups, options.output, tiles=options.tiles, jobs=options.jobs,
                               scheduler=options.scheduler, connect_timeout=options.connect_timeout,
                               progress=progress.update, **arguments)
    for text in summary.notes:
        note(f"{options.output}: {text}", options.common)
    n = summary.light_count
    ies = f" and {len(summary.ies_files)} IES {plural(len(summary.ies_files), 'profile')}" if summary.ies_files else ""
    tiled = getattr(summary, "tile_folder", None)
    if tiled is not None:
        k = len(summary.tile_files)
        ies += f" ({k} {plural(k, 'tile')} in {shown(tiled)})"
    note(f"wrote {n} {plural(n, 'light')} to {shown(summary.target)}{ies}", options.common)


def _in_chunks(spool, jobs: int | None):
    """Reading one large JSON input in ranges of lights, in ``--jobs`` worker processes, into its spool."""
    from sedris_light.chunks import stream_lights_in_chunks
    from sedris_light.usd.tiles import LightPart, default_jobs
    count = default_jobs() if jobs is None else jobs
    if count < 2:
        return None

    def read(path: str):
        return stream_lights_in_chunks(path, count, LightPart, spool.extend, spool.clear)
    return read


def _stem(path: str) -> str:
    return "stdin" if path == STDIN_NAME else Path(path).stem


def _source_name(path: str) -> str:
    return STDIN_NAME if path == STDIO else Path(path).name


def _sample_source(options: ConvertOptions, sample_set, groups):
    """The writer's samples callback: the grid or the samples file, evaluated per light."""
    if options.samples is None:
        return None
    frames = tuple((group.srf, dict(group.srf_parameters)) for group in groups)
    return _Samples(options.grid, sample_set, frames)


@dataclass(frozen=True)
class _Samples:
    """Evaluates a light's samples (a module-level object, so that it travels to the processes writing tiles).

    Observer positions are in each input's own SRF (``frames``: each group's SRF and parameters): converted once
    per input and process, as its lights were."""
    grid: tuple[int, int] | None
    sample_set: object
    frames: tuple = ()
    _in_earth: dict = field(default_factory=dict, compare=False, repr=False)

    def __call__(self, group_index, light_index, light):
        from sedris_light.evaluate import evaluate_light, evaluate_set
        from sedris_light.grid import grid_angles
        from sedris_light.resolve import frame_of
        from sedris_light.usd import LightSamples
        if self.grid is not None:
            result = evaluate_light(light, angles=grid_angles(light, *self.grid))
        else:
            if group_index not in self._in_earth:
                self._in_earth[group_index] = self.sample_set.in_earth(frame_of(*self.frames[group_index]))
            result = evaluate_set(light, self._in_earth[group_index])
        return LightSamples(result.h, result.v, result.intensity, [result.colour(k) for k in range(len(result))],
                            result.primary_weight)
