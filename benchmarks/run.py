"""Every performance figure of docs/PERFORMANCE.md in one run, with their bars.

    python benchmarks/run.py            # full: 100,000 lights to convert and parse, the chart rewritten
    python benchmarks/run.py --quick    # a few minutes: 10,000 lights (still 10M observers), no chart
    python benchmarks/run.py --threads 2 --only eval,parse --chart out.png

Each area runs in its own fresh process, which measures its figure and its baseline side by side, in alternation,
best of several runs (the machine is shared; other load only ever adds time):

* ``eval``    benchmarks/eval_bench.py: eval_stream_ratio (bar >= 0.35), eval_inside_stream_ratio (no bar),
              eval_python_speedup (bar >= 50), eval_max_abs_error (bar <= 1e-12);
* ``lobes``   benchmarks/lobes_bench.py: eval_cone_stream_ratio and eval_blend_stream_ratio (bars >= 0.35), the
              same 10M-observer measurement for a Cone and a Blend light, and their worst errors (bars <= 1e-12);
* ``time``    benchmarks/time_bench.py: eval_time_overhead (bar <= 0.10), the extra cost of evaluating at a time;
* ``convert`` benchmarks/usd_bench.py (its sides each in a fresh process of their own):
              convert_sdf_time_ratio and convert_sdf_memory_ratio (the flat layout; bars <= 1.5),
              convert_compact_time_ratio (bar <= 0.25), convert_compact_memory_ratio (bar <= 0.35) and
              open_compact_ratio (bar <= 0.5);
* ``parse``   benchmarks/parse_bench.py: parse_json_ratio (bar <= 3.0), parse_xml_ratio (bar <= 1.5);
* ``methods`` benchmarks/methods.py: throughput and worst error of the evaluation methods, the Pareto front
              (method_library_on_front: bar = 1), the IES grid steps; with a chart path, the chart;
* ``batch``   benchmarks/batch_bench.py: files per second of ``sedris-light validate`` with --jobs 1 and 2
              (1,000 sample files, 200 quick; no bar);
* ``host``    benchmarks/host_bench.py: host_parallel_speedup, what two processes give on this host (no bar);
* ``srf``     benchmarks/srf_bench.py --convert 100000: srf_convert_overhead (bar <= 0.05), srf_convert_share;
* ``tiles``   benchmarks/tiles_bench.py --lights 1000000: tiled_convert_time_ratio (bar <= 0.5),
              tiled_open_root_ratio (<= 0.01), tiled_open_all_ratio (<= 1.0), tiled_peak_process_mb (<= 1536);
* ``scale``   benchmarks/scale_bench.py (100,000 and 1,000,000 lights, four layouts, every command; about two hours
              and 20 GB of disk): scale_validate_json_ratio (bar <= 3), every scale_<command>_time_ratio (<= 1.2),
              scale_tiled_convert_time_ratio (<= 0.5: the tiled convert against --tiles none, reading included).

``srf``, ``tiles`` and ``scale`` run in the full mode only (or when named with --only): their bars are at a million
lights. A figure printed with a tag (``scale_evaluate_time_ratio[xml-top]: ...``) is held to the bar of its name.

A fresh process per area keeps one area's heap (10M-sample arrays, a 100,000-light model) from slowing the next.

Threads: ``--threads N`` (default 1) sets NUMBA_NUM_THREADS=N for every child and passes ``--threads N`` to the
evaluation benchmark, which runs the library with ``threads=N`` and splits the streaming baseline over N threads
(numpy drops the GIL in np.add); OMP/OpenBLAS/MKL are pinned to one thread (np.add never uses them anyway). One
thread is the default because on the 2-vCPU development machine two threads measured no faster (docs/EVALUATION.md).

Prints every child's ``name: value`` lines as they come, then ``bar_<name>: pass|FAIL (value op bar)`` for each bar
and a summary; exits 1 when a bar fails or a figure is missing, 0 otherwise.
"""
from __future__ import annotations

import argparse
import operator
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent

