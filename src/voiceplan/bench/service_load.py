"""The planner service under a bounded load (voiceplan.bench.robot, part 2): a server process started from its
command line, a load of text requests from 1, then 8, concurrent clients on 127.0.0.1, and the server stopped
with SIGTERM, its exit status recorded.

Why every bound: a benchmark that waits on a hung server never writes its report. The server gets
`start_timeout_s` to answer /health, the levels together `time_limit_s` (no request is sent past it, and a
request's timeout never reaches past it), one request `request_timeout_s`, and SIGTERM `stop_timeout_s` before
SIGKILL, so the load test stops by itself whatever the server does.
"""
from __future__ import annotations

import collections
import json
import re
import signal
import subprocess
import threading
import time
import urllib.error
import urllib.request
from collections.abc import Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from typing import Any

from voiceplan.bench.quantiles import latency

LISTENING = re.compile(r"http://127\.0\.0\.1:(\d+)\b")   # the line `voiceplan serve` prints once it listens


@dataclass(frozen=True)
class LoadBounds:
    """robot.yaml `service`: the load and its bounds (seconds)."""

    clients: tuple[int, ...]
    requests_per_client: int
    start_timeout_s: float
    time_limit_s: float
    request_timeout_s: float
    stop_timeout_s: float

    def __post_init__(self) -> None:
        if not self.clients or min(self.clients) < 1 or self.requests_per_client < 1:
            raise ValueError("robot.yaml service: clients must list counts of at least 1, requests_per_client >= 1")
        if min(self.start_timeout_s, self.time_limit_s, self.request_timeout_s, self.stop_timeout_s) <= 0:
            raise ValueError("robot.yaml service: every timeout and time limit must be over 0 s")


class NotServing(Exception):
    """The server exited, or did not answer /health, before serving: the one-line reason."""


class Server:
    """A server process started from `argv`: its port read from the line it prints on stderr, the rest of
    stderr kept (the last lines) for a reason, so the pipe never fills."""

    def __init__(self, argv: Sequence[str], env: Mapping[str, str]) -> None:
        self.proc = subprocess.Popen(list(argv), env=dict(env), stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                     stderr=subprocess.PIPE, text=True, errors="replace")
        self.port: int | None = None
        self.listening = threading.Event()
        self.tail: collections.deque[str] = collections.deque(maxlen=5)
        self._reader = threading.Thread(target=self._read, name="bench-serve-stderr", daemon=True)
        self._reader.start()

    def _read(self) -> None:
        assert self.proc.stderr is not None
        for line in self.proc.stderr:
            found = LISTENING.search(line) if self.port is None else None
            if found:
                self.port = int(found.group(1))
                self.listening.set()
            self.tail.append(line.strip())
        self.listening.set()   # stderr closed: the process is gone

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    def _why(self, what: str) -> str:
        lines = [line for line in self.tail if line]
        return f"{what}: {lines[-1]}" if lines else what

    def ready(self, timeout_s: float) -> dict[str, Any]:
        """/health's answer once it is 200; NotServing when the process exits first or `timeout_s` passes."""
        deadline = time.perf_counter() + timeout_s
        self.listening.wait(timeout_s)
        while time.perf_counter() < deadline:
            if self.proc.poll() is not None:
                self._reader.join(5)
                raise NotServing(self._why(f"the server exited with {self.proc.returncode} before serving"))
            if self.port is not None:
                wait = max(0.1, min(5.0, deadline - time.perf_counter()))
                try:
                    with urllib.request.urlopen(f"{self.url}/health", timeout=wait) as response:
                        return json.loads(response.read())
                except (OSError, ValueError):
                    pass
            time.sleep(0.2)
        raise NotServing(self._why(f"the server did not answer /health within {timeout_s:g} s"))

    def stop(self, timeout_s: float) -> dict[str, Any]:
        """SIGTERM, then SIGKILL after `timeout_s`: {"exit_code", "stopped_cleanly" (exit 0 on SIGTERM)}."""
        killed = False
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout_s)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
                killed = True
        self._reader.join(5)
        return {"exit_code": self.proc.returncode, "killed_after_stop_timeout": killed,
                "stopped_cleanly": self.proc.returncode == 0 and not killed}


