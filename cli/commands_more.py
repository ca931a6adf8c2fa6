"""convert, import, evaluate and plot."""
from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import click

from sedris_light import __version__
from sedris_light.errors import SedrisLightError

from .commands import max_bytes_option

_GRID = re.compile(r"grid:([1-9][0-9]{0,3})x([1-9][0-9]{0,3})\Z")


def _load(path, max_bytes):
    from sedris_light.api import load
    return load(path, max_bytes)


# ------------------------------------------------------------------------------------------------------ convert

@dataclass(frozen=True)
class ConvertOptions:
    inputs: tuple[str, ...]
    output: str
    samples: str | None
    ies_tolerance: float | None
    scale_by_candela: bool
    max_bytes: int


def _samples_spec(ctx, param, value):
    if value is None or value.startswith("grid:") is False:
        return value
    if not _GRID.match(value):
        raise click.BadParameter("a grid is grid:NxM with N and M from 1 to 9999 (e.g. grid:33x17)")
    return value


@click.command()
@click.argument("inputs", nargs=-1, required=True)
@click.option("-o", "--output", required=True, help="The stage to write: OUT.usda or OUT.usdc.")
@click.option("--samples", callback=_samples_spec, default=None, metavar="FILE.csv|grid:NxM",
              help="Store evaluated samples on each light: a samples CSV (x,y,z or h,v), or an N x M grid of plane "
                   "angles over the lobe and its surroundings.")
@click.option("--ies-tolerance", type=click.FloatRange(min=0, min_open=True), default=None, metavar="E",
              help="Also write one IES profile per distinct lobe, interpolating within E of the lobe.")
@click.option("--scale-by-candela", is_flag=True,
              help="inputs:intensity = full intensity x candela_value (when candela_value > 0).")
@max_bytes_option
def convert(inputs, output, samples, ies_tolerance, scale_by_candela, max_bytes):
    """Export the lights of one or many transmittals as one USD stage."""
    from sedris_light.usd import LightGroup, write_stage
    options = ConvertOptions(tuple(inputs), output, samples, ies_tolerance, scale_by_candela, max_bytes)
    loaded = [_load(path, options.max_bytes) for path in options.inputs]
    groups = [LightGroup(item.transmittal.name or Path(item.path).stem, item.transmittal.srf, item.lights)
              for item in loaded]
    sample_source = _sample_source(options.samples, groups) if options.samples else None
    summary = write_stage(groups, options.output, sources=[Path(p).name for p in options.inputs],
                          version=__version__, samples=sample_source, ies_tolerance=options.ies_tolerance,
                          scale_intensity_by_candela=options.scale_by_candela)
    click.echo(f"wrote {summary.light_count} lights to {summary.target}"
               + (f" and {len(summary.ies_files)} IES profiles" if summary.ies_files else ""), err=True)
    return 0


def grid_angles(light, n: int, m: int):
    """The N x M grid of plane angles for ``--samples grid:NxM``: 1.5 half-widths each way, capped short of π/2
    (an angle pair with |h| or |v| ≥ π/2 would leave the front half-space); ±1.5 rad for an omnidirectional light.
    """
    import numpy as np
    cap = math.pi / 2 * (1 - 1e-9)
    if light.lobe is None:
        h_max = v_max = 1.5
    else:
        h_max = min(cap, max(1.5 * light.lobe.horizontal_width / 2, 1e-3))
        v_max = min(cap, max(1.5 * light.lobe.vertical_width / 2, 1e-3))
    h, v = np.meshgrid(np.linspace(-h_max, h_max, n), np.linspace(-v_max, v_max, m), indexing="ij")
    return np.column_stack([h.ravel(), v.ravel()])


def _sample_source(spec: str, groups):
    from sedris_light.evaluate import evaluate_light, read_samples_csv
    from sedris_light.usd import LightSamples
    grid = _GRID.match(spec)
    if grid is None:
        kind, values = read_samples_csv(spec)
    n_m = (int(grid.group(1)), int(grid.group(2))) if grid else None

    def samples_of(group_index, light_index, light):
        if n_m is not None:
            result = evaluate_light(light, angles=grid_angles(light, *n_m))
        elif kind == "positions":
            result = evaluate_light(light, positions=values)
        else:
            result = evaluate_light(light, angles=values)
        return LightSamples(result.h, result.v, result.intensity, [result.colour(k) for k in range(len(result))])
    return samples_of


# ------------------------------------------------------------------------------------------------------- import

def _size(ctx, param, value):
    from sedris_light.usd.sandbox import MIN_MEMORY_LIMIT, format_size, parse_size
    try:
        size = None if value is None else parse_size(value)
    except ValueError as exc:
        raise click.BadParameter(str(exc)) from None
    if size is not None and size < MIN_MEMORY_LIMIT:
        raise click.BadParameter(f"the stage reader needs at least {format_size(MIN_MEMORY_LIMIT)}")
    return size


@click.command(name="import")
@click.argument("stage")
@click.option("-o", "--output", required=True, help="The transmittal to write: OUT.json or OUT.xml.")
@click.option("--max-lights", type=click.IntRange(min=1), metavar="N", help="Refuse a stage of more lights "
              "(default 200,000).")
