"""``sedris-light``: a thin click front end over the library.

Each command builds one frozen options object, calls the library, and turns the result into output and an exit
code (SPEC 6): 0 fine, 1 an input has errors (or warnings under --strict) or a named input/light/row is wrong,
2 a malformed command line, 3 an internal error, 130 on Ctrl-C. Data goes to stdout, messages to stderr; a user's
mistake is one located message, never a traceback.
"""
from __future__ import annotations

import signal
import sys
import traceback

import click

from sedris_light import __version__
from sedris_light.errors import SedrisLightError

from .commands import register

CONTEXT = {"help_option_names": ["-h", "--help"], "max_content_width": 100}


@click.group(context_settings=CONTEXT)
@click.version_option(__version__, prog_name="sedris-light")
def cli() -> None:
    """Validate SEDRIS light points, evaluate what an observer sees, and export them to OpenUSD."""


register(cli)


def main(argv: list[str] | None = None) -> None:
    # Past RLIMIT_FSIZE the kernel would kill the process with SIGXFSZ; ignored, the write fails with EFBIG and
    # becomes a clean "cannot write" message instead.
    if hasattr(signal, "SIGXFSZ"):
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    sys.exit(run(argv))


def run(argv: list[str] | None = None) -> int:
    try:
        result = cli.main(args=argv, prog_name="sedris-light", standalone_mode=False)
    except click.exceptions.Exit as exc:
        return exc.exit_code
    except click.exceptions.Abort:
        click.echo("interrupted", err=True)
        return 130
    except KeyboardInterrupt:
        click.echo("interrupted", err=True)
        return 130
    except click.ClickException as exc:
        exc.show()
        return exc.exit_code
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
