"""Speed against accuracy for ways of evaluating a light (the speed-accuracy chart), and IES grid step against error.

    python benchmarks/methods.py [--n 10000000] [--accuracy 3000] [--repeat 5] [--chart docs/speed-accuracy.png]

Every method computes the intensity and colour per observer position from three coordinate arrays, for the
benchmark light of eval_bench.py (a 40 x 20 degree lobe falling off linearly from 0.9 to 0.2, a red secondary).
They differ in how they get the plane angles, and in their arithmetic:

* ``library``: sedris_light.pyramid.observer_intensity, the fused kernel (blocks of DEFAULT_CHUNK samples, tangent
  comparisons, one atan inside the lobe, double-double components near the poles);
* ``library_unchunked``: the same kernel over the whole array as one block (each pass streams all of it);
* ``numpy``: pyramid.observer_intensity_numpy, the rule written literally in numpy (atan2 of every sample);
* ``atan2_loop``: a plain compiled loop (numba), atan2 of each component pair, then the rules;
* ``float32``: the same loop in single precision, from float32 positions (what a float32 pipeline stores);
* ``acos``: the loop with h = acos(z / |(x, z)|), the angle from a normalised dot product, and v alike;
* ``poly_atan3`` / ``poly_atan1``: the loop with a polynomial arctangent (the cubic of Rajan et al. 2006, at most
  0.0015 rad = 0.09 degrees off; the linear pi/4 * t, at most 0.071 rad = 4.1 degrees off);
* ``python``: a plain Python loop, math.atan2 per sample (eval_bench.python_loop);
* ``osg``: OpenSceneGraph's light-point falloff (osgSim::DirectionalSector): per axis the intensity is linear in
  the cosine of the plane angle between cos(lobe half-angle) and cos(lobe half-angle + fade angle), and the two
  axes multiply. OSG has one fade angle for both axes, so the closest it comes to a SEDRIS lobe of half-widths
  a > b is a fade of b with lobe angles 2(a - b) and 0: full intensity only on the axis (vertically), the fade
  ending exactly on SEDRIS's edges. Outside, SEDRIS's rule, so the error is the shape of the falloff alone.

Throughput: samples per second over N observers in all directions around the light (eval_bench's set: 1.9% inside
the lobe), best of --repeat runs taken in alternation, one thread each (numba's serial loops; the library with
threads=1). The Python loop is timed on a slice. Worst error: the largest absolute intensity error against the
50-digit reference (tests/mp_reference.py) over eval_bench's accuracy set, random, near-axis, near-edge and
just-behind samples around a local light, with a band of samples 1e-12 to 0.1 rad either side of the lobe's edges
(the "local" set), and observers 0.5 to 1.5 m from a light at geocentric
coordinates (the "geocentric" set), leaving out, as docs/EVALUATION.md does, samples within 1e-12 rad of a jump. Colour is
counted apart: a method that misjudges an edge shows the wrong colour within some distance of it (the intensity on
both sides of this lobe's edges is 0.2, so the intensity error does not show it); ``_wrong_colour_<part>`` counts
those samples and ``_wrong_colour_edge_distance_<part>`` gives the farthest of them from a jump, in radians.

The IES panel: for the same lobe, every candidate grid step of sedris_light.usd.ies, the bilinear interpolation
error away from the lobe's jumps (ies.interpolation_error, in units of the primary full intensity) and the size of
the LM-63-2002 file at that step (ies.render_ies).

Prints ``method_<name>_samples_per_second``, ``method_<name>_max_abs_error`` (and ``_local``, ``_geocentric``),
``method_<name>_wrong_colour_<part>`` (and ``_edge_distance_<part>``), ``method_pareto_front`` and
``method_library_on_front`` (1 or 0), ``method_library_inside_samples_per_second`` (every observer inside the lobe:
the library's worst case; the other methods compute their angles for every sample anyway) and
``ies_step_<deg>_error`` / ``_bytes``, ``ies_tolerance_<e>_step``.
"""
from __future__ import annotations

