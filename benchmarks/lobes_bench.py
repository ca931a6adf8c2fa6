"""Cone and Blend evaluation speed, as ratios to the memory-streaming baseline measured in the same run.

    python benchmarks/lobes_bench.py [--n 10000000] [--threads 1] [--repeat 5] [--accuracy 2000]

The same measurement as eval_bench.py's eval_stream_ratio (same observers in all directions around a 40 x 20 degree
lobe, same streaming baseline, same threads, outputs allocated once, best of --repeat runs in alternation), for a
Cone_Directional_Light (a linear falloff to min 0.2, a plane splitting the lobe at 0.05 rad, a red secondary) and a
Blend_Directional_Light (the DRM's approach-slope planes U = 0.027, L = -0.044 rad). Prints ``name: value`` lines:

* eval_cone_stream_ratio, eval_blend_stream_ratio: the fused kernels' rate over the baseline's (bar >= 0.35).
* eval_cone_numpy_stream_ratio, eval_blend_numpy_stream_ratio: the plain-numpy references on the same arrays.
* eval_lobes_pyramid_stream_ratio: the pyramid's kernel on the same arrays in the same run, for comparison.
* eval_cone_max_abs_error, eval_blend_max_abs_error (with --accuracy): the worst error of the kernels against the
  50-digit reference in tests/mp_reference_lobes.py over random, near-axis, near-edge, near-plane and geocentric
  samples, leaving out 1e-12 rad about a jump as the accuracy rule does.

:func:`figures` returns the same as a dict for a caller in-process; benchmarks/run.py runs this script as its
``lobes`` area.
"""
from __future__ import annotations

import argparse
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path[:0] = [ROOT, os.path.join(ROOT, "tests"), HERE]

from eval_bench import POSITION, Streaming, best_alternating, bench_light, observers_all_around  # noqa: E402
from sedris_light import numerics  # noqa: E402
from sedris_light.behaviours import blend, cone  # noqa: E402
from sedris_light.behaviours import pyramid as pyramid_rule  # noqa: E402


def cone_light(**overrides):
    fields = dict(directional_class="Cone_Directional_Light", has_plane=True, plane_angular_offset=0.05)
    fields.update(overrides)
    return bench_light(**fields)


def blend_light(**overrides):
    fields = dict(directional_class="Blend_Directional_Light", upper_plane_angular_offset=0.027,
                  lower_plane_angular_offset=-0.044, minimum_colour_intensity=0.0)
    fields.update(overrides)
    return bench_light(**fields)


