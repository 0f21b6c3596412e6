"""The command language that the generators speak and the rule planner reads.

It sits below both (neither `voiceplan.commands` nor `voiceplan.planners`), so a planner loads the
words and the reference rules without loading the generators:

    vocabulary (vocabulary.yaml)  verb synonyms, person descriptors, fixed phrases of dialogue
    refs       (refs.py)          what a reference means: does "drink" denote this cola, does
                                  "waving" describe this person (docs/actions.md, "Resolving references")

The simulator judges plans against these rules, so it keeps its own implementation (`voiceplan.sim.refs`);
tests/test_reference_matching.py checks that the two agree on a shared table of cases.

The package imports nothing (importing a submodule runs no other code): import from the submodules.
"""
