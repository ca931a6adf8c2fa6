"""The long fuzz run, on demand: the strategies and checks of tests/test_fuzz.py with many more examples.

    python benchmarks/fuzz_long.py --examples 200000            # split over the five properties by weight
    python benchmarks/fuzz_long.py --examples 5000 --only xml --seed 7

Each property runs to its share of the examples or to its first failure (Hypothesis then shrinks it and this
script prints the minimal input and goes on to the next property). At the end: how many inputs were tried, how
many were valid and reached evaluation, export and the read-back, and every failure. Exit 1 if anything failed.
Not a timed benchmark: it lives here because it is run on demand, not in CI.

The record (hostile input; 2 CPUs):
- 78,990 inputs in 425 s found three bugs, all fixed: ``"associations": null`` (any falsy non-list) on a
  Colour_Index skipped the type check and the rule raised TypeError (exit 3); an XML attribute named ``:green``
  was read by the fast target-parser path, whose lazy locator then re-parsed the file as a tree, which refused
  it (an exception out of check_bytes); the same through ``validate`` was exit 3.
- 200,000 inputs in 990 s after the fixes: no failure; numpy warned of an overflow for subnormal lobe widths
  (harmless, masked off; fixed, and warnings now fail the check).
- 60,000 inputs in 200 s on the final code, warnings as errors: no failure.
"""
from __future__ import annotations

import argparse
import sys
import tempfile
import time
import traceback
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from hypothesis import HealthCheck, given, seed, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

import test_fuzz as fuzz  # noqa: E402

# name: (weight, strategy, check(case, folder))
PROPERTIES = {
    "json": (0.30, fuzz.damaged_trees(),
             lambda case, folder: fuzz.check_input(fuzz.dumps(case[1]).encode("utf-8", "surrogatepass"),
                                                   f"{case[0]}.json", folder)),
    "valid-json": (0.25, fuzz.damaged_trees(operations=["plausible"] * 4 + ["reorder", "duplicate", "drop",
                                                                            "share-id"]),
                   lambda case, folder: fuzz.check_input(fuzz.dumps(case[1]).encode("utf-8", "surrogatepass"),
                                                         f"{case[0]}.json", folder)),
    "xml": (0.20, fuzz.damaged_xml(), lambda case, folder: fuzz.check_input(case[1], case[0], folder)),
    "bytes": (0.20, fuzz.damaged_bytes(),
              lambda case, folder: fuzz.check_input(case[1], case[0], folder, deep=False)),
    "cli": (0.05, st.one_of(fuzz.damaged_trees().map(lambda c: (f"{c[0]}.json",
                                                                fuzz.dumps(c[1]).encode("utf-8", "surrogatepass"))),
                            fuzz.damaged_xml(), fuzz.damaged_bytes()),
            lambda case, folder: fuzz.check_cli(case[1], Path(case[0]).name, folder)),
}


def run_property(name: str, examples: int, folder: Path, seed_value: int | None) -> str | None:
    """Run one property; the failure report, or None."""
    strategy, check = PROPERTIES[name][1], PROPERTIES[name][2]

    @settings(max_examples=examples, deadline=None, print_blob=True,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                     HealthCheck.filter_too_much])
    @given(strategy)
    def prop(case):
        check(case, folder)

    if seed_value is not None:
        prop = seed(seed_value)(prop)
    try:
        prop()
    except Exception:  # noqa: BLE001 - the point is to report it and go on
        return traceback.format_exc()
    return None


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--examples", type=int, default=20000, help="examples in all (split by weight)")
    parser.add_argument("--only", choices=sorted(PROPERTIES), action="append", help="run only these properties")
    parser.add_argument("--seed", type=int, default=None, help="a fixed seed (default: random)")
    args = parser.parse_args()
    names = args.only or list(PROPERTIES)
    total_weight = sum(PROPERTIES[n][0] for n in names)
    failures: dict[str, str] = {}
    started = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="sedris-fuzz-long-") as tmp:
        for name in names:
            share = max(1, round(args.examples * PROPERTIES[name][0] / total_weight))
            before = fuzz.TRIED["inputs"] + fuzz.TRIED["cli"]
            t0 = time.monotonic()
            report = run_property(name, share, Path(tmp), args.seed)
            tried = fuzz.TRIED["inputs"] + fuzz.TRIED["cli"] - before
            print(f"{name:>10}: {tried:>8} inputs in {time.monotonic() - t0:8.1f} s"
                  + (" — FAILED" if report else ""), flush=True)
            if report:
                failures[name] = report
    print(f"\n{fuzz.TRIED['inputs'] + fuzz.TRIED['cli']} inputs tried in {time.monotonic() - started:.0f} s "
          f"(the CLI property runs 5 commands on each)")
    print("reached: " + ", ".join(f"{k} {v}" for k, v in sorted(fuzz.REACHED.items())))
    for name, report in failures.items():
        print(f"\n===== {name} failed =====\n{report}")
    print(f"\n{len(failures)} of {len(names)} properties failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
