# @package _global_
# quick's data, prompt, recipe and evaluation with a training budget long enough to learn more of the task
# (issue 8): `quick` stops after 26 minutes, still climbing; this trains for 120. The rest of the pipeline
# took about 20 minutes with AMX bf16 (quick, 2026-12-15) and, from this profile's stage times measured on an
# fp32-only 2-core EPYC (2026-12-18), an estimated hour there, so the whole run stays near or under 3 hours.
# Run it as an experiment, `dvc exp run -S profile=cpu_full`; the README gives what a run reached.
defaults:
  - quick
  - _self_
profile:
  name: cpu_full
  sizes:
    llm_eval:               # evaluate_llm_clean: larger samples of the splits the quality targets name
      gpsr2024_seen: 40
      gpsr2024_unseen: 40
      alfred_valid_seen: 40
      alfred_valid_unseen: 40
train:
  budget_minutes: 120
  eval_every: 50
  clean_copies: true        # also each clean command as one hypothesis, as the clean evaluation points (evaluate_llm_clean) look
  work_dir: checkpoints/${model.name}-lora-cpu_full   # never resumes (or clobbers) quick's run
