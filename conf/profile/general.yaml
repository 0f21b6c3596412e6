# @package _global_
# The generalisation recipe of issue 37 (docs/training.md, "Probes for a cheaper retrain"): profile full's
# model, prompt, evaluation and sizes, trained on stage training_data's file (renamed arenas, people's
# phrasings, a WER ladder and recognised speech under the "please repeat" rule), early-stopped on a dev slice
# of those kinds of records (every copy of 8 commands a training split; never an evaluation split).
# `python stages/train.py profile=general` trains (and resumes) it in its own work dir.
defaults:
  - full
  - _self_
profile:
  name: general
train:
  data: ${training_data.out}
  dev:
    per_split: 8
  work_dir: checkpoints/${model.name}-lora-general
