"""Grammar-constrained decoding: per arena, one JSON schema for exactly the plans the executor accepts.

The schema is derived, never typed by hand: field names and types from `voiceplan.plans.schema`
(`plan_json_schema`, `FIELD_RULES`: which fields each action takes and which it needs), names from the arena
(rooms, locations, objects, categories, people) or, for ALFRED scenes (arena None), from ALFRED's object and
receptacle classes (`voiceplan.alfred.facts`). Variables follow the plan conventions (`obj1`, `person1`, ...;
docs/actions.md). Free text (`text`, `object_info`, `person_info`) is bounded in length, whitespace is compact,
and the empty plan is admissible (the "please repeat" answer).

outlines 1.x takes the schema (`JsonSchema` output type) and its llguidance backend converts the tokenizer;
llguidance compiles the grammar once per arena (cached) and masks each row's logits (README: why llguidance).
"""
from __future__ import annotations

import json
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from voiceplan.plans.schema import EITHER_OBJECT_OR_PERSON, FIELD_RULES, FIELDS, OPERATOR, plan_json_schema

if TYPE_CHECKING:
    from voiceplan.arenas.model import Arena

# variable kinds the plan conventions bind (voiceplan.plans.steps: obj1, person1, count1, info1)
VARIABLE_KINDS = ("obj", "person", "count", "info")
_NUMBER = "[1-9][0-9]?"

DEFAULTS: dict[str, Any] = {"text_max_chars": 80, "info_max_chars": 40, "max_actions": 24}


def arena_names(arena: "Arena | None") -> dict[str, list[str]]:
    """The names each reference field may take: `destination`, `object`, `person` (sorted, unique)."""
    if arena is None:
        from voiceplan.alfred.facts import facts

        alfred = facts()
        things = sorted(alfred.objects | alfred.receptacles)
        return {"destination": sorted({*things, OPERATOR}), "object": sorted({*things, "object"}),
                "person": sorted({"person", OPERATOR})}
    categories = {name for c in arena.categories for name in (c.name, c.singular)}
    return {
        "destination": sorted({*arena.rooms, *(loc.name for loc in arena.locations), OPERATOR}),
        "object": sorted({*(o.name for o in arena.objects), *categories, "object"}),
        "person": sorted({*(n.name for n in arena.names), "person", OPERATOR}),
    }


def _variable(kinds: tuple[str, ...]) -> dict[str, Any]:
    return {"type": "string", "pattern": f"^({'|'.join(kinds)}){_NUMBER}$"}


def _field_schemas(arena: "Arena | None", options: Mapping[str, Any]) -> dict[str, dict[str, Any]]:
    names = arena_names(arena)
    text = {"type": "string", "minLength": 1, "maxLength": int(options["text_max_chars"])}
    info = {"type": "string", "minLength": 1, "maxLength": int(options["info_max_chars"])}
    return {
        "destination": {"enum": names["destination"]},
        "object": {"anyOf": [{"enum": names["object"]}, _variable(("obj",))]},
        "person": {"anyOf": [{"enum": names["person"]}, _variable(("person",))]},
        "object_info": info,
        "person_info": info,
        "text": text,
        "output": _variable(VARIABLE_KINDS),
    }


def _action_variants(name: str) -> list[tuple[list[str], set[str]]]:
    """(fields in message order, required) per admissible shape of `name`; count/describe take either an
    object (with object_info) or a person (with person_info), so they have two shapes."""
    required, optional = FIELD_RULES[name]
    allowed = [f for f in FIELDS if f in required or f in optional]
    if name not in EITHER_OBJECT_OR_PERSON:
        return [(allowed, set(required))]
    shapes = []
    for keep, drop in (("object", "person"), ("person", "object")):
        fields = [f for f in allowed if f not in (drop, f"{drop}_info")]
        shapes.append((fields, {*required, keep}))
    return shapes


