"""Tiled stages against one layer (on demand, not in CI): converting and opening the same lights both ways.

    python benchmarks/tiles_bench.py                       # 100,000 lights
    python benchmarks/tiles_bench.py --lights 1000000      # the scale of SPEC 7
    python benchmarks/tiles_bench.py --repeat 3 --open-repeat 5        # best of repeated runs, for a busy machine
    python benchmarks/tiles_bench.py --sweep 1000,5000,10000,25000,50000 --lights 100000   # tile size against cost

Prints ``name: value`` lines, among them (SPEC 7's bars, at 1,000,000 lights, in brackets):

- ``tiled_convert_time_ratio`` [<= 0.5]: the tiled conversion with ``--jobs 2`` against the single-layer compact
  conversion of the same lights (wall time, same run); ``tiled_convert_time_ratio_jobs1`` the same with one job;
- ``tiled_peak_process_mb`` [<= 1536]: the largest resident set of any process of the tiled conversion (the
  parent, the fork server, each worker); ``tiled_peak_all_mb``: of all of them together, sampled;
- ``tiled_worker_parallel_speedup_before``/``_after``: what two processes give on this host for a tile's
  authoring (one tile alone, then two at once, as ``host_bench.py`` does with a loop; 2.0 on two free cores),
  measured before the conversions and after the openings: ``--jobs 2`` cannot beat ``--jobs 1`` by more;
- ``tiled_open_root_ratio`` [<= 0.01]: ``Usd.Stage.Open`` of the root with payloads unloaded and a traversal,
  against opening the single layer and traversing its lights; ``tiled_open_tile_ratio``: the root and one tile
  loaded; ``tiled_open_all_ratio`` [<= 1.0]: the root with every payload loaded and every light traversed.

The scene: usd_bench's airfield kinds of light (a dozen, each light with its own heading), spread over a square of
20 km (a regional database), with lights in memory (a list of Light records, built before any clock starts). Each
side runs in a fresh process; CPU times count every process of a side (the workers are reaped before the side
reports). The machine is shared: the host and the load average are printed with the figures, each side's best of
``--repeat`` runs (conversions, default 1) or ``--open-repeat`` runs (openings, default 3) is kept, and the CPU-time
ratios are printed besides the wall-time ones (other load inflates wall time far more than CPU time).
"""
from __future__ import annotations

import argparse
import json
import math
import os
import random
import resource
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))
LSR = "LOCAL_SPACE_RECTANGULAR_3D"
SIDE_KM = 20.0


def build_lights(count: int, seed: int = 2024):
    from usd_bench import KINDS
    from sedris_light.lights import Light, LightColour, Lobe
    rng = random.Random(seed)
    half = SIDE_KM * 500.0
    lights = []
    for i in range(count):
        directional, widths, use_full, minimum, invisible, primary, secondary, candela = KINDS[i % len(KINDS)]
        heading = rng.uniform(0, 2 * math.pi)
        d = (math.cos(heading), math.sin(heading), 0.05)
        n = math.hypot(*d)
        lobe = Lobe(widths[0], widths[1], (d[0] / n, d[1] / n, d[2] / n), (0.0, 0.0, 1.0)) if directional else None
        lights.append(Light(id=f"light-{i:07d}", pointer=f"/objects/{i}",
                            position=(rng.uniform(-half, half), rng.uniform(-half, half), rng.uniform(0, 5)),
                            directional_class="Pyramid_Directional_Light" if lobe else "Light_Rendering_Properties",
                            lobe=lobe, use_full_intensity=use_full if lobe else False,
                            minimum_colour_intensity=minimum if lobe else 0.0,
                            invisible_behind=invisible if lobe else False, primary=LightColour(*primary),
                            secondary=LightColour(*secondary) if secondary else None, candela_value=candela))
    return lights


# -- memory of a process tree ----------------------------------------------------------------------------------------

def _tree(root: int) -> list[int]:
    children: dict[int, list[int]] = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as fh:
                parent = int(fh.read().rsplit(")", 1)[1].split()[1])
        except (OSError, ValueError, IndexError):
            continue
        children.setdefault(parent, []).append(int(entry))
    out, stack = [], [root]
    while stack:
        pid = stack.pop()
        out.append(pid)
        stack += children.get(pid, [])
    return out


def _rss(pid: int) -> int:
    try:
        with open(f"/proc/{pid}/statm") as fh:
            return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, IndexError):
        return 0


