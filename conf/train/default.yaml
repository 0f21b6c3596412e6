# LoRA fine-tuning (stage `train`, voiceplan.training). The paper's recipe: r = alpha = 16 on all linear
# projections, AdamW (8-bit on CUDA for the 4-bit model), lr 2e-4, batch 2 x 4 accumulation, early stopping on
# the dev action success rate every 50 steps, up to 50 epochs. Profiles override the budget (conf/profile).
lora_r: 16
lora_alpha: 16
lora_dropout: 0.0              # 0.05 costs 25-30 % of a step on this CPU
target_modules: all-linear
lora_layers: null              # LoRA on the top N decoder layers only (null: all); the backward pass stops below them
init_adapter: null             # warm start from this adapter (e.g. models/smollm2-135m-lora); null: from zero
learning_rate: 2.0e-4
lr_scheduler: linear           # transformers' lr_scheduler_type (constant_with_warmup for wall-clock budgets)
warmup_steps: 0
weight_decay: 0.0
batch_size: 2
grad_accum: 4
optim: auto                    # auto: adamw_8bit for a 4-bit model on CUDA (the paper), else adamw_torch
max_length: 1536               # longer prompt + plan: the example is dropped (counted), never truncated
gradient_checkpointing: auto   # auto: on with CUDA, off on CPU (it does not pay there)
dtype: auto                    # training autocast dtype (voiceplan.llm.models.pick_dtype): bf16 where supported, else fp32
threads: null                  # torch threads; null: torch's default
# early stopping (voiceplan.training.callback)
eval_every: 50                 # optimizer steps between dev evaluations (each one also a checkpoint)
save_every: null               # steps between checkpoints besides those (null: only at evaluations); where or how
                               # often a run can stop, not what it learns: not in the run's stamp
patience: 5                    # evaluations without gain before stopping
min_delta: 0.0
max_epochs: 50
max_steps: null                # null: max_epochs decides
budget_minutes: null           # wall-clock budget for training (evaluations included); null: none
# data (voiceplan.training.data): the noisy training set of stage inject_noise
data: ${noise.out_dir}/train.jsonl
clean_copies: false            # true: also each clean command as a single hypothesis (what clean eval splits look like)
limit: null                    # a seeded sample of this many training examples; null: all
exclude_splits: []             # splits of the training file left out, e.g. [operator_train]: the model without
                               # the operator paraphrases (issue 10's before/after comparison, same budget)
dev:
  per_split: 20                # dev commands held out of each training split (all their copies leave training)
  seed: ${seed}
# where things go: checkpoints outside the DVC outputs (DVC deletes outs before it runs a stage), so a
# killed run resumes; the kept adapter is the stage's output
work_dir: checkpoints/${model.name}-lora
out_dir: models/${model.name}-lora
save_total_limit: 2
resume_root: resume            # committed packs of unfinished runs: <resume_root>/<work_dir's name> (training/resume_pack.py)
fewshot: ${adaptation.fewshot}  # retrieved examples in each training prompt (the lora_fewshot* adaptations); null: none
share_prefix: true             # micro-batches from one prompt-prefix group (one arena map), the prefix run once
