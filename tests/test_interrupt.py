"""Interrupted and failing writes (docs/USD.md and 6): outputs are atomic, and a failure is a clean exit.

Each test runs the real command line in a subprocess and does to it what a pipeline or a user does: Ctrl-C
(SIGINT) half-way through a large conversion, SIGTERM, kill -9, a missing or read-only folder, a full disk
(RLIMIT_FSIZE: cli/main.py ignores SIGXFSZ, so the write fails with EFBIG instead of the kernel killing the
process), a target that is a folder or a device. What must hold every time: the exit code (130 for Ctrl-C, 143
for SIGTERM, 1 for an output that cannot be written), no traceback, the earlier output byte for byte as it was,
and, except after kill -9 (which no process can clean up after), no temporary file left beside it.

The large conversion: 10,000 lights (SEDRIS_INTERRUPT_LIGHTS to change it). The issue suggests ~50,000; at
~0.6 ms a light that is half a minute a conversion on the CI machine, and what the tests need is only a write
long enough to be caught in the middle (the .usda export of 10,000 lights takes over a second).
"""
from __future__ import annotations

import json
import os
import resource
import shutil
import signal
import stat
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "hostile"))
import generate  # noqa: E402  (tests/hostile/generate.py)

LIGHTS = int(os.environ.get("SEDRIS_INTERRUPT_LIGHTS", "10000"))
#: Generous bounds that grow with the input (a conversion takes ~0.6 ms a light here, several runs share the CPU).
PATIENCE = 120.0 + LIGHTS / 100
ORIGINAL = b"#usda 1.0\n(\n    doc = \"the output of an earlier run, which must survive\"\n)\n"
SEED = generate.SEED_JSON
CLI = [sys.executable, "-m", "sedris_light_cli.main"]


