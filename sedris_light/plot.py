"""The library side of ``sedris-light plot``: a picture of one light's lobe, for a content author to check at a glance.

Two panels over the plane angles (h, v), in degrees: what an observer sees (the colour times its intensity) and the
intensity alone with a colour bar; both with the lobe's edge (|h| = a, |v| = b) drawn. The window is square in
angle and covers the lobe and about as much again around it (all of [-180, 180] degrees for lobes wider than that
allows). Angle pairs that are no direction (docs/EVALUATION.md: one angle in front of the light's plane, the other behind it)
are grey.

matplotlib is an optional extra (``sedris-light[plot]``), imported only here and only when a plot is drawn; the
figure is rendered through its Agg canvas without pyplot, so no global backend or figure state is touched (the
rcParams only for the moment of drawing, and put back). Text is drawn as it is: the light's id is the author's,
never a formula or LaTeX.
"""
from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np

from .numerics import SOURCE_BLEND
from .atomic import check_target, write_with
from .behaviours import rule_for
from .errors import PlotError
from .lights import Light
from .paths import shown

#: Samples along each axis of the picture.
GRID = 401
_FORMATS = {".png": "png", ".svg": "svg", ".pdf": "pdf"}
_NO_DIRECTION_GREY = (0.55, 0.55, 0.55)


def plot_extent(light: Light) -> float:
    """Half the side of the square window, in radians: the lobe and its surroundings, at most pi."""
    if light.lobe is None:
        return math.pi
    half = max(light.lobe.horizontal_width, light.lobe.vertical_width) / 2
    return min(math.pi, 1.6 * half + math.radians(5))


def lobe_image(light: Light, grid: int = GRID) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, float]:
    """(angles, intensity, source, valid, extent) on a grid x grid window; rows are v, columns are h.

    ``intensity`` is NaN and ``source`` 0 where the pair is no direction (``valid`` False).
    """
    extent = plot_extent(light)
    angles = np.linspace(-extent, extent, grid)
    h, v = np.meshgrid(angles, angles)
    half_pi = math.pi / 2
    ah, av = np.abs(h), np.abs(v)
    valid = ((ah < half_pi) & (av < half_pi)) | ((ah > half_pi) & (av > half_pi)) | (ah == half_pi) | (av == half_pi)
    intensity = np.full(h.shape, np.nan)
    source = np.zeros(h.shape, np.uint8)
    values, codes, _ = rule_for(light.directional_class).from_angles(light, h[valid], v[valid])
    intensity[valid] = values
    source[valid] = codes
    return angles, intensity, source, valid, extent


