"""What the geographic SRFs cost: ``to_geocentric`` + ``vector_bases`` of N lights per SRF (on demand, not in CI).

    python benchmarks/srf_bench.py [--n 1000000] [--repeat 5]
    python benchmarks/srf_bench.py --convert 100000       # and srf_convert_overhead, end to end (minutes)

The lights are N points scattered over 20 km around an aerodrome near 52.3 N 4.76 E (UTM zone 31 N), written in each
SRF's coordinates (the same physical points). Each SRF is timed on its own (N, 3) array: ``to_geocentric`` then
``vector_bases`` (two calls, as a caller that needs both and does not use ``convert``), and ``convert`` (both in one
pass). The baseline, in the same run, streams the same memory: ``np.copy`` of the (N, 3) coordinates plus
``np.copy`` of an (N, 3, 3) array, the sizes of what the conversion reads and writes. Best of --repeat runs taken
in alternation, by CPU time (user and system; the machine is shared, and other load only ever adds time) and by
the wall clock.

Prints the host (``lscpu``'s model name), then one line per SRF: seconds, nanoseconds a light, and the ratio to
the baseline.

``--convert M``: ``srf_convert_overhead`` (SPEC 2.1's cost, target <= 0.05): M of those lights written as
GEOCENTRIC_3D, GEODETIC_3D and UTM_3D transmittals (the seed's light at each point, aimed along its local east with
its vertical axis up: the same physical lights, their vectors written in each SRF's axes), each converted by
``sedris-light convert`` as a user runs it (a fresh process, the default tiling), best of two by CPU time of the
process tree; the figure is (geographic - geocentric) / geocentric for the worse of geodetic and UTM. Printed
besides it: ``srf_convert_share``, the conversion of the coordinates alone (``convert`` above, scaled to M lights)
against the geocentric command's CPU time, which the end-to-end difference is made of.
"""
from __future__ import annotations

import argparse
import json
import math
import resource
import tempfile
from pathlib import Path
import os
import platform
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.dirname(HERE)]

from sedris_light import srf  # noqa: E402

SITE = (4.7639, 52.3086, -3.0)       # longitude, latitude, ellipsoidal height
ZONE = 31


def host() -> str:
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout
        model = next(line.split(":", 1)[1].strip() for line in out.splitlines() if line.startswith("Model name"))
    except (OSError, subprocess.CalledProcessError, StopIteration):
        model = platform.processor() or platform.machine()
    return f"{model}, {os.cpu_count()} CPUs, Python {platform.python_version()}, numpy {np.__version__}"


def lights(n: int) -> dict[str, tuple[srf.EarthFrame, np.ndarray]]:
    """The same n points in every Earth-fixed SRF: (frame, coordinates) by SRF name."""
    import pyproj

    rng = np.random.default_rng(31)
    longitude = SITE[0] + rng.uniform(-0.15, 0.15, n)
    latitude = SITE[1] + rng.uniform(-0.09, 0.09, n)
    height = SITE[2] + rng.uniform(0.0, 30.0, n)
    geodetic = np.column_stack([longitude, latitude, height])
    easting, northing = pyproj.Proj(f"+proj=utm +zone={ZONE} +ellps=WGS84 +algo=poder_engsager")(longitude, latitude)
    tangent = srf.earth_frame(srf.LTSE, {"geodetic_longitude": SITE[0], "geodetic_latitude": SITE[1],
                                         "height_offset": SITE[2], "azimuth": 0.4})
    geocentric = srf.earth_frame(srf.GEODETIC).to_geocentric(geodetic)
    offsets = geocentric - tangent.origin
    local = offsets @ tangent.axes          # the tangent frame's x, y, z (its axes are orthonormal)
    return {
        srf.GEOCENTRIC: (srf.earth_frame(srf.GEOCENTRIC), geocentric),
        srf.GEODETIC: (srf.earth_frame(srf.GEODETIC), geodetic),
        srf.UTM: (srf.earth_frame(srf.UTM, {"zone": ZONE, "hemisphere": "NORTH"}),
                  np.column_stack([easting, northing, height])),
        srf.LTSE: (tangent, local),
    }


def _cpu_time() -> float:
    # The process's CPU time, user and system, from the scheduler's own clock: precise to the microsecond. (User
    # time alone comes from tick sampling, which splits a 20 ms copy between user and system time at random; the
    # system time here is the zeroing of fresh output pages, which both sides pay alike.)
    return time.process_time()


def best_alternating(functions, repeat):
    """(best CPU time, best wall time) of each function, run in alternation after a warm-up."""
    for fn in functions:
        fn()
    best = [[math.inf, math.inf] for _ in functions]
    for _ in range(repeat):
        for i, fn in enumerate(functions):
            cpu, wall = _cpu_time(), time.perf_counter()
            fn()
            best[i][0] = min(best[i][0], _cpu_time() - cpu)
            best[i][1] = min(best[i][1], time.perf_counter() - wall)
    return [tuple(b) for b in best]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=1_000_000, help="lights per SRF")
    parser.add_argument("--repeat", type=int, default=5, help="timed runs of each side (best taken)")
    parser.add_argument("--convert", type=int, default=0, metavar="M",
                        help="also convert M lights in three SRFs end to end (srf_convert_overhead)")
    args = parser.parse_args(argv)

    cases = lights(args.n)
    coordinates = cases[srf.GEODETIC][1]
    bases_sized = np.zeros((args.n, 3, 3))

    def baseline():
        np.copy(coordinates)
        np.copy(bases_sized)

    names = list(cases)
    functions = [baseline]
    for name in names:
        frame, c = cases[name]
        functions.append(lambda frame=frame, c=c: (frame.to_geocentric(c), frame.vector_bases(c)))
        functions.append(lambda frame=frame, c=c: frame.convert(c))
    timings = best_alternating(functions, args.repeat)

    print(f"host: {host()}")
    print(f"lights: {args.n:,} per SRF; best of {args.repeat}; CPU seconds (wall seconds)")
    base_cpu, base_wall = timings[0]
    print(f"baseline np.copy of (N,3) + (N,3,3): {base_cpu:.4f} s ({base_wall:.4f} s)")
    for i, name in enumerate(names):
        for label, (cpu, wall) in (("to_geocentric+vector_bases", timings[1 + 2 * i]),
                                   ("convert", timings[2 + 2 * i])):
            ratio = cpu / base_cpu if base_cpu > 0 else math.inf
            print(f"srf_{name.lower()}_{label}: {cpu:.4f} s ({wall:.4f} s), {1e9 * cpu / args.n:.0f} ns a light, "
                  f"{ratio:.1f} x the baseline")
    if args.convert:
        convert_overhead(args.convert, per_light={name: timings[2 + 2 * i][0] / args.n
                                                  for i, name in enumerate(names)})
    return 0


