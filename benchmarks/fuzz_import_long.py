"""The long import fuzz run, on demand: the strategies and checks of tests/test_import_fuzz.py for as long as asked.

    python benchmarks/fuzz_import_long.py --minutes 10                 # the three strategies in turn
    python benchmarks/fuzz_import_long.py --minutes 2 --only specs --seed 7

The strategies take turns in rounds of ``--round`` examples each (a fresh random seed a round unless ``--seed``),
until the time is up. A failure is shrunk by Hypothesis, printed, and the strategy goes on with the next round. At
the end: how many stages each strategy made, what became of them (valid, refused with located issues, unreadable:
crash / memory / CPU / USD error, refused for another reason), and every failure. Exit 1 if anything failed.
Not a timed benchmark: it lives here because it is run on demand, not in CI.

The record (2 busy cores, 2 GiB and 10 s a stage):
- the first bounded CI run (110 stages) found USD's parser naming its C++ namespace in a parse error
  (``pxrInternal_v0_26_11__pxrReserved___pegtl::…``, three underscores, so the cleaning missed it); fixed;
- 3 minutes: 2,500 stages, no failure;
- 10 minutes on the final code: 6,400 stages (bytes 2,200, text 2,200, specs 2,000), no failure: 1,527 imported
  and validated, 1,410 refused with located issues (field-type 878, field-missing 279, field-range 133, ...),
  3,123 not readable as USD (or referring to other files), 252 not a sedris-light stage, 56 crashes of USD (a
  prim nested 70,000 deep) and 32 USD errors past the open, each one clean message.
"""
from __future__ import annotations

import argparse
import random
import shutil
import sys
import tempfile
import time
import traceback
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from hypothesis import HealthCheck, given, seed, settings  # noqa: E402

import test_import_fuzz as fuzz  # noqa: E402
from sedris_light.usd.sandbox import WarmSandbox  # noqa: E402

PROPERTIES = {
    "bytes": (fuzz.damaged_bytes(), fuzz.check_bytes_case),
    "text": (fuzz.damaged_text(), fuzz.check_text_case),
    "specs": (fuzz.damaged_specs(), fuzz.check_specs_case),
}


def run_round(name: str, examples: int, folder: Path, sandbox: WarmSandbox, seed_value: int) -> str | None:
    """One round of one strategy; the failure report, or None."""
    strategy, check = PROPERTIES[name]

    @seed(seed_value)
    @settings(max_examples=examples, deadline=None, database=None, print_blob=True,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                     HealthCheck.filter_too_much])
    @given(strategy)
    def prop(case):
        check(case, folder, sandbox)

    try:
        prop()
    except Exception:  # noqa: BLE001 - the point is to report it and go on
        return traceback.format_exc()[-6000:]
    return None


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--minutes", type=float, default=10.0, help="how long to run (default 10)")
    parser.add_argument("--round", type=int, default=200, help="examples per strategy per round (default 200)")
    parser.add_argument("--only", choices=sorted(PROPERTIES), action="append", help="run only these strategies")
    parser.add_argument("--seed", type=int, default=None, help="the first round's seed (default: random)")
    args = parser.parse_args()
    names = args.only or list(PROPERTIES)
    rng = random.Random(args.seed)
    failures: list[tuple[str, int, str]] = []
    started = time.monotonic()
    deadline = started + args.minutes * 60
    folder = Path(tempfile.mkdtemp(prefix="sedris-import-fuzz-long-"))
    try:
        with WarmSandbox() as sandbox:
            rounds = 0
            while time.monotonic() < deadline:
                for name in names:
                    if time.monotonic() >= deadline:
                        break
                    seed_value = rng.randrange(1 << 32)
                    report = run_round(name, args.round, folder, sandbox, seed_value)
                    if report:
                        failures.append((name, seed_value, report))
                rounds += 1
                print(f"round {rounds}: {dict(fuzz.TRIED)} in {time.monotonic() - started:.0f} s", flush=True)
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    elapsed = time.monotonic() - started
    print(f"\n{fuzz.TRIED['stages']} stages in {elapsed:.0f} s: " +
          ", ".join(f"{n} {fuzz.TRIED[n]}" for n in names))
    print("outcomes: " + ", ".join(f"{k} {v}" for k, v in fuzz.OUTCOMES.most_common()))
    for name, seed_value, report in failures:
        print(f"\n===== {name} failed (seed {seed_value}) =====\n{report}")
    print(f"\n{len(failures)} failing rounds")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
