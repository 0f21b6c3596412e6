"""Re-say generated training commands the way people say them; the plan (the target) stays the same.

Why (issue 37): the GPSR/EGPSR generators say every command in a few fixed word orders ("reach the cupboard
and tell me the name of the person there"). A planner fine-tuned on those alone learns the generators'
phrasings, not people's. `rephrase` re-says a command with training-only phrasings from `phrasings.yaml`;
the evaluation templates (operator/templates_eval.yaml) stay held out: the test suite checks that this file
shares no phrase of three words or more with them.

The transformations, each drawn with the probability in the yaml's `p:` block from the caller's
`random.Random` (in this order):

- `there`: a later exact repeat of "in the X" / "at the X" after an earlier "the X" (with no other thing
  named in between) becomes "there";
- `reorder`: a command of 2-3 clauses is said with a frame ("after you {first}, {rest}"); a frame that says
  {rest} first is used only when {rest} has no pronoun;
- `front`: "put|place|leave|set <object> on|in the <place>" becomes "on the <place>, put <object>" (a
  single clause, or the last one; not when the object is a pronoun), when `reorder` did not fire;
- `verb`: a clause's opening verb phrase becomes a training-only synonym (only unambiguous verbs);
- `article`: each "the" is dropped (never one inside a command-language phrase such as "the time");
- `wrap`: a politeness wrapper around the whole command;
- `filler`: one hesitation word where a clause starts.

Clauses are split at joiners (", and ", ", then ", " and then ", " then ", ", ", " and ") only where the text
after the joiner opens with a verb phrase of the command language (language/vocabulary.yaml's verbs, "tell
me" and the yaml's `clause_verbs`; whole words, longest first). Names are never split or changed: the
transformations move whole clauses and touch only words outside them; `rephrase(..., names=...)` (which
`phrase_example` passes from the example's world) also masks every known name while it works.
"""
from __future__ import annotations

import os
import random
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from pathlib import Path
from types import MappingProxyType
from typing import Any

import yaml

from voiceplan.datasets.dev_slice import base_id
from voiceplan.datasets.example import Example
from voiceplan.language.vocabulary import vocabulary

TRANSFORMS = ("there", "reorder", "front", "verb", "article", "wrap", "filler")
JOINERS = (", and ", ", then ", " and then ", " then ", ", ", " and ")
PHRASED_SUFFIX = "#phrased"
BOUNDARY = "\uf8ff"          # marks where a clause starts while the text is assembled (fillers go there)
MASK_BASE = 0xE000           # names are masked as private-use characters (neither word characters nor spaces)
MASK_LIMIT = 0x1000
PRIVATE = re.compile("[\ue000-\uf8ff]")
REPEAT = re.compile(r"(?<![\w'])(?:in|at)\s+the\s+", re.IGNORECASE)
PLACEHOLDER = re.compile(r"\{(\w*)\}")
# Words that end the noun phrase after "the" ("the kitchen and ...", "the bed to the couch").
STOP_WORDS = frozenset({"to", "from", "on", "in", "at", "into", "onto", "and", "then", "with", "by", "for", "of",
                        "there", "but"})
PERSON_WORDS = frozenset({"person", "people", "one", "everyone", "everybody", "men", "women"})
# A clause ending in a front verb's place, after the joiner is made to read well before "on the ..., put it".
FRONT_JOINERS = {" and ": ", and ", " then ": ", then ", " and then ": ", and then ", ", ": ", then "}
FRAME_FIELDS = ("text", "rest_without_pronoun")
WRAPPER_FIELDS = ("text", "verb_start", "no_me")
TOP_KEYS = ("p", "frames", "rest_joiners", "pronouns", "clause_verbs", "wrappers", "fillers", "verbs",
            "front_verbs", "front_prepositions")


class PhrasingError(ValueError):
    """A phrasings file is malformed: unreadable YAML, a missing or unknown key, a bad probability or template."""


@dataclass(frozen=True)
class Frame:
    text: str                        # "after you {first}, {rest}"
    rest_without_pronoun: bool = False


@dataclass(frozen=True)
class Wrapper:
    text: str                        # "could you kindly {core}?"
    verb_start: bool = False         # only around a command that opens with a verb
    no_me: bool = False              # only around a command without "me"


