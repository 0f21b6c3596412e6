"""A small grammar formalism and an all-parses backtracking matcher for it.

Why not regular expressions: the command language nests (a person phrase inside a delivery inside a
chain of clauses), its terminals are multiword arena phrases with overlapping spellings ("kitchen" /
"kitchen cabinet", "orange" / "orange juice"), and one form must often be tried with several splits.
The grammar (grammar.yaml) is written in a compact notation:

    word            a literal word (normalised)
    @type           a lexicon phrase of that type (longest candidates first)
    $group          a verb group or word list of language/vocabulary.yaml (also a lexicon type)
    <rule>          a sub-rule; its captures join the enclosing ones
    [ ... ]         optional (tried with, then without)
    ( a | b )       choice, in order
    key=item        capture: the canonical value of a @/$ phrase, the captures of a <rule>, or the words

A rule is a list of alternatives; an alternative is a form string or {form: ..., set: {...}} whose `set`
adds fixed slots. The matcher returns every parse, in preference order, with memoised sub-rules.
"""
from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Union

from voiceplan.planners.rule.lexicon import Lexicon
from voiceplan.planners.rule.normalise import tokens as normal_tokens


class GrammarError(ValueError):
    """grammar.yaml is malformed (a programming error, reported with the offending form)."""


@dataclass(frozen=True)
class Lit:
    words: tuple[str, ...]


@dataclass(frozen=True)
class Ent:
    type: str


@dataclass(frozen=True)
class Ref:
    rule: str


@dataclass(frozen=True)
class Opt:
    body: "Node"


@dataclass(frozen=True)
class Alt:
    options: tuple["Node", ...]


@dataclass(frozen=True)
class Seq:
    items: tuple["Node", ...]


@dataclass(frozen=True)
class Cap:
    name: str
    body: "Node"


Node = Union[Lit, Ent, Ref, Opt, Alt, Seq, Cap]
Caps = dict[str, Any]

_TOKEN = re.compile(r"\s*(?:(\[|\]|\(|\)|\|)|(\w+)=|(@[\w.]+|\$\w+|<\w+>)|([\w']+))")


def _lex_form(form: str) -> list[tuple[str, str]]:
    out, pos = [], 0
    form = form.strip()
    while pos < len(form):
        m = _TOKEN.match(form, pos)
        if not m or m.end() == pos:
            raise GrammarError(f"cannot read grammar form {form!r} at {form[pos:]!r}")
        pos = m.end()
        punct, cap, ref, word = m.groups()
        if punct:
            out.append(("punct", punct))
        elif cap:
            out.append(("cap", cap))
        elif ref:
            out.append(("ref", ref))
        elif word:
            out.append(("word", word))
    return out


class _FormParser:
    """Recursive descent over the notation: alts := seq ('|' seq)*; seq := item*; item := [key=] atom."""

    def __init__(self, form: str) -> None:
        self.form = form
        self.toks = _lex_form(form)
        self.i = 0

    def parse(self) -> Node:
        node = self._alts()
        if self.i != len(self.toks):
            raise GrammarError(f"unbalanced brackets in grammar form {self.form!r}")
        return node

    def _peek(self) -> tuple[str, str] | None:
        return self.toks[self.i] if self.i < len(self.toks) else None

    def _alts(self) -> Node:
        options = [self._seq()]
        while self._peek() == ("punct", "|"):
            self.i += 1
            options.append(self._seq())
        return options[0] if len(options) == 1 else Alt(tuple(options))

    def _seq(self) -> Node:
        items: list[Node] = []
        while (tok := self._peek()) is not None and tok not in (("punct", "|"), ("punct", "]"), ("punct", ")")):
            items.append(self._item())
        merged: list[Node] = []
        for item in items:  # consecutive literal words become one literal
            if isinstance(item, Lit) and merged and isinstance(merged[-1], Lit):
                merged[-1] = Lit(merged[-1].words + item.words)
            else:
                merged.append(item)
        return merged[0] if len(merged) == 1 else Seq(tuple(merged))

    def _item(self) -> Node:
        kind, text = self.toks[self.i]
        if kind == "cap":
            self.i += 1
            if self._peek() is None:
                raise GrammarError(f"capture {text}= without an item in {self.form!r}")
            return Cap(text, self._atom())
        return self._atom()

    def _atom(self) -> Node:
        kind, text = self.toks[self.i]
        self.i += 1
        if kind == "word":
            words = normal_tokens(text)
            if not words:
                raise GrammarError(f"empty literal {text!r} in {self.form!r}")
            return Lit(words)
        if kind == "ref":
            if text.startswith("<"):
                return Ref(text[1:-1])
            return Ent(text[1:] if text.startswith("@") else text)
        if text in ("[", "("):
            body = self._alts()
            close = "]" if text == "[" else ")"
            if self._peek() != ("punct", close):
                raise GrammarError(f"missing {close!r} in grammar form {self.form!r}")
            self.i += 1
            return Opt(body) if text == "[" else body
        raise GrammarError(f"unexpected {text!r} in grammar form {self.form!r}")


def compile_form(form: str) -> Node:
    return _FormParser(form).parse()


@dataclass(frozen=True)
class Alternative:
    node: Node
    fixed: Mapping[str, Any]
    form: str


