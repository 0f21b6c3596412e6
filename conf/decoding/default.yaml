# How the LLM planner decodes (voiceplan.planners.llm), for the evaluate* points, the training callback and the CLI alike.
dtype: auto             # auto: bf16 where the hardware has fast bf16 (checked at run time), else fp32
threads: null           # torch threads (null: torch's default). On a CPU shared with other jobs use 1: measured
                        # here under load, one decode step took 0.095 s with 1 thread and 0.65 s with 2
batch_size: 16          # prompts per forward pass, sorted by length so padding stays small
max_new_tokens: 192     # the longest ground-truth plan is 137 SmolLM2 tokens
prefix_cache: true      # the prompt's shared start (system text) is read once; its KV cache is reused
fast_forward: false     # batch 1: feed the tokens the grammar forces in one pass (README: measured gain)
draft_tokens: 0         # batch 1: tokens guessed by prompt lookup, checked in the same pass (0: off; README)
draft_plan: null        # batch 1 with drafts: a planner whose plan is also checked as a guess (robot.yaml: rule)
draft_plan_tokens: 96   # the most tokens of that guess checked in one pass (a plan: 40-140 SmolLM2 tokens)
grammar:                # bounds of the per-arena plan grammar (voiceplan.llm.grammar)
  text_max_chars: 80    # `text` (ground truth: at most 33)
  info_max_chars: 40    # `object_info`, `person_info` (ground truth: at most 23)
  max_actions: 24       # ground truth: at most 15
