"""Text -> task frames: a command is a chain of clauses (grammar.yaml), each a kind with slots.

The parser yields every full reading of a command in preference order (clause kinds in grammar order,
longer phrases first); the planner takes the first reading it can turn into a plan. When there is none,
`Unparsed` says how far the command was understood, which becomes the empty plan's reason.
"""
from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from typing import Any

import yaml

from voiceplan.planners.rule.grammar import Grammar, Matcher
from voiceplan.planners.rule.lexicon import Lexicon
from voiceplan.planners.rule.normalise import tokens

GRAMMAR_FILE = "grammar.yaml"


@dataclass(frozen=True)
class Clause:
    kind: str
    slots: dict[str, Any]

    def to_dict(self) -> dict[str, Any]:
        return {"kind": self.kind, **self.slots}


@dataclass
class Frame:
    """One reading of a command: its clauses in order (the task frame of the SocRob pipeline)."""

    clauses: list[Clause] = field(default_factory=list)

    @property
    def task(self) -> str:
        return "+".join(c.kind for c in self.clauses)

    def to_dict(self) -> dict[str, Any]:
        return {"task": self.task, "clauses": [c.to_dict() for c in self.clauses]}


@dataclass(frozen=True)
class Unparsed:
    """Why no reading covers the whole command."""

    reason: str


@lru_cache(maxsize=1)
def grammar_spec() -> dict[str, Any]:
    """grammar.yaml as loaded (rules, clauses, lexicon section)."""
    with resources.files("voiceplan.planners.rule").joinpath(GRAMMAR_FILE).open(encoding="utf-8") as fh:
        return yaml.safe_load(fh)


@lru_cache(maxsize=1)
def default_grammar() -> Grammar:
    spec = grammar_spec()
    return Grammar(spec["rules"], spec["clauses"])


class Parser:
    """Readings of normalised commands under one grammar and lexicon."""

    def __init__(self, grammar: Grammar, lexicon: Lexicon, max_readings: int = 64,
                 max_clauses: int = 12) -> None:
        self.grammar = grammar
        self.lexicon = lexicon
        self.max_readings = max_readings
        self.max_clauses = max_clauses
        self._too_long = False

    def readings(self, text: str) -> Iterator[Frame] | Unparsed:
        """The full readings of `text`, best first; Unparsed when there are none."""
        toks = tokens(text)
        if not toks:
            return Unparsed("empty command")
        matcher = Matcher(self.grammar, self.lexicon, toks)
        self._too_long = False
        found = list(self._chains(matcher, 0, 0))
        if not found:
            if self._too_long:
                return Unparsed(f"the command has more than {self.max_clauses} steps: say it in parts")
            return Unparsed(_explain(toks, matcher.furthest))
        return iter(found)

    def _chains(self, matcher: Matcher, pos: int, depth: int) -> Iterator[Frame]:
        """Clause chains that cover toks[pos:], at most `max_readings` of them."""
        produced = 0
        n = len(matcher.toks)
        if depth >= self.max_clauses:
            self._too_long = True
            return
        for kind in self.grammar.clauses:
            for end, slots in matcher.clause(kind, pos):
                clause = Clause(kind, slots)
                if end == n:
                    yield Frame([clause])
                    produced += 1
                else:
                    starts = [j for j, _ in matcher.rule("joiner", end)] + [end]
                    for start in dict.fromkeys(starts):
                        if start >= n:
                            continue
                        for rest in self._chains(matcher, start, depth + 1):
                            yield Frame([clause, *rest.clauses])
                            produced += 1
                            if produced >= self.max_readings:
                                return
                if produced >= self.max_readings:
                    return


def _quote(words: tuple[str, ...], limit: int = 8, tail: bool = False) -> str:
    """A few words of the command for a reason ("... the kitchen and"), not all of a long one."""
    if len(words) <= limit:
        return repr(" ".join(words))
    shown = words[-limit:] if tail else words[:limit]
    return repr(("... " if tail else "") + " ".join(shown) + ("" if tail else " ..."))


def _explain(toks: tuple[str, ...], furthest: int) -> str:
    """Where understanding stopped: the first word no reading could continue with."""
    if furthest >= len(toks):
        return f"the command is incomplete: {_quote(toks, tail=True)} needs more words"
    if furthest == 0:
        return f"could not understand the command: {toks[0]!r} does not start any known command"
    return (f"could not understand the command after {_quote(toks[:furthest], tail=True)}: "
            f"{toks[furthest]!r} is not understood there")