#: name -> (comparison, bar). method_library_on_front is the chart's requirement (the library's method is on the
#: Pareto front), checked like the others.
BARS = {
    "eval_stream_ratio": (">=", 0.35),
    "eval_python_speedup": (">=", 50.0),
    "eval_max_abs_error": ("<=", 1e-12),
    "eval_cone_stream_ratio": (">=", 0.35),
    "eval_blend_stream_ratio": (">=", 0.35),
    "eval_cone_max_abs_error": ("<=", 1e-12),
    "eval_blend_max_abs_error": ("<=", 1e-12),
    "eval_time_overhead": ("<=", 0.10),
    "convert_compact_time_ratio": ("<=", 0.25),
    "convert_compact_memory_ratio": ("<=", 0.35),
    "open_compact_ratio": ("<=", 0.5),
    "convert_sdf_time_ratio": ("<=", 1.5),
    "convert_sdf_memory_ratio": ("<=", 1.5),
    "parse_json_ratio": ("<=", 3.0),
    "parse_xml_ratio": ("<=", 1.5),
    "method_library_on_front": (">=", 1.0),
    "srf_convert_overhead": ("<=", 0.05),
    "tiled_convert_time_ratio": ("<=", 0.5),
    "tiled_open_root_ratio": ("<=", 0.01),
    "tiled_open_all_ratio": ("<=", 1.0),
    "tiled_peak_process_mb": ("<=", 1536.0),
    "scale_validate_json_ratio": ("<=", 3.0),
    "scale_tiled_convert_time_ratio": ("<=", 0.5),
    **{f"scale_{command}_time_ratio": ("<=", 1.2) for command in ("validate", "evaluate", "convert", "import")},
}
#: Figures that must be printed, bar or not.
REQUIRED = ["eval_stream_ratio", "eval_inside_stream_ratio", "eval_python_speedup", "eval_max_abs_error",
            "eval_cone_stream_ratio", "eval_blend_stream_ratio", "eval_time_overhead",
            "convert_sdf_time_ratio", "convert_sdf_memory_ratio", "convert_compact_time_ratio",
            "convert_compact_memory_ratio", "open_compact_ratio", "parse_json_ratio", "parse_xml_ratio"]
_COMPARE = {">=": operator.ge, "<=": operator.le}
SECTIONS = ("eval", "lobes", "time", "convert", "parse", "methods", "batch", "host", "srf", "tiles", "scale")
#: Areas a quick run leaves out unless named (their bars are at a million lights).
FULL_ONLY = ("srf", "tiles", "scale")


def area(figure: str) -> str:
    """The area (section) that prints a figure: its name's first word, or its first two for the lobes and time."""
    first_two = "_".join(figure.split("_")[:2])
    if first_two in ("eval_cone", "eval_blend", "eval_lobes"):
        return "lobes"
    if first_two == "eval_time":
        return "time"
    if first_two == "open_compact":
        return "convert"
    return {"method": "methods", "tiled": "tiles"}.get(figure.split("_")[0], figure.split("_")[0])


def commands(quick: bool, threads: int, chart: str | None) -> dict[str, list[str]]:
    """The child command line of each area, for a quick or a full run."""
    py = sys.executable
    lights = "10000" if quick else "100000"
    methods = [py, str(HERE / "methods.py"), "--n", "2000000" if quick else "10000000",
               "--repeat", "2" if quick else "5", "--accuracy", "500" if quick else "3000",
               "--python-samples", "50000" if quick else "200000"]
    if chart:
        methods += ["--chart", chart]
    return {
        # N = 10M observers in both modes: smaller arrays sit in cache and flatter the streaming baseline.
        "eval": [py, str(HERE / "eval_bench.py"), "--n", "10000000", "--threads", str(threads),
                 "--repeat", "3" if quick else "7", "--accuracy", "1000" if quick else "5000",
                 "--python-samples", "100000" if quick else "300000"],
        "lobes": [py, str(HERE / "lobes_bench.py"), "--n", "10000000", "--threads", str(threads),
                  "--repeat", "3" if quick else "7", "--accuracy", "400" if quick else "2000"],
        "time": [py, str(HERE / "time_bench.py")] + (["--quick"] if quick else []),
        "convert": [py, str(HERE / "usd_bench.py"), "--lights", lights, "--repeat", "2" if quick else "3"],
        "parse": [py, str(HERE / "parse_bench.py"), "--lights", lights, "--repeat", "5"],
        "methods": methods,
        "batch": [py, str(HERE / "batch_bench.py"), "--files", "200" if quick else "1000"],
        "host": [py, str(HERE / "host_bench.py")],
        "srf": [py, str(HERE / "srf_bench.py"), "--n", "1000000", "--convert", "20000" if quick else "100000"],
        "tiles": [py, str(HERE / "tiles_bench.py"), "--lights", "100000" if quick else "1000000",
                  "--open-repeat", "2"],
        "scale": [py, str(HERE / "scale_bench.py")] + (["--sizes", "10000,100000"] if quick else []),
    }


