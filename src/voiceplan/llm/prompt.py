"""The planner's prompt (the paper's Fig. 2) and the target text, rendered with the model's own chat template.

One function renders the prompt for training and for planning, so the model is asked at inference exactly as
it was taught. Layout: a system message (the robot's role, the executor's actions and fields, the answer
rules), then the user message (the semantic map, the retrieved examples of the few-shot adaptations, then
the numbered hypotheses). What every command of an arena shares comes first, so its KV cache can be computed
once (voiceplan.llm.decoding).

Input is checked before it reaches this module (voiceplan.planners.request: the map's shape, every size limit
of conf/limits, empty commands), so the functions here may assume a map of the documented shape. Here the
prompt keeps the paper's format: at most `max_hypotheses` hypotheses (the rest are left out, and the plan's
note says so), each on one line, with the tokenizer's special tokens (`<|im_end|>`, ...) defused in the
hypotheses, the examples and the map, so neither a transcript nor a map name can forge a chat turn.
Hypotheses are not cut: the one hypothesis-length limit is `limits.max_chars`, which refuses a longer one
(`prompt.max_hypothesis_chars` is no longer read).
"""
from __future__ import annotations

import json
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from voiceplan.plans.schema import FIELD_RULES, FIELDS, Plan

_SPACE = re.compile(r"\s+")


def actions_text() -> str:
    """One line per executor action, fields in message order, optional ones marked `?`
    (from voiceplan.plans.schema.FIELD_RULES, the table docs/actions.md lists)."""
    lines = []
    for name, (required, optional) in FIELD_RULES.items():
        fields = [f if f in required else f"{f}?" for f in FIELDS if f in required or f in optional]
        lines.append(f"- {name}({', '.join(fields)})")
    return "\n".join(lines)


def system_text(prompt_cfg: Mapping[str, Any]) -> str:
    return str(prompt_cfg["system"]).format(robot_name=prompt_cfg.get("robot_name", "Bob"), actions=actions_text())


def map_text(semantic_map: Mapping[str, Any] | None, fmt: str = "json") -> str:
    """The semantic map: compact JSON (Fig. 2), or `compact`, one line per room:
    `kitchen: kitchen table ~1.98 [wine bottle], fridge ~2.1 []; locations: kitchen door ~4.2`."""
    if semantic_map is None:
        return "(nothing known)"
    if fmt == "json":
        return json.dumps(semantic_map, ensure_ascii=False, separators=(",", ":"))
    if fmt != "compact":
        raise ValueError(f"unknown map_format {fmt!r}; use json or compact")
    lines = []
    for room in semantic_map.get("rooms", []):
        surfaces = ", ".join(f"{s['name']} ~{s['distance']:g} [{', '.join(s.get('contains_objects', []))}]"
                             for s in room.get("contains_surfaces", []))
        places = ", ".join(f"{loc['name']} ~{loc['distance']:g}"
                           + (f" [{', '.join(loc['contains_objects'])}]" if loc.get("contains_objects") else "")
                           for loc in room.get("contains_locations", []))
        parts = [surfaces] if surfaces else []
        if places:
            parts.append(f"locations: {places}")
        lines.append(f"{room['name']}: {'; '.join(parts)}")
    return "\n".join(lines)


@dataclass(frozen=True)
class Bounded:
    """Hypotheses as the model sees them, and what was cut (None when nothing was)."""

    hypotheses: list[str]
    note: str | None


def bound_hypotheses(hypotheses: Sequence[str], prompt_cfg: Mapping[str, Any]) -> Bounded:
    """At most `max_hypotheses` (the paper's four), each on one line. Their length is not cut here: the input
    check (voiceplan.planners.request, `limits.max_chars`) has refused any that is too long."""
    limit_n = int(prompt_cfg.get("max_hypotheses", 4))
    hyps = [_SPACE.sub(" ", str(h)).strip() for h in hypotheses]
    note = None
    if len(hyps) > limit_n:
        note = f"read the first {limit_n} of {len(hyps)} hypotheses"
        hyps = hyps[:limit_n]
    return Bounded(hyps, note)


def _defuse(text: str, tokenizer: Any) -> str:
    """Break up special-token strings so user text is never read as a chat-control token."""
    for token in getattr(tokenizer, "all_special_tokens", []):
        if len(token) > 1 and token in text:
            text = text.replace(token, f"{token[0]} {token[1:]}")
    return text


def plan_text(plan: Plan) -> str:
    """A plan as the model writes it: compact JSON (no spaces: fewest tokens; the grammar emits the same)."""
    return json.dumps(plan.to_dict(), ensure_ascii=False, separators=(",", ":"))


def shots_text(shots: Sequence[tuple[str, Plan]], prompt_cfg: Mapping[str, Any], tokenizer: Any = None) -> str:
    """In-context examples (voiceplan.llm.fewshot): the heading `examples`, then `<command> -> <plan JSON>` a line."""
    lines = (f"{_defuse(_SPACE.sub(' ', command).strip(), tokenizer)} -> {plan_text(plan)}"
             for command, plan in shots)
    return "\n".join([str(prompt_cfg["examples"]), *lines])


def messages(hypotheses: Sequence[str], semantic_map: Mapping[str, Any] | None,
             prompt_cfg: Mapping[str, Any], tokenizer: Any = None,
             shots: Sequence[tuple[str, Plan]] | None = None) -> list[dict[str, str]]:
    """System text, then the user turn: map, the examples when there are `shots` (after the map, so the shared
    prompt start is unchanged), the numbered hypotheses."""
    hyps = bound_hypotheses(hypotheses, prompt_cfg).hypotheses or [""]
    numbered = "\n".join(f"{i}. {_defuse(h, tokenizer)}" for i, h in enumerate(hyps))
    examples = f"{shots_text(shots, prompt_cfg, tokenizer)}\n" if shots else ""
    smap = _defuse(map_text(semantic_map, prompt_cfg.get("map_format", "json")), tokenizer)
    user = (f"{prompt_cfg['environment']}\n{smap}\n"
            f"{examples}{prompt_cfg['hypotheses']}\n{numbered}")
    return [{"role": "system", "content": system_text(prompt_cfg)}, {"role": "user", "content": user}]


def render_prompt(tokenizer: Any, hypotheses: list[str], semantic_map: Mapping[str, Any] | None,
                  prompt_cfg: Mapping[str, Any], shots: Sequence[tuple[str, Plan]] | None = None) -> str:
    """The chat-templated prompt, ending where the assistant's answer starts (add_generation_prompt=True)."""
    return tokenizer.apply_chat_template(messages(hypotheses, semantic_map, prompt_cfg, tokenizer, shots),
                                         tokenize=False, add_generation_prompt=True)


_MARK = "\x00PLAN\x00"


def end_of_turn(tokenizer: Any) -> str:
    """What the chat template writes after an assistant message (ChatML: `<|im_end|>`), trailing space cut."""
    chat = [{"role": "user", "content": "x"}]
    prompt = tokenizer.apply_chat_template(chat, tokenize=False, add_generation_prompt=True)
    full = tokenizer.apply_chat_template(chat + [{"role": "assistant", "content": _MARK}], tokenize=False)
    if not full.startswith(prompt) or _MARK not in full:
        return str(tokenizer.eos_token)
    return full[len(prompt):].split(_MARK, 1)[1].rstrip() or str(tokenizer.eos_token)


def render_completion(plan: Plan, tokenizer: Any) -> str:
    """The target text: the compact plan JSON and the template's end-of-turn."""
    return plan_text(plan) + end_of_turn(tokenizer)
