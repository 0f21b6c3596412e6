"""Constrained-decoding backends compared (`make bench` -> reports/bench/grammar.json): the measurement behind
the planner's choice of llguidance over outlines' own JSON-schema processor (outlines_core)."""
from __future__ import annotations

import time
from collections.abc import Mapping
from typing import Any

import torch

from voiceplan.llm.grammar import schema_text


def outlines_processor(schema: Mapping[str, Any], model: Any, tokenizer: Any, backend: str) -> Any:
    """outlines' own logits processor for `schema` (used by the benchmark that chose the backend)."""
    import outlines
    from outlines.backends import get_json_schema_logits_processor

    steerable = outlines.from_transformers(model, tokenizer)
    json_schema = outlines.types.JsonSchema(schema_text(schema, backend))
    whitespace = "" if backend == "outlines_core" else None
    return get_json_schema_logits_processor(backend, steerable, json_schema.schema, whitespace)


def bench_grammar(backends: tuple[str, ...] = ("llguidance", "outlines_core"), steps: int = 48,
                  batch: int = 8, cfg: Any = None) -> dict[str, Any]:
    """Grammar build time and masking cost per token for each backend on the robocup2024 grammar (with the
    pipeline's tokenizer): the measurement behind the backend choice. outlines_core compiles the schema
    to one regex/automaton; its `maxItems` blows the automaton up, so it is measured without that bound."""
    from omegaconf import OmegaConf

    from voiceplan.arenas.model import load_arena
    from voiceplan.llm.grammar import Grammar, plan_schema
    from voiceplan.llm.models import ModelUnavailable, load_model

    from voiceplan.config import pipeline_config

    cfg = cfg if cfg is not None else pipeline_config()
    try:
        loaded = load_model(OmegaConf.to_container(cfg.model, resolve=True), dtype="fp32")
    except ModelUnavailable as exc:
        return {"skipped": str(exc)}
    arena = load_arena("robocup2024")
    options = OmegaConf.to_container(cfg.decoding.grammar, resolve=True)
    vocab = len(loaded.tokenizer)
    out: dict[str, Any] = {"arena": arena.name, "batch": batch, "steps": steps}
    for backend in backends:
        opts = {**options, "max_actions": None} if backend == "outlines_core" else options
        schema = plan_schema(arena, opts)
        start = time.perf_counter()
        if backend == "llguidance":
            grammar = Grammar(schema, loaded.model, loaded.tokenizer)
        else:
            processor = outlines_processor(schema, loaded.model, loaded.tokenizer, backend)
        build = time.perf_counter() - start
        torch.manual_seed(0)
        spent, tokens = 0.0, 0
        if backend == "llguidance":
            constraint = grammar.start(batch)
            rows = list(range(batch))
            for _ in range(steps):
                logits = torch.randn(len(rows), vocab)
                t = time.perf_counter()
                constraint.mask(logits, rows)
                chosen = logits.argmax(-1).tolist()
                rows = [r for r, tok in zip(rows, chosen) if constraint.consume(r, tok)]
                spent += time.perf_counter() - t
                tokens += len(chosen)
                if not rows:
                    break
        else:
            processor.reset()
            ids = torch.zeros((batch, 0), dtype=torch.long)
            for _ in range(steps):
                logits = torch.randn(batch, vocab)
                t = time.perf_counter()
                logits = processor(ids, logits)
                spent += time.perf_counter() - t
                ids = torch.cat([ids, logits.argmax(-1)[:, None]], dim=1)
                tokens += batch
        out[backend] = {"build_s": round(build, 2), "ms_per_token": round(1000 * spent / max(1, tokens), 3),
                        "schema": "no maxItems" if backend == "outlines_core" else "full"}
    return out
