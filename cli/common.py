"""What the commands share at run time: reading inputs (files or stdin) with their warnings, writing data to a file
or stdout, and progress on a terminal."""
from __future__ import annotations

import sys
from dataclasses import dataclass
from typing import Iterable

import click

from sedris_light.errors import SedrisLightError
from sedris_light.report import issue_line

from .options import STDIO, InputOptions

#: How an input read from stdin is named in messages.
STDIN_NAME = "<stdin>"


class StrictWarnings(SedrisLightError):
    """--strict and at least one warning: the command stops before writing anything."""


@dataclass
class StreamedInput:
    """One input read as a stream by :func:`read_lights`: its name, transmittal name, srf and parameters, how many
    lights it has, the first few ids (sorted), and the frame its observers are read in."""
    path: str
    name: str
    srf: str
    srf_parameters: dict
    count: int
    first_ids: list
    frame: object
    issues: list


def read_lights(path: str, options: InputOptions, on_light, *, ids=None, on_restart=None,
                quiet_warnings: bool = False, in_chunks=None) -> StreamedInput:
    """Read one input (a file, or ``-`` for stdin) as a stream, giving ``on_light`` each of its lights (those of
    ``ids`` when given) as it is checked. Its warnings are printed (unless --quiet) once it has been read; errors
    raise InvalidTransmittal (after the warnings), and so does a warning under --strict (StrictWarnings). What
    ``on_light`` was given counts only when this returns. ``quiet_warnings``: leave the warnings (and --strict) to
    the caller. ``in_chunks(path)``: read a JSON file in worker processes instead, when it can be (the
    :class:`~sedris_light.lightstream.Streamed`, or None: then it is read here)."""
    from sedris_light.api import _encoding_of, _format_unknown
    from sedris_light.errors import InvalidTransmittal, ReadFailure
    from sedris_light.lightstream import stream_lights
    from sedris_light.paths import shown
    from sedris_light.reading import open_input, open_stream
    name = STDIN_NAME if path == STDIO else shown(path)
    try:
        source = open_stream(sys.stdin.buffer, STDIN_NAME, options.max_bytes) if path == STDIO else \
            open_input(path, options.max_bytes)
    except ReadFailure as failure:
        raise InvalidTransmittal(name, [failure.issue]) from None
    with source:
        encoding = options.input_format if path == STDIO else _encoding_of(path, source)
        if encoding is None:
            raise InvalidTransmittal(name, [_format_unknown()])
        streamed = in_chunks(path) if in_chunks is not None and path != STDIO and encoding == "json" else None
        if streamed is None:
            streamed = stream_lights(source, encoding, on_light, ids=ids, on_restart=on_restart)
    checked = streamed.checked
    if not checked.ok:
        if not quiet_warnings:
            show_warnings(name, checked.issues, options)
        raise InvalidTransmittal(name, checked.issues)
    found = StreamedInput(name, checked.name, checked.srf, dict(checked.parameters), streamed.count,
                          streamed.first_ids, streamed.frame, checked.issues)
    if not quiet_warnings:
        show_warnings(name, checked.issues, options)
        check_strict_issues(checked.issues, options)
    return found


def read_all_lights(paths, options: InputOptions, on_light_of, progress: Progress | None = None,
                    on_restart_of=None, in_chunks_of=None) -> list[StreamedInput]:
    """:func:`read_lights` for each input in turn (``on_light_of(k)`` takes the k-th input's lights): warnings
    printed once all are read (not through a progress bar), the first input with errors stops the reading
    (InvalidTransmittal, its errors printed by the caller after those warnings), --strict checked over all of
    them."""
    from sedris_light.errors import InvalidTransmittal
    found: list[StreamedInput] = []
    failed = None
    try:
        for k, path in enumerate(paths):
            restart = on_restart_of(k) if on_restart_of is not None else None
            try:
                chunked = in_chunks_of(k) if in_chunks_of is not None else None
                found.append(read_lights(path, options, on_light_of(k), on_restart=restart, quiet_warnings=True,
                                         in_chunks=chunked))
            except InvalidTransmittal as exc:
                failed = exc
                raise
            if progress is not None:
                progress.step()
    finally:
        if progress is not None:
            progress.close()
        for item in found:
            show_warnings(item.path, item.issues, options)
        if failed is not None:
            show_warnings(failed.path, failed.issues, options)
    check_strict_issues([issue for item in found for issue in item.issues], options)
    return found


