"""The Batcher alone: at most max_batch a batch, what queued meanwhile taken together, the window waited for
stragglers, a failing request failing alone, and a close that still answers what was submitted."""
from __future__ import annotations

from concurrent.futures import Future

import pytest
from gated import Gated   # tests/serve/gated.py

from voiceplan.planners.base import PlanResult
from voiceplan.serve.batcher import Batcher


def _queued(planner: Gated, max_batch: int, first: str, then: list[str]) -> tuple[Batcher, list[Future]]:
    """A started batcher planning `first` alone at the gate, with `then` queued behind it; the gate opened."""
    batcher = Batcher(planner, max_batch=max_batch, window_s=0)
    batcher.start()
    futures = [batcher.submit(([first], None))]
    assert planner.entered.wait(20)
    futures += [batcher.submit(([t], None)) for t in then]
    assert batcher.pending() == len(then)
    planner.gate.set()
    return batcher, futures


def _said(future: Future[PlanResult | None]) -> str:
    return future.result(20).actions[0].text


def test_queued_requests_go_in_batches_of_at_most_max_batch() -> None:
    planner = Gated()
    batcher, futures = _queued(planner, 3, "0", [str(i) for i in range(1, 8)])
    assert [_said(f) for f in futures] == [str(i) for i in range(8)]
    batcher.close(20)
    assert planner.batches == [["0"], ["1", "2", "3"], ["4", "5", "6"], ["7"]] and batcher.batches == [1, 3, 3, 1]


def test_the_window_waits_for_a_straggler() -> None:
    planner = Gated()
    planner.gate.set()
    batcher = Batcher(planner, max_batch=4, window_s=1.0)
    batcher.start()
    a = batcher.submit((["a"], None))
    b = batcher.submit((["b"], None))   # well inside the window
    assert [_said(a), _said(b)] == ["a", "b"]
    batcher.close(20)
    assert planner.batches == [["a", "b"]]


def test_a_failing_request_fails_alone() -> None:
    planner = Gated()
    batcher, (first, a, boom, b) = _queued(planner, 8, "x", ["a", "boom", "b"])
    assert [_said(first), _said(a), _said(b)] == ["x", "a", "b"]
    with pytest.raises(RuntimeError, match="planning this request failed"):
        boom.result(20)
    batcher.close(20)
    assert planner.batches[1] == ["a", "boom", "b"] and planner.batches[2:] == [["a"], ["boom"], ["b"]]


def test_close_answers_what_was_submitted_then_refuses_more() -> None:
    planner = Gated()
    batcher = Batcher(planner, max_batch=2, window_s=0)
    batcher.start()
    futures = [batcher.submit(([str(i)], None)) for i in range(5)]
    planner.gate.set()
    batcher.close(20)
    assert [_said(f) for f in futures] == ["0", "1", "2", "3", "4"]
    with pytest.raises(RuntimeError, match="shutting down"):
        batcher.submit((["late"], None))
