"""The planner as an HTTP service: the FastAPI app `build_app` makes from a planner that is already loaded.

The contract is the `plan` CLI's (README, "Command line"; "The planner as a service"): a request is read,
checked and refused by the batch module's own reader (voiceplan.planners.batch.read_request: the same strict
JSON, the same limits of conf/limits, the same reasons, cut the same way), and answered like one line of
`voiceplan plan --input`: `{"id", "actions"}` with `"note"` when the planner remarks, or `{"id", "actions": [],
"reason"}` for a refusal (HTTP 200: the robot asks the operator to repeat). Without a `map` a request is planned
on the arena's semantic map, as the CLI's single command is. What cannot be read at all is one JSON error of the
same shape with a 4xx status: 400 (not UTF-8, not standard JSON, wrong types, nested too deeply), 413 (a body
over conf/serve's limit, refused unread), 415 (an upload that is not a WAV), 422 (audio with no speech in it);
a request the planner fails on is a 500 for that request alone. No request ends in a dropped connection.

Planning happens on the Batcher's thread (voiceplan.serve.batcher); recognition on a thread of its own, the
recogniser loaded there on the first audio request, so a service that is only sent text never loads Whisper.
"""
from __future__ import annotations

import asyncio
import functools
import logging
from collections.abc import AsyncIterator, Awaitable, Callable, Mapping
from concurrent.futures import ThreadPoolExecutor
from contextlib import asynccontextmanager
from typing import Any

import numpy as np
from fastapi import FastAPI, Request
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException
from starlette.formparsers import MultiPartException, MultiPartParser
from starlette.datastructures import UploadFile

from voiceplan.asr.speech import SpeechError
from voiceplan.io import dumps_strict, loads_strict
from voiceplan.limits import Limits, truncate
from voiceplan.planners.base import TOO_DEEP, Planner, PlanResult, model_name
from voiceplan.planners.batch import read_request, request_output
from voiceplan.serve.audio import NotWav, wav_audio
from voiceplan.serve.batcher import Batcher
from voiceplan.serve.settings import ServeSettings

log = logging.getLogger(__name__)

class Rejected(Exception):
    """A request answered with an error status: one JSON answer `{"id", "actions": [], "reason"}`."""

    def __init__(self, status: int, reason: str, record_id: Any = None) -> None:
        super().__init__(reason)
        self.status, self.reason, self.record_id = status, reason, record_id


def _one_answer(limits: Limits) -> Callable[[Callable[..., Awaitable[JSONResponse]]],
                                            Callable[..., Awaitable[JSONResponse]]]:
    """Every way a handler can end is one JSON answer: Rejected as its status, anything else a 500 (logged)."""
    def wrap(handler: Callable[..., Awaitable[JSONResponse]]) -> Callable[..., Awaitable[JSONResponse]]:
        @functools.wraps(handler)
        async def answered(request: Request) -> JSONResponse:
            try:
                return await handler(request)
            except Rejected as exc:
                return _error(exc.status, exc.reason, limits, exc.record_id)
            except Exception:
                log.exception("%s %s failed", request.method, request.url.path)
                return _error(500, "internal error: the server's log says why", limits)
        return answered
    return wrap


def _error(status: int, reason: str, limits: Limits, record_id: Any = None) -> JSONResponse:
    return JSONResponse({"id": record_id, "actions": [], "reason": truncate(reason, limits.max_reason_chars)},
                        status_code=status)


async def _body(request: Request, limit: int, setting: str) -> bytes:
    """The request body, refused (413) as soon as it is known to be over `limit` bytes: unread past it."""
    too_big = Rejected(413, f"the request body is over the limit of {limit} bytes ({setting} in conf/serve)")
    declared = request.headers.get("content-length", "")
    if declared.isdigit() and int(declared) > limit:
        raise too_big
    chunks: list[bytes] = []
    size = 0
    async for chunk in request.stream():
        size += len(chunk)
        if size > limit:
            raise too_big
        chunks.append(chunk)
    return b"".join(chunks)


async def _upload(request: Request, body: bytes, settings: ServeSettings) -> tuple[bytes, dict[str, str]]:
    """(the WAV's bytes, the text fields): a multipart form's one file part and its fields `id` and `map`, or
    the raw body with `id` from the query string."""
    if not request.headers.get("content-type", "").startswith("multipart/form-data"):
        return body, {k: v for k, v in request.query_params.items() if k == "id"}

    async def once() -> AsyncIterator[bytes]:
        yield body

    parser = MultiPartParser(request.headers, once(), max_files=1, max_fields=2,
                             max_part_size=settings.max_body_bytes)
    try:
        form = await parser.parse()
    except MultiPartException as exc:
        raise Rejected(400, f"not a multipart form: {exc.message}") from None
    files = [v for v in form.values() if isinstance(v, UploadFile)]
    fields = {k: v for k, v in form.items() if isinstance(v, str)}
    unknown = sorted(set(fields) - {"id", "map"})
    if unknown:
        raise Rejected(400, f"the form has the unknown field {unknown[0][:40]!r} (known: a file, id, map)")
    if not files:
        raise Rejected(400, "the form has no file part (the WAV)")
    return await files[0].read(), fields