def plot_lobe(light: Light, path: str | os.PathLike, *, force: bool = False) -> None:
    """Draw the light's intensity and colours over (h, v) with the lobe's edge, and write it to ``path``.

    The format follows the suffix: .png, .svg or .pdf. The file is written atomically; ``force`` replaces a
    read-only one.
    """
    fmt = _FORMATS.get(Path(os.fsdecode(path)).suffix.lower())
    if fmt is None:
        raise PlotError(f"cannot plot to {shown(path)}: give a .png, .svg or .pdf file", path=shown(path))
    check_target(path, force=force)  # before the drawing, which takes a second
    try:
        import matplotlib
        from matplotlib import colormaps
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
        from matplotlib.lines import Line2D
        from matplotlib.patches import Patch
    except ImportError:
        raise PlotError("plotting needs matplotlib: install sedris-light[plot]") from None

    angles, intensity, source, valid, extent = lobe_image(light)
    palette = np.array([(0.0, 0.0, 0.0), light.primary.rgb,
                        light.secondary.rgb if light.secondary is not None else (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)])
    seen = palette[source] * np.nan_to_num(intensity)[..., None]
    blended = source == SOURCE_BLEND
    if blended.any():   # the displayed colour of a blend: w·I_P·c_P + (1 − w)·I_S·c_S
        h, v = np.meshgrid(angles, angles)
        _, _, weight = rule_for(light.directional_class).from_angles(light, h[blended], v[blended])
        secondary = light.secondary or light.primary
        seen[blended] = (weight[:, None] * light.primary.full_intensity * np.array(light.primary.rgb) +
                         (1.0 - weight[:, None]) * secondary.full_intensity * np.array(secondary.rgb))
    seen[~valid] = _NO_DIRECTION_GREY
    deg = math.degrees(extent)
    box = (-deg, deg, -deg, deg)

    # Never LaTeX, whatever a matplotlibrc asks (text.usetex): the labels need none, it may not be installed,
    # and the caption holds the author's text.
    with matplotlib.rc_context({"text.usetex": False}):
        figure = Figure(figsize=(11, 5), layout="constrained")
        FigureCanvasAgg(figure)
        seen_axes, intensity_axes = figure.subplots(1, 2)
        seen_axes.imshow(np.clip(seen, 0, 1), origin="lower", extent=box, interpolation="nearest")
        seen_axes.set_title("what an observer sees (colour x intensity)")
        masked = np.ma.masked_invalid(intensity)
        cmap = colormaps["viridis"].with_extremes(bad=_NO_DIRECTION_GREY)
        image = intensity_axes.imshow(masked, origin="lower", extent=box, cmap=cmap, vmin=0.0,
                                      vmax=max(1.0, float(np.nanmax(intensity)) if valid.any() else 1.0),
                                      interpolation="nearest")
        figure.colorbar(image, ax=intensity_axes, label="intensity")
        intensity_axes.set_title("intensity")

        handles = [Patch(color=light.primary.rgb, label="primary"), Patch(color="black", label="none"),
                   Patch(color=_NO_DIRECTION_GREY, label="no direction")]
        if light.secondary is not None:
            handles.insert(1, Patch(color=light.secondary.rgb, label="secondary"))
        if light.lobe is not None:
            edge_h, edge_v, label = lobe_edge(light)
            for axes in (seen_axes, intensity_axes):
                axes.plot(np.degrees(edge_h), np.degrees(edge_v), color="tab:orange", linewidth=1.2)
            handles.append(Line2D([], [], color="tab:orange", label=label))
            planes = section_planes(light)
            for axes in (seen_axes, intensity_axes):
                for offset in planes:
                    a = math.degrees(light.lobe.horizontal_width / 2)
                    axes.plot([-min(a, deg), min(a, deg)], [math.degrees(offset)] * 2, color="tab:red",
                              linewidth=1.0, linestyle="--")
            if planes:
                handles.append(Line2D([], [], color="tab:red", linestyle="--",
                                      label="blend planes (v = U, v = L)" if len(planes) == 2 else
                                      "section plane (v = offset)"))
        for axes in (seen_axes, intensity_axes):
            axes.set_xlim(-deg, deg)
            axes.set_ylim(-deg, deg)
            axes.set_xlabel("h (degrees)")
            axes.set_ylabel("v (degrees)")
        seen_axes.legend(handles=handles, loc="lower left", fontsize="small", framealpha=0.8)
        # The light's id, drawn as it is: not read as mathtext, where ``$...$`` is a formula (``$\foo$`` made the
        # parser fail, ``$x^2$`` was drawn as x squared).
        figure.suptitle(_caption(light), parse_math=False, usetex=False)
        write_with(path, lambda tmp: figure.savefig(tmp, format=fmt, dpi=110), force=force)


def lobe_edge(light: Light, points: int = 721) -> tuple[np.ndarray, np.ndarray, str]:
    """The lobe's edge in plane angles (h, v) radians, and its legend: the rectangle |h| = a, |v| = b of a pyramid or
    a blend; the ellipse rho = 1 of a cone (theta(phi) = 1 / sqrt((cos phi / a)^2 + (sin phi / b)^2) about the axis,
    each direction then read as its plane angles)."""
    a = light.lobe.horizontal_width / 2
    b = light.lobe.vertical_width / 2
    if light.directional_class in ("Cone_Directional_Light", "Spot_Light") and a > 0 and b > 0:
        phi = np.linspace(0.0, 2.0 * math.pi, points)
        theta = np.minimum(math.pi, 1.0 / np.sqrt((np.cos(phi) / a) ** 2 + (np.sin(phi) / b) ** 2))
        x, y, z = np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)
        return np.arctan2(x, z), np.arctan2(y, z), "lobe edge (rho = 1)"
    return (np.array([-a, a, a, -a, -a]), np.array([-b, -b, b, b, -b]), "lobe edge (|h| = a, |v| = b)")


def section_planes(light: Light) -> tuple[float, ...]:
    """The plane offsets (v) that split a lobe into sections: a blend's upper and lower plane, a cone's plane."""
    if light.directional_class == "Blend_Directional_Light":
        return (light.upper_plane_angular_offset, light.lower_plane_angular_offset)
    if light.directional_class == "Cone_Directional_Light" and light.has_plane:
        return (light.plane_angular_offset,)
    return ()


def _caption(light: Light) -> str:
    name = light.source_id
    if light.lobe is None:
        return f"{name}: omnidirectional, primary at {light.primary.full_intensity:g} everywhere"
    lobe = light.lobe
    kind = {"Cone_Directional_Light": "cone", "Blend_Directional_Light": "blend",
            "Spot_Light": "spot"}.get(light.directional_class, "")
    falloff = ("blended between planes" if kind == "blend" else
               "full intensity in the lobe" if light.use_full_intensity else "linear falloff")
    behind = ", invisible behind" if light.invisible_behind else ""
    return (f"{name}: {math.degrees(lobe.horizontal_width):.4g}° x {math.degrees(lobe.vertical_width):.4g}° "
            f"{kind + ' ' if kind else ''}lobe, "
            f"{falloff}, full {light.primary.full_intensity:g}, min {light.minimum_colour_intensity:g}{behind}")
