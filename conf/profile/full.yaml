# @package _global_
# quick's data, prompt and evaluation with the adapter trained to convergence, not to a clock (issue 19):
# retrieval-tuned LoRA + GCD (conf/adaptation/lora_fewshot_gcd.yaml), micro-batches of 8 that share the arena
# prefix (train.share_prefix), early stopping on dev action success over a dev slice of every training split
# (ALFRED and the catastrophic examples included). Why this recipe: docs/training.md (the probes).
# The default profile (conf/config.yaml): `make repro` evaluates the shipped adapter (models/<model>-lora, in git)
# at the sizes of issue 19, and finds the LLM's points up to date (their plan files are in git too).
# Retrain with `dvc repro -f train`, or resume a run directly: `python stages/train.py profile=full`.
defaults:
  - quick
  - override /adaptation: lora_fewshot_gcd
  - _self_
profile:
  name: full
  sizes:                    # samples that can tell: a 95 % interval of about +-6.5 points at n = 200, +-9 at 100
    spoken_per_split: 200   # espeak-ng -> Whisper, both planners
    asr_study_per_split: 50    # stage asr_study: each recogniser variant, both planners
    recognised_per_split: 500   # stage recognise_train: training commands per split, several voices
    renamed_copies: 2         # stage training_data: renamed-arena copies per training command
    ladder_per_level: 500       # stage training_data: copies per WER level 0.2-0.7
    llm_point: 100          # every LLM point of the WER sweep (Fig. 4) and of the ablation (Fig. 5), per split
    llm_operator: null      # every operator command (317 / 324)
    llm_eval:               # the clean points (Fig. 3): all of gpsr2024 and of ALFRED's validation splits
      gpsr_train: 100
      egpsr_train: 100
      gpsr2024_seen: null
      gpsr2024_unseen: null
      alfred_train: 100
      alfred_valid_seen: null
      alfred_valid_unseen: null
eval:
  trained_adaptations: [lora_fewshot_gcd]                  # the default, at every WER level (Fig. 4)
  ablation_adaptations: [lora, lora_gcd, lora_fewshot]     # the same adapter without retrieval / grammar (Fig. 5)
  spoken_adaptations: [lora_fewshot_gcd]
train:
  budget_minutes: null      # no wall clock: max_epochs and early stopping decide
  max_epochs: 3
  batch_size: 8             # one micro-batch of 8 from one prefix group instead of 2 x 4 accumulation
  grad_accum: 1
  learning_rate: 1.0e-3
  lr_scheduler: constant_with_warmup
  warmup_steps: 10
  eval_every: 100           # 800 examples between dev evaluations
  save_every: 25            # and a checkpoint every 25 steps (about 15 minutes): a sitting that ends loses less
  patience: 5
  clean_copies: true        # also each clean command as one hypothesis, as the clean evaluation points look
  dev:
    per_split: 30
  work_dir: checkpoints/${model.name}-lora-full   # never resumes (or clobbers) quick's run
