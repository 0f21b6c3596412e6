"""The rule-based baseline planner, in the style of the SocRob@Home pipeline: text -> task frame -> plan.

    normalise     (normalise.py)      lower case, punctuation, "an" -> "a", accents, apostrophes
    lexicon       (lexicon.py)        arena + semantic map + vocabulary.yaml phrases, typed, longest match first
    grammar       (grammar.yaml)      the command forms: clause kinds and their slots (grammar.py runs them)
    parser        (parser.py)         a command is a chain of clauses: the task frame
    frame_to_plan (frame_to_plan.py)  each clause kind -> plan steps via voiceplan.plans.steps
    planner       (planner.py)        RulePlanner: the first reading of the likeliest hypothesis that has a plan

It reads our command language (`voiceplan.language`: the words of vocabulary.yaml and the reference
rules) and the arena, never the generators (`voiceplan.commands`) nor the simulator. The package imports
nothing: `from voiceplan.planners.rule.planner import RulePlanner`.
"""
