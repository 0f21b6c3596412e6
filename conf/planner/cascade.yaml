# What a robot runs: the rule parser answers when it parses, the LLM when the rule parser refuses (issue 36).
# The two fail in opposite ways: the parser is precise but refuses what it cannot parse; the LLM answers nearly
# everything. The planner family's factory, called as factory(arena, cfg=..., **options) by
# voiceplan.planners.registry; `llm` stays the LLM alone, the paper's subject.
factory: voiceplan.planners.cascade:cascade_planner
adapted: true      # its LLM part plans with a model and an adaptation (conf/adaptation), as `llm` does
uses: [rule, llm]  # built by name through the registry, in this order: the first answers, the second gets
                   # only what the first refused; its points run both families' code (tests/test_dvc_deps.py)