class Sampler(threading.Thread):
    """The resident set of this process and its descendants, every 20 ms: the largest of one process, and of
    their sum."""

    def __init__(self):
        super().__init__(daemon=True)
        self.stop = threading.Event()
        self.largest = self.total = 0

    def run(self) -> None:
        while not self.stop.is_set():
            sizes = [_rss(pid) for pid in _tree(os.getpid())]
            self.largest = max(self.largest, max(sizes))
            self.total = max(self.total, sum(sizes))
            self.stop.wait(0.02)

    def __enter__(self):
        self.start()
        return self

    def __exit__(self, *exc):
        self.stop.set()
        self.join()


def _cpu() -> float:
    me, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return me.ru_utime + me.ru_stime + children.ru_utime + children.ru_stime


# -- one side, in a fresh process --------------------------------------------------------------------------------------

def side(kind: str, count: int, out: Path, jobs: int, tile_size: int) -> dict:
    import pxr.Usd  # noqa: F401  (imports before the clocks)
    import sedris_light.usd  # noqa: F401
    from sedris_light.usd import LightGroup, write_stage
    from sedris_light.usd import tiles
    if kind.startswith("open"):
        return _open(kind, out)
    lights = build_lights(count)
    group = LightGroup("region", LSR, lights)
    options = dict(sources=["region.json"], version="bench")
    with Sampler() as sampler:
        start, cpu = time.perf_counter(), _cpu()
        if kind == "single":
            write_stage([group], out, **options)
        else:
            summary = tiles.write_tiled_stage([tiles.tiled_group(group)], out, tile_size=tile_size, jobs=jobs,
                                              **options)
            from multiprocessing import forkserver
            forkserver._forkserver._stop()  # its workers' CPU time reaches this process's children once it is reaped
        seconds = time.perf_counter() - start
        cpu_seconds = _cpu() - cpu
    result = {"seconds": seconds, "cpu_seconds": cpu_seconds, "largest_rss": sampler.largest,
              "total_rss": sampler.total, "self_maxrss": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024,
              "children_maxrss": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024}
    if kind != "single":
        result["tiles"] = len(summary.tile_files)
        result["tile_bytes"] = sum(p.stat().st_size for p in summary.tile_files)
    result["file_bytes"] = out.stat().st_size
    return result


def _open(kind: str, out: Path) -> dict:
    from pxr import Sdf, Usd, UsdLux
    start, cpu = time.perf_counter(), time.process_time()
    if kind == "open":
        stage = Usd.Stage.Open(str(out))
    else:
        stage = Usd.Stage.Open(str(out), Usd.Stage.LoadNone)
        if kind == "open_tile":
            world = stage.GetPrimAtPath("/World")
            first = next(iter(next(iter(world.GetChildren())).GetAllChildren()))
            stage.Load(first.GetPath())
        elif kind == "open_all":
            stage.Load(Sdf.Path("/World"))
    lights = sum(1 for prim in stage.Traverse() if prim.IsA(UsdLux.SphereLight))
    return {"seconds": time.perf_counter() - start, "cpu_seconds": time.process_time() - cpu, "lights": lights,
            "maxrss": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024}


