"""What two worker processes can give on this host (on demand): a CPU-bound loop alone, then two at once.

    python benchmarks/host_bench.py [--repeat 3]

Every parallel figure here (``--jobs 2`` of a batch, of a tiled conversion) is bounded by this: on a host whose
virtual CPUs contend (two vCPUs scheduled on less than two cores' worth of time), two processes each run slower
than one alone. Prints ``host_parallel_speedup``: the work of two loops over the wall time of running them side by
side, in units of one loop alone (2.0 on two free cores), best of --repeat.
"""
from __future__ import annotations

import argparse
import multiprocessing
import os
import platform
import subprocess
import time


def loop(_=None) -> float:
    start = time.perf_counter()
    total = 0
    for i in range(20_000_000):
        total += i * i
    return time.perf_counter() - start


def host() -> str:
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        model = next(line.split(":", 1)[1].strip() for line in out.splitlines() if line.startswith("Model name"))
    except (OSError, StopIteration):
        model = platform.processor() or platform.machine()
    return f"{model}, {os.cpu_count()} CPUs"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args(argv)
    print(f"host: {host()}; load {' '.join(f'{v:.2f}' for v in os.getloadavg())}")
    best_alone = best_pair = float("inf")
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        pool.map(abs, [0, 1])  # both workers started before any clock
        for _ in range(args.repeat):
            best_alone = min(best_alone, pool.apply(loop))
            start = time.perf_counter()
            pool.map(loop, [0, 1], chunksize=1)
            best_pair = min(best_pair, time.perf_counter() - start)
    print(f"one loop alone: {best_alone:.2f} s; two side by side: {best_pair:.2f} s")
    print(f"host_parallel_speedup: {2 * best_alone / best_pair:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
