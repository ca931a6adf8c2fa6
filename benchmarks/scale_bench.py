"""Scale: every command on a regional database of 100,000 and 1,000,000 lights, as a user runs them (SPEC 7).

    python benchmarks/scale_bench.py                  # 100,000 and 1,000,000 lights (some 20 GB of disk, an hour)
    python benchmarks/scale_bench.py --sizes 20000,200000 --commands validate
    python benchmarks/scale_bench.py --keep DIR       # the generated files stay in DIR (reused when present)

The transmittals are generated, streamed to disk (never one object in memory): ``n`` copies of the seed's light on
a 1 m grid, ids ``L0000000``..., in four layouts: JSON with the lights at the top level and the colour table first;
JSON with every light inside one ``Aggregate_Geometry`` and the table after the lights; and the same two in XML.
Each command runs in a fresh process (``python -m sedris_light_cli.main``), measured from outside: wall time, CPU
time of the process tree (its children's rusage), and peak resident memory of the whole tree (the sum over its
processes, polled every 20 ms from /proc). Printed, per command and layout:

* ``scale_<command>_memory_per_light``: (peak RSS at the largest size - peak RSS of the same command on a 10-light
  file) / lights, bytes a light (SPEC 7: a small table a light; the target for validate is <= 200 bytes);
* ``scale_<command>_time_ratio``: CPU time per light at the largest size / at the smallest (bar <= 1.2: linear),
  the smallest measured before and after the largest and its faster run kept (the host's speed drifts);
* ``scale_validate_json_ratio``: validate's CPU time against ``json.loads`` of the same file with the cycle
  collector paused, in a fresh process of the same run (bar <= 3);
* ``scale_validate_jobs_speedup``: validate's wall time over ``validate --jobs N``'s (N: ``--jobs``, default 2),
  the same file in the same run (no bar: it is bounded by what two processes get on the host; the JSON layouts
  are split, XML is checked in one process).
* ``scale_tiled_convert_time_ratio``: at the largest size, ``convert``'s wall time (a tiled stage above 100,000
  lights, ``--jobs`` N workers, default the CPU count) over ``convert_single``'s (``--tiles none``: one layer),
  the same file in the same run: SPEC 7's bar (<= 0.5 with two jobs) as a user meets it, reading included
  (``tiles_bench.py`` measures it with the lights already in memory).

The commands: ``validate FILE``; ``validate_jobs``: ``validate --jobs N FILE``; ``evaluate FILE --light <the middle
light> --at 0,0`` (one light of the file);
``convert FILE -o OUT.usdc`` (the default layout and tiling); ``convert_single``: the same with ``--tiles none``;
``import OUT.usdc -o BACK.json``.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
SEED = REPO / "samples" / "pyramid-example-1.json"
CLI = [sys.executable, "-m", "sedris_light_cli.main"]
LAYOUTS = ("json-top", "json-container-tables-after", "xml-top", "xml-container-tables-after")
COMMANDS = ("validate", "validate_jobs", "evaluate", "convert", "convert_single", "import")


# -- generating ------------------------------------------------------------------------------------------------------

def _seed() -> tuple[dict, dict]:
    tree = json.loads(SEED.read_text())
    point, palette = tree["objects"]
    return point, palette


def write_json(path: Path, n: int, container: bool, tables_after: bool) -> None:
    """``n`` lights as JSON, one light a line, written as they are made."""
    point, palette = _seed()
    template = json.dumps(point, separators=(",", ":"))
    head, tail = template.split('"id":"L"', 1)
    location = '"coordinates":[0.0,0.0,0.0]'
    assert tail.count(location) == 1
    with open(path, "w", encoding="utf-8") as fh:
        fh.write('{"format":"sedris-light/1","name":"scale","srf":"LOCAL_SPACE_RECTANGULAR_3D","objects":[\n')
        if not tables_after:
            fh.write(json.dumps(palette, separators=(",", ":")) + ",\n")
        if container:
            fh.write('{"class":"Aggregate_Geometry","id":"region","components":[\n')
        for i in range(n):
            coordinates = f'"coordinates":[{float(i % 1000)!r},{float(i // 1000)!r},0.0]'
            fh.write(("," if i else "") + head + f'"id":"L{i:07d}"' + tail.replace(location, coordinates) + "\n")
        if container:
            fh.write("]}")
        if tables_after:
            fh.write(("," if n or container else "") + json.dumps(palette, separators=(",", ":")))
        fh.write("]}\n")


def write_xml(path: Path, n: int, container: bool, tables_after: bool) -> None:
    """The same lights as XML."""
    from sedris_light.formats import xml_format
    point, palette = _seed()
    light = xml_format.write({"format": "sedris-light/1", "objects": [point]}).decode("utf-8")
    body = light.split("\n", 2)[2].rsplit("</Transmittal>", 1)[0]   # the Point's element, indented
    table = xml_format.write({"format": "sedris-light/1", "objects": [palette]}).decode("utf-8")
    table = table.split("\n", 2)[2].rsplit("</Transmittal>", 1)[0]
    assert body.count('id="L"') == 1 and body.count('coordinates="0.0 0.0 0.0"') == 1
    with open(path, "w", encoding="utf-8") as fh:
        fh.write('<?xml version="1.0" encoding="UTF-8"?>\n<Transmittal format="sedris-light/1" name="scale" '
                 'srf="LOCAL_SPACE_RECTANGULAR_3D">\n')
        if not tables_after:
            fh.write(table)
        if container:
            fh.write('<Aggregate_Geometry id="region">\n')
        for i in range(n):
            fh.write(body.replace('id="L"', f'id="L{i:07d}"', 1)
                     .replace('coordinates="0.0 0.0 0.0"', f'coordinates="{float(i % 1000)!r} {float(i // 1000)!r} 0.0"'))
        if container:
            fh.write("</Aggregate_Geometry>\n")
        if tables_after:
            fh.write(table)
        fh.write("</Transmittal>\n")


def generate(folder: Path, n: int, layout: str) -> Path:
    encoding, _, rest = layout.partition("-")
    path = folder / f"scale-{n}-{layout}.{encoding}"
    if not path.exists():
        writer = write_json if encoding == "json" else write_xml
        tmp = path.with_suffix(".partial")
        writer(tmp, n, container="container" in rest, tables_after="after" in rest)
        tmp.rename(path)
    return path


# -- measuring -------------------------------------------------------------------------------------------------------

def _tree_rss(root: int) -> int:
    """Resident bytes of a process and all its descendants now (Linux /proc), 0 once it is gone."""
    total = 0
    stack = [root]
    seen = set()
    while stack:
        pid = stack.pop()
        if pid in seen:
            continue
        seen.add(pid)
        try:
            with open(f"/proc/{pid}/statm") as fh:
                total += int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
            for task in os.listdir(f"/proc/{pid}/task"):
                with open(f"/proc/{pid}/task/{task}/children") as fh:
                    stack.extend(int(c) for c in fh.read().split())
        except (OSError, ValueError):
            continue
    return total


def run(argv: list[str], cwd: Path | None = None) -> dict:
    """One command in a fresh process: wall and CPU seconds (of the whole tree), peak tree RSS in bytes."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    started = time.perf_counter()
    process = subprocess.Popen(argv, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    peak = 0
    done = threading.Event()

    def poll() -> None:
        nonlocal peak
        while not done.is_set():
            peak = max(peak, _tree_rss(process.pid))
            done.wait(0.02)
    poller = threading.Thread(target=poll, daemon=True)
    poller.start()
    _, err = process.communicate()
    done.set()
    poller.join()
    wall = time.perf_counter() - started
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if process.returncode not in (0,):
        raise SystemExit(f"{' '.join(map(str, argv))} exited {process.returncode}: {err.decode()[-2000:]}")
    return {"wall": wall, "cpu": cpu, "peak": peak}


_LOADS = """
import gc, json, sys, time
data = open(sys.argv[1], "rb").read()
gc.disable()
started = time.process_time()
json.loads(data)
print(time.process_time() - started)
"""


def loads_cpu(path: Path) -> float:
    """CPU seconds of json.loads of the file with the collector paused, in a fresh process."""
    done = subprocess.run([sys.executable, "-c", _LOADS, str(path)], capture_output=True, text=True, check=True)
    return float(done.stdout.strip())


def show(command: str, got: dict, n: int) -> None:
    print(f"  {command:13s} wall {got['wall']:8.1f} s  cpu {got['cpu']:8.1f} s  peak "
          f"{got['peak'] / 1e6:8.1f} MB  ({got['cpu'] / n * 1e6:.1f} us a light)", flush=True)


def command_argv(command: str, path: Path, n: int, work: Path, jobs: int | None) -> list[str]:
    stage = work / f"{path.stem}.usdc"
    if command == "validate":
        return [*CLI, "validate", str(path)]
    if command == "validate_jobs":
        return [*CLI, "validate", "--jobs", str(jobs or 2), str(path)]
    if command == "evaluate":
        return [*CLI, "evaluate", str(path), "--light", f"L{n // 2:07d}", "--at", "0,0"]
    if command == "convert":
        argv = [*CLI, "convert", str(path), "-o", str(stage), "-q", "--force"]
        return argv + (["--jobs", str(jobs)] if jobs else [])
    if command == "convert_single":
        return [*CLI, "convert", str(path), "-o", str(work / f"{path.stem}-single.usdc"), "-q", "--force",
                "--tiles", "none"]
    # The default limits: they guard time, and must let a database of this scale through.
    return [*CLI, "import", str(stage), "-o", str(work / f"{path.stem}-back.json"), "-q", "--force"]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="100000,1000000", help="light counts, smallest first")
    parser.add_argument("--layouts", default=",".join(LAYOUTS))
    parser.add_argument("--commands", default=",".join(COMMANDS))
    parser.add_argument("--jobs", type=int, default=None,
                        help="--jobs for convert (default: the command's) and validate_jobs (default 2)")
    parser.add_argument("--keep", type=Path, default=None, help="a folder for the generated files (kept)")
    args = parser.parse_args(argv)
    sizes = [int(s) for s in args.sizes.split(",")]
    layouts = [s for s in args.layouts.split(",") if s]
    commands = [s for s in args.commands.split(",") if s]
    folder = args.keep or Path(tempfile.mkdtemp(prefix="sedris-scale-"))
    folder.mkdir(parents=True, exist_ok=True)
    host = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as fh:
            host = next(line.split(":", 1)[1].strip() for line in fh if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    print(f"host: {host}, {os.cpu_count()} CPUs, load {os.getloadavg()[0]:.2f}; python {platform.python_version()}")
    try:
        for layout in layouts:
            tiny = generate(folder, 10, layout)
            baseline = {c: run(command_argv(c, tiny, 10, folder, args.jobs))["peak"] for c in commands}
            results: dict[str, dict[int, dict]] = {c: {} for c in commands}
            for n in sizes:
                path = generate(folder, n, layout)
                print(f"{layout} {n:,} lights: {path.stat().st_size / 1e6:,.0f} MB", flush=True)
                for command in commands:
                    got = run(command_argv(command, path, n, folder, args.jobs))
                    results[command][n] = got
                    show(command, got, n)
                if "validate" in commands and layout.startswith("json"):
                    loads = loads_cpu(path)
                    ratio = results["validate"][n]["cpu"] / loads
                    print(f"  json.loads (paused) cpu {loads:.1f} s; scale_validate_json_ratio[{layout},{n}]: "
                          f"{ratio:.2f}", flush=True)
                    if n == sizes[-1] and layout == "json-top":
                        print(f"scale_validate_json_ratio: {ratio:.3f}")
            for n in sizes if {"validate", "validate_jobs"} <= set(commands) else ():
                speedup = results["validate"][n]["wall"] / results["validate_jobs"][n]["wall"]
                tag = "" if layout == "json-top" else f"[{layout}]"
                print(f"scale_validate_jobs_speedup{tag}[{n}]: {speedup:.2f}", flush=True)
            small, large = sizes[0], sizes[-1]
            if {"convert", "convert_single"} <= set(commands):
                tag = "" if layout == "json-top" else f"[{layout}]"
                ratio = results["convert"][large]["wall"] / results["convert_single"][large]["wall"]
                print(f"scale_tiled_convert_time_ratio{tag}: {ratio:.3f} (--jobs {args.jobs or os.cpu_count()}, "
                      f"{large:,} lights)", flush=True)
            if len(sizes) > 1:
                # The host's speed drifts by a quarter within the hour: the smallest size is measured again after
                # the largest and its faster run counts, so that a slow first run never flatters the ratio.
                path = generate(folder, small, layout)
                print(f"{layout} {small:,} lights again", flush=True)
                for command in commands:
                    got = run(command_argv(command, path, small, folder, args.jobs))
                    show(command, got, small)
                    if got["cpu"] < results[command][small]["cpu"]:
                        results[command][small] = got
            for command in commands:
                per_small = results[command][small]["cpu"] / small
                per_large = results[command][large]["cpu"] / large
                memory = (results[command][large]["peak"] - baseline[command]) / large
                tag = "" if layout == "json-top" else f"[{layout}]"
                print(f"scale_{command}_time_ratio{tag}: {per_large / per_small:.3f}")
                print(f"scale_{command}_memory_per_light{tag}: {memory:.0f}")
            for n in [10, *sizes]:   # the stages and their imports, not the inputs (--keep reuses those)
                stem = f"scale-{n}-{layout}"
                for stale in (folder / f"{stem}.usdc", folder / f"{stem}-single.usdc", folder / f"{stem}-back.json"):
                    if stale.exists():
                        stale.unlink()
                shutil.rmtree(folder / f"{stem}_tiles", ignore_errors=True)
    finally:
        if args.keep is None:
            shutil.rmtree(folder, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
