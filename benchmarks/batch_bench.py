"""Files per second for `validate` over a batch of sample files, with --jobs 1 and --jobs 2.

    python benchmarks/batch_bench.py [--files 1000]

Copies the bundled samples round-robin into a temporary folder (1,000 files by default), then times the whole
CLI (`sedris-light validate --format json DIR`) in a fresh process per setting, so start-up and the process pool
are part of the figure, as a user meets them.
"""
from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--files", type=int, default=1000)
    args = parser.parse_args()
    samples = sorted(p for p in (ROOT / "samples").glob("*.*") if p.suffix in (".json", ".xml"))
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(args.files):
            source = samples[i % len(samples)]
            shutil.copy(source, Path(tmp) / f"{i:05d}-{source.name}")
        rates = {}
        for jobs in (1, 2):
            start = time.perf_counter()
            result = subprocess.run([sys.executable, "-m", "sedris_light_cli.main", "validate", "--format", "json",
                                     "--jobs", str(jobs), tmp], capture_output=True, text=True)
            elapsed = time.perf_counter() - start
            if result.returncode != 0:
                raise SystemExit(f"validate failed: {result.stderr[-2000:]}")
            rates[jobs] = args.files / elapsed
            print(f"batch_files_per_second_jobs{jobs}: {rates[jobs]:.1f}")
        print(f"batch_jobs2_speedup: {rates[2] / rates[1]:.2f}")


if __name__ == "__main__":
    main()