import argparse
import math
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.dirname(HERE), os.path.join(os.path.dirname(HERE), "tests"), HERE]

import eval_bench  # noqa: E402  (the light, the observer sets, the timing loop and the Python loop)
from sedris_light import numerics  # noqa: E402
from sedris_light.behaviours import pyramid  # noqa: E402

LABELS = {
    "library": "sedris-light (fused kernel, chunked)",
    "library_unchunked": "same kernel, unchunked",
    "numpy": "plain numpy (atan2 per sample)",
    "atan2_loop": "compiled loop, atan2 per sample",
    "float32": "compiled loop, float32",
    "acos": "acos of a normalised dot product",
    "poly_atan3": "polynomial atan, cubic (0.09°)",
    "poly_atan1": "polynomial atan, linear (4.1°)",
    "python": "plain Python loop (math.atan2)",
    "osg": "OSG DirectionalSector (cosine falloff)",
}


SHORT = {"library": "sedris-light", "library_unchunked": "unchunked", "numpy": "numpy", "atan2_loop": "atan2 loop",
         "float32": "float32", "acos": "acos", "poly_atan3": "cubic atan", "poly_atan1": "linear atan",
         "python": "Python", "osg": "OSG"}


# -------------------------------------------------------------------------------------------------- the kernels

def _parameters(light, dtype=np.float64) -> np.ndarray:
    """One light as the loops read it: position, frame (correctly rounded, numerics.exact_frame), half-widths,
    the pyramid's values and the rule's outside value and colour."""
    r, u, f = numerics.exact_frame(light.lobe.light_direction, light.lobe.vertical_axis)
    outside = pyramid._outside(light)
    rng = light.light_extinguishing_range
    return np.array([*light.position, *r, *u, *f, light.lobe.horizontal_width / 2, light.lobe.vertical_width / 2,
                     float(light.use_full_intensity), light.minimum_colour_intensity, light.primary.full_intensity,
                     outside.intensity, float(outside.source), float(light.invisible_behind),
                     rng * rng if rng > 0 else math.inf], dtype=dtype)


