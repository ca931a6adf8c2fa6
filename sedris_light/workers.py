"""A process pool for batches that survives its workers being killed.

``concurrent.futures.ProcessPoolExecutor`` cannot: when one worker dies (the OOM killer's SIGKILL, a crash in a C
library) the whole pool is broken, every pending future fails, and nothing says which input was being worked on.
Here each worker has its own pipe and is handed a few inputs at a time; it sends back each result as soon as it
has it, so when a worker dies the first input it had not answered is the one it died on. That input is tried
once more in a fresh worker (the first death may have been another file's doing, a machine short of memory); if
that one dies too, the input's result is made by ``on_death``. The inputs the dead worker held after it are handed
out again, and the pool goes on at full size.

Results come back in input order. On Linux workers are forked (they start in milliseconds, without importing
everything again, and inherit the parent's state, test doubles included); a pool whose workers cannot be started at all (a process limit, no memory to fork)
runs the inputs in this process instead, and one that can start only some of them carries on with those.
"""
from __future__ import annotations

import multiprocessing
import signal
import sys
from collections import deque
from dataclasses import dataclass, field
from multiprocessing.connection import Connection, wait
from typing import Any, Callable, Iterator, Sequence

from .errors import SedrisLightError

#: Tries an input gets: the first and one more in a fresh worker.
ATTEMPTS = 2
#: Seconds a worker gets to leave after it was told to (at the end) or sent SIGTERM (on Ctrl-C).
_GRACE = 5.0

_STOPPING = {signal.SIGINT, signal.SIGTERM}
# fork on Linux only: elsewhere (macOS) the system libraries are not safe to use in a forked child.
_CONTEXT = multiprocessing.get_context("fork" if sys.platform.startswith("linux") else None)


@dataclass(eq=False)  # by identity: a worker is a key
class _Worker:
    process: Any
    conn: Connection
    held: deque = field(default_factory=deque)  # indices handed to it and not answered yet, in order


def run_pool(items: Sequence, work: Callable[[Any], Any], on_death: Callable[[Any, int], Any], *, size: int,
             chunk: int = 1, ahead: int = 0, context=None) -> Iterator[Any]:
    """``work(item)`` for every item, in worker processes, yielded in input order.

    ``work`` must not raise (it is the caller's job to turn its failures into results). ``on_death(item,
    exitcode)`` makes the result of an item whose worker died on it ``ATTEMPTS`` times (``exitcode`` is
    ``-signal`` for a signal, as in :attr:`multiprocessing.Process.exitcode`). ``size``: workers at most.
    ``chunk``: inputs handed to a worker at a time. ``ahead``: batches a worker is handed beyond the one it works
    on (it takes them in while it works, so that it never waits for the parent between inputs; worth it when an
    input is costly to make or to send, as a tile's lights are). ``context``: the multiprocessing context to start
    workers with (default: fork on Linux); with another than fork, ``work`` must pickle.
    """
    pool = _Pool(items, work, on_death, size, chunk, context or _CONTEXT, ahead)
    try:
        yield from pool.results()
    finally:
        pool.stop()


