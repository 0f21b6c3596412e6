# The fine-tuned LLM planner (the paper's subject): the planner family's factory, called as
# factory(arena, cfg=..., **options) by voiceplan.planners.registry.
factory: voiceplan.planners.llm.factory:llm_planner
adapted: true    # a model with an adaptation (conf/adaptation): a point names it, plans a seeded sample
                 # (eval.llm_sample) and records its model
