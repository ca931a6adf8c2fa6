"""Evaluation speed and accuracy (docs/PERFORMANCE.md: the eval_* figures), as ratios measured in one run.

    python benchmarks/eval_bench.py [--n 10000000] [--threads 1] [--repeat 7] [--chunks] [--accuracy 3000]

Prints one ``name: value`` line per figure:

* eval_stream_ratio: the library's rate (sedris_light.pyramid.observer_intensity: intensity and colour source, no
  angles) for N observers in uniformly random directions and distances around one light with a 40 x 20 degree lobe
  that falls off linearly (min > 0), divided by the rate of a memory-streaming baseline over the same three float64
  arrays (``np.add(x, y, out=o); np.add(o, z, out=o)``), both with the same number of threads, best of --repeat
  runs taken in alternation. Both write into buffers allocated once (the first touch of fresh pages is not
  evaluation); eval_stream_ratio_fresh_output gives the library's rate with fresh outputs.
* eval_inside_stream_ratio: the same with every observer inside the lobe (the worst case: one arctangent a sample).
* eval_numpy_stream_ratio: the plain-numpy rule (atan2 of every sample, chunked) on the same arrays.
* eval_python_speedup: the library's rate over a plain Python loop (math.atan2 per sample, same semantics), timed
  on a slice of the arrays.
* eval_max_abs_error: the worst absolute error against the 50-digit reference in tests/mp_reference.py over random,
  near-axis, near-edge, behind and geocentric samples (excluding, as docs/EVALUATION.md does, 1e-12 rad about a jump).
* with --chunks: eval_chunk_<size>_stream_ratio for a range of chunk sizes (how DEFAULT_CHUNK was chosen).
"""
from __future__ import annotations

import argparse
import math
import os
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path[:0] = [ROOT, os.path.join(ROOT, "tests")]

from sedris_light import numerics  # noqa: E402
from sedris_light.behaviours import pyramid  # noqa: E402
from sedris_light.lights import Light, LightColour, Lobe  # noqa: E402

DIRECTION = (0.6, 0.48, 0.64)
POSITION = (10.0, 20.0, 30.0)


def bench_light(**overrides) -> Light:
    """The benchmark's light: a 40 x 20 degree lobe with a linear falloff from 0.9 to 0.2, a red secondary."""
    fields = dict(id="bench", pointer="/objects/0", position=POSITION, directional_class="Pyramid_Directional_Light",
                  lobe=Lobe(math.radians(40), math.radians(20), DIRECTION, (0.0, 0.0, 1.0)),
                  use_full_intensity=False, minimum_colour_intensity=0.2, invisible_behind=False,
                  primary=LightColour((1.0, 1.0, 1.0), 0.9), secondary=LightColour((1.0, 0.0, 0.0), 1.0))
    fields.update(overrides)
    return Light(**fields)


def observers_all_around(n: int, rng) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    directions = rng.standard_normal((3, n))
    directions /= np.linalg.norm(directions, axis=0)
    distances = rng.uniform(1.0, 1000.0, n)
    return tuple(np.ascontiguousarray(POSITION[k] + directions[k] * distances) for k in range(3))


def observers_inside(n: int, rng, light: Light) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    r, u, f = numerics.exact_frame(light.lobe.light_direction, light.lobe.vertical_axis)
    a, b = light.lobe.horizontal_width / 2, light.lobe.vertical_width / 2
    th = np.tan(rng.uniform(-a, a, n) * 0.999)
    tv = np.tan(rng.uniform(-b, b, n) * 0.999)
    distances = rng.uniform(1.0, 1000.0, n)
    return tuple(np.ascontiguousarray(POSITION[k] + distances * (f[k] + th * r[k] + tv * u[k])) for k in range(3))


