"""LLMPlanner: the planner of the `llm` family (hypotheses + semantic map -> the model's JSON plan); built from
the configuration by voiceplan.planners.llm.spec, its model loaded by voiceplan.planners.llm.factory.

The prompt is the paper's (voiceplan.llm.prompt), with a `retriever` also the `shots` training commands most
like the first hypothesis and their plans (the few-shot adaptations, voiceplan.llm.fewshot); with `gcd` the
answer is constrained to the arena's plan grammar (voiceplan.llm.grammar), so it always parses and names only
known things; without it, an answer that is not a plan becomes the empty plan with reason "unparseable: ..."
and is scored `invalid`.
Commands are planned in batches sorted by prompt length, the shared prompt start read once
(voiceplan.llm.decoding). Before any prompt is rendered each request passes the check every planner shares
(voiceplan.planners.request: map shape, size limits, empty commands); a rendered prompt over
`limits.max_prompt_tokens` is refused too. A refused request costs only its own result, never the batch.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from voiceplan.arenas.model import Arena
from voiceplan.limits import Limits, default_limits
from voiceplan.llm.decoding import Decoder, common_prefix
from voiceplan.llm.fewshot import Retriever, Shot
from voiceplan.llm.models import LoadedModel
from voiceplan.llm.prompt import bound_hypotheses, end_of_turn, plan_text, render_prompt
from voiceplan.planners.base import Planner, PlanResult
from voiceplan.planners.request import refusal
from voiceplan.plans.parse import PlanError, parse_plan

EMPTY_ANSWER = "the model answered with the empty plan: please repeat the command"


class LLMPlanner:
    """Implements voiceplan.planners.base.Planner with a (possibly LoRA-adapted) causal LM."""

    name = "llm"

    def __init__(self, arena: Arena | None, *, loaded: LoadedModel, gcd: bool, prompt_cfg: Mapping[str, Any],
                 max_new_tokens: int = 192, batch_size: int = 16, prefix_cache: bool = True,
                 fast_forward: bool = False, draft_tokens: int = 0, grammar: Mapping[str, Any] | None = None,
                 retriever: Retriever | None = None, shots: int = 0, limits: Limits | None = None,
                 drafter: Planner | None = None, draft_plan_tokens: int = 96, dtype: str = "auto",
                 decoder_class: type[Decoder] = Decoder) -> None:
        self.arena = arena
        self.drafter = drafter   # a cheap planner whose plan is checked as a guess (batch 1 with drafts only)
        self.limits = limits or default_limits()
        self.retriever = retriever
        self.shots = max(0, int(shots)) if retriever is not None else 0
        self.loaded = loaded
        self.gcd = gcd
        self.prompt_cfg = dict(prompt_cfg)
        self.batch_size = max(1, int(batch_size))
        tok = loaded.tokenizer
        drafting = {"draft_tokens": max(0, int(draft_tokens)), "hint_tokens": max(0, int(draft_plan_tokens))}
        if drafting["draft_tokens"] and not hasattr(decoder_class, "draft_tokens"):
            raise ValueError("draft_tokens > 0 needs a drafting decoder (voiceplan.llm.drafting.DraftingDecoder)")
        self.decoder = decoder_class(loaded.model, tok, stop_ids=stop_ids(tok), max_new_tokens=int(max_new_tokens),
                                     prefix_cache=prefix_cache, fast_forward=fast_forward,
                                     **(drafting if hasattr(decoder_class, "draft_tokens") else {}))
        options = dict(grammar or {})
        # the grammar's bounds on free text, applied without GCD too (after parsing): a `say` is what a command
        # can ask, not a speech a transcript dictates
        self.text_bounds = {"text": int(options.get("text_max_chars", 80)),
                            "object_info": int(options.get("info_max_chars", 40)),
                            "person_info": int(options.get("info_max_chars", 40))}
        self.grammar = None
        if gcd:
            from voiceplan.llm.grammar import grammar_for

            self.grammar = grammar_for(arena, loaded.model, tok, grammar)
        self.shared_prefix = shared_prompt_prefix(tok, self.prompt_cfg)
        self.dtype = dtype   # the number format asked for (decoding.dtype); loaded.dtype is what it became

    @property
    def model_name(self) -> str:
        return self.loaded.name

    def describe(self) -> dict[str, Any]:
        """What an evaluation point records about how it planned: the number format and why (CPU model, bf16
        flags, without the timing, so a rerun writes the same bytes); points decoded in bf16 and in fp32 can
        differ by a command, so every point says which it was."""
        from voiceplan.llm.numerics import choose_dtype

        choice = choose_dtype(self.dtype)
        return {"compute_dtype": str(choice.dtype).removeprefix("torch."), "dtype_choice": choice.record(measured=False)}

    def examples_for(self, hypotheses: list[str]) -> list[Shot]:
        """The in-context examples for a command: the shots nearest its first hypothesis (as the model sees it:
        bounded), none without a retriever."""
        if not self.shots or self.retriever is None:
            return []
        hyps = bound_hypotheses(hypotheses, self.prompt_cfg).hypotheses
        return self.retriever.nearest(hyps[0] if hyps else "", self.shots)

    def prompt_ids(self, hypotheses: list[str], semantic_map: Mapping[str, Any] | None) -> list[int]:
        text = render_prompt(self.loaded.tokenizer, hypotheses, semantic_map, self.prompt_cfg,
                             shots=self.examples_for(hypotheses))
        return self.loaded.tokenizer(text, add_special_tokens=False)["input_ids"]

    def plan(self, hypotheses: list[str], semantic_map: Mapping[str, Any] | None = None) -> PlanResult:
        return self.plan_batch([(hypotheses, semantic_map)])[0]

    def plan_batch(self, items: Sequence[tuple[list[str], Mapping[str, Any] | None]]) -> list[PlanResult]:
        """Plans in input order; batches are formed longest prompt first so rows of a batch pad little. A
        request the input check refuses, or whose prompt is too long, gets its refusal and is not decoded."""
        results: list[PlanResult | None] = [None] * len(items)
        notes: dict[int, str | None] = {}
        prompts: dict[int, list[int]] = {}
        for i, (hypotheses, semantic_map) in enumerate(items):
            hyps = [hypotheses] if isinstance(hypotheses, str) else hypotheses
            why = refusal(hyps, semantic_map, self.limits)
            if why is not None:
                results[i] = PlanResult(reason=why)
                continue
            ids = self.prompt_ids(list(hyps), semantic_map)
            if len(ids) > self.limits.max_prompt_tokens:
                results[i] = PlanResult(reason=f"the prompt has {len(ids)} tokens, over the limit of "
                                               f"{self.limits.max_prompt_tokens} (max_prompt_tokens in conf/limits)")
                continue
            notes[i], prompts[i] = bound_hypotheses(list(hyps), self.prompt_cfg).note, ids
        order = sorted(prompts, key=lambda i: -len(prompts[i]))
        for start in range(0, len(order), self.batch_size):
            chunk = order[start:start + self.batch_size]
            hint = self.hint_ids(*items[chunk[0]]) if len(chunk) == 1 else None
            answers = self.decoder.generate([prompts[i] for i in chunk], self.grammar, self.shared_prefix, hint)
            for i, answer in zip(chunk, answers):
                results[i] = self._result(answer.text, answer.stopped, notes[i])
        return [r for r in results if r is not None]

    def hint_ids(self, hypotheses: list[str] | str, semantic_map: Mapping[str, Any] | None) -> list[int] | None:
        """The drafter's plan for a command as the model would write it (token ids), for a lone row that drafts;
        None without a drafter, without drafts, or when the drafter finds no plan. Only a guess: the decoder
        keeps the model's own choices (voiceplan.llm.decoding)."""
        if self.drafter is None or self.decoder.lookahead() <= 0:
            return None
        hyps = [hypotheses] if isinstance(hypotheses, str) else list(hypotheses)
        try:
            guess = self.drafter.plan(hyps, dict(semantic_map) if semantic_map is not None else None)
        except Exception:   # a guess that fails costs speed only, never the model's plan
            return None
        if not guess.actions:
            return None
        return self.loaded.tokenizer(plan_text(guess.plan), add_special_tokens=False)["input_ids"]

    def _result(self, text: str, stopped: bool, note: str | None) -> PlanResult:
        try:
            plan = parse_plan(text.strip())
        except PlanError as exc:
            why = str(exc) if stopped else f"no end of plan within {self.decoder.max_new_tokens} tokens ({exc})"
            return PlanResult(reason=_with_note(f"unparseable: {why}", note), invalid=True)
        if plan.is_empty:
            return PlanResult(reason=_with_note(EMPTY_ANSWER, note))
        over = self._over_text_bound(plan.actions)
        if over is not None:
            return PlanResult(reason=_with_note(f"unparseable: {over}", note), invalid=True)
        return PlanResult(actions=list(plan.actions), note=note)

    def _over_text_bound(self, actions: Sequence[Any]) -> str | None:
        """Which free-text field is longer than the grammar allows (None: all within); GCD cannot write one."""
        for n, action in enumerate(actions):
            for key, limit in self.text_bounds.items():
                value = getattr(action, key, None)
                if isinstance(value, str) and len(value) > limit:
                    return (f"actions.{n}.{key} has {len(value)} characters, over the grammar's bound of {limit} "
                            "(decoding.grammar)")
        return None


def _with_note(reason: str, note: str | None) -> str:
    return f"{reason} ({note})" if note else reason


def stop_ids(tokenizer: Any) -> frozenset[int]:
    """Where a plan ends: the chat template's end-of-turn token and the tokenizer's eos."""
    ids = set(tokenizer(end_of_turn(tokenizer), add_special_tokens=False)["input_ids"][:1])
    if tokenizer.eos_token_id is not None:
        ids.add(int(tokenizer.eos_token_id))
    return frozenset(ids)


def shared_prompt_prefix(tokenizer: Any, prompt_cfg: Mapping[str, Any]) -> list[int]:
    """The token prefix every prompt shares (the system text and the start of the user turn), found by
    rendering two unlike prompts: it follows the chat template, whatever the model."""
    a = render_prompt(tokenizer, ["a"], {"rooms": []}, prompt_cfg)
    b = render_prompt(tokenizer, ["zz yy"], None, prompt_cfg)
    ids_a = tokenizer(a, add_special_tokens=False)["input_ids"]
    ids_b = tokenizer(b, add_special_tokens=False)["input_ids"]
    return ids_a[:common_prefix([ids_a, ids_b])]