@dataclass(frozen=True)
class VerbGroup:
    said: tuple[str, ...]            # as the generators say it ("go to", "navigate to")
    as_: tuple[str, ...]             # the training-only synonyms ("proceed to")


@dataclass(frozen=True)
class Phrasings:
    """The content of a phrasings file (see phrasings.yaml's comments), validated by `load_phrasings`."""

    p: Mapping[str, float]
    frames: tuple[Frame, ...]
    rest_joiners: tuple[str, ...]
    pronouns: tuple[str, ...]
    clause_verbs: tuple[str, ...]
    wrappers: tuple[Wrapper, ...]
    fillers: tuple[str, ...]
    verbs: tuple[VerbGroup, ...]
    front_verbs: tuple[str, ...]
    front_prepositions: tuple[str, ...]
    _grammar: _Grammar = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_grammar", _Grammar(self))

    def texts(self) -> list[str]:
        """Every frame, wrapper and synonym text (for the disjointness check against the evaluation templates)."""
        return [*(f.text for f in self.frames), *(w.text for w in self.wrappers),
                *(s for g in self.verbs for s in g.as_)]


# --- loading -------------------------------------------------------------------------------------------


def default_phrasings_path() -> Path:
    """The packaged phrasings.yaml."""
    return Path(str(resources.files("voiceplan.augment").joinpath("phrasings.yaml")))


def load_phrasings(path: str | os.PathLike[str] | None = None) -> Phrasings:
    """A phrasings file (None: the packaged phrasings.yaml), validated; PhrasingError when it is malformed."""
    if path is None:
        return _packaged()
    return _read(Path(path))


@lru_cache(maxsize=1)
def _packaged() -> Phrasings:
    with resources.files("voiceplan.augment").joinpath("phrasings.yaml").open(encoding="utf-8") as fh:
        return _parse(fh.read(), "phrasings.yaml")


def _read(path: Path) -> Phrasings:
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise PhrasingError(f"{path}: cannot read: {exc}") from exc
    return _parse(text, str(path))


def _parse(text: str, where: str) -> Phrasings:
    try:
        raw = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise PhrasingError(f"{where}: not valid YAML: {exc}") from exc
    if not isinstance(raw, dict):
        raise PhrasingError(f"{where}: expected a mapping with keys {', '.join(TOP_KEYS)}")
    missing = [k for k in TOP_KEYS if k not in raw]
    unknown = sorted(set(raw) - set(TOP_KEYS))
    if missing or unknown:
        raise PhrasingError(f"{where}: missing keys {missing}, unknown keys {unknown}")
    return Phrasings(
        p=_probabilities(raw["p"], where),
        frames=tuple(_frame(e, where) for e in _entries(raw, "frames", where)),
        rest_joiners=_strings(raw, "rest_joiners", where, strip=False),
        pronouns=_strings(raw, "pronouns", where),
        clause_verbs=_strings(raw, "clause_verbs", where, allow_empty=True),
        wrappers=tuple(_wrapper(e, where) for e in _entries(raw, "wrappers", where)),
        fillers=_strings(raw, "fillers", where),
        verbs=_distinct_said(tuple(_verb_group(e, where) for e in _entries(raw, "verbs", where)), where),
        front_verbs=_strings(raw, "front_verbs", where),
        front_prepositions=_strings(raw, "front_prepositions", where),
    )


def _probabilities(raw: Any, where: str) -> Mapping[str, float]:
    if not isinstance(raw, dict) or set(raw) != set(TRANSFORMS):
        got = sorted(raw) if isinstance(raw, dict) else type(raw).__name__
        raise PhrasingError(f"{where}: p: needs exactly the keys {', '.join(TRANSFORMS)}; got {got}")
    out = {}
    for key, value in raw.items():
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0.0 <= float(value) <= 1.0:
            raise PhrasingError(f"{where}: p.{key}: {value!r} is not a probability in [0, 1]")
        out[key] = float(value)
    return MappingProxyType(out)


def _entries(raw: dict[str, Any], key: str, where: str) -> list[Any]:
    value = raw[key]
    if not isinstance(value, list) or not value:
        raise PhrasingError(f"{where}: {key}: expected a non-empty list")
    return value


