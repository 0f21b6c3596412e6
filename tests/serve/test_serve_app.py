"""`voiceplan serve`'s app (FastAPI's TestClient, the rule planner): each request answered like one line of
`voiceplan plan --input` (compared with the batch module's own output for that line), one JSON error per bad
request with the next good one still answered, concurrent requests batched, one failure costing one request."""
from __future__ import annotations

import io
import json
import time
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import numpy as np
import pytest
import soundfile as sf
from fastapi.testclient import TestClient
from gated import Gated   # tests/serve/gated.py

from voiceplan.arenas.model import load_arena
from voiceplan.arenas.semantic_map import arena_semantic_map
from voiceplan.limits import default_limits
from voiceplan.planners.batch import plan_records
from voiceplan.planners.registry import get_planner
from voiceplan.serve.app import build_app
from voiceplan.serve.settings import serve_settings

ARENA = load_arena("robocup2024")
SMAP = arena_semantic_map(ARENA)
GOOD = {"id": "good", "command": "go to the office"}


def _app(planner: Any, recognizer: Any = None, **settings: Any):
    return build_app(planner, arena_name="robocup2024", semantic_map=SMAP, limits=default_limits(),
                     settings=serve_settings().replace(**settings), recognizer=recognizer, arena=ARENA)


@pytest.fixture(scope="module")
def rule():
    return get_planner("rule", ARENA)


@pytest.fixture(scope="module")
def client(rule) -> Iterator[TestClient]:
    with TestClient(_app(rule)) as c:
        yield c


def _as_a_line(rule, body: bytes) -> dict[str, Any]:
    """What `voiceplan plan --input` writes for `body` as the only line of a file (the arena's map unless the
    line brings one), less what only a file has: the line number."""
    try:
        record = json.loads(body)
        if isinstance(record, dict) and record.get("map") is None:
            body = json.dumps({**record, "map": SMAP}).encode()
    except (ValueError, RecursionError):
        pass
    (out,) = plan_records(rule, [body], progress=False)
    out.pop("line", None)
    if "reason" in out:
        out["reason"] = out["reason"].removeprefix("input line 1: ")
    return out


def test_health(client) -> None:
    health = client.get("/health").json()
    assert health == {"ok": True, "planner": "rule", "arena": "robocup2024", "model": "none",
                      "model_loaded": False, "asr": None, "asr_loaded": False,
                      "max_batch": serve_settings().max_batch, "batch_window_ms": serve_settings().batch_window_ms,
                      "pending": 0}


@pytest.mark.parametrize("request_body", [
    {"id": 1, "command": "go to the office"},
    {"id": "h", "hypotheses": ["go to the ofice", "go to the office"]},
    {"command": "find a person in the kitchen"},                                        # no id: null
    {"id": 2, "command": "go to the office", "map": {"rooms": [{"name": "office"}]}},  # its own map
    {"id": 3, "command": "   "},                                                        # empty command
    {"id": 4, "command": "please do the thing"},                                        # no reading
])
def test_text_and_hypotheses_are_answered_like_a_line(client, rule, request_body) -> None:
    body = json.dumps(request_body).encode()
    response = client.post("/plan", content=body)
    assert response.status_code == 200
    assert response.json() == _as_a_line(rule, body)


def test_a_planned_command_without_a_map_uses_the_arena_map(client) -> None:
    assert client.post("/plan", json=GOOD).json() == {"id": "good", "actions": [{"action": "move_to",
                                                                                 "destination": "office"}]}


def _nested(depth: int) -> bytes:
    return b'{"id": 9, "command": "go", "x": ' + b"[" * depth + b"]" * depth + b"}"


BAD = {
    "invalid JSON": (b'{"id": 5, "command": "go to the', 400),
    "not an object": (b'["go to the office"]', 400),
    "empty body": (b"", 400),
    "non-UTF-8 bytes": (b'{"id": 6, "command": "go to the \xff office"}', 400),
    "hypotheses a string": (b'{"id": 7, "hypotheses": "a string"}', 400),
    "hypotheses not text": (b'{"id": 7, "hypotheses": ["go", 3]}', 400),
    "NaN": (b'{"id": 8, "command": "go", "x": NaN}', 400),
    "deep nesting": (_nested(100_000), 400),
    "lone surrogate": (b'{"id": 10, "command": "go to \\ud800 the office"}', 400),
    "too many hypotheses": (json.dumps({"id": 11, "hypotheses": ["go"] * 17}).encode(), 200),
    "oversized map": (json.dumps({"id": 12, "command": "go to the office",
                                  "map": {"rooms": [{"name": f"r{i}"} for i in range(65)]}}).encode(), 200),
    "map of the wrong shape": (json.dumps({"id": 13, "command": "go", "map": {"rooms": "kitchen"}}).encode(), 200),
}