def _kernels() -> dict:
    """The compiled loops, by method name (numba, compiled here: a few seconds)."""
    import numba

    jit = numba.njit(cache=False, nogil=True, fastmath=False)

    def loop_with(angles):
        """A plain loop: frame components, the method's |h| and |v|, then the rules literally."""
        @jit
        def kernel(px, py, pz, p, out_i, out_s):
            lx, ly, lz = p[0], p[1], p[2]
            a, b = p[12], p[13]
            use_full, minimum, full = p[14] != 0.0, p[15], p[16]
            out_value, out_source = p[17], np.uint8(p[18])
            invisible_behind, range_sq = p[19] != 0.0, p[20]
            for k in range(px.shape[0]):
                dx, dy, dz = px[k] - lx, py[k] - ly, pz[k] - lz
                x = dx * p[3] + dy * p[4] + dz * p[5] + 0.0
                y = dx * p[6] + dy * p[7] + dz * p[8] + 0.0
                z = dx * p[9] + dy * p[10] + dz * p[11] + 0.0
                if (invisible_behind and z < 0.0) or dx * dx + dy * dy + dz * dz > range_sq:
                    out_i[k] = 0.0
                    out_s[k] = 0
                    continue
                ah, av = angles(x, y, z)
                if ah < a and av < b:
                    out_i[k] = full if use_full else minimum + (1.0 - max(ah / a, av / b)) * (full - minimum)
                    out_s[k] = 1
                else:
                    out_i[k] = out_value
                    out_s[k] = out_source
        return kernel

    @jit
    def atan2_angles(x, y, z):
        return abs(math.atan2(x, z)), abs(math.atan2(y, z))

    @jit
    def acos_angles(x, y, z):
        nh, nv = math.sqrt(x * x + z * z), math.sqrt(y * y + z * z)
        ah = math.acos(min(1.0, max(-1.0, z / nh))) if nh > 0.0 else 0.0
        av = math.acos(min(1.0, max(-1.0, z / nv))) if nv > 0.0 else 0.0
        return ah, av

    def poly_angles(cubic):
        @jit
        def atan01(s):          # atan(s) for s in [0, 1]
            if cubic:
                return s * 0.7853981633974483 - s * (s - 1.0) * (0.2447 + 0.0663 * s)
            return s * 0.7853981633974483

        @jit
        def angle(c, z):        # |atan2(c, z)| for c >= 0, in [0, pi]
            if c == 0.0 and z >= 0.0:
                return 0.0
            t = abs(z)
            e = atan01(c / t) if c <= t else 1.5707963267948966 - atan01(t / c)
            return e if z >= 0.0 else math.pi - e

        @jit
        def angles(x, y, z):
            return angle(abs(x), z), angle(abs(y), z)
        return angles

    @jit
    def osg_loop(px, py, pz, p, out_i, out_s):
        lx, ly, lz = p[0], p[1], p[2]
        a, b = p[12], p[13]
        minimum, full = p[15], p[16]
        out_value, out_source = p[17], np.uint8(p[18])
        invisible_behind, range_sq = p[19] != 0.0, p[20]
        fade = min(a, b)
        cos_a, cos_b = math.cos(a), math.cos(b)                       # where the fade ends: SEDRIS's edges
        cos_lobe_h, cos_lobe_v = math.cos(a - fade), math.cos(b - fade)  # where it starts (OSG's lobe angles)
        for k in range(px.shape[0]):
            dx, dy, dz = px[k] - lx, py[k] - ly, pz[k] - lz
            x = dx * p[3] + dy * p[4] + dz * p[5] + 0.0
            y = dx * p[6] + dy * p[7] + dz * p[8] + 0.0
            z = dx * p[9] + dy * p[10] + dz * p[11] + 0.0
            if (invisible_behind and z < 0.0) or dx * dx + dy * dy + dz * dz > range_sq:
                out_i[k] = 0.0
                out_s[k] = 0
                continue
            nh, nv = math.sqrt(x * x + z * z), math.sqrt(y * y + z * z)
            cos_h = z / nh if nh > 0.0 else 1.0                        # the normalised projections' dot products
            cos_v = z / nv if nv > 0.0 else 1.0
            if cos_h > cos_a and cos_v > cos_b:
                azimuth = 1.0 if cos_h >= cos_lobe_h else (cos_h - cos_a) / (cos_lobe_h - cos_a)
                elevation = 1.0 if cos_v >= cos_lobe_v else (cos_v - cos_b) / (cos_lobe_v - cos_b)
                out_i[k] = minimum + azimuth * elevation * (full - minimum)
                out_s[k] = 1
            else:
                out_i[k] = out_value
                out_s[k] = out_source

    @jit
    def float32_loop(px, py, pz, p, out_i, out_s):
        # Everything in single precision: positions, light, frame, differences, angles and the falloff.
        one, zero = np.float32(1.0), np.float32(0.0)
        lx, ly, lz = p[0], p[1], p[2]
        a, b = p[12], p[13]
        use_full, minimum, full = p[14] != zero, p[15], p[16]
        out_value, out_source = p[17], np.uint8(p[18])
        invisible_behind, range_sq = p[19] != zero, p[20]
        for k in range(px.shape[0]):
            dx, dy, dz = px[k] - lx, py[k] - ly, pz[k] - lz
            x = dx * p[3] + dy * p[4] + dz * p[5] + zero
            y = dx * p[6] + dy * p[7] + dz * p[8] + zero
            z = dx * p[9] + dy * p[10] + dz * p[11] + zero
            if (invisible_behind and z < zero) or dx * dx + dy * dy + dz * dz > range_sq:
                out_i[k] = zero
                out_s[k] = 0
                continue
            ah, av = abs(math.atan2(x, z)), abs(math.atan2(y, z))
            if ah < a and av < b:
                out_i[k] = full if use_full else minimum + (one - max(ah / a, av / b)) * (full - minimum)
                out_s[k] = 1
            else:
                out_i[k] = out_value
                out_s[k] = out_source

    return {"atan2_loop": loop_with(atan2_angles), "acos": loop_with(acos_angles),
            "poly_atan3": loop_with(poly_angles(True)), "poly_atan1": loop_with(poly_angles(False)),
            "osg": osg_loop, "float32": float32_loop}