class Streaming:
    """The memory-streaming baseline, split over ``threads`` threads like the library (numpy drops the GIL)."""

    def __init__(self, x, y, z, threads):
        self.arrays = (x, y, z)
        self.out = np.zeros_like(x)
        self.threads = threads
        self.pool = ThreadPoolExecutor(threads) if threads > 1 else None

    def _part(self, lo, hi):
        x, y, z = (a[lo:hi] for a in self.arrays)
        o = self.out[lo:hi]
        np.add(x, y, out=o)
        np.add(o, z, out=o)

    def __call__(self):
        n = self.out.shape[0]
        if self.pool is None:
            self._part(0, n)
            return
        bounds = np.linspace(0, n, self.threads + 1).astype(int)
        list(self.pool.map(lambda k: self._part(bounds[k], bounds[k + 1]), range(self.threads)))


def best_alternating(functions, repeat):
    """Best time of each function, run in alternation so that a noisy neighbour hits all alike."""
    for fn in functions:
        fn()                                   # warm up: compile, fault pages in
    best = [math.inf] * len(functions)
    for _ in range(repeat):
        for i, fn in enumerate(functions):
            t = time.perf_counter()
            fn()
            best[i] = min(best[i], time.perf_counter() - t)
    return best


def python_loop(light: Light, xs, ys, zs):
    """The rule per sample with math.atan2: the plain Python loop the product is compared with."""
    r, u, f = numerics.exact_frame(light.lobe.light_direction, light.lobe.vertical_axis)
    lx, ly, lz = light.position
    a, b = light.lobe.horizontal_width / 2, light.lobe.vertical_width / 2
    full, minimum = light.primary.full_intensity, light.minimum_colour_intensity
    out_value = light.secondary.full_intensity if minimum == 0 else minimum
    intensity, source = [], []
    for px, py, pz in zip(xs.tolist(), ys.tolist(), zs.tolist()):
        dx, dy, dz = px - lx, py - ly, pz - lz
        x = dx * r[0] + dy * r[1] + dz * r[2] + 0.0
        y = dx * u[0] + dy * u[1] + dz * u[2] + 0.0
        z = dx * f[0] + dy * f[1] + dz * f[2] + 0.0
        h, v = abs(math.atan2(x, z)), abs(math.atan2(y, z))
        if h < a and v < b:
            intensity.append(minimum + (1.0 - max(h / a, v / b)) * (full - minimum))
            source.append(1)
        else:
            intensity.append(out_value)
            source.append(2)
    return intensity, source


