"""What the generators need to know about objects: which ones a reference means, what a superlative
compares, which colours can describe them, and how gpsr2024 commands refer to one.

Matching follows `voiceplan.language.refers_to_object` (shared with the rule planner); a placed object
also answers to its instance id (goals name the exact instance).
"""
from __future__ import annotations

from dataclasses import dataclass

from voiceplan.arenas.model import Arena, ArenaObject
from voiceplan.language.refs import refers_to_object
from voiceplan.language.vocabulary import vocabulary
from voiceplan.world.state import WorldObject


def spec_matches(arena: Arena, spec: ArenaObject | WorldObject, ref: str) -> bool:
    """Whether an object of this kind matches `ref` (`voiceplan.language.refers_to_object`)."""
    return refers_to_object(ref, spec.name, arena.category(spec.category))


def object_matches(arena: Arena, obj: WorldObject, ref: str) -> bool:
    """Whether a placed object matches `ref`: its id, or anything its kind matches (`spec_matches`)."""
    return ref == obj.id or spec_matches(arena, obj, ref)


def metric(obj: WorldObject | ArenaObject, superlative: str) -> float:
    """The value a superlative maximises (vocabulary `superlatives`: `-size_cm` means smallest)."""
    field = vocabulary()["superlatives"][superlative]
    sign = -1.0 if field.startswith("-") else 1.0
    return sign * float(getattr(obj, field.lstrip("-")))


def object_colors(arena: Arena) -> list[str]:
    """Colours an object can be described by; not ones that are also object names ("the orange orange")."""
    names = {o.name for o in arena.objects}
    names |= {c.name for c in arena.categories} | {c.singular for c in arena.categories}
    return [c for c in vocabulary()["colors"] if c not in names]


@dataclass(frozen=True)
class ObjRef:
    """How a command refers to an object: by name ("the cola") or by category ("a drink")."""

    ref: str        # the plan's `object` field and the goals' object reference
    phrase: str     # the words in the command
    name: str | None = None      # the object name, when referred to by name
    category: str | None = None  # the category (plural), when referred to by category


__all__ = ["ObjRef", "metric", "object_colors", "object_matches", "spec_matches"]
