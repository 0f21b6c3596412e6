"""`voiceplan serve` as a real process: it prints where it listens, answers, refuses a non-loopback host and a
port in use in one line (exit 2), and stops cleanly on SIGTERM and SIGINT: exit 0, the port closed."""
from __future__ import annotations

import json
import os
import re
import signal
import socket
import subprocess
import sys
import urllib.error
import urllib.request
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
ENV = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT / "src"), os.environ.get("PYTHONPATH", "")]),
       "HF_HUB_OFFLINE": "1"}


def _serve(*args: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "voiceplan.cli", "serve", "--env", "robocup2024", *args],
                            cwd=ROOT, env=ENV, stderr=subprocess.PIPE, text=True)


def _port(proc: subprocess.Popen) -> int:
    line = proc.stderr.readline()
    found = re.search(r"http://127\.0\.0\.1:(\d+) ", line)
    assert found, line + proc.stderr.read()
    return int(found.group(1))


def _post(port: int, path: str, body: bytes) -> tuple[int, dict]:
    request = urllib.request.Request(f"http://127.0.0.1:{port}{path}", data=body, method="POST")
    try:
        with urllib.request.urlopen(request, timeout=30) as response:
            return response.status, json.loads(response.read())
    except urllib.error.HTTPError as exc:
        return exc.code, json.loads(exc.read())


def _closed(port: int) -> bool:
    with socket.socket() as sock:
        return sock.connect_ex(("127.0.0.1", port)) != 0


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT])
def test_serves_then_stops_cleanly_on_a_signal(sig) -> None:
    proc = _serve("--port", "0")
    try:
        port = _port(proc)
        assert _post(port, "/plan", b'{"id": 1, "command": "go to the office"}') == (
            200, {"id": 1, "actions": [{"action": "move_to", "destination": "office"}]})
        assert _post(port, "/plan", b'{"id": 2, "command": ') [0] == 400
        assert _post(port, "/plan", b'{"id": 3, "command": "go to the kitchen"}')[0] == 200
        proc.send_signal(sig)
        assert proc.wait(60) == 0
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    err = proc.stderr.read()
    assert "stopped" in err and "Traceback" not in err
    assert _closed(port)


def test_a_remote_host_needs_allow_remote() -> None:
    done = subprocess.run([sys.executable, "-m", "voiceplan.cli", "serve", "--env", "robocup2024",
                           "--host", "0.0.0.0"], cwd=ROOT, env=ENV, capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and "--allow-remote" in done.stderr and len(done.stderr.splitlines()) == 1


def test_a_port_in_use_is_one_line_and_exit_2() -> None:
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen(1)
        port = taken.getsockname()[1]
        done = subprocess.run([sys.executable, "-m", "voiceplan.cli", "serve", "--env", "robocup2024",
                               "--port", str(port)], cwd=ROOT, env=ENV, capture_output=True, text=True, timeout=120)
    assert done.returncode == 2, done.stderr
    assert done.stderr.startswith("voiceplan serve: error: Address already in use")
    assert len(done.stderr.splitlines()) == 1