class _Pool:
    def __init__(self, items, work, on_death, size, chunk, context=_CONTEXT, ahead=0):
        self.context = context
        self.ahead = max(0, ahead)
        self.items = items
        self.work = work
        self.on_death = on_death
        self.size = max(1, min(size, len(items)))
        self.chunk = max(1, chunk)
        self.queue: deque[int] = deque(range(len(items)))
        self.retries: deque[int] = deque()      # handed out alone, before the queue
        self.deaths: dict[int, int] = {}         # index -> how many workers died on it
        self.done: dict[int, Any] = {}
        self.workers: list[_Worker] = []
        self.idle_deaths = 0

    # -- workers --------------------------------------------------------------------------------------------

    def _start(self) -> _Worker | None:
        """A new worker, or None when no process can be started."""
        parent, child = self.context.Pipe()
        # What a forked worker inherits of the other pipes (a worker started otherwise inherits nothing).
        inherited = [w.conn for w in self.workers] + [parent] if self.context.get_start_method() == "fork" else []
        process = self.context.Process(target=_serve, args=(child, self.work, inherited, self.ahead > 0),
                                       daemon=True)
        # Ctrl-C and SIGTERM held off across the fork: the worker sets its own handlers first (a Ctrl-C meeting
        # the command line's handler in a worker would print a traceback), and the parent acts on it after.
        held = _block(_STOPPING)
        try:
            process.start()
        except (OSError, AssertionError):
            # EAGAIN (a process limit), ENOMEM: carry on with the workers there are, or in this process. (An
            # AssertionError: this process is itself a daemonic worker, which may not have children.)
            parent.close()
            child.close()
            return None
        finally:
            _restore(held)
        child.close()  # so that the parent sees EOF once the worker is gone
        worker = _Worker(process, parent)
        self.workers.append(worker)
        return worker

    def _fill(self) -> None:
        while len(self.workers) < self.size and self._start() is not None:
            pass

    def _hand_out(self) -> None:
        for worker in self.workers:
            while self._takes_more(worker):
                if self.retries:
                    batch = [self.retries.popleft()]
                else:
                    batch = [self.queue.popleft() for _ in range(min(self.chunk, len(self.queue)))]
                if not batch:
                    return
                self._send(worker, batch)

    def _takes_more(self, worker: _Worker) -> bool:
        """Whether ``worker`` is handed another batch now: an idle one is; one at work up to ``ahead`` batches beyond
        the one it works on, but not while an input a worker died on waits or is held (that one is tried alone:
        nothing is queued behind it, nor it behind another)."""
        if not worker.held:
            return True
        if self.retries or any(index in self.deaths for index in worker.held):
            return False
        return len(worker.held) <= self.chunk * self.ahead

    def _send(self, worker: _Worker, batch: list[int]) -> None:
        worker.held.extend(batch)
        try:
            worker.conn.send([(i, self.items[i]) for i in batch])
        except OSError:  # it is already gone; its sentinel says so next
            pass

    # -- the loop -------------------------------------------------------------------------------------------

    def results(self) -> Iterator[Any]:
        total = len(self.items)
        following = 0
        self._fill()
        while following < total:
            if not self.workers:
                self._in_process()
            else:
                self._hand_out()
                self._wait()
            while following in self.done:
                yield self.done.pop(following)
                following += 1

    def _wait(self) -> None:
        by_handle = {}
        for worker in self.workers:
            by_handle[worker.conn] = worker
            by_handle[worker.process.sentinel] = worker
        ready = wait(list(by_handle))
        for worker in dict.fromkeys(by_handle[r] for r in ready):
            alive = self._receive(worker)
            if not alive or not worker.process.is_alive():
                self._buried(worker)

    def _receive(self, worker: _Worker) -> bool:
        """Take every result the worker has sent; False once its pipe is closed (it has ended)."""
        try:
            while worker.conn.poll():
                index, result = worker.conn.recv()
                self.done[index] = result
                if worker.held and worker.held[0] == index:
                    worker.held.popleft()
                else:  # cannot happen (a worker answers in order), but never lose track of an input
                    worker.held.remove(index)
        except (EOFError, OSError):
            return False
        return True

    def _buried(self, worker: _Worker) -> None:
        worker.process.join(_GRACE)
        if worker.process.is_alive():  # its pipe broke but it lives on: it is of no use
            worker.process.kill()
            worker.process.join()
        self.workers.remove(worker)
        worker.conn.close()
        code = worker.process.exitcode
        if worker.held:
            culprit = worker.held.popleft()
            self.queue.extendleft(reversed(worker.held))  # not its fault: back at the front, in order
            self.deaths[culprit] = self.deaths.get(culprit, 0) + 1
            if self.deaths[culprit] < ATTEMPTS:
                fresh = self._start()  # alone, in a process that has held nothing else
                if fresh is not None:
                    self._send(fresh, [culprit])
                else:
                    self.retries.append(culprit)
            else:
                self.done[culprit] = self.on_death(self.items[culprit], code)
        else:
            self.idle_deaths += 1
        # Workers that die before they get anything (a broken environment) are not replaced for ever.
        if self.idle_deaths <= self.size:
            self._fill()

    def _in_process(self) -> None:
        """No worker could be started: what is left is worked on here, but for an input that killed a worker
        already, which would kill this process too."""
        while self.retries:
            index = self.retries.popleft()
            self.done[index] = self.on_death(self.items[index], None)
        while self.queue:
            index = self.queue.popleft()
            self.done[index] = self.work(self.items[index])

    def stop(self) -> None:
        """Tell every worker to leave (at the end) or make it (an error, Ctrl-C), and wait until they have."""
        finished = not self.queue and not self.retries and not any(w.held for w in self.workers)
        for worker in self.workers:
            try:
                if finished:
                    worker.conn.send(None)
                else:
                    worker.process.terminate()
            except (OSError, ValueError):
                pass
        for worker in self.workers:
            worker.process.join(_GRACE)
            if worker.process.is_alive():
                worker.process.kill()
                worker.process.join()
            worker.conn.close()
        self.workers = []


