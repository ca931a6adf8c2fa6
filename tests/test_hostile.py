"""Hostile and broken inputs (hostile input): every case of ``tests/hostile/manifest.json`` through ``sedris-light
validate`` in its own process, under a watchdog of time and memory; the size limit; names that try to escape.

The watchdog is a guard against hangs and blow-ups, not a speed test: 30 s and 1 GiB of address space
(``RLIMIT_AS``, so a reader that tries to hold an expanded entity bomb or a 10 GB file fails with MemoryError,
an exit 3 with a traceback, instead of slowly eating the machine). Every run must exit 0 or 1 as the manifest
says, print no traceback, and report exactly the manifest's issues.

The corpus runs one process per file, forked from a warm server (``tests/hostile/forkserver.py``: the same
``main()`` as the console script, without half a second of imports each time), two servers at once; a few cold
starts of the real command check that nothing differs.
"""
from __future__ import annotations

import json
import os
import resource
import socketserver
import subprocess
import sys
import threading
import time
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
HOSTILE = HERE / "hostile"
MANIFEST = json.loads((HOSTILE / "manifest.json").read_text())["cases"]
sys.path.insert(0, str(HOSTILE))
import generate  # noqa: E402  (tests/hostile/generate.py)

TIMEOUT = 30.0
MEMORY = 1 << 30
ELLIPSIS = "\u2026"
# Issues of a file that does not parse carry the line (and column where the parser gives it) of the failure.
PARSE_FAILURES = {"json-syntax", "xml-syntax", "encoding-invalid", "json-non-finite", "xml-doctype",
                  "nesting-too-deep"}


#: convert and import load USD, which maps ~670 MB of libraries and starts thread pools: under 1 GiB of address
#: space pxr dies with SIGSEGV when an allocation fails (not a clean MemoryError), so they get 4 GiB.
USD_MEMORY = 4 << 30


def limits(memory: int = MEMORY):
    def limit_resources() -> None:
        """preexec_fn of every watched run: a cap on address space, no core dumps."""
        resource.setrlimit(resource.RLIMIT_AS, (memory, memory))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    return limit_resources


limit_resources = limits()


@dataclass
class Run:
    returncode: int
    stdout: str
    stderr: str
    seconds: float


def watched(*args: str, cwd: Path | None = None, timeout: float = TIMEOUT, memory: int = MEMORY) -> Run:
    """``sedris-light ARGS`` in a fresh process under the watchdog; a hang fails the test with the time it ran."""
    started = time.monotonic()
    try:
        done = subprocess.run([sys.executable, "-m", "sedris_light_cli.main", *map(str, args)], cwd=cwd,
                              capture_output=True, text=True, errors="replace", timeout=timeout,
                              preexec_fn=limits(memory))
    except subprocess.TimeoutExpired:
        pytest.fail(f"sedris-light {' '.join(map(str, args))[:200]} still running after {timeout} s (a hang)")
    return Run(done.returncode, done.stdout, done.stderr, time.monotonic() - started)


# ------------------------------------------------------------------------------------ the network sentinel

class _Sentinel(socketserver.ThreadingTCPServer):
    """A TCP server on 127.0.0.1 that the network cases point at. It counts connections: there must be none,
    since nothing may ever be fetched (it would answer with an entity bomb if anything asked)."""
    daemon_threads = True
    allow_reuse_address = True

    def __init__(self):
        super().__init__(("127.0.0.1", 0), _Answer)
        self.connections: list[tuple[str, int]] = []

    def verify_request(self, request, client_address) -> bool:
        self.connections.append(client_address)
        return True


class _Answer(socketserver.StreamRequestHandler):
    def handle(self) -> None:
        self.rfile.readline()
        body = b'<!ENTITY % x "&#x26;#x26;"><!ENTITY bomb "' + b"lol" * 1000 + b'">'
        self.wfile.write(b"HTTP/1.0 200 OK\r\nContent-Type: application/xml-dtd\r\n\r\n" + body)


@pytest.fixture(scope="module")
def sentinel():
    server = _Sentinel()
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield server
    server.shutdown()
    server.server_close()


# ------------------------------------------------------------------------------------------- the corpus runs

