# @package _global_
# The GPU path (`python -m voiceplan.gpu_run`, `make gpu`): the paper's setting trained and scored in one run
# on one GPU, sized to fit one 10-minute command of a 15-minute device lease (the machine's start counts too). It starts from `quick`, so every LLM point plans the same seeded
# commands as the pipeline's committed points (eval.llm_sample from quick's profile.sizes), and puts back what
# quick changed for the CPU: the paper's prompt and the paper's recipe (conf/train/default.yaml: lr 2e-4,
# linear schedule, no warm-up, batch 2 x 4, r = alpha = 16, evaluation every 50 steps, patience 5).
# The model (model=phi3 on a local copy, else the default model) is chosen by voiceplan.gpu_run.
defaults:
  - quick
  - override /prompt: paper
profile:
  name: gpu
train:
  learning_rate: 2.0e-4
  lr_scheduler: linear
  warmup_steps: 0
  eval_every: 50
  patience: 5
  budget_minutes: 4.5         # training's wall clock, dev evaluations included: the rest of gpu.minutes loads and scores
gpu:
  minutes: 9                  # the whole run's deadline (prepare, train, evaluate): a phase still running is stopped,
                              # one not begun is skipped, and the summary says which
  phi3_env: VOICEPLAN_PHI3    # a local copy of Phi-3-mini-4k-instruct (or --phi3 PATH); else model.source if downloaded
  fallback_model: smollm2     # no Phi-3 weights here: the default model with the same recipe
  # the points scored (stage evaluate, eval.adaptation = the trained default adaptation): clean splits, and the
  # paper's noisy copies at one WER level
  points:
    - {split: gpsr2024_seen, wer: null}
    - {split: gpsr2024_unseen, wer: null}
    - {split: alfred_valid_seen, wer: null}
    - {split: alfred_valid_unseen, wer: null}
    - {split: gpsr2024_seen, wer: 0.3}
    - {split: gpsr2024_unseen, wer: 0.3}
