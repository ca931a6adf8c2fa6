"""The first run of the compiled evaluation kernel: where numba caches it, and saying so while it compiles.

numba compiles the kernel the first time a process evaluates many observer positions (tens of seconds on a slow
machine) and caches the machine code on disk; later runs load it in a second or two. The cache goes beside the
package (``sedris_light/__pycache__``) when that folder is writable; in a read-only install (a system package, a
container image) it goes to the user's cache folder instead, ``$XDG_CACHE_HOME/sedris-light/numba`` (by default
``~/.cache/sedris-light/numba``), so that the compile is paid once per user rather than on every run.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import MutableMapping

import click

#: The message shown on a terminal while the kernel compiles.
COMPILING = "compiling the evaluation kernel, once (later runs load it from the cache)…"


def user_cache_dir(environ: MutableMapping[str, str] = os.environ) -> Path:
    """The user's cache folder for sedris-light's numba cache."""
    if sys.platform == "win32" and environ.get("LOCALAPPDATA"):
        base = Path(environ["LOCALAPPDATA"])
    elif sys.platform == "darwin":
        base = Path.home() / "Library" / "Caches"
    else:
        base = Path(environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    return base / "sedris-light" / "numba"


def package_dir() -> Path:
    import sedris_light  # light: its __init__ loads the error classes only
    return Path(sedris_light.__file__).resolve().parent


def writable(folder: Path) -> bool:
    """Whether numba could write its cache in ``folder/__pycache__`` (made if missing)."""
    pycache = folder / "__pycache__"
    target = pycache if pycache.is_dir() else folder
    return os.access(target, os.W_OK | os.X_OK)


def configure_numba_cache(environ: MutableMapping[str, str] = os.environ, folder: Path | None = None) -> str | None:
    """Set NUMBA_CACHE_DIR to the user's cache folder when the package folder is not writable (and the user has not
    chosen one). Must run before numba is imported: numba reads it once, at import. Returns the folder set, if any.
    """
    if environ.get("NUMBA_CACHE_DIR"):
        return None
    if writable(folder or package_dir()):
        return None
    cache = str(user_cache_dir(environ))
    environ["NUMBA_CACHE_DIR"] = cache
    return cache


def kernel_cached(environ: MutableMapping[str, str] = os.environ) -> bool:
    """Whether numba's cache holds the evaluation kernel (an index file of it), wherever numba looks first."""
    pattern = "*._evaluate_*.nbi"     # the lobes' kernels, in sedris_light/behaviours
    chosen = environ.get("NUMBA_CACHE_DIR")
    if chosen:  # numba keeps each source folder's entries in a sub-folder of its own
        return any(Path(chosen).glob(f"*/{pattern}"))
    return any((package_dir() / "behaviours" / "__pycache__").glob(pattern))


def announce_kernel(observer_samples: int) -> None:
    """On a terminal, say that the kernel is about to compile, when this evaluation will compile it."""
    from sedris_light.evaluate import COMPILED_MIN_SAMPLES
    if observer_samples < COMPILED_MIN_SAMPLES or not _stderr_is_terminal():
        return
    if not kernel_cached():
        click.echo(COMPILING, err=True)


def _stderr_is_terminal() -> bool:
    from .common import on_terminal
    return on_terminal()