def _form_map(fields: Mapping[str, str]) -> Any:
    """The form's `map` field (JSON text) as data, read before any audio is decoded; None without one."""
    if "map" not in fields:
        return None
    try:
        return loads_strict(fields["map"])
    except RecursionError:
        raise Rejected(400, f"map: {TOO_DEEP}", fields.get("id")) from None
    except ValueError as exc:   # json.JSONDecodeError is a ValueError
        raise Rejected(400, f"map: not standard JSON: {exc}", fields.get("id")) from None


def _audio_request(hypotheses: list[str], fields: Mapping[str, str], semantic_map: Any) -> str:
    """The planning request for a transcribed upload, as the JSON text `read_request` reads and checks like a
    line: the hypotheses, the form's `id` and its map."""
    record: dict[str, Any] = {"hypotheses": hypotheses}
    if "id" in fields:
        record["id"] = fields["id"]
    if semantic_map is not None:
        record["map"] = semantic_map
    try:
        return dumps_strict(record)
    except (ValueError, RecursionError):   # what loads_strict read it writes back, but for nesting
        raise Rejected(400, f"map: {TOO_DEEP}", fields.get("id")) from None


def build_app(planner: Planner, *, arena_name: str, semantic_map: Mapping[str, Any] | None, limits: Limits,
              settings: ServeSettings, recognizer: Callable[[], Any] | None = None, arena: Any = None) -> FastAPI:
    """The service for `planner` (loaded already: the model is loaded once, before the first request) on the
    arena `arena_name` with its `semantic_map`. `recognizer` builds the Whisper recogniser on first use (None:
    POST /plan/audio answers 503); it hears with `arena`'s words when its settings bias it (conf/asr `bias`)."""
    batcher = Batcher(planner, settings.max_batch, settings.batch_window_ms / 1000)
    asr_pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="voiceplan-asr")
    loaded: dict[str, Any] = {}   # the recogniser, touched only on asr_pool's one thread

    def transcribe(audio: np.ndarray) -> list[str]:
        if "asr" not in loaded:
            loaded["asr"] = recognizer() if recognizer else None
        return loaded["asr"].transcribe_audio(audio, source="the upload", arena=arena).hypotheses

    @asynccontextmanager
    async def lifespan(_: FastAPI) -> AsyncIterator[None]:
        batcher.start()
        try:
            yield
        finally:   # uvicorn has let the requests in flight finish (shutdown_timeout_s)
            batcher.close(settings.shutdown_timeout_s)
            asr_pool.shutdown(wait=True, cancel_futures=True)

    app = FastAPI(title="voiceplan", lifespan=lifespan, docs_url=None, redoc_url=None, openapi_url=None)
    app.state.batcher = batcher
    one_answer = _one_answer(limits)

    @app.exception_handler(HTTPException)
    async def http_error(_: Request, exc: HTTPException) -> JSONResponse:   # 404, 405: the same shape
        return _error(exc.status_code, str(exc.detail), limits)

    async def planned(kind: str, out: dict[str, Any] | None, record: dict[str, Any] | None,
                      hypotheses: list[str], extra: Mapping[str, Any] | None = None) -> JSONResponse:
        if out is None and record is not None:
            smap = record.get("map")
            try:
                future = batcher.submit((hypotheses, smap if smap is not None else semantic_map))
            except RuntimeError as exc:
                raise Rejected(503, str(exc), record.get("id")) from None
            try:
                result: PlanResult | None = await asyncio.wrap_future(future)
            except RuntimeError as exc:
                raise Rejected(500, f"{exc} (the server's log says why)", record.get("id")) from None
            kind, out = request_output(result, record, limits)
        assert out is not None
        return JSONResponse({**out, **(extra or {})}, status_code=400 if kind == "unreadable" else 200)

    @app.get("/health")
    async def health() -> dict[str, Any]:
        model = model_name(planner)
        return {"ok": True, "planner": planner.name, "arena": arena_name, "model": model,
                "model_loaded": model != "none", "asr": settings.asr if recognizer else None,
                "asr_loaded": loaded.get("asr") is not None, "max_batch": settings.max_batch,
                "batch_window_ms": settings.batch_window_ms, "pending": batcher.pending()}

    @app.post("/plan")
    @one_answer
    async def plan(request: Request) -> JSONResponse:
        body = await _body(request, settings.max_body_bytes, "max_body_bytes")
        return await planned(*read_request(body, limits))

    @app.post("/plan/audio")
    @one_answer
    async def plan_audio(request: Request) -> JSONResponse:
        body = await _body(request, settings.max_audio_bytes, "max_audio_bytes")
        wav, fields = await _upload(request, body, settings)
        record_id, form_map = fields.get("id"), _form_map(fields)
        try:
            audio = wav_audio(wav)
        except NotWav as exc:
            raise Rejected(415, str(exc), record_id) from None
        except SpeechError as exc:
            raise Rejected(400, str(exc), record_id) from None
        if recognizer is None:
            raise Rejected(503, "this service has no recogniser", record_id)
        try:
            hypotheses = await asyncio.wrap_future(asr_pool.submit(transcribe, audio))
        except SpeechError as exc:   # RecognitionError: silence, no words heard
            raise Rejected(422, str(exc), record_id) from None
        return await planned(*read_request(_audio_request(hypotheses, fields, form_map), limits),
                             extra={"hypotheses": hypotheses})

    return app


__all__ = ["Rejected", "build_app"]
