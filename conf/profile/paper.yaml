# @package _global_
# The sizes of the paper's Table I and its training budget.
profile:
  name: paper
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
    spoken_per_split: 200
    asr_study_per_split: 200
    recognised_per_split: 500
    renamed_copies: 2
    ladder_per_level: 500
    llm_point: null            # commands per LLM point of the evaluate_* matrices (null: all)
    llm_operator: null         # commands per operator split for the LLM (evaluate_llm_operator; null: all)
    llm_eval: null          # every example of every split
train:                      # the paper: up to 50 epochs, early stopping every 50 steps (conf/train/default.yaml)
  max_epochs: 50
  eval_every: 50
asr:
  diverse: true           # as in the paper (Vijayakumar et al. diverse beam search)
