"""The rule-based baseline planner, in the style of the SocRob@Home pipeline: text -> task frame -> plan.

    normalise (normalise.py)  lower case, punctuation, "an" -> "a", accents, apostrophes
    lexicon   (lexicon.py)    arena + semantic map + vocabulary.yaml phrases, typed, longest match first
    grammar   (grammar.yaml)  the command forms: clause kinds and their slots (grammar.py runs them)
    parser    (parser.py)     a command is a chain of clauses: the task frame
    planner   (planner.py)    each clause kind -> plan steps via voiceplan.plans.steps

It reads our command language (the words of commands/vocabulary.yaml and of the arena), never the
generators' templates or records.
"""
from voiceplan.planners.rule.rule_planner import RulePlanner

__all__ = ["RulePlanner"]