def accuracy_set(rng, count):
    """(light, observers) pairs: random, near the axis, near an edge, just behind, geocentric."""
    import mp_reference  # noqa: F401  (fail early if mpmath is missing)
    light = bench_light()
    geo = bench_light(position=(4.2e6, 1.1e6, 4.7e6), invisible_behind=True)
    behind = bench_light(lobe=Lobe(5.0, 4.0, DIRECTION, (0.0, 0.0, 1.0)), invisible_behind=False)
    sets = []
    k = max(1, count // 5)
    x, y, z = observers_all_around(k, rng)
    sets.append((light, np.column_stack([x, y, z])))
    r, u, f = numerics.exact_frame(DIRECTION, (0.0, 0.0, 1.0))
    offsets = rng.standard_normal((k, 2)) * 10.0 ** rng.uniform(-12, -1, (k, 1))
    sets.append((light, np.array(POSITION) + 50.0 * (f + offsets[:, :1] * r + offsets[:, 1:] * u)))
    a = light.lobe.horizontal_width / 2
    edge = a + rng.uniform(-1e-9, 1e-9, k)
    sets.append((light, np.array(POSITION) + 20.0 * (f + np.tan(edge)[:, None] * r
                                                     + rng.uniform(-0.1, 0.1, (k, 1)) * u)))
    tilt = rng.uniform(-1e-12, -1e-15, (k, 1))
    sets.append((behind, np.array(POSITION) + 3.0 * (tilt * f + rng.uniform(-1, 1, (k, 1)) * r
                                                     + rng.uniform(-1, 1, (k, 1)) * u)))
    gr, gu, gf = numerics.exact_frame(geo.lobe.light_direction, geo.lobe.vertical_axis)
    spread = rng.uniform(-0.3, 0.3, (k, 2))
    sets.append((geo, np.array(geo.position) + rng.uniform(0.5, 1.5, (k, 1))
                 * (gf + spread[:, :1] * gr + spread[:, 1:] * gu)))
    return sets


def max_error(sets):
    import mp_reference
    worst = 0.0
    counted = 0
    for light, observers in sets:
        intensity, source = pyramid.observer_intensity(light, observers)
        for k, observer in enumerate(observers):
            exact = mp_reference.exact_observer(light, observer)
            if exact.jump_distance <= 1e-12:
                continue
            counted += 1
            if source[k] != exact.source:
                return math.inf, counted
            worst = max(worst, abs(float(intensity[k]) - exact.intensity))
    return worst, counted


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=10_000_000)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--chunks", action="store_true", help="also sweep the kernel's chunk size")
    parser.add_argument("--accuracy", type=int, default=3000, help="samples in the accuracy set (0: skip)")
    parser.add_argument("--python-samples", type=int, default=200_000)
    args = parser.parse_args(argv)
    rng = np.random.default_rng(2024)
    light = bench_light()
    n = args.n
    out_i, out_s = np.zeros(n), np.zeros(n, np.uint8)

    def library(xs, ys, zs, chunk=pyramid.DEFAULT_CHUNK):
        return lambda: pyramid.observer_intensity(light, xs, ys, zs, out_intensity=out_i, out_source=out_s,
                                                   chunk=chunk, threads=args.threads)

    x, y, z = observers_all_around(n, rng)
    stream = Streaming(x, y, z, args.threads)
    t_lib, t_fresh, t_numpy, t_stream = best_alternating([
        library(x, y, z),
        lambda: pyramid.observer_intensity(light, x, y, z, threads=args.threads),
        lambda: pyramid.observer_intensity_numpy(light, x, y, z),
        stream], args.repeat)
    inside_fraction = float(np.mean(out_s == numerics.SOURCE_PRIMARY))
    print(f"eval_samples: {n}")
    print(f"eval_threads: {args.threads}")
    print(f"eval_chunk: {pyramid.DEFAULT_CHUNK}")
    print(f"eval_inside_fraction: {inside_fraction:.4f}")
    print(f"eval_samples_per_second: {n / t_lib:.4g}")
    print(f"eval_stream_samples_per_second: {n / t_stream:.4g}")
    print(f"eval_stream_ratio: {t_stream / t_lib:.3f}")
    print(f"eval_stream_ratio_fresh_output: {t_stream / t_fresh:.3f}")
    print(f"eval_numpy_stream_ratio: {t_stream / t_numpy:.3f}")

    if args.chunks:
        sizes = [256, 1024, 2048, 4096, 8192, 16384, 65536, 262144]
        times = best_alternating([library(x, y, z, size) for size in sizes] + [stream], args.repeat)
        for size, t in zip(sizes, times[:-1]):
            print(f"eval_chunk_{size}_stream_ratio: {times[-1] / t:.3f}")

    m = min(args.python_samples, n)
    t = time.perf_counter()
    python_loop(light, x[:m], y[:m], z[:m])
    t_python = (time.perf_counter() - t) / m
    print(f"eval_python_speedup: {t_python / (t_lib / n):.1f}")

    del x, y, z, stream
    x, y, z = observers_inside(n, rng, light)
    stream = Streaming(x, y, z, args.threads)
    t_inside, t_stream = best_alternating([library(x, y, z), stream], args.repeat)
    assert np.all(out_s == numerics.SOURCE_PRIMARY)
    print(f"eval_inside_samples_per_second: {n / t_inside:.4g}")
    print(f"eval_inside_stream_ratio: {t_stream / t_inside:.3f}")

    if args.accuracy:
        worst, counted = max_error(accuracy_set(rng, args.accuracy))
        print(f"eval_accuracy_samples: {counted}")
        print(f"eval_max_abs_error: {worst:.3g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