class Grammar:
    """Compiled rules (name -> alternatives) and clause kinds (kind -> alternatives)."""

    def __init__(self, rules: Mapping[str, Sequence[Any]], clauses: Mapping[str, Sequence[Any]]) -> None:
        self.rules = {name: [self._alternative(a) for a in alts] for name, alts in rules.items()}
        self.clauses = {kind: [self._alternative(a) for a in alts] for kind, alts in clauses.items()}
        self._check_refs()

    @staticmethod
    def _alternative(spec: Any) -> Alternative:
        if isinstance(spec, str):
            return Alternative(compile_form(spec), {}, spec)
        if isinstance(spec, Mapping) and isinstance(spec.get("form"), str):
            return Alternative(compile_form(spec["form"]), dict(spec.get("set") or {}), spec["form"])
        raise GrammarError(f"a grammar alternative is a form string or {{form, set}}: {spec!r}")

    def _check_refs(self) -> None:
        def walk(node: Node, where: str) -> None:
            if isinstance(node, Ref) and node.rule not in self.rules:
                raise GrammarError(f"{where}: unknown rule <{node.rule}>")
            for child in _children(node):
                walk(child, where)

        for name, alts in [*self.rules.items(), *self.clauses.items()]:
            for alt in alts:
                walk(alt.node, f"{name}: {alt.form!r}")

    def entity_types(self) -> set[str]:
        """Every @type / $group the grammar uses (the lexicon must know them, or they never match)."""
        found: set[str] = set()

        def walk(node: Node) -> None:
            if isinstance(node, Ent):
                found.add(node.type)
            for child in _children(node):
                walk(child)

        for alts in [*self.rules.values(), *self.clauses.values()]:
            for alt in alts:
                walk(alt.node)
        return found


def _children(node: Node) -> tuple[Node, ...]:
    if isinstance(node, (Opt, Cap)):
        return (node.body,)
    if isinstance(node, Alt):
        return node.options
    if isinstance(node, Seq):
        return node.items
    return ()


Result = tuple[int, Caps, Any]   # (end position, captures, value of the node)


class Matcher:
    """All parses of one token sequence; `furthest` is how far any terminal matched (for error messages)."""

    def __init__(self, grammar: Grammar, lexicon: Lexicon, toks: tuple[str, ...], max_results: int = 200) -> None:
        self.grammar = grammar
        self.lexicon = lexicon
        self.toks = toks
        self.max_results = max_results
        self.furthest = 0
        self._memo: dict[tuple[str, int], list[Result]] = {}

    def clause(self, kind: str, pos: int) -> list[tuple[int, Caps]]:
        """(end, slots) of every reading of a clause of `kind` at `pos`."""
        return [(end, caps) for end, caps, _ in self._alternatives(("clause", kind), pos)]

    def rule(self, name: str, pos: int) -> list[tuple[int, Caps]]:
        """(end, captures) of every match of rule `name` at `pos`."""
        return [(end, caps) for end, caps, _ in self._alternatives(("rule", name), pos)]

    def _alternatives(self, key: tuple[str, str], pos: int) -> list[Result]:
        memo_key = (f"{key[0]}:{key[1]}", pos)
        if memo_key in self._memo:
            return self._memo[memo_key]
        self._memo[memo_key] = []  # guards against left recursion
        alts = self.grammar.clauses[key[1]] if key[0] == "clause" else self.grammar.rules[key[1]]
        out: list[Result] = []
        for alt in alts:
            for end, caps, _ in self._match(alt.node, pos):
                merged = {**caps, **alt.fixed}
                out.append((end, merged, merged))
        out = _unique(out)[: self.max_results]
        self._memo[memo_key] = out
        return out

    def _match(self, node: Node, pos: int) -> list[Result]:
        toks = self.toks
        if isinstance(node, Lit):
            end = pos + len(node.words)
            if toks[pos:end] == node.words:
                self.furthest = max(self.furthest, end)
                return [(end, {}, " ".join(node.words))]
            return []
        if isinstance(node, Ent):
            hits = self.lexicon.match(node.type, toks, pos)
            if hits:
                self.furthest = max(self.furthest, hits[0][0])
            return [(end, {}, value) for end, value in hits]
        if isinstance(node, Ref):
            return self._alternatives(("rule", node.rule), pos)
        if isinstance(node, Opt):
            return self._match(node.body, pos) + [(pos, {}, None)]
        if isinstance(node, Alt):
            return [r for option in node.options for r in self._match(option, pos)]
        if isinstance(node, Cap):
            out = []
            for end, caps, value in self._match(node.body, pos):
                # a rule's captures (even none), a phrase's canonical value, else the words matched
                if isinstance(node.body, Ref) or isinstance(value, str) or value:
                    captured = value
                else:
                    captured = " ".join(toks[pos:end])
                out.append((end, {node.name: captured}, captured))
            return out
        # Seq
        partial: list[tuple[int, Caps]] = [(pos, {})]
        for item in node.items:
            step: list[tuple[int, Caps]] = []
            for at, caps in partial:
                for end, more, _ in self._match(item, at):
                    step.append((end, {**caps, **more} if more else caps))
            partial = step[: self.max_results]
            if not partial:
                return []
        return [(end, caps, caps) for end, caps in partial]


def _unique(results: list[Result]) -> list[Result]:
    seen: set[tuple[int, str]] = set()
    out = []
    for end, caps, value in results:
        key = (end, repr(sorted(caps.items(), key=lambda kv: kv[0])))
        if key not in seen:
            seen.add(key)
            out.append((end, caps, value))
    return out