class Methods:
    """Each method as ``evaluate(name, light, x, y, z, out_i, out_s)``, all writing into given buffers."""

    def __init__(self):
        self.kernels = _kernels()

    def evaluate(self, name, light, x, y, z, out_i, out_s):
        if name == "library":
            pyramid.observer_intensity(light, x, y, z, out_intensity=out_i, out_source=out_s, threads=1)
        elif name == "library_unchunked":
            pyramid.observer_intensity(light, x, y, z, out_intensity=out_i, out_source=out_s, threads=1,
                                        chunk=max(1, x.shape[0]))
        elif name == "numpy":
            out_i[:], out_s[:] = pyramid.observer_intensity_numpy(light, x, y, z)
        elif name == "python":
            intensity, source = eval_bench.python_loop(light, x, y, z)
            out_i[:], out_s[:] = intensity, source
        elif name == "float32":
            self.kernels["float32"](x.astype(np.float32, copy=False), y.astype(np.float32, copy=False),
                                    z.astype(np.float32, copy=False), _parameters(light, np.float32), out_i, out_s)
        else:
            self.kernels[name](x, y, z, _parameters(light), out_i, out_s)


# ----------------------------------------------------------------------------------------------------- measuring

def throughputs(methods: Methods, n: int, repeat: int, python_samples: int) -> dict[str, float]:
    rng = np.random.default_rng(2024)
    light = eval_bench.bench_light()
    x, y, z = eval_bench.observers_all_around(n, rng)
    x32, y32, z32 = (c.astype(np.float32) for c in (x, y, z))     # a float32 pipeline stores them so
    out_i, out_i32, out_s = np.zeros(n), np.zeros(n, np.float32), np.zeros(n, np.uint8)
    names = ["library", "library_unchunked", "numpy", "atan2_loop", "float32", "acos", "poly_atan3", "poly_atan1",
             "osg"]

    def run(name):
        if name == "float32":
            return lambda: methods.evaluate(name, light, x32, y32, z32, out_i32, out_s)
        return lambda: methods.evaluate(name, light, x, y, z, out_i, out_s)
    times = eval_bench.best_alternating([run(name) for name in names], repeat)
    rates = {name: n / t for name, t in zip(names, times)}
    m = min(python_samples, n)
    start = time.perf_counter()
    eval_bench.python_loop(light, x[:m], y[:m], z[:m])
    rates["python"] = m / (time.perf_counter() - start)
    del x, y, z, x32, y32, z32
    x, y, z = eval_bench.observers_inside(n, rng, light)
    (t_inside,) = eval_bench.best_alternating([lambda: methods.evaluate("library", light, x, y, z, out_i, out_s)],
                                              repeat)
    rates["library_inside"] = n / t_inside
    return rates