def run_side(kind: str, count: int, out: Path, jobs: int = 1, tile_size: int = 0) -> dict:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(REPO)] + ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else []))
    done = subprocess.run([sys.executable, __file__, "--side", kind, "--lights", str(count), "--out", str(out),
                           "--jobs", str(jobs), "--tile-size", str(tile_size)], env=env, capture_output=True,
                          text=True)
    if done.returncode:
        raise RuntimeError(f"side {kind} failed:\n{done.stderr[-3000:]}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def host() -> str:
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        return next(line.split(":", 1)[1].strip() for line in out.splitlines() if line.startswith("Model name"))
    except (OSError, StopIteration):
        return "unknown"


def _mb(n: float) -> float:
    return round(n / 1e6, 1)


def _best(runs: list[dict]) -> dict:
    """The fastest of repeated runs of one side (other load on a shared machine only ever adds), with the
    smallest peak."""
    best = dict(min(runs, key=lambda r: r["seconds"]))
    best["cpu_seconds"] = min(r["cpu_seconds"] for r in runs)
    for key in ("largest_rss", "total_rss", "children_maxrss", "maxrss"):
        if key in best:
            best[key] = min(r[key] for r in runs)
    return best


_TILE_JOB = None


def _author_a_tile(tile_size: int) -> float:
    """Author one tile of ``tile_size`` lights in this process (a worker of the pool below); its wall time."""
    global _TILE_JOB
    from sedris_light.usd import tiles
    if _TILE_JOB is None or len(_TILE_JOB[1].lights) != tile_size:
        lights = build_lights(tile_size)
        context = tiles._Context(".usdc", "compact", "bench", None, None, False, False, {}, None)
        _TILE_JOB = (context, tiles._Job(0, LSR, (0.0, 0.0, 0.0), lights, [f"L{i}" for i in range(tile_size)],
                                         list(range(tile_size))))
    start = time.perf_counter()
    tiles.author_tile(*_TILE_JOB)
    return time.perf_counter() - start


def worker_parallel_speedup(tile_size: int, repeat: int = 3) -> float:
    """What two processes give on this host for the tiled conversion's own work (host_bench's measure with a tile's
    authoring instead of a loop): one tile alone, then one in each of two processes at once; 2.0 on two free
    cores, best of ``repeat``. A tiled conversion with two jobs can be no faster than its one-job CPU time over this."""
    import multiprocessing
    alone = pair = float("inf")
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        pool.map(_author_a_tile, [tile_size, tile_size], chunksize=1)  # lights built, USD loaded, before any clock
        for _ in range(repeat):
            alone = min(alone, pool.apply(_author_a_tile, (tile_size,)))
            start = time.perf_counter()
            pool.map(_author_a_tile, [tile_size, tile_size], chunksize=1)
            pair = min(pair, time.perf_counter() - start)
    return 2 * alone / pair


def measure(count: int, tile_size: int, repeat: int = 1, open_repeat: int = 3) -> dict:
    with tempfile.TemporaryDirectory(prefix="tiles-bench-") as folder:
        folder = Path(folder)
        single = folder / "single.usdc"
        figures = {"lights": count, "tile_size": tile_size, "host": host(),
                   "load_average_before": " ".join(f"{v:.2f}" for v in os.getloadavg())}
        figures["tiled_worker_parallel_speedup_before"] = round(worker_parallel_speedup(tile_size), 2)
        runs: dict[str, list] = {"single": [], "tiled_jobs1": [], "tiled_jobs2": []}
        for k in range(repeat):  # the sides in turn, each into a fresh target (every tile written every time)
            runs["single"].append(run_side("single", count, single))
            runs["tiled_jobs1"].append(run_side("tiled", count, folder / f"t1_{k}.usdc", jobs=1,
                                                tile_size=tile_size))
            runs["tiled_jobs2"].append(run_side("tiled", count, folder / f"t2_{k}.usdc", jobs=2,
                                                tile_size=tile_size))
        runs = {side: _best(r) for side, r in runs.items()}
        root = folder / "t1_0.usdc"
        opens: dict[str, list] = {"open_single": [], "open_root": [], "open_tile": [], "open_all": []}
        for _ in range(open_repeat):
            opens["open_single"].append(run_side("open", count, single))
            for kind in ("open_root", "open_tile", "open_all"):
                opens[kind].append(run_side(kind, count, root))
        figures["open_single_all_runs_s"] = [round(r["seconds"], 3) for r in opens["open_single"]]
        figures["open_all_all_runs_s"] = [round(r["seconds"], 3) for r in opens["open_all"]]
        opens = {kind: _best(r) for kind, r in opens.items()}
        figures["load_average_after"] = " ".join(f"{v:.2f}" for v in os.getloadavg())
        figures["tiled_worker_parallel_speedup_after"] = round(worker_parallel_speedup(tile_size), 2)
    s, t1, t2 = runs["single"], runs["tiled_jobs1"], runs["tiled_jobs2"]
    figures.update({
        "single_seconds": round(s["seconds"], 2), "single_cpu_seconds": round(s["cpu_seconds"], 2),
        "single_peak_mb": _mb(s["largest_rss"]),
        "tiled_jobs1_seconds": round(t1["seconds"], 2), "tiled_jobs1_cpu_seconds": round(t1["cpu_seconds"], 2),
        "tiled_jobs2_seconds": round(t2["seconds"], 2), "tiled_jobs2_cpu_seconds": round(t2["cpu_seconds"], 2),
        "tiled_convert_time_ratio": round(t2["seconds"] / s["seconds"], 3),
        "tiled_convert_time_ratio_jobs1": round(t1["seconds"] / s["seconds"], 3),
        "tiled_convert_cpu_ratio_jobs2": round(t2["cpu_seconds"] / s["cpu_seconds"], 3),
        "tiled_peak_process_mb": _mb(max(t2["largest_rss"], t2["children_maxrss"])),
        "tiled_peak_all_mb": _mb(t2["total_rss"]),
        "tiled_jobs1_peak_process_mb": _mb(t1["largest_rss"]),
        "tiles": t2["tiles"], "single_file_mb": _mb(s["file_bytes"]), "tiles_mb": _mb(t2["tile_bytes"]),
        "open_single_seconds": round(opens["open_single"]["seconds"], 3),
        "open_root_seconds": round(opens["open_root"]["seconds"], 4),
        "open_tile_seconds": round(opens["open_tile"]["seconds"], 4),
        "open_all_seconds": round(opens["open_all"]["seconds"], 3),
        "open_all_peak_mb": _mb(opens["open_all"]["maxrss"]),
        "open_single_peak_mb": _mb(opens["open_single"]["maxrss"]),
        "open_single_cpu_seconds": round(opens["open_single"]["cpu_seconds"], 3),
        "open_all_cpu_seconds": round(opens["open_all"]["cpu_seconds"], 3),
        "tiled_open_all_cpu_ratio": round(opens["open_all"]["cpu_seconds"] / opens["open_single"]["cpu_seconds"], 3),
        "tiled_open_root_ratio": round(opens["open_root"]["seconds"] / opens["open_single"]["seconds"], 4),
        "tiled_open_tile_ratio": round(opens["open_tile"]["seconds"] / opens["open_single"]["seconds"], 4),
        "tiled_open_all_ratio": round(opens["open_all"]["seconds"] / opens["open_single"]["seconds"], 3),
    })
    assert opens["open_all"]["lights"] == opens["open_single"]["lights"] == count
    return figures


def sweep(count: int, sizes: list[int]) -> list[dict]:
    """Tile size against the cost of writing (one job: CPU time, peak) and of opening (root, one tile, all)."""
    rows = []
    with tempfile.TemporaryDirectory(prefix="tiles-sweep-") as folder:
        for size in sizes:
            root = Path(folder) / f"tiled_{size}.usdc"
            w = run_side("tiled", count, root, jobs=1, tile_size=size)
            o = {k: run_side(k, count, root) for k in ("open_root", "open_tile", "open_all")}
            rows.append({"tile_size": size, "tiles": w["tiles"], "write_cpu_s": round(w["cpu_seconds"], 2),
                         "write_wall_s": round(w["seconds"], 2), "write_peak_mb": _mb(w["largest_rss"]),
                         "open_root_s": round(o["open_root"]["seconds"], 4),
                         "open_tile_s": round(o["open_tile"]["seconds"], 4),
                         "open_all_s": round(o["open_all"]["seconds"], 3),
                         "open_all_cpu_s": round(o["open_all"]["cpu_seconds"], 3),
                         "open_all_peak_mb": _mb(o["open_all"]["maxrss"]),
                         "load": " ".join(f"{v:.2f}" for v in os.getloadavg())})
            print(json.dumps(rows[-1]), flush=True)
    return rows


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lights", type=int, default=100_000)
    parser.add_argument("--tile-size", type=int, default=0, help="lights per tile (default: the library's)")
    parser.add_argument("--sweep", default=None, help="comma-separated tile sizes to compare")
    parser.add_argument("--repeat", type=int, default=1, help="runs of each conversion (the best kept)")
    parser.add_argument("--open-repeat", type=int, default=3, help="runs of each opening (the best kept)")
    parser.add_argument("--side", default=None, help=argparse.SUPPRESS)
    parser.add_argument("--out", type=Path, default=None, help=argparse.SUPPRESS)
    parser.add_argument("--jobs", type=int, default=1, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.side:
        print(json.dumps(side(args.side, args.lights, args.out, args.jobs, args.tile_size)))
        return 0
    if args.sweep:
        print(f"host: {host()}")
        sweep(args.lights, [int(v) for v in args.sweep.split(",")])
        return 0
    from sedris_light.usd.tiles import DEFAULT_TILE_SIZE
    figures = measure(args.lights, args.tile_size or DEFAULT_TILE_SIZE, args.repeat, args.open_repeat)
    for name, value in figures.items():
        print(f"{name}: {value}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
