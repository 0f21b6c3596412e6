"""When a training example's target is "please repeat" (the empty plan): the one rule, for every noise source.

Why (issue 37): the planner should ask again when what it heard cannot give the plan, and plan when it can.
The noise simulator's catastrophic copies teach the first half only for garbled speech; at WER 0.2-0.7 and on
real recogniser output the plan is sometimes recoverable and sometimes not. Which, is decided here, from the
example alone:

  **The rule.** A *needed phrase* is a value of a plan action's `source`, `destination`, `object` or `person`
  field (a place, an object or category, a person's name) that the command says (whole words, after the
  recogniser's normalisation: lower case, no punctuation; phrases found longest first without overlap,
  voiceplan.asr.arena_words.PhraseMatcher). A needed phrase is *lost* when none of the hypotheses contains it.
  An example with hypotheses and at least one lost phrase gets the empty plan and no goals ("please repeat");
  its plan and goals move to `noise["clean_plan"]` / `noise["clean_goals"]` (as a catastrophic copy keeps
  them) and `noise["lost"]` lists the lost phrases. Every other example keeps its plan.

A phrase the plan needs but the command never said ("bring me a drink" planned to the nearest drinks place) is
not needed from the ear: the map supplies it. "Recoverable" means present as whole words: a hypothesis with
"sight table" for "side table" has lost the place, since the planner cannot know which table was meant.
"""
from __future__ import annotations

from voiceplan.asr.arena_words import PhraseMatcher
from voiceplan.datasets.example import Example
from voiceplan.plans.schema import Plan
from voiceplan.world.goals import GOALS

PLAN_FIELDS = ("source", "destination", "object", "person")


def plan_phrases(plan: Plan) -> list[str]:
    """The values of the plan's name fields (PLAN_FIELDS), each once, in plan order."""
    seen: dict[str, None] = {}
    for action in plan.actions:
        for name in PLAN_FIELDS:
            value = getattr(action, name, None)
            if value:
                seen.setdefault(str(value).replace("_", " "), None)
    return list(seen)


def needed_phrases(example: Example) -> list[str]:
    """The plan's phrases that the command says (normalised), in the order the command says them."""
    matcher = PhraseMatcher(plan_phrases(example.plan))
    return list(matcher.find(example.command))


def lost_phrases(example: Example) -> list[str]:
    """The needed phrases that no hypothesis contains (none when the example has no hypotheses)."""
    if not example.hypotheses:
        return []
    needed = needed_phrases(example)
    heard = [PhraseMatcher(needed).find(h) for h in example.hypotheses]
    return [p for p in needed if not any(p in found for found in heard)]


def apply_repeat_rule(example: Example) -> Example:
    """`example` with the empty plan when a needed phrase is lost (the rule above), else `example` itself."""
    lost = lost_phrases(example)
    if not lost or not example.plan.actions:
        return example
    noise = dict(example.noise or {})
    noise.update(repeat=True, lost=lost, clean_plan=example.plan.to_dict(),
                 clean_goals=GOALS.dump_python(example.goals, mode="json"))
    return example.model_copy(update={"plan": Plan(), "goals": [], "noise": noise}, deep=True)


def is_repeat(example: Example) -> bool:
    """Whether the rule turned `example` into a "please repeat" target."""
    return bool((example.noise or {}).get("repeat"))

