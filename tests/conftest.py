from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SAMPLES = ROOT / "samples"


@pytest.fixture
def cli(capsys):
    """Run the CLI in-process: returns (exit code, stdout, stderr)."""
    from sedris_light_cli.main import run

    def invoke(*args: str):
        code = run([str(a) for a in args])
        out, err = capsys.readouterr()
        return code, out, err
    return invoke


def run_cli(*args: str, **kwargs) -> subprocess.CompletedProcess:
    """Run the installed CLI in a fresh process (for what needs one: signals, limits, import side effects)."""
    return subprocess.run([sys.executable, "-m", "sedris_light_cli.main", *map(str, args)],
                          capture_output=True, text=True, **kwargs)


@pytest.fixture
def seed_tree():
    return json.loads((SAMPLES / "pyramid-example-1.json").read_text())


def sample_files() -> list[Path]:
    """The bundled transmittals (what `sedris-light validate samples/*` sees: the shell skips dot files)."""
    return sorted(p for p in SAMPLES.iterdir() if p.suffix in (".json", ".xml") and not p.name.startswith("."))