@click.option("--memory-limit", callback=_size, metavar="SIZE", help="Memory the stage reader may use, e.g. 4G "
              "(default 4 GiB).")
@click.option("--cpu-limit", type=click.FloatRange(min=1), metavar="SECONDS", help="CPU time the stage reader "
              "may use (default 120).")
def import_(stage, output, max_lights, memory_limit, cpu_limit):
    """Read the lights of a stage that convert wrote back into a transmittal."""
    from sedris_light.api import write_tree
    from sedris_light.usd.sandbox import import_stage
    if not Path(stage).is_file():
        raise SedrisLightError(f"no such file: {stage}", path=stage)
    limits = {"max_lights": max_lights, "memory_limit": memory_limit, "cpu_limit": cpu_limit}
    write_tree(import_stage(stage, **{k: v for k, v in limits.items() if v is not None}), output)
    click.echo(f"wrote {output}", err=True)
    return 0


# ----------------------------------------------------------------------------------------------------- evaluate

@dataclass(frozen=True)
class EvaluateOptions:
    input: str
    light_ids: tuple[str, ...]
    at: tuple[tuple[float, float], ...]
    observers: tuple[tuple[float, float, float], ...]
    samples: str | None
    output_format: str
    max_bytes: int


def _angle_pairs(ctx, param, values):
    from sedris_light.evaluate import AngleSyntaxError, parse_pair
    try:
        return tuple(parse_pair(v) for v in values)
    except AngleSyntaxError as exc:
        raise click.BadParameter(str(exc)) from None


def _triples(ctx, param, values):
    from sedris_light.evaluate import AngleSyntaxError, parse_triple
    try:
        return tuple(parse_triple(v) for v in values)
    except AngleSyntaxError as exc:
        raise click.BadParameter(str(exc)) from None


@click.command()
@click.argument("input")
@click.option("--light", "light_ids", multiple=True, metavar="ID", help="A light's id (repeatable; default: all).")
@click.option("--at", multiple=True, callback=_angle_pairs, metavar="H,V",
              help="Plane angles in radians, or with a deg suffix (repeatable).")
@click.option("--observer", "observers", multiple=True, callback=_triples, metavar="X,Y,Z",
              help="An observer position in the transmittal's SRF (repeatable).")
@click.option("--samples", type=click.Path(dir_okay=False), default=None, metavar="FILE.csv",
              help="Samples: a CSV with a header x,y,z or h,v.")
@click.option("--format", "output_format", type=click.Choice(["json", "csv"]), default="json", show_default=True)
@max_bytes_option
def evaluate(input, light_ids, at, observers, samples, output_format, max_bytes):
    """The intensity and colour an observer sees, per light and sample (SPEC 4)."""
    import numpy as np

    from sedris_light.evaluate import evaluate_light, read_samples_csv, samples_to_csv, samples_to_json
    given = [bool(at), bool(observers), samples is not None]
    if sum(given) != 1:
        raise click.UsageError("give exactly one of --at, --observer, --samples")
    options = EvaluateOptions(input, tuple(light_ids), at, observers, samples, output_format, max_bytes)
    loaded = _load(options.input, options.max_bytes)
    lights = _select(loaded.lights, options.light_ids, options.input)
    if options.at:
        kind, values = "angles", np.array(options.at, dtype=np.float64)
    elif options.observers:
        kind, values = "positions", np.array(options.observers, dtype=np.float64)
    else:
        kind, values = read_samples_csv(options.samples)
    results = [(light.source_id, evaluate_light(light, **{kind: values})) for light in lights]
    click.echo(samples_to_json(results) if options.output_format == "json" else samples_to_csv(results), nl=False)
    return 0


def _select(lights, ids, path):
    if not ids:
        if not lights:
            raise SedrisLightError(f"{path}: no lights (no Point has Light_Rendering_Properties)", path=path)
        return lights
    by_id = {}
    for light in lights:
        by_id.setdefault(light.source_id, light)
    missing = [i for i in ids if i not in by_id]
    if missing:
        known = ", ".join(sorted(by_id)[:10])
        raise SedrisLightError(f"{path}: no light with id {', '.join(map(repr, missing))} (lights: {known}"
                               f"{', …' if len(by_id) > 10 else ''})", path=path)
    return [by_id[i] for i in ids]


# --------------------------------------------------------------------------------------------------------- plot

@click.command()
@click.argument("input")
@click.option("--light", "light_id", required=True, metavar="ID", help="The light to draw.")
@click.option("-o", "--output", required=True, help="The picture to write (PNG).")
@max_bytes_option
def plot(input, light_id, output, max_bytes):
    """A picture of a light's intensity over (h, v), with the lobe's edge and its colours."""
    from sedris_light.plot import plot_lobe
    loaded = _load(input, max_bytes)
    (light,) = _select(loaded.lights, (light_id,), input)
    plot_lobe(light, output)
    click.echo(f"wrote {output}", err=True)
    return 0


def register(group: click.Group) -> None:
    for command in (convert, import_, evaluate, plot):
        group.add_command(command)
