# @package _global_
# quick's data, prompt and evaluation with the adapter trained to convergence, not to a clock (issue 19):
# retrieval-tuned LoRA + GCD (conf/adaptation/lora_fewshot_gcd.yaml), micro-batches of 8 that share the arena
# prefix (train.share_prefix), early stopping on dev action success over a dev slice of every training split
# (ALFRED and the catastrophic examples included). Why this recipe: docs/training.md (the probes).
# Run it as `dvc exp run -S profile=full`, or resume it directly: `python stages/train.py profile=full`.
defaults:
  - quick
  - override /adaptation: lora_fewshot_gcd
  - _self_
profile:
  name: full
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