@pytest.mark.parametrize("name", sorted(BAD))
def test_a_bad_request_is_one_answer_and_the_next_one_is_planned(client, rule, name) -> None:
    body, status = BAD[name]
    response = client.post("/plan", content=body)
    assert response.status_code == status, response.text
    answer = response.json()
    assert answer["actions"] == [] and answer["reason"]
    if name not in ("deep nesting", "empty body"):   # a file skips a blank line; Python's json reads no
                                                     # line that deep (the batch module says the same)
        assert answer == _as_a_line(rule, body)
    assert client.post("/plan", json=GOOD).json()["actions"] == [{"action": "move_to", "destination": "office"}]


def test_a_megabyte_command_is_refused_unread(client) -> None:
    body = json.dumps({"id": 14, "command": "go " * 350_000}).encode()
    response = client.post("/plan", content=body)
    assert response.status_code == 413
    assert response.json()["reason"].startswith("the request body is over the limit of")
    assert client.post("/plan", json=GOOD).status_code == 200


def test_the_body_limit_admits_the_largest_request_the_limits_allow(client) -> None:
    """A request of max_input_chars characters, each written as a 12-byte JSON escape (a surrogate pair), is
    read and checked, not refused unread: conf/serve/default.yaml's reasoning for max_body_bytes."""
    limits = default_limits()
    hypotheses = limits.max_hypotheses
    each = "\\ud83d\\ude00" * (limits.max_input_chars // hypotheses)
    body = ('{"id": 15, "hypotheses": [' + ", ".join(f'"{each}"' for _ in range(hypotheses)) + "]}").encode()
    assert 12 * limits.max_input_chars <= len(body) <= serve_settings().max_body_bytes
    response = client.post("/plan", content=body)
    assert response.status_code == 200 and response.json()["id"] == 15   # read and checked, with the arena map
    assert response.json()["reason"].endswith("over the limit of 12000 (max_input_chars in conf/limits)")


def test_unknown_paths_and_methods_are_json_errors(client) -> None:
    assert client.get("/nope").json() == {"id": None, "actions": [], "reason": "Not Found"}
    assert client.get("/plan").status_code == 405 and client.get("/plan").json()["actions"] == []


def _wait_for(condition: Any, seconds: float = 20) -> None:
    end = time.monotonic() + seconds
    while not condition():
        assert time.monotonic() < end, "timed out"
        time.sleep(0.01)


COMMANDS = ["go to the office", "find a person in the kitchen", "go to the kitchen", "boom",
            "please do the thing", "go to the living room", "go to the hallway"]


def test_concurrent_requests_are_batched_and_each_gets_its_own_answer(rule) -> None:
    planner = Gated(rule.plan_batch)
    app = _app(planner, max_batch=16, batch_window_ms=0)
    with TestClient(app) as client, ThreadPoolExecutor(len(COMMANDS) + 1) as pool:
        first = pool.submit(client.post, "/plan", json={"id": "first", "command": "go to the office"})
        assert planner.entered.wait(20)   # the first request is being planned, alone
        rest = [pool.submit(client.post, "/plan", json={"id": i, "command": c}) for i, c in enumerate(COMMANDS)]
        _wait_for(lambda: app.state.batcher.pending() == len(COMMANDS))
        planner.gate.set()
        answers = [f.result() for f in rest]
        assert first.result().json()["id"] == "first"
    assert app.state.batcher.batches[0] == 1 and len(planner.batches) >= 2
    # all that queued, in one batch (in the order the threads sent them); it raised, so each was replanned alone
    assert sorted(planner.batches[1]) == sorted(COMMANDS) and len(planner.batches) == 2 + len(COMMANDS)
    for i, (command, response) in enumerate(zip(COMMANDS, answers)):
        answer = response.json()
        assert answer["id"] == i
        if command == "boom":   # the planner's failure costs this request alone
            assert response.status_code == 500 and answer["actions"] == [] and "log" in answer["reason"]
        else:
            assert response.status_code == 200
            assert answer == _as_a_line(rule, json.dumps({"id": i, "command": command}).encode())


def _wav(seconds: float, rate: int = 16000) -> bytes:
    buffer = io.BytesIO()
    t = np.arange(int(seconds * rate)) / rate
    sf.write(buffer, (0.3 * np.sin(2 * np.pi * 440 * t)).astype(np.float32), rate, format="WAV")
    return buffer.getvalue()


class HeardFixed:
    """A recogniser that hears one text (the real one is tests/serve/test_serve_audio.py's)."""

    def __init__(self, text: str) -> None:
        self.text = text
        self.audio: list[np.ndarray] = []
        self.arenas: list[Any] = []

    def transcribe_audio(self, audio: np.ndarray, source: str = "audio", arena: Any = None) -> Any:
        self.audio.append(audio)
        self.arenas.append(arena)
        return type("Heard", (), {"hypotheses": [self.text] * 4})()


def test_a_wav_upload_is_transcribed_then_planned(rule) -> None:
    heard = HeardFixed("go to the office")
    with TestClient(_app(rule, recognizer=lambda: heard)) as client:
        raw = client.post("/plan/audio?id=w1", content=_wav(1.0), headers={"content-type": "audio/wav"})
        assert raw.status_code == 200
        assert raw.json() == {"id": "w1", "actions": [{"action": "move_to", "destination": "office"}],
                              "hypotheses": ["go to the office"] * 4}
        assert heard.audio[0].shape == (16000,)
        assert heard.arenas[0] is ARENA   # the recogniser hears with the service's arena words (conf/asr bias)
        own_map = {"rooms": [{"name": "kitchen", "contains_locations": [{"name": "fridge", "distance": 1}]}]}
        form = client.post("/plan/audio", files={"file": ("cmd.wav", _wav(0.5, 8000), "audio/wav")},
                           data={"id": "w2", "map": json.dumps(own_map)})
        as_text = client.post("/plan", json={"id": "w2", "hypotheses": ["go to the office"] * 4, "map": own_map})
        assert form.status_code == 200 and form.json() == {**as_text.json(), "hypotheses": ["go to the office"] * 4}
        assert heard.audio[1].shape == (8000,)   # resampled to 16 kHz
        assert client.get("/health").json()["asr_loaded"] is True


@pytest.mark.parametrize("send, status, reason", [
    (lambda c: c.post("/plan/audio", content=b"hello, not a wav"), 415, "not a WAV file"),
    (lambda c: c.post("/plan/audio", files={"file": ("x.txt", b"plain text", "text/plain")}), 415, "not a WAV"),
    (lambda c: c.post("/plan/audio", content=b"RIFF\x00\x00\x00\x00WAVEjunk"), 400, "cannot read the upload"),
    (lambda c: c.post("/plan/audio", content=_wav(31.0)), 400, "31.0 s of audio"),
    (lambda c: c.post("/plan/audio", content=b"x" * (serve_settings().max_audio_bytes + 1)), 413, "over the limit"),
    (lambda c: c.post("/plan/audio", files={"id": (None, "no file")}), 400, "no file part"),
    (lambda c: c.post("/plan/audio", files={"file": ("a.wav", _wav(0.5), "audio/wav")}, data={"map": "{nope"}),
     400, "map: not standard JSON"),
    (lambda c: c.post("/plan/audio", files={"file": ("a.wav", _wav(0.5), "audio/wav")}, data={"other": "x"}),
     400, "unknown field 'other'"),
    (lambda c: c.post("/plan/audio", content=b"--x\r\nbroken", headers={"content-type": "multipart/form-data"}),
     400, "not a multipart form"),
])
def test_a_bad_upload_is_one_error_and_the_next_request_is_planned(rule, send, status, reason) -> None:
    heard = HeardFixed("go to the office")
    with TestClient(_app(rule, recognizer=lambda: heard)) as client:
        response = send(client)
        assert response.status_code == status, response.text
        assert response.json()["actions"] == [] and reason in response.json()["reason"]
        assert heard.audio == []
        assert client.post("/plan/audio", content=_wav(0.5)).status_code == 200


def test_without_a_recogniser_audio_is_503(rule) -> None:
    with TestClient(_app(rule)) as client:
        response = client.post("/plan/audio", content=_wav(0.5))
        assert response.status_code == 503 and "no recogniser" in response.json()["reason"]