def _strings(raw: dict[str, Any], key: str, where: str, *, strip: bool = True,
             allow_empty: bool = False) -> tuple[str, ...]:
    value = raw[key]
    if not isinstance(value, list) or (not value and not allow_empty):
        raise PhrasingError(f"{where}: {key}: expected a {'' if allow_empty else 'non-empty '}list of strings")
    for item in value:
        if not isinstance(item, str) or not item.strip() or (strip and item != item.strip()):
            raise PhrasingError(f"{where}: {key}: {item!r} is not a non-empty string")
    return tuple(value)


def _template(text: Any, allowed: set[str], where: str, key: str) -> str:
    if not isinstance(text, str) or not text.strip():
        raise PhrasingError(f"{where}: {key}: {text!r} is not a non-empty string")
    names = PLACEHOLDER.findall(text)
    if sorted(names) != sorted(allowed) or text.count("{") != len(names) or text.count("}") != len(names):
        want = " and ".join("{" + a + "}" for a in sorted(allowed))
        raise PhrasingError(f"{where}: {key}: {text!r} must name {want} once each and no other placeholder")
    return text


def _flags(entry: Any, fields: tuple[str, ...], where: str, key: str) -> dict[str, Any]:
    if isinstance(entry, str):
        return {"text": entry}
    if not isinstance(entry, dict) or "text" not in entry or set(entry) - set(fields):
        raise PhrasingError(f"{where}: {key}: {entry!r} must be a string or a mapping with text and "
                            f"optional {', '.join(fields[1:])}")
    for flag in fields[1:]:
        if flag in entry and not isinstance(entry[flag], bool):
            raise PhrasingError(f"{where}: {key}: {flag} of {entry['text']!r} must be true or false")
    return entry


def _frame(entry: Any, where: str) -> Frame:
    e = _flags(entry, FRAME_FIELDS, where, "frames")
    return Frame(_template(e["text"], {"first", "rest"}, where, "frames"), e.get("rest_without_pronoun", False))


def _wrapper(entry: Any, where: str) -> Wrapper:
    e = _flags(entry, WRAPPER_FIELDS, where, "wrappers")
    return Wrapper(_template(e["text"], {"core"}, where, "wrappers"), e.get("verb_start", False),
                   e.get("no_me", False))


def _verb_group(entry: Any, where: str) -> VerbGroup:
    if not isinstance(entry, dict) or set(entry) != {"said", "as"}:
        raise PhrasingError(f"{where}: verbs: {entry!r} must be a mapping with said: and as:")
    said = _strings(entry, "said", f"{where}: verbs")
    as_ = _strings(entry, "as", f"{where}: verbs")
    return VerbGroup(said, as_)


def _distinct_said(groups: tuple[VerbGroup, ...], where: str) -> tuple[VerbGroup, ...]:
    seen: set[str] = set()
    for group in groups:
        for phrase in group.said:
            key = " ".join(phrase.lower().split())
            if key in seen:
                raise PhrasingError(f"{where}: verbs: {phrase!r} is said: in two groups")
            seen.add(key)
    return groups


# --- the command language ------------------------------------------------------------------------------


def _phrases(phrases: Iterable[str]) -> re.Pattern[str]:
    """Any of `phrases` as whole words, longest first, case-insensitive (use with .match at a position)."""
    alts = sorted({" ".join(p.lower().split()) for p in phrases if p.strip()}, key=lambda s: (-len(s), s))
    if not alts:
        return re.compile(r"(?!x)x")  # matches nothing
    body = "|".join(r"\s+".join(map(re.escape, p.split())) for p in alts)
    return re.compile(rf"(?<![\w'])(?:{body})(?![\w'])", re.IGNORECASE)


def _words(words: Iterable[str]) -> re.Pattern[str]:
    return re.compile(r"(?<![\w'])(?:" + "|".join(map(re.escape, words)) + r")(?![\w'])", re.IGNORECASE)


