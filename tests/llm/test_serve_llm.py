"""`voiceplan serve --planner cascade` on the tiny random LLM: the process loads the model before it listens,
/health says so, the rule parser answers what it parses and the LLM the rest, and SIGTERM stops it (exit 0)."""
from __future__ import annotations

import json
import signal
import subprocess
import sys
import urllib.request
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "serve"))
from test_serve_process import ENV, ROOT, _closed, _port, _post  # noqa: E402  (the same helpers, not a copy)


def test_the_cascade_served_by_a_real_process(tiny_cfg) -> None:
    proc = subprocess.Popen([sys.executable, "-m", "voiceplan.cli", "serve", "--env", "robocup2024", "--port", "0",
                             "--planner", "cascade", "--model", tiny_cfg["checkpoint"], "--adaptation", "gcd"],
                            cwd=ROOT, env=ENV, stderr=subprocess.PIPE, text=True)
    try:
        port = _port(proc)
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/health", timeout=30) as response:
            health = json.loads(response.read())
        assert health["planner"] == "cascade" and health["model"] == tiny_cfg["name"] and health["model_loaded"]
        bodies = [b'{"id": "parsed", "command": "go to the office"}',
                  b'{"id": "refused", "command": "please do the thing with the stuff over there"}',
                  b'{"id": "empty", "command": " "}']
        with ThreadPoolExecutor(3) as pool:
            (s1, parsed), (s2, refused), (s3, empty) = pool.map(lambda b: _post(port, "/plan", b), bodies)
        assert (s1, s2, s3) == (200, 200, 200)
        assert parsed == {"id": "parsed", "actions": [{"action": "move_to", "destination": "office"}]}
        assert refused["id"] == "refused"
        assert refused["note"].startswith("planned by the llm planner") if refused["actions"] \
            else refused["reason"].startswith("rule: ") and "; llm: " in refused["reason"]
        assert empty == {"id": "empty", "actions": [], "reason": "empty command"}
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(60) == 0
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert _closed(port)
