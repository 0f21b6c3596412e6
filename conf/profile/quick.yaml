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
    llm_eval:               # plan_eval sample per split (null or absent: all), sized for the 60-minute make repro:
      gpsr_train: 5         # a dev evaluation of the early model took 8.6 s a command here (it rarely ends its
      egpsr_train: 5        # plan before decoding.max_new_tokens), so these are small samples: read each SR
      gpsr2024_seen: 15     # with its n
      gpsr2024_unseen: 15
      alfred_train: 5
      alfred_valid_seen: 10
      alfred_valid_unseen: 10
train:                      # a wall-clock budget on the 2-core CPU; lr: see the README (the paper's 2e-4 is too slow here)
  budget_minutes: 30
  learning_rate: 1.0e-3
  lr_scheduler: constant_with_warmup
  warmup_steps: 5
  eval_every: 15
  patience: 4
  threads: 1                # measured on the shared 2-core machine: 1 torch thread ~2x faster a step than 2, at 1/4 the CPU
  dev:
    per_split: 12