class _Grammar:
    """The patterns one `Phrasings` needs, built once with the command language's vocabulary."""

    def __init__(self, ph: Phrasings) -> None:
        vocab = vocabulary()
        language = [s for synonyms in vocab["verbs"].values() for s in synonyms]
        splitting = [*language, "tell me", *ph.clause_verbs]
        self.split = _phrases(splitting)                              # where a clause may start
        self.language = _phrases([*splitting, *vocab["bring_me"]])   # the longest verb phrase opening a clause
        self.said = _phrases(s for g in ph.verbs for s in g.said)
        self.synonyms = {" ".join(s.lower().split()): g.as_ for g in ph.verbs for s in g.said}
        trained = [s for g in ph.verbs for s in g.as_]
        self.opening = _phrases([*splitting, *vocab["bring_me"], *self.synonyms, *trained])  # a command opens with
        self.pronouns = _words(ph.pronouns)
        self.me = _words(["me"])
        verbs = "|".join(map(re.escape, ph.front_verbs))
        preps = "|".join(map(re.escape, ph.front_prepositions))
        self.front = re.compile(
            rf"(?P<verb>{verbs})\s+(?P<obj>[^,]+?)\s+(?P<prep>{preps})\s+(?P<place>the\s+[^,]+)", re.IGNORECASE)
        kept = [*vocab["tell_topics"], *vocab["gestures"], vocab["dialogue"]["introduce_yourself"]]
        self.kept = _phrases(k for k in kept if re.search(r"\bthe\b", k))  # never drop an article in these
        genders = [w for names in vocab["genders"].values() for n in names for w in n.split()]
        self.person_words = PERSON_WORDS | {w.lower() for w in genders}


# --- the transformations -------------------------------------------------------------------------------


def _split(text: str, g: _Grammar) -> tuple[list[str], list[str]]:
    """Clauses and the joiners between them (len(joiners) == len(clauses) - 1)."""
    lower = text.lower()
    clauses: list[str] = []
    joiners: list[str] = []
    start = i = 0
    while i < len(text):
        for joiner in JOINERS:
            if lower.startswith(joiner, i) and g.split.match(text, i + len(joiner)):
                clauses.append(text[start:i])
                joiners.append(joiner)
                start = i = i + len(joiner)
                break
        else:
            i += 1
    clauses.append(text[start:])
    if any(not c.strip() for c in clauses):
        return [text], []
    return clauses, joiners


def _phrase_after_the(text: str, at: int) -> tuple[str, int]:
    """The words from `at` up to a stop word, a comma or the end: ("bed", end) of "bed to the couch"."""
    run = re.match(r"[^\s,]+(?: [^\s,]+)*", text[at:])
    words: list[str] = []
    for word in run.group().split(" ") if run else []:
        if word.lower() in STOP_WORDS:
            break
        words.append(word)
    phrase = " ".join(words)
    return phrase, at + len(phrase)


def _only_people_between(between: str, g: _Grammar) -> bool:
    """No other thing is named ("the <phrase>") between the earlier mention and its repeat, except people."""
    for m in re.finditer(r"(?<![\w'])the\s+", between, re.IGNORECASE):
        phrase, _ = _phrase_after_the(between, m.end())
        if not {w.lower() for w in phrase.split()} & g.person_words:
            return False
    return True


def _there(clauses: list[str], rng: random.Random, p: float, g: _Grammar) -> bool:
    """Later repeats "in the X" / "at the X" of an earlier "the X" -> "there" (each with probability p)."""
    fired = False
    for k, clause in enumerate(clauses):
        pos = 0
        while m := REPEAT.search(clause, pos):
            x, end = _phrase_after_the(clause, m.end())
            pos = m.end()
            if not x:
                continue
            before = "\n".join([*clauses[:k], clause[: m.start()]])
            earlier = [e for e in re.finditer(rf"(?<![\w'])the\s+{re.escape(x)}(?=$|[\s,])", before, re.IGNORECASE)
                       if _phrase_after_the(before, e.end() - len(x))[0] == x]
            if not earlier or not _only_people_between(before[earlier[-1].end():], g):
                continue
            if rng.random() < p:
                clause = clause[: m.start()] + "there" + clause[end:]
                clauses[k] = clause
                fired = True
                pos = m.start() + len("there")
    return fired


def _opens_with_verb(text: str, g: _Grammar) -> bool:
    return g.opening.match(text.replace(BOUNDARY, "").lstrip()) is not None


