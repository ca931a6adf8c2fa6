"""The process pool (sedris_light.workers.run_pool): results in input order, whatever the workers do; an input a
worker dies on is tried once more alone, then answered by on_death; the inputs the dead worker held besides are
handed out again. With ``ahead`` a worker holds its next inputs while it works; none of that may change."""
import os
import signal
from pathlib import Path

import pytest

from sedris_light.workers import ATTEMPTS, run_pool


def _work(item):
    kind, value, marker = item
    if kind == "poison":  # kills every worker that takes it
        os.kill(os.getpid(), signal.SIGKILL)
    if kind == "flaky" and not os.path.exists(marker):  # kills the first worker only
        Path(marker).write_text("died once")
        os._exit(3)
    return ("ok", value * value, os.getpid())


def _death(item, exitcode):
    return ("died", item[1], exitcode)


@pytest.mark.parametrize("ahead", [0, 1, 2])
@pytest.mark.parametrize("chunk", [1, 3])
def test_results_in_order_whatever_the_workers_do(tmp_path, ahead, chunk):
    items = []
    for k in range(24):
        kind = "poison" if k in (5, 17) else "flaky" if k in (2, 11) else "plain"
        items.append((kind, k, str(tmp_path / f"marker-{k}")))
    results = list(run_pool(items, _work, _death, size=2, chunk=chunk, ahead=ahead))
    assert [r[1] if r[0] == "died" else int(r[1] ** 0.5) for r in results] == list(range(24))
    for k, result in enumerate(results):
        if k in (5, 17):
            assert result == ("died", k, -signal.SIGKILL)
        else:
            assert result[:2] == ("ok", k * k)
    for k in (2, 11):  # each died once, and the second try in a fresh process succeeded
        assert (tmp_path / f"marker-{k}").exists()


def test_a_poisoned_input_is_tried_twice_then_answered_by_on_death(tmp_path):
    tries = tmp_path / "tries"
    tries.mkdir()

    items = [("plain", 1, ""), ("poison", 2, ""), ("plain", 3, "")]
    results = list(run_pool(items, _counting(tries), _death, size=2, ahead=1))
    assert results[1] == ("died", 2, -signal.SIGKILL)
    assert len(list(tries.iterdir())) == ATTEMPTS
    assert [results[0][:2], results[2][:2]] == [("ok", 1), ("ok", 9)]


class _counting:
    def __init__(self, folder: Path):
        self.folder = folder

    def __call__(self, item):
        if item[0] == "poison":
            (self.folder / str(os.getpid())).write_text("")
        return _work(item)


class _Recorded(list):
    """Inputs that remember which of them the pool has asked for (it asks when it hands one to a worker)."""

    def __init__(self, items):
        super().__init__(items)
        self.asked: list[int] = []

    def __getitem__(self, index):
        self.asked.append(index)
        return super().__getitem__(index)


@pytest.mark.parametrize("ahead", [0, 1])
def test_ahead_hands_a_worker_its_next_input_while_it_works(ahead):
    # A large input (8 MB, more than a pipe holds) with each: a worker that did not take inputs in while it
    # works would hold up the parent's send.
    items = _Recorded([("plain", k, "", b"x" * 8_000_000) for k in range(8)])
    results = run_pool(items, _work_large, _death, size=2, ahead=ahead)
    first = next(results)
    assert first[:2] == ("ok", 0)
    # Before the first result, each of the two workers was handed 1 + ahead inputs (maybe more since).
    assert set(range(2 * (1 + ahead))) <= set(items.asked)
    assert [r[:2] for r in results] == [("ok", k * k) for k in range(1, 8)]


def _work_large(item):
    return _work(item[:3])
