# @package _global_
# A handful of everything: the same code paths as `quick`, in seconds (used by `make test`).
defaults:
  - override /asr: tiny   # the small recogniser, plain beam search: seconds, not minutes
  - override /model: tiny_random   # the LLM stages run a tiny random Llama: code path, not quality
profile:
  name: smoke
  sizes:
    gpsr_train: 20
    egpsr_train: 20
    gpsr2024_seen: 15
    gpsr2024_unseen: 15
    alfred_max_per_split: 12     # null: every trajectory
    catastrophic_train: 6
    # operator splits (data.operator): source examples per family; the stage keeps those it can re-say
    operator_gpsr: 9
    operator_egpsr: 17
    operator_gpsr2024_seen: 18
    operator_gpsr2024_unseen: 18
    spoken_per_split: 2
    asr_study_per_split: 2
    recognised_per_split: 2
    renamed_copies: 1
    ladder_per_level: 4
    llm_point: 2            # commands per LLM point of the evaluate_* matrices (null: all)
    llm_operator: 3         # commands per operator split for the LLM (evaluate_llm_operator; null: all)
    llm_eval:               # the LLM's clean points (evaluate_llm_clean): sample per split (null or absent: all)
      gpsr_train: 2
      egpsr_train: 2
      gpsr2024_seen: 3
      gpsr2024_unseen: 3
      alfred_train: 2
      alfred_valid_seen: 2
      alfred_valid_unseen: 2
train:                      # a few steps on tiny_random: code path, not quality
  max_steps: 4
  eval_every: 4             # one dev evaluation (the callback's decisions are unit-tested in tests/training)
  patience: 2
  grad_accum: 1
  limit: 24
  dev:
    per_split: 1
decoding:
  max_new_tokens: 48        # an untrained model never ends its plan: bound the smoke run's decoding
# Each matrix with one split per arena, not every split: every point is a process of its own (about 15 s of
# imports, Hydra and MLflow on 2 cores whatever its size), and the smoke repro was the suite's critical path.
noise:
  wer_levels: [0.0, 0.3]    # two levels: the matrices' wiring, in a fraction of the points
  eval_splits: [gpsr2024_unseen]
  spoken:
    splits: [gpsr2024_unseen]
eval:
  splits: [gpsr_train, gpsr2024_unseen, alfred_valid_unseen]   # the three arenas: GPSR 2018, RoboCup 2024, ALFRED
  operator_splits: [operator_robocup2024]
  untrained_adaptations: [none, fewshot_gcd]   # one point without and one with GCD (+ retrieval)
  trained_adaptations: [lora_gcd]
  ablation_adaptations: [lora_fewshot_gcd]
