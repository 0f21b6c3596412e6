# @package _global_
# The CPU default behind `make repro`: full-size command generation and ALFRED conversion (cheap),
# and small budgets for the expensive LLM stages.
profile:
  name: quick
  sizes:
    gpsr_train: 962
    egpsr_train: 821
    gpsr2024_seen: 200
    gpsr2024_unseen: 200
    alfred_max_per_split: null
    catastrophic_train: 689
    # operator splits (data.operator): source examples per family; the stage keeps those it can re-say
    operator_gpsr: 90
    operator_egpsr: 119
    operator_gpsr2024_seen: 108
    operator_gpsr2024_unseen: 324
    spoken_per_split: 10