def check_strict_issues(issues, options: InputOptions) -> None:
    if not options.strict:
        return
    count = sum(1 for issue in issues if issue.severity == "warning")
    if count:
        raise StrictWarnings(f"{count} {plural(count, 'warning')} under --strict: nothing written")


def show_warnings(path: str, issues, options: InputOptions) -> None:
    if options.quiet:
        return
    for issue in issues:
        if issue.severity == "warning":
            click.echo(issue_line(path, issue), err=True)


def note(message: str, options: InputOptions) -> None:
    """A message about what was done ("wrote …"), on stderr; --quiet leaves it out."""
    if not options.quiet:
        click.echo(message, err=True)


def plural(count: int, word: str, words: str | None = None) -> str:
    return word if count == 1 else (words or word + "s")


def to_stdout(output: str | None) -> bool:
    return output is None or output == STDIO


#: Output to stdout is held back until it reaches this size: a typical result is then all or nothing (an error
#: part-way leaves stdout empty), while a large one still streams in constant memory.
HOLD_BACK_BYTES = 8 << 20


def write_pieces(pieces: Iterable[str], output: str | None, force: bool = False) -> None:
    """Text pieces to stdout (``output`` None or ``-``), or to a file, atomically (a failure part-way leaves no
    partial file). On stdout, the first :data:`HOLD_BACK_BYTES` are held until the end or until there are more;
    past that, a failure leaves what was written, and the exit code says it is incomplete."""
    if to_stdout(output):
        held: list[str] | None = []
        size = 0
        for piece in pieces:
            if held is None:
                sys.stdout.write(piece)
                continue
            held.append(piece)
            size += len(piece)
            if size >= HOLD_BACK_BYTES:
                sys.stdout.write("".join(held))
                held = None
        if held:
            sys.stdout.write("".join(held))
        sys.stdout.flush()
        return
    from sedris_light.atomic import write_with

    def write(tmp) -> None:
        with open(tmp, "w", encoding="utf-8", newline="") as fh:
            for piece in pieces:
                fh.write(piece)
    write_with(output, write, force=force)


def write_data(data: bytes, output: str | None, force: bool = False) -> None:
    """Bytes to stdout (``output`` None or ``-``) or to a file, atomically."""
    if to_stdout(output):
        binary = getattr(sys.stdout, "buffer", None)
        if binary is None:  # a text-only stand-in (a caller's io.StringIO)
            sys.stdout.write(data.decode("utf-8"))
            return
        sys.stdout.flush()
        binary.write(data)
        binary.flush()
        return
    from sedris_light.atomic import write_bytes
    write_bytes(output, data, force=force)


def on_terminal() -> bool:
    """Whether stderr is a terminal (a person watching), where progress is shown."""
    try:
        return sys.stderr.isatty()
    except (AttributeError, ValueError):  # replaced or closed
        return False


class Progress:
    """Progress bars on stderr, one per phase (``reading``, ``writing``, ``saving``, ``validating``), when stderr
    is a terminal and the phase has at least ``threshold`` steps; nothing otherwise.

    :meth:`update` takes ``(phase, done, total)``, the shape of the USD writer's ``progress`` callback;
    :meth:`step` advances the current phase by one.
    """

    def __init__(self, enabled: bool | None = None, threshold: int = 20):
        self.enabled = on_terminal() if enabled is None else enabled
        self.threshold = threshold
        self.phase: str | None = None
        self.bar = None
        self.done = 0

    def start(self, phase: str, total: int) -> None:
        self.close()
        self.phase, self.done = phase, 0
        if self.enabled and total >= self.threshold:
            # redrawn every ~0.5 % rather than at every step: a stage of 100,000 lights would otherwise print
            # 100,000 lines' worth of redraws to the terminal
            self.bar = click.progressbar(length=total, label=phase, file=sys.stderr,
                                         update_min_steps=max(1, total // 200))
            self.bar.__enter__()

    def step(self, *_ignored) -> None:
        self.done += 1
        if self.bar is not None:
            self.bar.update(1)

    def update(self, phase: str, done: int, total: int) -> None:
        if phase != self.phase:
            self.start(phase, total)
        if self.bar is not None and done > self.done:
            self.bar.update(done - self.done)
        self.done = max(self.done, done)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.__exit__(None, None, None)
            self.bar = None
        self.phase = None

    def __enter__(self) -> Progress:
        return self

    def __exit__(self, *exc) -> bool:
        self.close()
        return False
