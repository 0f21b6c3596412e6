"""Concurrent requests planned together: one worker thread owns the planner and plans what has queued up (at most
`max_batch`, waiting at most `window_s` after the first) with one `plan_many` call.

Why a thread of its own: torch is not re-entrant across threads here, and an LLM's batch of 8 costs little more
than one command (README, "LLM planner (inference)"), so requests that arrive together should share a pass. The
HTTP handlers only put requests in a queue and await their futures; the model is touched by this thread alone.
A batch that raises is replanned one request at a time, so a failure costs only the request that caused it.
"""
from __future__ import annotations

import logging
import queue
import threading
import time
from collections.abc import Mapping
from concurrent.futures import Future
from dataclasses import dataclass, field
from typing import Any

from voiceplan.planners.base import Planner, PlanResult, plan_many

log = logging.getLogger(__name__)

Item = tuple[list[str], Mapping[str, Any] | None]


@dataclass
class _Job:
    item: Item
    future: Future[PlanResult | None] = field(default_factory=Future)


class Batcher:
    """Plans submitted requests in batches on its own thread (`start` it, `close` it); `batches` counts the
    plan_many calls and their sizes, for /health and the tests."""

    def __init__(self, planner: Planner, max_batch: int, window_s: float) -> None:
        if max_batch < 1 or window_s < 0:
            raise ValueError("max_batch must be at least 1 and the window at least 0 s")
        self.planner = planner
        self.max_batch = max_batch
        self.window_s = window_s
        self.batches: list[int] = []
        self._queue: queue.Queue[_Job | None] = queue.Queue()
        self._thread = threading.Thread(target=self._run, name="voiceplan-planner", daemon=True)
        self._closed = False

    def start(self) -> None:
        self._thread.start()

    def submit(self, item: Item) -> Future[PlanResult | None]:
        """The future of one request's result (None: nested too deeply for the planner, as plan_many says; an
        exception: planning it failed)."""
        if self._closed:
            raise RuntimeError("the planner is shutting down")
        job = _Job(item)
        self._queue.put(job)
        return job.future

    def pending(self) -> int:
        """Requests waiting for a batch (not the one being planned)."""
        return self._queue.qsize()

    def close(self, timeout_s: float | None = None) -> None:
        """Plans what was already submitted, then stops the thread (waiting at most `timeout_s`)."""
        self._closed = True
        self._queue.put(None)
        if self._thread.is_alive():
            self._thread.join(timeout_s)

    def _run(self) -> None:
        stop = False
        while not stop:
            first = self._queue.get()
            if first is None:
                break
            jobs = [first]
            deadline = time.monotonic() + self.window_s
            while len(jobs) < self.max_batch:
                try:   # what is queued already is taken at once; then wait out the window
                    job = self._queue.get(timeout=max(0.0, deadline - time.monotonic()))
                except queue.Empty:
                    break
                if job is None:
                    stop = True
                    break
                jobs.append(job)
            self._plan(jobs)
        while True:   # a request that raced the close still gets an answer
            try:
                job = self._queue.get_nowait()
            except queue.Empty:
                return
            if job is not None and job.future.set_running_or_notify_cancel():
                job.future.set_exception(RuntimeError("the planner is shutting down"))

    def _plan(self, jobs: list[_Job]) -> None:
        jobs = [job for job in jobs if job.future.set_running_or_notify_cancel()]
        if not jobs:
            return
        self.batches.append(len(jobs))
        try:
            results = plan_many(self.planner, [job.item for job in jobs])
        except Exception:
            if len(jobs) == 1:
                log.exception("planning a request failed")
                jobs[0].future.set_exception(RuntimeError("planning this request failed"))
                return
            for job in jobs:   # one at a time: only the request that fails gets the error
                self._plan_alone(job)
            return
        for job, result in zip(jobs, results):
            job.future.set_result(result)

    def _plan_alone(self, job: _Job) -> None:
        try:
            (result,) = plan_many(self.planner, [job.item])
        except Exception:
            log.exception("planning a request failed")
            job.future.set_exception(RuntimeError("planning this request failed"))
        else:
            job.future.set_result(result)


__all__ = ["Batcher"]
