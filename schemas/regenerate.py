"""Regenerate every generated file of the repository: ``python schemas/regenerate.py [--check]``.

What is generated from what: see :mod:`sedris_light.regenerate`. ``--check`` writes nothing and exits 1 when a
committed file is stale.
"""
from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sedris_light import regenerate  # noqa: E402


def main(argv: list[str]) -> int:
    if "--check" in argv:
        changed = regenerate.stale()
        for name in changed:
            print(f"stale: {name}", file=sys.stderr)
        return 1 if changed else 0
    written = regenerate.regenerate()
    print(f"regenerated {len(written)} file(s): {', '.join(written) or 'none was stale'}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
