"""Render a generated example's meaning as an operator would say it (see the package docstring).

A `TemplateSet` (templates_eval.yaml or templates_train.yaml) holds
  - `cores`: per plan signature (a regular expression over `frames.signature`), command cores with
    `{slot}` / `{slot|mod}` placeholders; a core applies when its signature matches and the slots it names are
    exactly the example's canonical slots (`frames.canonical_slots`), so nothing is dropped or invented;
  - `wrappers` ("could you {core}?") for imperative cores, `prefixes` ("robot, ") for cores that are already
    questions ("...?") or statements ("i need ..."), and the realisations of persons, objects and attributes;
  - `fillers` and `restarts` (spoken disfluencies) and `loose` names (a location said in two words), each
    applied with the probability under `p`.
Slot text is kept whole: fillers and restarts never split a name or a place.
"""
from __future__ import annotations

import random
import re
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from typing import Any

import yaml

from voiceplan.arenas.model import Arena
from voiceplan.language.vocabulary import vocabulary
from voiceplan.datasets.example import Example
from voiceplan.operator.frames import Person, canonical_slots, signature

PLACEHOLDER = re.compile(r"\{(\w+)(?:\|(\w+))?\}")
OPEN, CLOSE = "\x02", "\x03"  # around slot text while disfluencies are inserted
PLACE_SLOTS = {"source", "source2", "destination", "person_location", "person_location2", "room", "back", "door"}
PERSON_SLOTS = {"person", "person2"}
OBJECT_SLOTS = {"object", "object2"}
IRREGULAR_PLURALS = {"man": "men", "woman": "women", "person": "people", "child": "children"}


class TemplateError(ValueError):
    """A template names an unknown slot or modifier, or a template file is malformed."""


@dataclass(frozen=True)
class Core:
    signature: re.Pattern[str]
    text: str
    slots: frozenset[str]

    @property
    def form(self) -> str:
        """`ask` (a question), `state` ("i need ..."), or `do` (an imperative, which a wrapper may wrap)."""
        if self.text.endswith("?"):
            return "ask"
        if self.text.startswith("!") or re.match(r"i(\s|'d\s)", self.text):
            return "state"
        return "do"


@dataclass
class TemplateSet:
    name: str
    cores: list[Core]
    wrappers: list[str]
    prefixes: list[str]
    fillers: list[str]
    restarts: list[str]
    persons: dict[str, list[str]]
    people: dict[str, list[str]]
    objects: dict[str, list[str]]
    attributes: dict[str, list[str]]
    loose: dict[str, list[str]]
    p: dict[str, float] = field(default_factory=dict)

    def texts(self) -> set[str]:
        """Every template text of the set (cores and wrappers), for the disjointness check."""
        return {c.text for c in self.cores} | set(self.wrappers)


def _slots_of(text: str) -> frozenset[str]:
    return frozenset(m.group(1) for m in PLACEHOLDER.finditer(text))


@lru_cache(maxsize=4)
def load_templates(name: str) -> TemplateSet:
    """`eval` or `train`: the package's templates_<name>.yaml."""
    with resources.files("voiceplan.operator").joinpath(f"templates_{name}.yaml").open(encoding="utf-8") as fh:
        raw = yaml.safe_load(fh)
    cores = []
    for sig, texts in raw["cores"].items():
        pattern = re.compile(sig)
        for text in texts:
            slots = _slots_of(text)
            unknown = slots - PLACE_SLOTS - PERSON_SLOTS - OBJECT_SLOTS - {
                "attribute", "back_me", "color", "container", "superlative", "thing", "topic"}
            if unknown:
                raise TemplateError(f"templates_{name}.yaml: {text!r} names unknown slots {sorted(unknown)}")
            cores.append(Core(pattern, text, slots))
    return TemplateSet(name=name, cores=cores, wrappers=raw["wrappers"], prefixes=raw["prefixes"],
                       fillers=raw["fillers"], restarts=raw["restarts"], persons=raw["persons"],
                       people=raw["people"], objects=raw["objects"], attributes=raw["attributes"],
                       loose=raw.get("loose", {}), p=raw["p"])


def applicable(templates: TemplateSet, example: Example) -> list[Core]:
    """The cores that say exactly this example's meaning."""
    sig = signature(example.plan.to_dict()["actions"])
    slots = frozenset(canonical_slots(example.frame, vocabulary()))
    return [c for c in templates.cores if c.slots == slots and c.signature.fullmatch(sig)]


