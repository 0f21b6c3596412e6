# @package _global_
# A 30-minute demonstration (`dvc exp run -S profile=quick`): full-size command generation and ALFRED conversion
# (cheap), a wall-clock training budget and small samples for the expensive LLM stages. Not the default: that is
# profile full (conf/config.yaml), which evaluates the shipped adapter.
defaults:
  - override /prompt: compact   # 618 prompt tokens an example against the JSON map's 757 (SmolLM2): 17 % fewer a step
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
    asr_study_per_split: 5
    recognised_per_split: 10
    renamed_copies: 1
    ladder_per_level: 20
    llm_point: 8            # commands per LLM point of the evaluate_* matrices (null: all)
    llm_operator: 24         # commands per operator split for the LLM (evaluate_llm_operator; null: all)
    llm_eval:               # the LLM's clean points (evaluate_llm_clean): sample per split (null or absent: all), sized for the 60-minute make repro:
      gpsr_train: 5         # a dev evaluation of the early model took 8.6 s a command here (it rarely ends its
      egpsr_train: 5        # plan before decoding.max_new_tokens), so these are small samples: read each SR
      gpsr2024_seen: 15     # with its n
      gpsr2024_unseen: 15
      alfred_train: 5
      alfred_valid_seen: 10
      alfred_valid_unseen: 10
train:                      # a wall-clock budget on the 2-core CPU; lr: see the README (the paper's 2e-4 is too slow here)
  budget_minutes: 26
  learning_rate: 1.0e-3
  lr_scheduler: constant_with_warmup
  warmup_steps: 5
  eval_every: 25
  patience: 4
  threads: null             # torch default (all cores): 12.8 s a step with 2 threads, 21 s with 1, on an idle 2-core machine
  dev:
    per_split: 8