def _reorder(clauses: list[str], rng: random.Random, ph: Phrasings, g: _Grammar) -> str | None:
    """The command said with a frame, or None when no frame fits or the draw says no."""
    if not 2 <= len(clauses) <= 3 or any("," in c for c in clauses) or not g.split.match(clauses[0]):
        return None
    rest_text = " ".join(clauses[1:])
    frames = [f for f in ph.frames if not (f.rest_without_pronoun and g.pronouns.search(rest_text))]
    if not frames or rng.random() >= ph.p["reorder"]:
        return None
    frame = rng.choice(frames)
    rest_joiner = rng.choice(ph.rest_joiners) if len(clauses) > 2 else ""
    rest = rest_joiner.join(BOUNDARY + c for c in clauses[1:])
    return frame.text.replace("{first}", BOUNDARY + clauses[0]).replace("{rest}", rest)


def _verb(text: str, rng: random.Random, p: float, g: _Grammar) -> str | None:
    """`text` with its opening verb phrase replaced by a training-only synonym, or None."""
    said = g.said.match(text)
    if said is None:
        return None
    language = g.language.match(text)
    if language is not None and language.end() > said.end():
        return None  # "put away ..." is not "put ...", "tell me how many" has its own synonyms
    if rng.random() >= p:
        return None
    synonym = rng.choice(g.synonyms[" ".join(said.group().lower().split())])
    return synonym + text[said.end():]


def _front(clause: str, g: _Grammar) -> tuple[str, str] | None:
    """("on the desk, ", "leave the cloth") for "leave the cloth on the desk"; None when it is no such clause."""
    m = g.front.fullmatch(clause)
    if m is None:
        return None
    language = g.language.match(clause)
    if language is None or language.end() != m.end("verb") or g.pronouns.fullmatch(m.group("obj")):
        return None  # "put away ..." is not "put"; "on the desk, leave it" is poor English
    return f"{m.group('prep')} {m.group('place')}, ", f"{m.group('verb')} {m.group('obj')}"


def _drop_articles(text: str, rng: random.Random, p: float, g: _Grammar) -> tuple[str, bool]:
    kept = [(m.start(), m.end()) for m in g.kept.finditer(text)]
    out, last, fired = [], 0, False
    for m in re.finditer(r"(?<![\w'])the\s+(?=\S)", text):
        if any(a <= m.start() < b for a, b in kept):
            continue
        if rng.random() < p:
            out.append(text[last: m.start()])
            last = m.end()
            fired = True
    out.append(text[last:])
    return "".join(out), fired


def _wrap(text: str, rng: random.Random, ph: Phrasings, g: _Grammar) -> str | None:
    core = text.replace(BOUNDARY, "")
    fits = [w for w in ph.wrappers
            if not (w.verb_start and not _opens_with_verb(core, g)) and not (w.no_me and g.me.search(core))]
    if not fits or rng.random() >= ph.p["wrap"]:
        return None
    return rng.choice(fits).text.replace("{core}", text)


def _filler(text: str, rng: random.Random, ph: Phrasings) -> str | None:
    """One filler where a clause starts: at the very start, or after a comma, "and" or "then"."""
    spots = [0] + [i for i, ch in enumerate(text) if ch == BOUNDARY and i > 0
                   and re.search(r"(,|(?<![\w'])and|(?<![\w'])then)\s*$", text[:i].replace(BOUNDARY, ""))]
    if rng.random() >= ph.p["filler"]:
        return None
    at = rng.choice(spots)
    word = rng.choice(ph.fillers)
    if at == 0:
        return f"{word}, {text}"
    left = text[:at].rstrip()
    return f"{left if left.endswith(',') else left + ','} {word}, {text[at:]}"


def _mask(command: str, names: Iterable[str]) -> tuple[str, dict[str, str]]:
    """`command` with every whole-word occurrence of a name replaced by one private-use character."""
    wanted = sorted({n for n in names if n and n.strip()}, key=lambda n: (-len(n), n))
    if not wanted:
        return command, {}
    pattern = re.compile(r"(?<![\w'])(?:" + "|".join(r"\s+".join(map(re.escape, n.split())) for n in wanted)
                         + r")(?![\w'])", re.IGNORECASE)
    tokens: dict[str, str] = {}

    def token(m: re.Match[str]) -> str:
        surface = m.group()
        for tok, said in tokens.items():
            if said == surface:
                return tok
        tok = chr(MASK_BASE + len(tokens) % MASK_LIMIT)
        tokens[tok] = surface
        return tok

    return pattern.sub(token, command), tokens


