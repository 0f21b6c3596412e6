"""Plan simulator: execute plans in a world state with a coloured Petri net and score them.

    execute(plan, world) -> Execution            run a plan; where and why it stopped; final state
    score(plan_like, example) -> Score           one example's action success, EC, SR, GC, empty, invalid
    aggregate(scores, examples) -> dict          overall / by_split / by_task_type / by_source means
    simulate_files(plans_jsonl, examples_jsonl)  the `voiceplan simulate` command as a function

Action semantics follow docs/actions.md; the net is in `voiceplan.sim.net`.

The package imports nothing (importing a submodule runs no other code): import from the submodules.
"""
