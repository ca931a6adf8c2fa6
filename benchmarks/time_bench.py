"""What a time costs: the 10M-observer evaluation given a time, against the same evaluation without one.

    python benchmarks/time_bench.py [--n 10000000] [--repeat 5] [--quick]

The light and observers are eval_bench's (a 40 x 20 degree lobe with a linear falloff; observers in every direction
at 1 m to 1 km). Both sides call the public :func:`sedris_light.evaluation.evaluate_light` on the same N x 3 array,
best of --repeat runs taken in alternation (the machine is shared; other load only ever adds time). Prints one
``name: value`` line per figure:

* eval_time_overhead_steady: the bench light with no time behaviour, given t, over the same without t, minus 1;
* eval_time_overhead_turning: the bench light flashing (on at the t used) and rotating, given t, over the same light
  without t (steady) — the time turns the lobe, so different samples fall inside it: this is the cost of the
  same amount of work, the turn itself costing nothing per sample;
* eval_time_overhead_moving: the bench light moving, given t (its observers' offsets taken in double-double, one
  extra pass over the observers), over the same without t;
* eval_time_overhead: the largest of the three (the bar: <= 0.10).

Each figure compares user CPU time (see :func:`best_alternating_cpu`); ``..._wall`` gives the same by the wall clock.

:func:`measure` returns the same figures as a dict, for benchmarks/run.py.
"""
from __future__ import annotations

import argparse
import dataclasses
import math
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.dirname(HERE), HERE]
if __name__ == "__main__":
    # One compiled-kernel thread unless told otherwise (as benchmarks/run.py runs every area): idle worker threads
    # that spin after a parallel region would bill their CPU time to whichever side runs next.
    os.environ.setdefault("NUMBA_NUM_THREADS", "1")

from eval_bench import bench_light, observers_all_around  # noqa: E402
from sedris_light.evaluation import evaluate_light  # noqa: E402
from sedris_light.lights import Flashing, Moving  # noqa: E402

#: The time the timed side is evaluated at: large (the digits-keeping path is the one timed) and with the flasher on.
T = 123456.25


def variants():
    """(figure suffix, light evaluated with a time, light evaluated without one)."""
    from sedris_light.behaviours import timing
    steady = bench_light()
    turning = dataclasses.replace(steady, flashing=Flashing(2.0, 0.0, 1.5), rotating_period=30.0)
    assert timing.is_on(turning, T)
    moving = dataclasses.replace(steady, moving=Moving(3.3, 1.0, (0.6, 0.0, 0.8)))
    # The side without a time evaluates the light as it stands at T (turned, moved), so both sides do the same
    # work per sample and the difference is what the time itself costs.
    return [("steady", steady, steady),
            ("turning", turning, dataclasses.replace(timing.light_at(turning, T), flashing=None, rotating_period=None)),
            ("moving", moving, dataclasses.replace(timing.light_at(moving, T), moving=None))]


def best_alternating_cpu(functions, repeat):
    """(best user CPU time, best wall time) of each function, run in alternation after a warm-up.

    User CPU time (this process's, all threads) is the figure. On the shared development machine the wall clock
    also counts the time the process waits for a core, and the kernel time is dominated by zeroing the fresh pages
    of each call's output arrays (the same allocations on both sides); for identical calls both varied several-fold
    between runs, the user time by a few percent.
    """
    for fn in functions:
        fn()
    best = [[math.inf, math.inf] for _ in functions]
    for _ in range(repeat):
        for i, fn in enumerate(functions):
            user, wall = os.times().user, time.perf_counter()
            fn()
            best[i][0] = min(best[i][0], os.times().user - user)
            best[i][1] = min(best[i][1], time.perf_counter() - wall)
    return [tuple(b) for b in best]


def measure(n: int = 10_000_000, repeat: int = 5, seed: int = 2024) -> dict[str, float]:
    """The eval_time_overhead figures (see the module's docstring)."""
    rng = np.random.default_rng(seed)
    positions = np.column_stack(observers_all_around(n, rng))
    figures: dict[str, float] = {}
    for name, with_time, without_time in variants():
        # Observers around where the light stands at T (the moving light has travelled ~400 km by then).
        observers = positions + (np.asarray(without_time.position) - np.asarray(with_time.position))
        (timed, timed_wall), (untimed, untimed_wall) = best_alternating_cpu([
            lambda: evaluate_light(with_time, positions=observers, t=T),
            lambda: evaluate_light(without_time, positions=observers)], repeat)
        figures[f"eval_time_overhead_{name}"] = timed / untimed - 1.0
        figures[f"eval_time_overhead_{name}_wall"] = timed_wall / untimed_wall - 1.0
        del observers
    figures["eval_time_overhead"] = max(v for k, v in figures.items() if not k.endswith("_wall"))
    return figures


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=10_000_000)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--quick", action="store_true", help="3 runs each (still 10M observers: fewer sit in cache)")
    args = parser.parse_args(argv)
    n, repeat = (args.n, 3) if args.quick else (args.n, args.repeat)
    print(f"eval_time_samples: {n}")
    for name, value in measure(n, repeat).items():
        print(f"{name}: {value:.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