def child_environment(threads: int) -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(REPO)] + ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else []))
    env["NUMBA_NUM_THREADS"] = str(threads)
    for name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        env[name] = "1"
    env["PYTHONUNBUFFERED"] = "1"
    return env


def run_section(name: str, command: list[str], env: dict[str, str], figures: dict[str, str]) -> bool:
    """Run one area, echoing its lines and collecting its figures; False if it failed."""
    start = time.perf_counter()
    process = subprocess.Popen(command, stdout=subprocess.PIPE, text=True, env=env, cwd=REPO)
    assert process.stdout is not None
    for line in process.stdout:
        line = line.rstrip("\n")
        print(line, flush=True)
        key, sep, value = line.partition(": ")
        if sep and key and " " not in key:
            figures[key] = value.strip()
    code = process.wait()
    print(f"section_{name}_seconds: {time.perf_counter() - start:.1f}", flush=True)
    if code != 0:
        print(f"section_{name}: FAILED (exit {code})", flush=True)
        return False
    return True


def _number(text: str) -> float:
    return float(text.split()[0])


def check_bars(figures: dict[str, str], only: list[str]) -> list[str]:
    """Print one bar line per bar of the areas run; return what fails (a bar missed, a figure missing)."""
    failed = [f"{name} (missing)" for name in REQUIRED if area(name) in only and name not in figures]
    for name, (op, bar) in BARS.items():
        if area(name) not in only:
            continue
        tagged = [key for key in figures if key == name or key.startswith(name + "[")]
        if not tagged:
            print(f"bar_{name}: FAIL (missing)")
            if f"{name} (missing)" not in failed:
                failed.append(f"{name} (missing)")
            continue
        for key in tagged:
            value = _number(figures[key])
            ok = _COMPARE[op](value, bar)
            print(f"bar_{key}: {'pass' if ok else 'FAIL'} ({figures[key]} {op} {bar:g})")
            if not ok:
                failed.append(key)
    return failed


def machine() -> str:
    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as fh:
            model = next((line.split(":", 1)[1].strip() for line in fh if line.startswith("model name")), model)
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} CPUs, Python {platform.python_version()}"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="10,000 lights instead of 100,000; no chart")
    parser.add_argument("--threads", type=int, default=1, help="threads for the evaluation and its baseline")
    parser.add_argument("--only", default=None, help=f"comma-separated areas: {', '.join(SECTIONS)} (default: all; "
                        f"--quick leaves out {', '.join(FULL_ONLY)})")
    parser.add_argument("--chart", default=None,
                        help="write the chart here (default: docs/speed-accuracy.png in a full run, none in --quick)")
    parser.add_argument("--no-chart", action="store_true", help="do not write the chart")
    args = parser.parse_args(argv)
    if args.only is None:
        only = [s for s in SECTIONS if not (args.quick and s in FULL_ONLY)]
    else:
        only = [s.strip() for s in args.only.split(",") if s.strip()]
    unknown = set(only) - set(SECTIONS)
    if unknown:
        parser.error(f"unknown areas: {', '.join(sorted(unknown))}")
    chart = None if args.no_chart else (args.chart or (None if args.quick else str(REPO / "docs" /
                                                                                   "speed-accuracy.png")))
    start = time.perf_counter()
    print(f"run_mode: {'quick' if args.quick else 'full'}")
    print(f"run_threads: {args.threads}")
    print(f"run_machine: {machine()}")
    print(f"run_load_average: {' '.join(f'{x:.2f}' for x in os.getloadavg())}", flush=True)
    figures: dict[str, str] = {}
    env = child_environment(args.threads)
    crashed = [name for name, command in commands(args.quick, args.threads, chart).items()
               if name in only and not run_section(name, command, env, figures)]
    print(f"run_seconds: {time.perf_counter() - start:.0f}")
    failed = check_bars(figures, only)
    failed += [f"section {name} failed" for name in crashed]
    if failed:
        print(f"bars: FAIL ({len(failed)}): {', '.join(failed)}")
        return 1
    print("bars: all pass")
    return 0


if __name__ == "__main__":
    sys.exit(main())