def _block(signals: set) -> set | None:
    return signal.pthread_sigmask(signal.SIG_BLOCK, signals) if hasattr(signal, "pthread_sigmask") else None


def _restore(mask: set | None) -> None:
    if mask is not None:
        signal.pthread_sigmask(signal.SIG_SETMASK, mask)


def _unblock(signals: set) -> None:
    if hasattr(signal, "pthread_sigmask"):  # the mask outlives fork and exec
        signal.pthread_sigmask(signal.SIG_UNBLOCK, signals)


def _serve(conn: Connection, work: Callable[[Any], Any], inherited: list[Connection], ahead: bool = False) -> None:
    """A worker: ``work`` each input it is handed, sending back each result at once, until told to leave.
    ``ahead``: the parent hands it inputs while it works, which a thread takes in (else the parent's send of a
    large input would wait for this worker to finish the one before)."""
    # Ctrl-C is the parent's to handle (it stops the workers); SIGTERM simply ends a worker (not the command
    # line's handler, inherited through fork, which would print a traceback).
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    _unblock(_STOPPING)
    # The parent's ends of every pipe, this one's too, came along with the fork: held here, they would keep a
    # worker whose parent was killed waiting for input for ever instead of seeing the end of its pipe.
    for other in inherited:
        other.close()
    receive = _received_in_thread(conn) if ahead else conn.recv
    while True:
        try:
            batch = receive()
        except (EOFError, OSError):
            return
        if batch is None:
            return
        for index, item in batch:
            result = work(item)
            try:
                conn.send((index, result))
            except OSError:
                return


def _received_in_thread(conn: Connection) -> Callable[[], Any]:
    """What ``conn`` receives, taken in by a thread as it comes: a function that gives the next (or raises the
    EOFError or OSError that ended the pipe)."""
    import queue
    import threading
    inbox: queue.SimpleQueue = queue.SimpleQueue()

    def take_in() -> None:
        while True:
            try:
                item = conn.recv()
            except (EOFError, OSError) as exc:
                inbox.put(exc)
                return
            inbox.put(item)
            if item is None:
                return

    threading.Thread(target=take_in, name="sedris-light-inbox", daemon=True).start()

    def receive() -> Any:
        item = inbox.get()
        if isinstance(item, BaseException):
            raise item
        return item

    return receive


def connect_dask(scheduler: str, connect_timeout: float):
    """A ``distributed.Client`` of the scheduler at ``scheduler``; :class:`SedrisLightError` in one line when
    distributed is missing or the scheduler cannot be reached within ``connect_timeout`` seconds."""
    import logging
    try:
        from distributed import Client
    except ImportError:
        raise SedrisLightError("--scheduler needs Dask distributed: pip install 'sedris-light[dask]'") from None
    # distributed logs each failed attempt; the one message below says what happened
    quiet = [logging.getLogger(name) for name in ("distributed", "distributed.client", "distributed.comm")]
    levels = [logger.level for logger in quiet]
    for logger in quiet:
        logger.setLevel(logging.CRITICAL)
    try:
        return Client(scheduler, timeout=connect_timeout)
    except Exception as exc:  # OSError, TimeoutError, and whatever a comm backend raises for a bad peer
        reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise SedrisLightError(f"cannot reach the Dask scheduler at {scheduler} within {connect_timeout:g} s: "
                               f"{reason}") from None
    finally:
        for logger, level in zip(quiet, levels):
            logger.setLevel(level)