class ForkServer:
    """A client of tests/hostile/forkserver.py: one warm process that forks a child per command line."""

    def __init__(self, folder: Path):
        self.folder = folder
        self.count = 0
        self.proc = subprocess.Popen([sys.executable, str(HOSTILE / "forkserver.py")], stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, text=True, preexec_fn=limit_resources)

    def run(self, *args: str, timeout: float = TIMEOUT) -> Run:
        self.count += 1
        out, err = self.folder / f"{self.count}.out", self.folder / f"{self.count}.err"
        request = {"args": [str(a) for a in args], "stdout": str(out), "stderr": str(err), "timeout": timeout}
        self.proc.stdin.write(json.dumps(request) + "\n")
        self.proc.stdin.flush()
        reply = json.loads(self.proc.stdout.readline())
        run = Run(reply["returncode"], out.read_text(errors="replace"), err.read_text(errors="replace"),
                  reply["seconds"])
        out.unlink()
        err.unlink()
        if reply["timed_out"]:
            pytest.fail(f"sedris-light {' '.join(map(str, args))[:200]} still running after {timeout} s (a hang)")
        return run

    def close(self) -> None:
        self.proc.stdin.close()
        self.proc.wait(timeout=10)


@pytest.fixture(scope="module")
def corpus_runs(tmp_path_factory, sentinel):
    """name -> Future of the ``validate --format json`` run of that case, all started at once."""
    folder = tmp_path_factory.mktemp("hostile")
    url = f"http://127.0.0.1:{sentinel.server_address[1]}"
    workers = 2
    servers = [ForkServer(tmp_path_factory.mktemp("forkserver")) for _ in range(workers)]
    free = list(servers)
    lock = threading.Lock()
    pool = ThreadPoolExecutor(max_workers=workers)

    def one(name: str) -> Run:
        with lock:
            server = free.pop()
        try:
            if MANIFEST[name].get("generated"):
                path = generate.make(name.split("/", 1)[1], folder, url)
            else:
                path = HOSTILE / name
            # --max-issues keeps the report of the 300,000-issue cases small; issues_left_out still counts all.
            run = server.run("validate", path, "--format", "json", "--max-issues", "1000")
            if MANIFEST[name].get("generated"):
                path.unlink()  # the biggest are 50 MB each
            return run
        finally:
            with lock:
                free.append(server)

    futures: dict[str, Future] = {}
    for name in sorted(MANIFEST, key=lambda n: (not MANIFEST[n].get("generated"), n)):  # the slow ones first
        futures[name] = pool.submit(one, name)
    yield futures
    pool.shutdown(wait=True, cancel_futures=True)
    for server in servers:
        server.close()


def _matches(expected: list[str], found: dict) -> bool:
    code, pointer = expected
    if found["code"] != code:
        return False
    if pointer.endswith(ELLIPSIS):
        return found["pointer"].startswith(pointer[:-1])
    return found["pointer"] == pointer


@pytest.mark.parametrize("name", sorted(MANIFEST))
def test_validate_answers_each_hostile_input(name, corpus_runs):
    case = MANIFEST[name]
    run = corpus_runs[name].result()
    assert "Traceback" not in run.stderr, run.stderr[-2000:]
    assert run.returncode == case["exit"], f"exit {run.returncode}: {run.stderr[-1000:]}"
    report = json.loads(run.stdout)
    (result,) = report["files"]
    assert result["ok"] is (case["exit"] == 0)
    issues = result["issues"]
    for expected in case["issues"]:
        assert any(_matches(expected, found) for found in issues), \
            f"expected {expected}, got {[(i['code'], i['pointer'][:100]) for i in issues[:10]]}"
    for found in issues:
        assert any(_matches(expected, found) for expected in case["issues"]), \
            f"unexpected {found['code']} at {found['pointer'][:100]!r}: {found['message'][:200]}"
    count = case.get("count")
    total = len(issues) + result["issues_left_out"]
    assert total == (count if count is not None else len(issues)), f"{total} issues"
    for found in issues:
        if found["code"] in PARSE_FAILURES:
            assert found["pointer"] == "" and found["line"] is not None, found
        # A message quotes at most a short excerpt of a hostile value, never all of its megabytes.
        assert len(found["message"]) < 1000, found["message"][:200]


COLD = ["files/billion-laughs.xml", "generated/deep-arrays-100000.json", "generated/deep-elements-100000.xml",
        "generated/huge-id.json", "files/bom.xml", "files/truncated-in-string.json"]


