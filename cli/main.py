"""``sedris-light``: a thin click front end over the library.

Each command builds one frozen options object, calls the library, and turns the result into output and an exit
code: 0 fine, 1 an input has errors (or warnings under --strict) or a named input/light/row is wrong,
2 a malformed command line, 3 an internal error, 130 on Ctrl-C. Data goes to stdout, messages to stderr; a user's
mistake is one located message, never a traceback.
"""
from __future__ import annotations

import os
import signal
import sys


def _interrupted_while_starting(signum, frame):  # pragma: no cover - timing-dependent; tested in a subprocess
    # Ctrl-C (or SIGTERM) while the modules below load: nothing has been read or written yet, so leave at once,
    # with the exit code of an interrupted run and without the traceback of an import cut short.
    os.write(2, b"interrupted\n")
    os._exit(128 + signum)


# Installed before the heavy imports (click, pydantic, lxml: about half a second), which a signal could otherwise
# cut short with a traceback; main() replaces it once the commands can clean up after themselves. Only when this
# process is the program (the console script, or python -m): a test process that imports run() keeps its own.
if __name__ == "__main__" or os.path.basename(sys.argv[0] if sys.argv else "").startswith("sedris-light"):
    signal.signal(signal.SIGINT, _interrupted_while_starting)
    signal.signal(signal.SIGTERM, _interrupted_while_starting)

import traceback  # noqa: E402

from . import firstrun  # noqa: E402

# Before anything can import numba, which reads NUMBA_CACHE_DIR once, at import.
firstrun.configure_numba_cache()

import click  # noqa: E402

from sedris_light import __version__  # noqa: E402
from sedris_light.errors import InvalidTransmittal, SedrisLightError  # noqa: E402
from sedris_light.report import issue_line  # noqa: E402

from .convert import convert  # noqa: E402
from .evaluate import evaluate  # noqa: E402
from .import_ import import_  # noqa: E402
from .plot import plot  # noqa: E402
from .schema import schema  # noqa: E402
from .validate import validate  # noqa: E402

_NO_ARGS_IS_HELP = getattr(click.exceptions, "NoArgsIsHelpError", ())
CONTEXT = {"help_option_names": ["-h", "--help"], "max_content_width": 100}
COMMANDS = (validate, evaluate, convert, import_, plot, schema)


@click.group(context_settings=CONTEXT)
@click.version_option(__version__, prog_name="sedris-light")
def cli() -> None:
    """Validate SEDRIS light points, evaluate what an observer sees, and export them to OpenUSD."""


for _command in COMMANDS:
    cli.add_command(_command)


class Terminated(KeyboardInterrupt):
    """SIGTERM (a pipeline's timeout, ``kill``), raised like Ctrl-C's KeyboardInterrupt so that the same clean-up
    runs: the temporary file of an output being written is removed and the original output stays as it was."""


def _terminate(signum, frame):
    raise Terminated()


def main(argv: list[str] | None = None) -> None:
    # Past RLIMIT_FSIZE the kernel would kill the process with SIGXFSZ; ignored, the write fails with EFBIG and
    # becomes a clean "cannot write" message instead.
    if hasattr(signal, "SIGXFSZ"):
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    signal.signal(signal.SIGINT, signal.default_int_handler)
    signal.signal(signal.SIGTERM, _terminate)
    sys.exit(run(argv))


def _interrupted(cause: BaseException | None) -> int:
    if isinstance(cause, Terminated):
        click.echo("terminated", err=True)
        return 128 + signal.SIGTERM
    click.echo("interrupted", err=True)
    return 130


def run(argv: list[str] | None = None) -> int:
    try:
        result = cli.main(args=argv, prog_name="sedris-light", standalone_mode=False)
    except click.exceptions.Exit as exc:
        return exc.exit_code
    except click.exceptions.Abort as exc:  # click turns a KeyboardInterrupt into Abort, keeping it as the cause
        return _interrupted(exc.__cause__)
    except KeyboardInterrupt as exc:
        return _interrupted(exc)
    except _NO_ARGS_IS_HELP as exc:  # the bare program name (click >= 8.2): the help, as click shows it
        exc.show()
        return exc.exit_code
    except click.UsageError as exc:  # one line, in the product's words, and where to read more
        command = exc.ctx.command_path if exc.ctx is not None else "sedris-light"
        click.echo(f"error: {exc.format_message()} (see '{command} --help')", err=True)
        return exc.exit_code
    except click.ClickException as exc:
        exc.show()
        return exc.exit_code
    except InvalidTransmittal as exc:  # each error already reads "file:line:column pointer — error: …"
        for issue in exc.issues:
            if issue.severity == "error":
                click.echo(issue_line(exc.path, issue), err=True)
        return 1
    except SedrisLightError as exc:
        click.echo(f"error: {exc.located()}", err=True)
        return 1
    except BrokenPipeError:
        return 1
    except Exception:  # a bug: say so, with the traceback, and exit 3
        click.echo("internal error (a bug in sedris-light; please report it):", err=True)
        click.echo(traceback.format_exc(), err=True)
        return 3
    return result if isinstance(result, int) else 0


if __name__ == "__main__":  # pragma: no cover
    main()