def _tidy(text: str, tokens: Mapping[str, str]) -> str:
    text = text.replace(BOUNDARY, "")
    text = re.sub(r"\s+", " ", text).strip()
    text = re.sub(r"\s+([,?])", r"\1", text)
    text = re.sub(r",(?:\s*,)+", ",", text)
    for tok, surface in tokens.items():
        text = text.replace(tok, surface)
    return text


# --- the public functions ------------------------------------------------------------------------------


def rephrase(command: str, rng: random.Random, phrasings: Phrasings, *,
             names: Iterable[str] = ()) -> tuple[str, list[str]]:
    """(`command` re-said, the names of the transformations applied in order); (`command`, []) when none.

    `names` (optional): arena names the command may contain; they are masked while the transformations work.
    """
    ph, g = phrasings, phrasings._grammar
    if PRIVATE.search(command):
        return command, []  # the characters used for masks and clause marks are taken
    masked, tokens = _mask(command, names)
    applied: list[str] = []
    clauses, joiners = _split(masked, g)
    if _there(clauses, rng, ph.p["there"], g):
        applied.append("there")
    text = _reorder(clauses, rng, ph, g)
    if text is not None:
        applied.append("reorder")
        # the frame's clauses get their verbs below, clause by clause
        text = _verbs_in_frame(text, rng, ph, g, applied)
    else:
        text = _plain(clauses, joiners, rng, ph, g, applied)
    text, dropped = _drop_articles(text, rng, ph.p["article"], g)
    if dropped:
        applied.append("article")
    for name, step in (("wrap", lambda t: _wrap(t, rng, ph, g)), ("filler", lambda t: _filler(t, rng, ph))):
        changed = step(text)
        if changed is not None:
            text = changed
            applied.append(name)
    result = _tidy(text, tokens)
    if result == command:
        return command, []
    return result, applied


def _verbs_in_frame(text: str, rng: random.Random, ph: Phrasings, g: _Grammar, applied: list[str]) -> str:
    parts = text.split(BOUNDARY)
    hit = False
    for i in range(1, len(parts)):
        changed = _verb(parts[i], rng, ph.p["verb"], g)
        if changed is not None:
            parts[i], hit = changed, True
    if hit:
        applied.append("verb")
    return BOUNDARY.join(parts)


def _plain(clauses: list[str], joiners: list[str], rng: random.Random, ph: Phrasings, g: _Grammar,
           applied: list[str]) -> str:
    """The clauses in their own order, the last one perhaps with its place fronted, verbs perhaps replaced."""
    leads = [""] * len(clauses)
    bodies = list(clauses)
    fronted = _front(clauses[-1], g)
    if fronted is not None and rng.random() < ph.p["front"]:
        leads[-1], bodies[-1] = fronted
        if joiners:
            joiners = [*joiners[:-1], FRONT_JOINERS.get(joiners[-1], joiners[-1])]
        applied.append("front")
    hit = False
    for i, body in enumerate(bodies):
        changed = _verb(body, rng, ph.p["verb"], g)
        if changed is not None:
            bodies[i], hit = changed, True
    if hit:
        applied.append("verb")
    out = [BOUNDARY + leads[0] + bodies[0]]
    for joiner, lead, body in zip(joiners, leads[1:], bodies[1:]):
        out.append(joiner + BOUNDARY + lead + body)
    return "".join(out)


def example_names(example: Example) -> list[str]:
    """The arena names of an example's world: rooms, locations, objects and their categories, people's names."""
    w = example.world
    return [*w.rooms, *(loc.name for loc in w.locations), *(o.name for o in w.objects),
            *(o.category for o in w.objects), *(p.name for p in w.people if p.name)]


def phrase_example(example: Example, rng: random.Random, phrasings: Phrasings) -> Example | None:
    """A copy of `example` with its command re-said (id "<base id>#phrased", no ASR hypotheses or noise);
    None when no transformation applied. The plan, goals, world, map, frame, split and task type stay."""
    command, applied = rephrase(example.command, rng, phrasings, names=example_names(example))
    if not applied:
        return None
    return example.model_copy(deep=True, update={
        "id": base_id(example.id) + PHRASED_SUFFIX, "command": command, "hypotheses": None, "noise": None})


__all__ = ("Frame", "PhrasingError", "Phrasings", "VerbGroup", "Wrapper", "default_phrasings_path",
           "example_names", "load_phrasings", "phrase_example", "rephrase")