@pytest.mark.parametrize("name", COLD)
def test_a_cold_start_answers_the_same(name, corpus_runs, tmp_path, sentinel):
    """The real entry point, from a fresh interpreter, for a few cases: the same exit code and report."""
    url = f"http://127.0.0.1:{sentinel.server_address[1]}"
    path = generate.make(name.split("/", 1)[1], tmp_path, url) if MANIFEST[name].get("generated") else HOSTILE / name
    cold = watched("validate", path, "--format", "json", "--max-issues", "1000")
    warm = corpus_runs[name].result()
    assert "Traceback" not in cold.stderr
    assert cold.returncode == warm.returncode == MANIFEST[name]["exit"]
    assert json.loads(cold.stdout)["files"][0]["issues"] == json.loads(warm.stdout)["files"][0]["issues"]


def test_nothing_is_fetched(corpus_runs, sentinel):
    """The network cases pointed at a live server: not one connection, not even for the external DTD."""
    for name in MANIFEST:
        if "network" in name:
            corpus_runs[name].result()
    assert sentinel.connections == []


@pytest.mark.parametrize("name", [n for n in sorted(MANIFEST) if "entity" in n or "dtd" in n or "xinclude" in n])
def test_no_file_content_leaks_into_the_report(name, corpus_runs):
    # /etc/passwd and /etc/hostname are the files the external entities name: nothing of them may be read.
    run = corpus_runs[name].result()
    assert "root:" not in run.stdout and "root:" not in run.stderr
    hostname = Path("/etc/hostname").read_text().strip() if Path("/etc/hostname").is_file() else ""
    if len(hostname) > 3:
        assert hostname not in run.stdout


def test_text_report_of_every_committed_file():
    """The text reporter too, over the whole committed corpus in one batch: located lines, no traceback.

    Pointers here hold control characters and megabyte keys; the text form must still be one line per issue.
    """
    files = sorted(n for n in MANIFEST if not MANIFEST[n].get("generated"))
    run = watched("validate", *[HOSTILE / n for n in files], timeout=60)
    assert "Traceback" not in run.stderr
    assert run.returncode == 1
    lines = run.stdout.splitlines()
    expected = sum(len(MANIFEST[n]["issues"]) for n in files)
    issue_lines = [line for line in lines if " — " in line]
    assert len(issue_lines) == expected, "one line per issue"
    for n in files:
        if MANIFEST[n]["exit"] == 1:
            assert any(line.startswith(str(HOSTILE / n)) for line in issue_lines), n


def test_manifest_names_every_committed_file():
    """A file added to tests/hostile/files without its expectation would never be checked."""
    on_disk = {f"files/{p.name}" for p in (HOSTILE / "files").iterdir()}
    listed = {n for n in MANIFEST if not MANIFEST[n].get("generated")}
    assert on_disk == listed
    assert {n.split("/", 1)[1] for n in MANIFEST if MANIFEST[n].get("generated")} == set(generate.CASES)


def test_the_corpus_stays_small():
    # Big inputs are generated at test time; the committed corpus is a few kilobytes a file.
    sizes = {p.name: p.stat().st_size for p in (HOSTILE / "files").iterdir()}
    assert max(sizes.values()) < 64 * 1024, max(sizes, key=sizes.get)


def test_every_new_hostile_code_is_exercised():
    # The two codes for hostile input appear in the corpus (not only in the folder-driven cases).
    codes = {code for case in MANIFEST.values() for code, _ in case["issues"]}
    assert {"character-invalid", "limit-exceeded", "nesting-too-deep", "file-empty"} <= codes


# ----------------------------------------------------------------------------------------------- size limit

@pytest.fixture
def ten_gigabytes(tmp_path) -> Path:
    """A sparse 10 GB file: no disk space used, but os.stat says 10 GB and reading it would take 10 GB."""
    path = tmp_path / "huge.json"
    with open(path, "wb") as fh:
        fh.write(b'{"format": "sedris-light/1", "objects": [')
        fh.truncate(10 * 2**30)
    return path


def test_a_ten_gigabyte_file_is_refused_before_it_is_read(ten_gigabytes):
    # Under the 1 GiB address-space limit, reading the file would be a MemoryError (exit 3): exit 1 with
    # file-too-large proves the size was checked first. The time bound says the same another way.
    run = watched("validate", ten_gigabytes, "--format", "json")
    assert run.returncode == 1, run.stderr[-500:]
    assert "Traceback" not in run.stderr
    (result,) = json.loads(run.stdout)["files"]
    assert [(i["code"], i["pointer"]) for i in result["issues"]] == [("file-too-large", "")]
    assert str(10 * 2**30) in result["issues"][0]["message"]
    assert run.seconds < 10


@pytest.mark.parametrize("command", [["convert", "{f}", "-o", "{d}/out.usda"], ["evaluate", "{f}", "--at", "0,0"],
                                     ["plot", "{f}", "--light", "L", "-o", "{d}/out.png"]])