@pytest.fixture(scope="module")
def big_input(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("big") / "many.json"
    path.write_bytes(generate.many_lights_json(LIGHTS))
    return path


def strays(folder: Path) -> list[str]:
    """Anything in the output folder but the output itself: temporary files, partial files."""
    return sorted(p.name for p in folder.iterdir() if p.name != "scene.usda")


def start(*args, **kwargs) -> subprocess.Popen:
    return subprocess.Popen([*CLI, *map(str, args)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            **kwargs)


def wait_for(condition, proc: subprocess.Popen, what: str, timeout: float = PATIENCE) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        if proc.poll() is not None:
            pytest.fail(f"the process ended (exit {proc.returncode}) before {what}: {proc.stderr.read()[-1000:]}")
        if time.monotonic() > deadline:
            proc.kill()
            pytest.fail(f"no {what} within {timeout} s")
        time.sleep(0.002)


def writing(folder: Path):
    """True while a temporary file sits beside the target: the stage is being written out."""
    return lambda: any(p.name.startswith(".scene.usda.") for p in folder.iterdir())


def finish(proc: subprocess.Popen, timeout: float = PATIENCE) -> tuple[int, str, str]:
    out, err = proc.communicate(timeout=timeout)
    return proc.returncode, out, err


def signal_mask(pid: int, field: str) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith(field + ":"):
            return int(line.split()[1], 16)
    return 0


# ---------------------------------------------------------------------------------------------- interrupts
# The scenarios on the big input run concurrently (a thread each, in one module fixture): each waits for its own
# moment and acts, and the tests then read the outcomes. Run one after another they would take half a minute.

@dataclass
class Outcome:
    code: int
    err: str
    target_after: bytes
    strays: list[str]
    writing_when_signalled: bool = False


def _scenario(big_input: Path, folder: Path, action: str, moment) -> Outcome:
    target = folder / "scene.usda"
    folder.mkdir()
    target.write_bytes(ORIGINAL)
    # The flat layout: its export takes long enough to be interrupted in the middle (a compact one can be done
    # before the signal lands).
    proc = start("convert", big_input, "-o", target, "--layout", "flat")
    was_writing = False
    if moment == "write":
        wait_for(writing(folder), proc, "temporary file")
        if action == "kill":
            time.sleep(0.2)  # into the export itself
        was_writing = True
    elif moment == "start-up" or isinstance(moment, float):
        # Counted from the moment cli/main.py's first lines have run, found, not guessed: they catch SIGTERM
        # (Python does not by default), so /proc says when. Before that the interpreter itself is starting
        # (tens of milliseconds), where a signal is Python's own business, not the program's.
        sigterm = 1 << (signal.SIGTERM - 1)
        wait_for(lambda: signal_mask(proc.pid, "SigCgt") & sigterm, proc, "the start-up handler")
        if isinstance(moment, float):
            time.sleep(moment)
            was_writing = writing(folder)()
    if action == "sigint":
        proc.send_signal(signal.SIGINT)
    elif action == "sigterm":
        proc.send_signal(signal.SIGTERM)
    elif action == "kill":
        proc.kill()
    code, out, err = finish(proc, timeout=2 * PATIENCE)
    return Outcome(code, err, target.read_bytes(), strays(folder), was_writing)


SCENARIOS = {
    "sigint-during-write": ("sigint", "write"),
    "sigterm-during-write": ("sigterm", "write"),
    "kill-during-write": ("kill", "write"),
    "left-alone": ("none", None),
    "sigint-at-start-up": ("sigint", "start-up"),
    # After start-up, convert imports pxr (the first half second or so), then reads and authors for seconds:
    **{f"sigint-at-{t}s": ("sigint", t) for t in (0.1, 0.2, 0.3, 0.4, 0.5, 0.7, 1.0, 2.0)},
}


@pytest.fixture(scope="module")
def outcomes(big_input, tmp_path_factory) -> dict[str, Outcome]:
    root = tmp_path_factory.mktemp("scenarios")
    with ThreadPoolExecutor(max_workers=len(SCENARIOS)) as pool:
        futures = {name: pool.submit(_scenario, big_input, root / name, *spec) for name, spec in SCENARIOS.items()}
        return {name: future.result() for name, future in futures.items()}


def _interrupted_cleanly(outcome: Outcome, code: int = 130) -> None:
    assert outcome.code == code, outcome.err[-2000:]
    assert "Traceback" not in outcome.err, outcome.err[-2000:]
    assert outcome.target_after == ORIGINAL
    assert outcome.strays == []


def test_ctrl_c_during_the_write_keeps_the_original(outcomes):
    outcome = outcomes["sigint-during-write"]
    _interrupted_cleanly(outcome)
    assert "interrupted" in outcome.err


def test_sigterm_cleans_up_like_ctrl_c(outcomes):
    outcome = outcomes["sigterm-during-write"]
    _interrupted_cleanly(outcome, 128 + signal.SIGTERM)
    assert "terminated" in outcome.err


def test_kill_9_during_the_write_keeps_the_original(outcomes):
    outcome = outcomes["kill-during-write"]
    assert outcome.code == -signal.SIGKILL
    assert outcome.target_after == ORIGINAL
    # Nothing can remove files after SIGKILL: what is left is hidden, named after the target, never the target.
    assert all(name.startswith(".scene.usda.") for name in outcome.strays), outcome.strays


def test_ctrl_c_while_the_program_starts(outcomes):
    """A Ctrl-C during the imports (before any command runs) is exit 130 too, not an import's traceback."""
    _interrupted_cleanly(outcomes["sigint-at-start-up"])


@pytest.mark.parametrize("moment", [n for n in SCENARIOS if n.startswith("sigint-at-") and n.endswith("s")])
def test_ctrl_c_while_loading_and_authoring(outcomes, moment):
    """Ctrl-C at moments across loading pxr, reading and authoring, before the write.

    Regression (the first moments): a Ctrl-C that landed while pxr loaded its modules was caught by USD's C++
    module loader, which printed a traceback and let the conversion run on to exit 0. SIGINT is now held
    during that import and delivered after it.
    """
    outcome = outcomes[moment]
    assert not outcome.writing_when_signalled, "the premise: signalled before the write (a slower input needed)"
    _interrupted_cleanly(outcome)


def test_a_finished_conversion_replaces_the_original(outcomes, tmp_path_factory):
    """The control: left alone, the same command does replace the output, with a complete stage."""
    outcome = outcomes["left-alone"]
    assert outcome.code == 0, outcome.err[-2000:]
    assert outcome.strays == []
    assert outcome.target_after != ORIGINAL
    from pxr import Sdf
    copy = tmp_path_factory.mktemp("control") / "scene.usda"
    copy.write_bytes(outcome.target_after)
    layer = Sdf.Layer.FindOrOpen(str(copy))
    assert layer.GetPrimAtPath(f"/World/many/Lights_{(LIGHTS - 1) // 1000:04d}/L{LIGHTS - 1:06d}") is not None


def test_ctrl_c_stops_a_parallel_validation_at_once(big_input, tmp_path):
    """Ctrl-C at a terminal reaches the whole process group, pool workers too. Regression: the workers printed
    tracebacks (or, with the parent waiting for the files they held, the command took 10-15 s to stop). Now the
    workers leave Ctrl-C to the parent, which stops them: exit 130 at once, no traceback, no process left."""
    folder = tmp_path / "batch"
    folder.mkdir()
    for i in range(64):  # the pool hands each worker 8 of them at a time
        (folder / f"t{i:02d}.json").symlink_to(big_input)
    proc = subprocess.Popen([*CLI, "validate", str(folder), "--jobs", "2"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, start_new_session=True)
    sigterm = 1 << (signal.SIGTERM - 1)
    wait_for(lambda: signal_mask(proc.pid, "SigCgt") & sigterm, proc, "the start-up handler")
    time.sleep(1.5)  # the pool is up and each worker is inside a file
    assert proc.poll() is None
    os.killpg(proc.pid, signal.SIGINT)
    sent = time.monotonic()
    code, out, err = finish(proc)
    assert code == 130, err[-2000:]
    assert "Traceback" not in err, err[-2000:]
    assert time.monotonic() - sent < 3, "not at once"
    left = subprocess.run(["pgrep", "-g", str(proc.pid)], capture_output=True, text=True).stdout.split()
    assert left == [], f"processes left behind: {left}"


# ---------------------------------------------------------------------------------------- failing outputs
# Each case prepares a folder, runs one command into it and records what it saw; the cases run three at a time
# (a module fixture), each test asserts on its own record.

RUNWAY = generate.ROOT / "samples" / "runway.json"
OUTPUTS = {  # every writer: the USD stage (text and crate), the transmittal (JSON and XML), the picture
    "convert-usda": (["convert", RUNWAY, "-o"], "scene.usda"),
    "convert-usdc": (["convert", RUNWAY, "-o"], "scene.usdc"),
    "import-json": (["import", "{stage}", "-o"], "scene.json"),
    "import-xml": (["import", "{stage}", "-o"], "scene.xml"),
    "plot-png": (["plot", RUNWAY, "--light", "appr09-cl-030", "-o"], "scene.png"),
}
SOME = ["convert-usda", "import-json", "plot-png"]  # where the writers share the code path being tested


def _fsize_limit(limit: int):
    def preexec():
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    return preexec


def _read_only_runner(folder: Path):
    """How to run a command with ``folder`` read-only, or the reason it cannot be done here.

    As root a mode of 0o555 stops nothing, so root gets a read-only bind mount of the folder over itself, in a
    private mount namespace that ends with the process (nothing is mounted on the machine). Without root, the
    mode does it.
    """
    if os.geteuid() != 0:
        folder.chmod(0o555)
        return lambda args: start(*args), None
    unshare = shutil.which("unshare")
    if unshare is None:
        return None, "running as root, where a read-only mode stops nothing, and no unshare(1) for a bind mount"
    probe = subprocess.run([unshare, "--mount", "--propagation", "private", "sh", "-c",
                            f'mount --bind -o ro "{folder}" "{folder}" && ! touch "{folder}/.probe" 2>/dev/null'],
                           capture_output=True, text=True)
    if probe.returncode != 0:
        return None, f"running as root, and a read-only bind mount is not permitted here: {probe.stderr.strip()}"
    script = f'mount --bind -o ro "{folder}" "{folder}" && exec "$@"'
    return (lambda args: subprocess.Popen([unshare, "--mount", "--propagation", "private", "sh", "-c", script,
                                           "sh", *CLI, *map(str, args)], stdout=subprocess.PIPE,
                                          stderr=subprocess.PIPE, text=True)), None


@dataclass
class Written:
    code: int
    err: str
    listing: list[str]        # the folder's entries afterwards
    output: Path
    before: bytes | None      # the output's bytes before, when there was one
    after: bytes | None
    skip: str | None = None


def _failing(case: str, kind: str, root: Path, stage: Path) -> Written:
    args, name = OUTPUTS[kind]
    args = [str(a).format(stage=stage) for a in args]
    folder = root / f"{case}-{kind}"
    folder.mkdir()
    runner = lambda argv: start(*argv)  # noqa: E731
    output = folder / name
    if case == "full-disk":
        output.write_bytes(ORIGINAL)
        # 2 kB: every one of these outputs is larger, so each write runs into the limit part-way.
        runner = lambda argv: start(*argv, preexec_fn=_fsize_limit(2048))  # noqa: E731
    elif case == "missing-folder":
        output = folder / "no" / "such" / name
    elif case == "file-as-folder":
        (folder / "notes.txt").write_text("a file, where the output's folder should be\n")
        output = folder / "notes.txt" / name
    elif case == "read-only":
        output.write_bytes(ORIGINAL)
        runner, why = _read_only_runner(folder)
        if runner is None:
            return Written(0, "", [], output, None, None, skip=why)
    elif case == "folder-target":
        output.mkdir()
        (output / "keep").write_text("inside")
    elif case == "device-target":
        # A symlink named like the output pointing at /dev/null. Never /dev/full, never a path inside /dev: as
        # root a rename onto a device replaces the device node, and a temporary file in /dev is made for real.
        output.symlink_to("/dev/null")
    before = output.read_bytes() if output.is_file() and not output.is_symlink() else None
    try:
        code, out, err = finish(runner([*args, output]))
    finally:
        folder.chmod(0o755)
    after = output.read_bytes() if output.is_file() and not output.is_symlink() else None
    listing = sorted(p.name for p in folder.iterdir())
    return Written(code, err, listing, output, before, after)


FAILING = [("full-disk", k) for k in OUTPUTS] + [("read-only", k) for k in OUTPUTS] + \
          [(case, k) for case in ("missing-folder", "file-as-folder", "folder-target", "device-target") for k in SOME]


@pytest.fixture(scope="module")
def stage(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("stage") / "runway.usda"
    code, out, err = finish(start("convert", RUNWAY, "-o", path))
    assert code == 0, err
    return path


@pytest.fixture(scope="module")
def written(stage, tmp_path_factory) -> dict[tuple[str, str], Written]:
    root = tmp_path_factory.mktemp("failing")
    with ThreadPoolExecutor(max_workers=3) as pool:
        futures = {key: pool.submit(_failing, *key, root, stage) for key in FAILING}
        return {key: future.result() for key, future in futures.items()}


def _record(written, case: str, kind: str) -> Written:
    if kind == "plot-png":
        pytest.importorskip("matplotlib")
    record = written[(case, kind)]
    if record.skip:
        pytest.skip(record.skip)
    assert record.code == 1, record.err[-2000:]
    assert "Traceback" not in record.err, record.err[-2000:]
    assert record.err.startswith("error: ") and len(record.err.splitlines()) <= 2, record.err[-2000:]
    return record


@pytest.mark.parametrize("kind", OUTPUTS)
def test_a_full_disk_is_a_clean_error(written, kind):
    """One message (not USD's error per buffer flushed: 70,000 lines once), the original untouched, no stray."""
    record = _record(written, "full-disk", kind)
    assert "the disk is full or the file is too large" in record.err
    assert record.after == record.before == ORIGINAL
    assert record.listing == [record.output.name]


@pytest.mark.parametrize("kind", OUTPUTS)
def test_a_read_only_folder_is_a_clean_error(written, kind):
    record = _record(written, "read-only", kind)
    assert "cannot write" in record.err
    assert "Read-only file system" in record.err or "Permission denied" in record.err
    assert record.after == record.before == ORIGINAL
    assert record.listing == [record.output.name]


@pytest.mark.parametrize("kind", SOME)
def test_a_missing_folder_is_a_clean_error(written, kind):
    record = _record(written, "missing-folder", kind)
    assert "does not exist" in record.err and str(record.output.parent) in record.err
    assert record.listing == []


@pytest.mark.parametrize("kind", SOME)
def test_a_file_in_place_of_the_folder_is_a_clean_error(written, kind):
    record = _record(written, "file-as-folder", kind)
    assert f"{record.output.parent} is not a folder" in record.err
    assert record.listing == ["notes.txt"]


@pytest.mark.parametrize("kind", SOME)
def test_a_folder_as_the_target_is_refused(written, kind):
    record = _record(written, "folder-target", kind)
    assert "not a regular file" in record.err
    assert (record.output / "keep").read_text() == "inside"
    assert record.listing == [record.output.name]


@pytest.mark.parametrize("kind", SOME)
def test_a_device_as_the_target_is_refused(written, kind):
    record = _record(written, "device-target", kind)
    assert "not a regular file" in record.err
    assert record.output.is_symlink() and os.readlink(record.output) == "/dev/null"
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)
    assert record.listing == [record.output.name]


def test_dev_null_itself_is_refused(stage):
    for args in (["convert", SEED, "-o", "/dev/null"], ["import", stage, "-o", "/dev/null"]):
        code, out, err = finish(start(*args))
        assert code == 1 and "Traceback" not in err, err
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)


def test_the_output_keeps_the_mode_of_the_file_it_replaces(stage, tmp_path):
    output = tmp_path / "scene.json"
    output.write_text("{}")
    output.chmod(0o640)
    code, out, err = finish(start("import", stage, "-o", output))
    assert code == 0, err
    assert stat.S_IMODE(output.stat().st_mode) == 0o640
    assert json.loads(output.read_text())["format"] == "sedris-light/1"