def plan_schema(arena: "Arena | None", options: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """The JSON schema of a plan in this arena (every plan it admits also passes `parse_plan`)."""
    opts = {**DEFAULTS, **(options or {})}
    base = plan_json_schema()  # the pydantic model's schema: field names, and that every field is a string
    base_fields = base["$defs"]["Action"]["properties"]
    fields = _field_schemas(arena, opts)
    variants = []
    for name in FIELD_RULES:
        for allowed, required in _action_variants(name):
            props: dict[str, Any] = {"action": {"const": name}}
            for f in allowed:
                assert base_fields[f]["type"] == "string", f  # the plan model's type, narrowed here
                props[f] = fields[f]
            variants.append({"type": "object", "properties": props,
                             "required": ["action", *[f for f in allowed if f in required]],
                             "additionalProperties": False})
    actions: dict[str, Any] = {"type": "array", "items": {"anyOf": variants}}
    if opts.get("max_actions"):
        actions["maxItems"] = int(opts["max_actions"])
    return {"type": "object", "properties": {"actions": actions}, "required": ["actions"],
            "additionalProperties": False}


def schema_text(schema: Mapping[str, Any], backend: str = "llguidance") -> str:
    """The schema as the backend compiles it; llguidance takes its compact-JSON switch inside the schema
    (outlines_core takes a whitespace pattern instead)."""
    if backend == "llguidance":
        schema = {**schema, "x-guidance": {"whitespace_flexible": False, "item_separator": ",",
                                           "key_separator": ":"}}
    return json.dumps(schema, ensure_ascii=False)


class Grammar:
    """One arena's plan grammar compiled for one tokenizer (llguidance through outlines' backend).

    Compiling costs about a second; a batch then gets cheap copies of the compiled matcher, one per row.
    Rows are driven individually (not outlines' whole-batch processor) so that finished rows cost nothing
    and forced tokens can be read off (`forced`)."""

    def __init__(self, schema: Mapping[str, Any], model: Any, tokenizer: Any) -> None:
        import llguidance
        import outlines
        from outlines.backends.llguidance import LLGuidanceBackend

        self.schema = dict(schema)
        self.llg_tokenizer = LLGuidanceBackend(outlines.from_transformers(model, tokenizer)).llg_tokenizer
        spec = llguidance.grammar_from("json_schema", outlines.types.JsonSchema(schema_text(schema)).schema)
        self._template = llguidance.LLMatcher(self.llg_tokenizer, spec, log_level=0)
        if self._template.is_error():
            raise ValueError(f"plan grammar does not compile: {self._template.get_error()}")

    def start(self, batch: int) -> "BatchConstraint":
        return BatchConstraint([self._template.deep_copy() for _ in range(batch)], self.llg_tokenizer.vocab_size)


class BatchConstraint:
    """The grammar state of each row of one batch."""

    def __init__(self, matchers: list[Any], vocab_size: int) -> None:
        import llguidance.torch

        self.matchers = matchers
        self.bitmask = llguidance.torch.allocate_token_bitmask(len(matchers), vocab_size)

    def mask(self, logits: Any, rows: list[int]) -> Any:
        """Set to -inf the logits the grammar forbids; logits row k belongs to batch row rows[k] (in place)."""
        import llguidance.torch

        for k, r in enumerate(rows):
            llguidance.torch.fill_next_token_bitmask(self.matchers[r], self.bitmask, k)
        llguidance.torch.apply_token_bitmask_inplace(logits, self.bitmask[:len(rows)].to(logits.device))
        return logits

    def consume(self, row: int, token: int) -> bool:
        """Advance row `row` by `token`; False when the grammar is done with it (accepting and stopped)."""
        self.matchers[row].consume_token(token)
        return not self.matchers[row].is_stopped()

    def forced(self, row: int) -> list[int]:
        """Tokens the grammar forces next on this row (keys, punctuation, the rest of a unique name)."""
        return list(self.matchers[row].compute_ff_tokens())

    def valid_prefix(self, row: int, tokens: list[int]) -> int:
        """How many of `tokens` the grammar would take next on this row, in order (its state unchanged)."""
        return int(self.matchers[row].validate_tokens(tokens)) if tokens else 0

    def accepting(self, row: int) -> bool:
        return bool(self.matchers[row].is_accepting())


_CACHE: dict[tuple[str, int, str, int], Grammar] = {}


def grammar_for(arena: "Arena | None", model: Any, tokenizer: Any, options: Mapping[str, Any] | None = None) -> Grammar:
    """The arena's grammar for this tokenizer, compiled once per process and reused."""
    schema = plan_schema(arena, options)
    key = (schema_text(schema), id(tokenizer), str(getattr(tokenizer, "name_or_path", "")), len(tokenizer))
    if key not in _CACHE:
        _CACHE[key] = Grammar(schema, model, tokenizer)
    return _CACHE[key]