class Renderer:
    """Fills one core for one example with the set's realisations, drawing every choice from `rng`."""

    def __init__(self, templates: TemplateSet, arena: Arena, rng: random.Random) -> None:
        self.t, self.arena, self.rng = templates, arena, rng
        self.applied: set[str] = set()  # which phenomena this rendering used (for the split's report)
        self.rooms = set(arena.rooms)
        self.placements = {loc.name for loc in arena.placements}
        self.categories = {c.name: c.singular for c in arena.categories}
        self.categories.update({c.singular: c.singular for c in arena.categories})
        self.plurals = {c.singular: c.name for c in arena.categories} | {c.name: c.name for c in arena.categories}

    def _chance(self, key: str) -> bool:
        hit = self.rng.random() < float(self.t.p.get(key, 0.0))
        if hit:
            self.applied.add(key)
        return hit

    def place(self, name: str, mod: str | None) -> str:
        said = name
        if name in self.t.loose and self._chance("loose"):
            said = self.rng.choice(self.t.loose[name])
        noun = said if self._chance("drop_article") else f"the {said}"
        if mod in (None, "bare"):
            return noun
        if mod == "in":
            return f"in {noun}" if name in self.rooms else f"at {noun}"
        if mod == "on":
            return f"in {noun}" if name in self.rooms else (f"on {noun}" if name in self.placements else f"at {noun}")
        if mod in ("from", "to"):
            return f"{mod} {noun}"
        raise TemplateError(f"unknown place modifier {mod!r}")

    def obj(self, name: str, mod: str | None) -> str:
        if name == "object":
            kind = "any"
        elif name in self.categories:
            kind = "category"
        else:
            kind = "named"
        singular = self.categories.get(name, name)
        if mod == "pl":
            if kind == "any":
                return self.rng.choice(self.t.objects["any_plural"])
            return self.plurals.get(name, name)
        if mod == "n":  # the bare noun, after a superlative or colour
            return self.rng.choice(self.t.objects["any_noun"]) if kind == "any" else singular
        if mod is not None:
            raise TemplateError(f"unknown object modifier {mod!r}")
        return self.rng.choice(self.t.objects[kind]).format(name=name, singular=singular)

    def person(self, who: Person, mod: str | None) -> str:
        if who.name:
            return who.name
        kind = who.kind or "anyone"
        if mod == "pl":
            value = who.value or ""
            if kind == "gender":
                words = value.split()
                value = " ".join([*words[:-1], IRREGULAR_PLURALS.get(words[-1], words[-1] + "s")])
            elif kind == "clothing":
                value += "es" if value.endswith("s") else "s"
            return self.rng.choice(self.t.people[kind]).format(value=value)
        if mod is not None:
            raise TemplateError(f"unknown person modifier {mod!r}")
        return self.rng.choice(self.t.persons[kind]).format(value=who.value)

    def slot(self, key: str, mod: str | None, slots: dict[str, Any]) -> str:
        value = slots[key]
        if key in PERSON_SLOTS:
            text = self.person(value, mod)
        elif key in OBJECT_SLOTS:
            text = self.obj(value, mod)
        elif key in PLACE_SLOTS:
            text = self.place(value, mod)
        elif key == "attribute":
            text = self.rng.choice(self.t.attributes.get(value, [value]))
        elif key == "container":
            text = f"the {value}"
        else:
            text = str(value)
        return f"{OPEN}{text}{CLOSE}"

    def fill(self, core: Core, slots: dict[str, Any]) -> str:
        return PLACEHOLDER.sub(lambda m: self.slot(m.group(1), m.group(2), slots), core.text.lstrip("!"))

    def command(self, core: Core, slots: dict[str, Any]) -> str:
        """The whole utterance: the core, its politeness wrapper or prefix, then disfluencies."""
        text = self.fill(core, slots)
        self.applied.add({"ask": "question", "state": "statement", "do": "imperative"}[core.form])
        if core.form == "do" and self._chance("wrapper"):
            text = self.rng.choice(self.t.wrappers).replace("{core}", text)
        elif core.form != "do" and self._chance("prefix"):
            text = self.rng.choice(self.t.prefixes) + text
        if self._chance("restart"):
            text = self._restart(text)
        if self._chance("filler"):
            text = self._filler(text)
        return re.sub(r"\s+", " ", text.replace(OPEN, "").replace(CLOSE, "")).strip()

    def _gaps(self, text: str) -> list[int]:
        """Positions of spaces outside slot text (where a speaker may hesitate)."""
        depth, gaps = 0, []
        for i, ch in enumerate(text):
            depth += ch == OPEN
            depth -= ch == CLOSE
            if ch == " " and depth == 0:
                gaps.append(i)
        return gaps

    def _filler(self, text: str) -> str:
        gaps = self._gaps(text)
        if not gaps:
            return text
        at = self.rng.choice(gaps)
        return f"{text[:at]} {self.rng.choice(self.t.fillers)}{text[at:]}"

    def _restart(self, text: str) -> str:
        """Say the first words, break off, start again: "could you, uh, could you bring me ..."."""
        gaps = self._gaps(text)[:3]
        if not gaps:
            return text
        head = text[: self.rng.choice(gaps)].rstrip(",")
        return self.rng.choice(self.t.restarts).format(head=head, filler=self.rng.choice(self.t.fillers)) + text


@dataclass(frozen=True)
class Paraphrase:
    command: str
    core: str                      # the template core it was made from
    phenomena: tuple[str, ...]     # what it used: question/statement/imperative, wrapper, filler, restart, loose...


def paraphrase(example: Example, templates: TemplateSet, arena: Arena, rng: random.Random) -> Paraphrase | None:
    """`example` said in the set's style, or None when no core says its meaning."""
    cores = applicable(templates, example)
    if not cores:
        return None
    core = rng.choice(cores)
    renderer = Renderer(templates, arena, rng)
    command = renderer.command(core, canonical_slots(example.frame, vocabulary()))
    return Paraphrase(command, core.text, tuple(sorted(renderer.applied)))


FILLER_WORDS = ("uh", "um", "er", "erm", "hmm", "ah")


def normalise_command(text: str) -> str:
    """The form in which commands are compared for leaks between splits: lower case, no punctuation,
    no fillers or restart markers, single spaces."""
    text = re.sub(r"[^\w\s']", " ", text.lower())
    words = [w for w in text.split() if w not in FILLER_WORDS]
    text = " ".join(words)
    for marker in ("i mean", "sorry", "no wait", "let me see", "you know"):
        text = re.sub(rf"\b{marker}\b", " ", text)
    return " ".join(text.split())