def accuracy_sets(rng, light, count):
    """(light, observers): random directions, near the axis, near the lobe's edge, near a plane that splits the
    lobe, and geocentric with 1 m offsets."""
    import dataclasses
    k = max(1, count // 5)
    r, u, f = numerics.exact_frame(light.lobe.light_direction, light.lobe.vertical_axis)
    a, b = light.lobe.horizontal_width / 2, light.lobe.vertical_width / 2
    x, y, z = observers_all_around(k, rng)
    sets = [(light, np.column_stack([x, y, z]))]
    offsets = rng.standard_normal((k, 2)) * 10.0 ** rng.uniform(-12, -1, (k, 1))
    sets.append((light, np.array(POSITION) + 50.0 * (f + offsets[:, :1] * r + offsets[:, 1:] * u)))
    near = 1 + rng.choice([-1, 1], k) * 10.0 ** rng.uniform(-11, -3, k)
    if light.directional_class == "Cone_Directional_Light":
        phi = rng.uniform(0, 2 * math.pi, k)
        theta = near / np.hypot(np.cos(phi) / a, np.sin(phi) / b)
        edge = np.cos(theta)[:, None] * f + np.sin(theta)[:, None] * (np.cos(phi)[:, None] * r
                                                                      + np.sin(phi)[:, None] * u)
        planes = np.full(k, light.plane_angular_offset)
    else:
        edge = f + np.tan(near * a)[:, None] * r + rng.uniform(-1, 1, (k, 1)) * math.tan(b) * u
        planes = rng.choice([light.upper_plane_angular_offset, light.lower_plane_angular_offset], k)
    sets.append((light, np.array(POSITION) + 20.0 * edge))
    v = planes + rng.choice([-1, 1], k) * 10.0 ** rng.uniform(-11, -3, k)
    across = rng.uniform(-0.3, 0.3, (k, 1))
    sets.append((light, np.array(POSITION) + 30.0 * (across * r + np.sin(v)[:, None] * u + np.cos(v)[:, None] * f)))
    geo = dataclasses.replace(light, position=(4.2e6, 1.1e6, 4.7e6))
    spread = rng.uniform(-0.3, 0.3, (k, 2))
    sets.append((geo, np.array(geo.position) + rng.uniform(0.5, 1.5, (k, 1))
                 * (f + spread[:, :1] * r + spread[:, 1:] * u)))
    return sets


def max_error(module, exact, sets):
    worst, counted = 0.0, 0
    for light, observers in sets:
        intensity, source, _ = module.observers_fast(light, observers)
        for k, observer in enumerate(observers):
            want = exact(light, observer)
            if want.jump_distance <= 1e-12:
                continue
            counted += 1
            if source[k] != want.source:
                return math.inf, counted
            worst = max(worst, abs(float(intensity[k]) - want.intensity))
    return worst, counted


def figures(n: int = 10_000_000, threads: int = 1, repeat: int = 5, accuracy: int = 2000, seed: int = 2024
            ) -> dict[str, str]:
    """The figures of this benchmark, by name (values formatted as printed)."""
    rng = np.random.default_rng(seed)
    x, y, z = observers_all_around(n, rng)
    stream = Streaming(x, y, z, threads)
    out = (np.zeros(n), np.zeros(n, np.uint8), np.zeros(n))
    lights = {"cone": (cone, cone_light()), "blend": (blend, blend_light())}
    calls = []
    for module, light in lights.values():
        calls.append(lambda m=module, lt=light: m.observers_fast(lt, x, y, z, threads=threads, out=out))
        calls.append(lambda m=module, lt=light: m.observers_reference(lt, x, y, z))
    # The pyramid's kernel on the same arrays, for comparison within the run (it writes no weight array).
    pyramid = bench_light()
    pyramid_out = (np.zeros(n), np.zeros(n, np.uint8))
    calls.append(lambda: pyramid_rule.observer_intensity(pyramid, x, y, z, out_intensity=pyramid_out[0],
                                                     out_source=pyramid_out[1], threads=threads))
    times = best_alternating(calls + [stream], repeat)
    t_stream = times[-1]
    result = {"eval_lobes_samples": str(n), "eval_lobes_threads": str(threads),
              "eval_lobes_pyramid_stream_ratio": f"{t_stream / times[-2]:.3f}"}
    for i, name in enumerate(lights):
        result[f"eval_{name}_stream_ratio"] = f"{t_stream / times[2 * i]:.3f}"
        result[f"eval_{name}_numpy_stream_ratio"] = f"{t_stream / times[2 * i + 1]:.3f}"
    if accuracy:
        import mp_reference_lobes as mpl
        for name, (module, light), exact in (("cone", lights["cone"], mpl.exact_cone_observer),
                                             ("blend", lights["blend"], mpl.exact_blend_observer)):
            worst, counted = max_error(module, exact, accuracy_sets(rng, light, accuracy))
            result[f"eval_{name}_accuracy_samples"] = str(counted)
            result[f"eval_{name}_max_abs_error"] = f"{worst:.3g}"
    return result


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=10_000_000)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--accuracy", type=int, default=2000, help="samples in each accuracy set (0: skip)")
    args = parser.parse_args(argv)
    for name, value in figures(args.n, args.threads, args.repeat, args.accuracy).items():
        print(f"{name}: {value}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