def _post(url: str, command: str, timeout_s: float) -> tuple[str, dict[str, Any] | None]:
    """("ok" | "timeout" | "error: ...", the plan) for one POST /plan."""
    body = json.dumps({"command": command}).encode("utf-8")
    request = urllib.request.Request(f"{url}/plan", data=body, method="POST",
                                     headers={"content-type": "application/json"})
    try:
        with urllib.request.urlopen(request, timeout=timeout_s) as response:
            return "ok", json.loads(response.read())
    except TimeoutError:
        return "timeout", None
    except urllib.error.HTTPError as exc:
        return f"error: HTTP {exc.code}", None
    except urllib.error.URLError as exc:
        return ("timeout", None) if isinstance(exc.reason, TimeoutError) else (f"error: {exc.reason}", None)
    except (OSError, ValueError) as exc:
        return f"error: {type(exc).__name__}", None


def _level(url: str, commands: Sequence[str], clients: int, per_client: int, deadline: float,
           request_timeout_s: float) -> dict[str, Any]:
    """`clients` threads, each sending its `per_client` commands one after another (client k starts at command
    k * per_client of the sample); a request's latency is from its send to its answer read."""
    def client(k: int) -> list[tuple[str, float, dict[str, Any] | None]]:
        done = []
        for j in range(per_client):
            left = deadline - time.perf_counter()
            if left <= 0:
                done.append(("not sent: time limit", 0.0, None))
                continue
            start = time.perf_counter()
            outcome, answer = _post(url, commands[(k * per_client + j) % len(commands)], min(request_timeout_s, left))
            done.append((outcome, time.perf_counter() - start, answer))
        return done

    start = time.perf_counter()
    with ThreadPoolExecutor(clients, thread_name_prefix="bench-client") as pool:
        outcomes = [o for per in pool.map(client, range(clients)) for o in per]
    wall = time.perf_counter() - start
    ok = [(seconds, answer) for outcome, seconds, answer in outcomes if outcome == "ok"]
    errors = collections.Counter(o for o, _, _ in outcomes if o.startswith("error"))
    return {"clients": clients, "requests": len(outcomes), "answered": len(ok),
            "timeouts": sum(o == "timeout" for o, _, _ in outcomes),
            "not_sent": sum(o.startswith("not sent") for o, _, _ in outcomes), "errors": sum(errors.values()),
            "error_kinds": dict(errors),
            **latency([s for s, _ in ok]), "wall_s": round(wall, 3),
            "throughput_per_s": round(len(ok) / wall, 3) if wall > 0 else None,
            "empty_plans": sum(not a.get("actions") for _, a in ok if a is not None)}


def load_test(argv: Sequence[str], env: Mapping[str, str], commands: Sequence[str],
              bounds: LoadBounds) -> dict[str, Any]:
    """Start the server `argv`, wait for /health, send one untimed-in-the-levels first request (reported as
    `first_request_s`), then each level of `bounds.clients`; stop it. A server that never serves is
    {"skipped": why}, with how it stopped."""
    if not commands:
        raise ValueError("the load test needs at least one command")
    started = time.perf_counter()
    server = Server(argv, env)
    try:
        health = server.ready(bounds.start_timeout_s)
    except NotServing as exc:
        return {"skipped": str(exc), **server.stop(bounds.stop_timeout_s)}
    except BaseException:
        server.stop(bounds.stop_timeout_s)
        raise
    try:
        ready_s = time.perf_counter() - started
        deadline = time.perf_counter() + bounds.time_limit_s
        first_start = time.perf_counter()
        first, _ = _post(server.url, commands[0], min(bounds.request_timeout_s, bounds.time_limit_s))
        first_s = time.perf_counter() - first_start
        levels = {str(c): _level(server.url, commands, c, bounds.requests_per_client, deadline,
                                 bounds.request_timeout_s) for c in bounds.clients}
        hit_limit = time.perf_counter() >= deadline
    finally:
        stopped = server.stop(bounds.stop_timeout_s)
    return {"health": health, "spawn_to_ready_s": round(ready_s, 3),
            "first_request": {"outcome": first, "seconds": round(first_s, 3)}, "clients": levels,
            "time_limit_reached": hit_limit, **stopped}
