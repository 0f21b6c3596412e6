# The robot's path: one command at a time, as `voiceplan plan "<command>" --planner llm` and a robot's loop plan
# (README: "LLM planner (inference)"). Only speed settings change, on top of default.yaml: with exact arithmetic
# they give the same plan; in bf16 a pass of several tokens rounds a little differently from several passes of one.
defaults:
  - default
  - _self_
fast_forward: true      # the tokens the grammar forces go in the same pass as the token chosen
draft_tokens: 6         # and up to 6 tokens guessed by prompt lookup, kept while the model agrees (probe: README)
draft_plan: rule        # and a whole plan guessed by the rule parser (voiceplan.planners.rule), checked in the
                        # prompt's own pass: one pass for a plan the model agrees with (README: measured gain)
