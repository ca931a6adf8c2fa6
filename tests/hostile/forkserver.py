"""Run many ``sedris-light`` command lines, each in its own process, without paying the start-up each time.

``python tests/hostile/forkserver.py`` imports the command line once, then reads requests from stdin, one JSON
object a line: ``{"args": [...], "stdout": PATH, "stderr": PATH, "timeout": SECONDS}``. For each it forks a
child that runs ``sedris-light ARGS`` (the same ``main()`` as the console script: its signal set-up, its exit
codes) with stdout and stderr sent to the two files, and answers one JSON line: ``{"returncode": N, "seconds": S,
"maxrss_kb": K, "timed_out": bool}``. A child still running after its timeout is killed (SIGKILL) and reported as
timed out. The child is a separate process with the server's resource limits (set by whoever started the server),
so a hang or a blow-up in one case is that case's failure and nothing else's.

Forking a warm process takes milliseconds where a cold start of the CLI takes half a second, which is what lets
the tests run the whole hostile corpus one process per file in a few seconds.
"""
from __future__ import annotations

import json
import os
import signal
import sys
import time

from sedris_light_cli import main as cli_main  # the heavy imports, once

_REPLIES = os.fdopen(os.dup(1), "w", buffering=1)


def _child(request: dict) -> None:
    out = os.open(request["stdout"], os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    err = os.open(request["stderr"], os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    os.dup2(out, 1)
    os.dup2(err, 2)
    os.close(out)
    os.close(err)
    sys.stdin = open(os.devnull)
    sys.stdout = os.fdopen(1, "w", encoding="utf-8", errors="backslashreplace", closefd=False)
    sys.stderr = os.fdopen(2, "w", encoding="utf-8", errors="backslashreplace", closefd=False)
    sys.argv = ["sedris-light", *request["args"]]
    code = 0
    try:
        cli_main.main(request["args"])
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    except BaseException:  # what would reach the interpreter: print it as the interpreter would
        import traceback
        traceback.print_exc()
        code = 120
    finally:
        try:
            sys.stdout.flush()
            sys.stderr.flush()
        except BaseException:
            pass
    os._exit(code)


def _wait(pid: int, timeout: float) -> tuple[int, bool, int]:
    deadline = time.monotonic() + timeout
    delay = 0.0005
    while True:
        done, status, usage = os.wait4(pid, os.WNOHANG)
        if done:
            return os.waitstatus_to_exitcode(status), False, usage.ru_maxrss
        if time.monotonic() > deadline:
            os.kill(pid, signal.SIGKILL)
            _, status, usage = os.wait4(pid, 0)
            return os.waitstatus_to_exitcode(status), True, usage.ru_maxrss
        time.sleep(delay)
        delay = min(delay * 2, 0.02)


def serve() -> None:
    for line in sys.stdin:
        request = json.loads(line)
        started = time.monotonic()
        pid = os.fork()
        if pid == 0:
            _child(request)
        returncode, timed_out, maxrss = _wait(pid, float(request.get("timeout", 30)))
        _REPLIES.write(json.dumps({"returncode": returncode, "timed_out": timed_out, "maxrss_kb": maxrss,
                                   "seconds": time.monotonic() - started}) + "\n")


if __name__ == "__main__":
    serve()