def write_transmittal(path: Path, name: str, parameters: dict, coordinates: np.ndarray,
                      vectors: tuple[np.ndarray, np.ndarray] | None = None) -> None:
    """The seed's light at each of ``coordinates`` (in SRF ``name``), streamed to ``path``; ``vectors``: each
    light's (light direction, vertical axis) in that SRF's axes, (N, 3) each (else the seed's own)."""
    seed = json.loads((Path(HERE).parent / "samples" / "pyramid-example-1.json").read_text())
    point, palette = seed["objects"]
    template = json.dumps(point, separators=(",", ":"))
    head, tail = template.split('"id":"L"', 1)
    location = '"coordinates":[0.0,0.0,0.0]'
    direction, vertical = '"unit_vector":[1,0,0]', '"unit_vector":[0,0,1]'
    assert tail.count(direction) == tail.count(vertical) == 1
    tail = tail.replace(location, "@L").replace(direction, "@D").replace(vertical, "@V")
    header = {"format": "sedris-light/1", "name": "srf-bench", "srf": name}
    if parameters:
        header["srf_parameters"] = parameters
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(json.dumps(header)[:-1] + ', "objects": [\n' + json.dumps(palette) + ",\n")
        seed_d, seed_v = [1, 0, 0], [0, 0, 1]
        d_all = vectors[0].tolist() if vectors is not None else None
        v_all = vectors[1].tolist() if vectors is not None else None
        for i, c in enumerate(coordinates.tolist()):
            d = d_all[i] if d_all is not None else seed_d
            v = v_all[i] if v_all is not None else seed_v
            fh.write(("," if i else "") + head + f'"id":"L{i:07d}"' +
                     tail.replace("@L", f'"coordinates":[{c[0]!r},{c[1]!r},{c[2]!r}]')
                     .replace("@D", f'"unit_vector":[{d[0]!r},{d[1]!r},{d[2]!r}]')
                     .replace("@V", f'"unit_vector":[{v[0]!r},{v[1]!r},{v[2]!r}]') + "\n")
        fh.write("]}\n")


def _convert_cpu(source: Path, target: Path) -> float:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([sys.executable, "-m", "sedris_light_cli.main", "convert", str(source), "-o", str(target),
                    "-q", "--force"], check=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def convert_overhead(m: int, per_light: dict[str, float]) -> None:
    cases = lights(m)
    wanted = {srf.GEOCENTRIC: {}, srf.GEODETIC: {}, srf.UTM: {"zone": ZONE, "hemisphere": "NORTH"}}
    with tempfile.TemporaryDirectory(prefix="sedris-srf-bench-") as folder:
        sources = {}
        # The same physical lights in every SRF: each aimed along its own local east, its vertical axis its own
        # up (the seed's vectors read in the geodetic SRF's axes), written in each SRF's axes. (The seed's vectors
        # as they are would aim every geocentric light the same way, which the crate writer stores once.)
        east_up = cases[srf.GEODETIC][0].vector_bases(cases[srf.GEODETIC][1])[:, :, [0, 2]]   # ECEF columns
        for name, parameters in wanted.items():
            frame, coordinates = cases[name]
            bases = frame.vector_bases(coordinates)            # this SRF's axes, as ECEF columns
            own = np.einsum("kji,kjl->kil", bases, east_up)    # the two vectors in this SRF's axes
            sources[name] = Path(folder) / f"{name.lower()}.json"
            write_transmittal(sources[name], name, parameters, coordinates, (own[:, :, 0], own[:, :, 1]))
        best = {name: math.inf for name in wanted}
        for _ in range(2):
            for name, source in sources.items():
                best[name] = min(best[name], _convert_cpu(source, Path(folder) / f"{name.lower()}.usdc"))
    base = best[srf.GEOCENTRIC]
    print(f"convert of {m:,} lights, CPU seconds of the process tree (best of 2): " +
          ", ".join(f"{name} {seconds:.1f} s" for name, seconds in best.items()))
    overheads = {name: (best[name] - base) / base for name in (srf.GEODETIC, srf.UTM)}
    for name, value in overheads.items():
        print(f"srf_convert_overhead[{name}]: {value:.4f}")
    print(f"srf_convert_overhead: {max(overheads.values()):.4f}")
    share = max(per_light[name] for name in (srf.GEODETIC, srf.UTM)) * m / base
    print(f"srf_convert_share: {share:.5f}")


if __name__ == "__main__":
    sys.exit(main())
