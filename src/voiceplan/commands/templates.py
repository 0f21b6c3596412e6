"""The template syntax of every command family, and how a template becomes a command.

A template is a plain string with fields in braces:

    {v_X}    a random synonym of verb group X of vocabulary.yaml (`{v_take}` -> take / get / grasp ...)
    {w_X}    a random word of the vocabulary list X (`{w_bring_me}`, `{w_question_nouns}`)
    {then}   a random joiner ("then", "and then", ...)
    {name}   any other field is a slot word the task sets ("{object}", "{who}", "{in_where}")

Each vocabulary field is drawn once, left to right, so the same template and words give the same
command for the same random state. The prefixes keep slot words and vocabulary apart: a task cannot
hide a verb group by setting a word of the same name.
"""
from __future__ import annotations

import random
import string
from collections.abc import Iterable, Mapping, Sequence

from voiceplan.language.vocabulary import vocabulary

_FORMATTER = string.Formatter()
Templates = Mapping[str, Sequence[str]]


def template_fields(template: str) -> list[str]:
    """The field names of `template`, left to right (repeats kept)."""
    return [name for _, name, _, _ in _FORMATTER.parse(template) if name is not None]


def is_vocabulary_field(name: str) -> bool:
    """Whether a field is filled from the vocabulary (`v_`, `w_`, `then`) rather than by the task."""
    return name == "then" or name.startswith(("v_", "w_"))


def missing_words(template: str, words: Iterable[str]) -> list[str]:
    """The slot fields of `template` that `words` does not give."""
    given = set(words)
    return [f for f in template_fields(template) if not is_vocabulary_field(f) and f not in given]


def render(rng: random.Random, template: str, **words: str) -> str:
    """The command for `template`: slot fields from `words`, each vocabulary field a random choice
    (left to right), white space collapsed. KeyError names a slot field that has no word."""
    vocab = vocabulary()
    values: dict[str, str] = {}
    for name in template_fields(template):
        if name in values:
            continue
        if name in words:
            values[name] = words[name]
        elif name.startswith("v_"):
            values[name] = rng.choice(vocab["verbs"][name[2:]])
        elif name.startswith("w_"):
            values[name] = rng.choice(vocab[name[2:]])
        elif name == "then":
            values[name] = rng.choice(vocab["joiners"])
        else:
            raise KeyError(f"template slot {name!r} not given: {template!r}")
    return " ".join(template.format(**values).split())


def count_templates(table: Mapping[str, Mapping[str, Sequence[str]]]) -> int:
    """How many templates a family's table (task kind -> variant -> templates) holds."""
    return sum(len(ts) for variants in table.values() for ts in variants.values())


__all__ = ["Templates", "count_templates", "is_vocabulary_field", "missing_words", "render", "template_fields"]