def edge_band(rng, count: int):
    """(light, observers) around the benchmark light's four edges, log-uniformly 1e-12 to 0.1 rad from them (either
    side): how far from an edge a method still misjudges it."""
    light = eval_bench.bench_light()
    r, u, f = numerics.exact_frame(light.lobe.light_direction, light.lobe.vertical_axis)
    a, b = light.lobe.horizontal_width / 2, light.lobe.vertical_width / 2
    offset = 10.0 ** rng.uniform(-12, -1, count) * rng.choice([-1.0, 1.0], count)
    across = rng.uniform(-0.9, 0.9, count)
    horizontal = rng.random(count) < 0.5
    h = np.where(horizontal, a + offset, across * a) * rng.choice([-1.0, 1.0], count)
    v = np.where(horizontal, across * b, b + offset) * rng.choice([-1.0, 1.0], count)
    distance = rng.uniform(1.0, 100.0, (count, 1))
    direction = f + np.tan(h)[:, None] * r + np.tan(v)[:, None] * u
    return light, np.array(light.position) + distance * direction


def errors(methods: Methods, count: int) -> dict[str, dict[str, float]]:
    """Worst error of each method over the local and the geocentric parts of eval_bench's accuracy set (and, in
    the local part, a band about the lobe's edges)."""
    import mp_reference
    rng = np.random.default_rng(7)
    sets = eval_bench.accuracy_set(rng, count)
    parts = {"local": sets[:4] + [edge_band(rng, max(1, count // 5))], "geocentric": sets[4:]}
    worst: dict[str, dict[str, float]] = {name: {} for name in LABELS}
    counted = {}
    for part, part_sets in parts.items():
        references = []
        for light, observers in part_sets:
            exact = [mp_reference.exact_observer(light, o) for o in observers]
            keep = np.array([e.jump_distance > 1e-12 for e in exact])
            references.append((light, observers[keep], np.array([e.intensity for e, k in zip(exact, keep) if k]),
                               np.array([e.source for e, k in zip(exact, keep) if k], np.uint8),
                               np.array([e.jump_distance for e, k in zip(exact, keep) if k])))
        counted[part] = sum(len(r[2]) for r in references)
        for name in LABELS:
            largest = 0.0
            worst[name][f"wrong_colour_{part}"] = 0
            worst[name][f"wrong_colour_edge_distance_{part}"] = 0.0
            for light, observers, intensity, source, jump_distance in references:
                x, y, z = (np.ascontiguousarray(observers[:, k]) for k in range(3))
                out_i = np.zeros(len(x), np.float32 if name == "float32" else np.float64)
                out_s = np.zeros(len(x), np.uint8)
                methods.evaluate(name, light, x, y, z, out_i, out_s)
                error = np.abs(out_i.astype(np.float64) - intensity)
                largest = max(largest, float(error.max()) if error.size else 0.0)
                wrong = out_s != source
                worst[name][f"wrong_colour_{part}"] += int(wrong.sum())
                if wrong.any():
                    key = f"wrong_colour_edge_distance_{part}"
                    worst[name][key] = max(worst[name][key], float(jump_distance[wrong].max()))
            worst[name][part] = largest
    for name in LABELS:
        worst[name]["all"] = max(worst[name]["local"], worst[name]["geocentric"])
    worst["_counted"] = counted
    return worst


def pareto_front(points: dict[str, tuple[float, float]]) -> list[str]:
    """The methods no other method beats on both counts (at least as fast and at least as accurate, better at one),
    fastest first."""
    front = []
    for name, (rate, error) in points.items():
        dominated = any(r >= rate and e <= error and (r > rate or e < error)
                        for other, (r, e) in points.items() if other != name)
        if not dominated:
            front.append(name)
    return sorted(front, key=lambda name: -points[name][0])


def ies_steps():
    """[(step in degrees, interpolation error, file bytes)] for the benchmark lobe, every candidate step; the
    resolution limit; and the step ies_profile picks for two tolerances."""
    from sedris_light.usd import ies
    parameters = ies.ProfileParameters.of(eval_bench.bench_light())
    rows = []
    for step in ies.CANDIDATE_STEPS:
        grid = ies._grid(parameters, step)   # the grid ies_profile would write at this step
        error = ies.interpolation_error(parameters, step, grid)
        cs, gammas, values, _ = grid
        profile = ies.IesProfile(parameters, step, gammas, cs, values, error, 1.0)
        rows.append((step, error, len(ies.render_ies(profile).encode("ascii"))))
    choices = [(tolerance, ies.ies_profile(parameters, tolerance).step, style)
               for tolerance, style in ((0.05, "--"), (0.01, "-."))]
    return rows, ies.resolution_limit(parameters), choices


# ------------------------------------------------------------------------------------------------------ charting

FLOOR = 1e-17   # where an error of 0 is drawn on the log axis


def chart(path: str, rates: dict, worst: dict, front: list[str], ies_rows, ies_limit, n_samples: int,
          ies_choices) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(16, 8.2), gridspec_kw={"width_ratios": [1.5, 1]})
    colours = plt.get_cmap("tab10")
    for i, name in enumerate(LABELS):
        rate, overall, local = rates[name], max(worst[name]["all"], FLOOR), max(worst[name]["local"], FLOOR)
        colour = colours(i)
        ax.plot([rate, rate], [local, overall], color=colour, lw=1, alpha=0.6)
        ax.scatter([rate], [local], s=40, facecolors="none", edgecolors=[colour], zorder=3)
        notes = [f"{part}: {worst[name]['wrong_colour_edge_distance_' + part]:.0e} rad"
                 for part in ("local", "geocentric") if worst[name]["wrong_colour_" + part]]
        colour_note = f"; wrong colour up to {', '.join(notes)} from an edge" if notes else ""
        ax.scatter([rate], [overall], s=160 if name == "library" else 55, color=colour, zorder=4,
                   marker="*" if name == "library" else "o", edgecolors="black" if name in front else "none",
                   label=f"{LABELS[name]}: {rate:.2g}/s, error {worst[name]['all']:.1g}{colour_note}")
        ax.annotate(SHORT[name], (rate, overall), xytext=(6, -11 if name == "library_unchunked" else 5),
                    textcoords="offset points", fontsize=7.5, color=colour)
        if name == "library":
            inside = rates["library_inside"]
            ax.annotate("", xy=(inside, overall), xytext=(rate, overall),
                        arrowprops=dict(arrowstyle="->", color=colour, lw=1))
            ax.text(inside, overall / 9, f"← its rate with every observer inside the lobe: {inside:.2g}/s",
                    fontsize=7, color=colour)
    # The front, and the region it dominates (slower and less accurate than some point of it), shaded.
    front_points = sorted(((rates[n], max(worst[n]["all"], FLOOR)) for n in front), reverse=True)
    left, top = min(rates.values()) / 3, 3.0
    xs, ys = [front_points[0][0]], [top]
    for rate, error in front_points:
        xs += [rate, rate]
        ys += [ys[-1], error]
    xs.append(left)
    ys.append(ys[-1])
    xs, ys = xs[1:], ys[1:]
    xs, ys = [front_points[0][0]] + xs, [top] + ys
    ax.fill_between(xs, ys, top, step=None, color="grey", alpha=0.08, zorder=0)
    ax.plot(xs, ys, color="black", lw=1.2, ls="--", zorder=2,
            label="Pareto front: " + ", ".join(LABELS[n] for n in front) + " (the shaded region is dominated)")
    ax.axhline(1e-12, color="crimson", lw=1.2, label="accuracy bar: 1e-12")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_ylim(FLOOR / 3, 3.0)
    ax.set_xlim(left, max(rates.values()) * 3)
    ax.set_xlabel(f"throughput (samples per second, one thread, {n_samples / 1e6:g}M observers in all directions "
                  "around a 40°×20° lobe)")
    ax.set_ylabel("worst absolute intensity error (filled: local + geocentric; hollow: local only)")
    ax.set_title("Speed against accuracy: ways to evaluate a SEDRIS pyramid light")
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(0.0, -0.09), ncol=1, frameon=False)

    steps = [r[0] for r in ies_rows]
    ax2.plot(steps, [max(r[1], FLOOR) for r in ies_rows], "o-", color="tab:blue", label="interpolation error")
    ax2.set_xscale("log")
    ax2.set_yscale("log")
    ax2.invert_xaxis()
    ax2.set_xlabel("IES grid step (degrees, coarse to fine)")
    ax2.set_ylabel("bilinear error away from jumps (× primary full intensity)", color="tab:blue")
    ax2.axvline(ies_limit, color="grey", ls=":", label=f"resolution limit {ies_limit:.2g}° (half the smaller "
                "half-width)")
    for tolerance, chosen, style in ies_choices:
        ax2.axhline(tolerance * 0.85, color="tab:green", ls=style, lw=1,
                    label=f"--ies-tolerance {tolerance}: accepted below {0.85 * tolerance:.3g}, grid {chosen:g}°")
        ax2.axvline(chosen, color="tab:green", ls=style, lw=0.8)
    ax3 = ax2.twinx()
    ax3.plot(steps, [r[2] / 1e3 for r in ies_rows], "s-", color="tab:orange", label="file size")
    ax3.set_yscale("log")
    ax3.set_ylabel("LM-63-2002 file size (kB)", color="tab:orange")
    lines = ax2.get_legend_handles_labels()
    lines3 = ax3.get_legend_handles_labels()
    ax2.legend(lines[0] + lines3[0], lines[1] + lines3[1], fontsize=8, loc="upper left",
               bbox_to_anchor=(0.0, -0.09), frameon=False)
    ax2.set_title("IES profile of the same lobe: grid step, error, size")
    ax2.grid(True, which="major", alpha=0.3)
    fig.tight_layout()
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, path)
    plt.close(fig)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=10_000_000)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--accuracy", type=int, default=3000, help="samples in the accuracy set")
    parser.add_argument("--python-samples", type=int, default=200_000)
    parser.add_argument("--chart", default=None, help="write the chart to this PNG")
    args = parser.parse_args(argv)
    methods = Methods()
    rates = throughputs(methods, args.n, args.repeat, args.python_samples)
    worst = errors(methods, args.accuracy)
    counted = worst.pop("_counted")
    print(f"method_samples: {args.n}")
    print(f"method_accuracy_samples_local: {counted['local']}")
    print(f"method_accuracy_samples_geocentric: {counted['geocentric']}")
    for name in LABELS:
        print(f"method_{name}_samples_per_second: {rates[name]:.4g}")
        print(f"method_{name}_max_abs_error: {worst[name]['all']:.3g}")
        print(f"method_{name}_max_abs_error_local: {worst[name]['local']:.3g}")
        print(f"method_{name}_max_abs_error_geocentric: {worst[name]['geocentric']:.3g}")
        for part in ("local", "geocentric"):
            print(f"method_{name}_wrong_colour_{part}: {worst[name]['wrong_colour_' + part]}")
            print(f"method_{name}_wrong_colour_edge_distance_{part}: "
                  f"{worst[name]['wrong_colour_edge_distance_' + part]:.3g}")
    front = pareto_front({name: (rates[name], worst[name]["all"]) for name in LABELS})
    print(f"method_pareto_front: {' '.join(front)}")
    print(f"method_library_on_front: {int('library' in front)}")
    print(f"method_library_inside_samples_per_second: {rates['library_inside']:.4g}")
    rows, limit, choices = ies_steps()
    for step, error, size in rows:
        print(f"ies_step_{step:g}_error: {error:.3g}")
        print(f"ies_step_{step:g}_bytes: {size}")
    for tolerance, step, _ in choices:
        print(f"ies_tolerance_{tolerance:g}_step: {step:g}")
    if args.chart:
        chart(args.chart, rates, worst, front, rows, limit, args.n, choices)
        print(f"method_chart: {args.chart}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