def test_every_command_refuses_a_ten_gigabyte_input(command, ten_gigabytes, tmp_path):
    args = [a.format(f=ten_gigabytes, d=tmp_path) for a in command]
    run = watched(*args, memory=USD_MEMORY)
    assert run.returncode == 1, run.stderr[-500:]
    assert "Traceback" not in run.stderr
    assert "over the limit" in run.stderr and "--max-bytes" in run.stderr
    assert not (tmp_path / "out.usda").exists() and not (tmp_path / "out.png").exists()


def test_max_bytes_is_the_limit(tmp_path):
    seed = generate.SEED_JSON
    size = seed.stat().st_size
    over = watched("validate", seed, "--max-bytes", str(size - 1), "--format", "json")
    assert over.returncode == 1
    assert json.loads(over.stdout)["files"][0]["issues"][0]["code"] == "file-too-large"
    exactly = watched("validate", seed, "--max-bytes", str(size))
    assert exactly.returncode == 0, exactly.stdout


def test_a_pipe_has_no_size_up_front_but_is_still_limited(tmp_path):
    # A FIFO (or process substitution) cannot be measured with os.stat: it is read up to the limit and refused
    # as soon as it passes it, without waiting for the writer to finish.
    fifo = tmp_path / "in.json"
    os.mkfifo(fifo)
    proc = subprocess.Popen([sys.executable, "-m", "sedris_light_cli.main", "validate", str(fifo), "--max-bytes",
                             "100000", "--format", "json"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, preexec_fn=limit_resources)
    writer_done = threading.Event()

    def write_forever():
        try:
            with open(fifo, "wb") as fh:
                while not writer_done.is_set():
                    fh.write(b" " * 65536)
        except BrokenPipeError:
            pass

    thread = threading.Thread(target=write_forever, daemon=True)
    thread.start()
    try:
        out, err = proc.communicate(timeout=TIMEOUT)
    finally:
        writer_done.set()
    assert proc.returncode == 1, err
    assert json.loads(out)["files"][0]["issues"][0]["code"] == "file-too-large"
    thread.join(timeout=5)


def test_small_inputs_fit_a_tight_address_space(tmp_path):
    """Regression: read_input once asked Python for read(max_bytes + 1), which reserves the whole gibibyte up
    front, so even a 2 kB file failed with MemoryError (exit 3) under ``ulimit -v`` or strict overcommit."""
    run = watched("validate", generate.SEED_JSON, generate.SEED_XML)
    assert run.returncode == 0, run.stdout + run.stderr[-500:]


# -------------------------------------------------------------------------------- names that try to escape

def _stage_paths(stage: Path):
    from pxr import Sdf
    layer = Sdf.Layer.FindOrOpen(str(stage))
    paths = []
    layer.Traverse(Sdf.Path.absoluteRootPath, lambda p: paths.append(p) if p.IsPrimPath() else None)
    return layer, paths


@pytest.mark.parametrize("encoding", ["json", "xml"])
def test_ids_and_names_never_escape_the_stage_root(encoding, tmp_path):
    """Ids like ``../../etc/passwd``, ``/absolute``, ``C:\\…``, ``..``, ``World``: every light lands at
    /World/<group>/<chunk>/<name> with a plain identifier for a name; the original id travels in sedris:sourceId."""
    from pxr import Sdf
    source = HOSTILE / "files" / f"ids-unusual.{encoding}"
    out = tmp_path / "out.usda"
    run = watched("convert", source, "-o", out, "--layout", "flat", timeout=60, memory=USD_MEMORY)
    assert run.returncode == 0, run.stderr[-1000:]
    layer, paths = _stage_paths(out)
    lights = [p for p in paths if layer.GetPrimAtPath(p).typeName == "SphereLight"]
    ids = [p["id"] for p in json.loads((HOSTILE / "files" / "ids-unusual.json").read_text())["objects"]
           if p["class"] == "Point"]
    assert len(lights) == len(ids)
    (group,) = {p.GetParentPath().GetParentPath() for p in lights}
    assert group.GetParentPath() == Sdf.Path("/World")
    for path in paths:
        assert path.pathString.startswith("/World"), path
        assert Sdf.Path.IsValidIdentifier(path.name), path
    for path in lights:
        assert path.pathElementCount == 4, path
    source_ids = sorted(layer.GetAttributeAtPath(p.AppendProperty("sedris:sourceId")).default for p in lights)
    assert source_ids == sorted(ids)
    names = [p.name for p in lights]
    assert len(set(names)) == len(names)
    # Nothing was written anywhere but the target (no file named after an id).
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.usda"]


def test_ies_profiles_stay_in_their_folder(tmp_path):
    pytest.importorskip("sedris_light.usd.ies")
    out = tmp_path / "stage" / "out.usda"
    out.parent.mkdir()
    run = watched("convert", HOSTILE / "files" / "ids-unusual.json", "-o", out, "--ies-tolerance", "0.05",
                  timeout=120, memory=USD_MEMORY)
    assert run.returncode == 0, run.stderr[-1000:]
    written = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*") if p.is_file())
    profiles = [p for p in written if p.suffix == ".ies"]
    assert profiles, written
    for p in written:
        assert p == Path("stage/out.usda") or p.parent == Path("stage/out_ies"), p
    layer, paths = _stage_paths(out)
    for path in paths:
        attr = layer.GetAttributeAtPath(path.AppendProperty("inputs:shaping:ies:file"))
        if attr is not None:
            resolved = (out.parent / attr.default.path).resolve()
            assert resolved.parent == (out.parent / "out_ies").resolve(), attr.default.path


@pytest.mark.parametrize("name", ["files/id-control-character.json", "files/name-lone-surrogate.json"])
def test_ids_usd_cannot_store_are_refused_before_conversion(name, tmp_path):
    # A NUL or an escape in an id would be cut short by USD's strings, a lone surrogate cannot be encoded at all
    # (convert used to end in a UnicodeEncodeError, exit 3): refused when read, with the pointer of the string.
    out = tmp_path / "out.usda"
    run = watched("convert", HOSTILE / name, "-o", out, memory=USD_MEMORY)
    assert run.returncode == 1, run.stderr[-1000:]
    assert "Traceback" not in run.stderr and "[character-invalid]" in run.stderr
    assert not out.exists()


def test_nul_in_an_id_is_refused(tmp_path):
    tree = generate.seed_tree()
    tree["objects"][0]["id"] = "../../x\u0000.usda"
    source = tmp_path / "nul.json"
    source.write_text(json.dumps(tree))
    run = watched("convert", source, "-o", tmp_path / "out.usda", memory=USD_MEMORY)
    assert run.returncode == 1 and "[character-invalid]" in run.stderr
    assert "/objects/0/id" in run.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["nul.json"]


# ------------------------------------------------------------------------------------- broken stages to import

@pytest.fixture(scope="module")
def seed_stages(tmp_path_factory) -> dict[str, bytes]:
    folder = tmp_path_factory.mktemp("stages")
    stages = {}
    for suffix in (".usda", ".usdc"):
        run = watched("convert", generate.SEED_JSON, "-o", folder / f"seed{suffix}", memory=USD_MEMORY)
        assert run.returncode == 0, run.stderr
        stages[suffix] = (folder / f"seed{suffix}").read_bytes()
    return stages


@pytest.mark.parametrize("damage", ["not-utf8", "truncated", "zeroed", "empty", "json-named-usda"])
@pytest.mark.parametrize("suffix", [".usda", ".usdc"])
def test_a_broken_stage_is_a_clean_import_error(seed_stages, tmp_path, damage, suffix):
    """import reads files too. Regression: a .usda that is not UTF-8 made USD's own error message fail to
    decode (UnicodeDecodeError: exit 3, a traceback); and USD's errors came with their C++ source locations."""
    data = seed_stages[suffix]
    if damage == "not-utf8":
        at = data.index(b"sedris:sourceId") if suffix == ".usda" else len(data) // 2
        data = data[:at] + b"\xf3\x28\xff" + data[at + 3:]
    elif damage == "truncated":
        data = data[: len(data) * 2 // 3]
    elif damage == "zeroed":
        data = data[:64] + b"\0" * 256 + data[320:]
    elif damage == "empty":
        data = b""
    else:
        data = generate.seed_json()
    stage = tmp_path / f"broken{suffix}"
    stage.write_bytes(data)
    out = tmp_path / "back.json"
    run = watched("import", stage, "-o", out, memory=USD_MEMORY)
    assert run.returncode == 1, (run.returncode, run.stderr[-1500:])
    assert "Traceback" not in run.stderr
    assert run.stderr.startswith("error: ") and len(run.stderr.splitlines()) == 1, run.stderr[-1500:]
    assert "pxrInternal" not in run.stderr and ".cpp" not in run.stderr
    assert not out.exists()
