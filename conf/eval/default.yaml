# The evaluation points (stage `evaluate`, voiceplan.pipeline.evaluate: the one code that plans and scores).
# dvc.yaml's matrices name which points run: the clean splits listed here, the operator splits, each of
# noise.eval_splits at every noise.wer_levels, the spoken sample of noise.spoken.splits.
splits: ${splits.all}
# The held-out operator splits (data.operator): check_ground_truth checks them with the splits above;
# the evaluate_rule_operator (rule parser) and evaluate_llm_operator (trained LLM) matrices score them.
operator_splits: ${splits.operator}
family_task_types: ${splits.operator}   # splits whose task types are reported as family/task (they mix families)
# One point: planner x adaptation x split x WER. The matrices and Hydra multirun
# (`python stages/evaluate.py -m eval.wer=0.0,0.1,0.3 eval.adaptation=none,gcd`) sweep these.
planner: rule                    # rule (the rule-based parser) | llm (the LLM planner, with `eval.adaptation`)
untrained_adaptations: [none, gcd, fewshot, fewshot_gcd]   # dvc.yaml's evaluate_llm_untrained matrix (WER 0)
trained_adaptations: [lora, lora_gcd]                      # evaluate_llm_wer: the adapter, every WER level
ablation_adaptations: [lora_fewshot, lora_fewshot_gcd]     # evaluate_llm_ablation: the adapter's other Fig. 5 rows (WER 0)
spoken_adaptations: [lora_gcd]                             # evaluate_llm_spoken: the spoken sample (Fig. 4's star)
adaptation: ${adaptation.name}   # by name (conf/adaptation/<name>.yaml), so dvc.yaml's matrix can set it
split: gpsr2024_seen
wer: 0.0                         # the noisy eval copy at this level (one of noise.wer_levels); null: the clean split
spoken: false                    # true: the spoken sample of eval.split (stage spoken) instead; eval.wer is ignored
# Commands an LLM point plans: a seeded draw per split (datasets.splits.sample_examples), the same commands at
# every point of a split; null: all. The rule parser plans every command; the spoken sample is a sample already.
llm_sample:
  wer: ${profile.sizes.llm_point}           # each noisy copy (evaluate_llm_untrained, evaluate_llm_wer)
  clean: ${profile.sizes.llm_eval}          # split -> size on the clean splits (a split not named: all)
  operator: ${profile.sizes.llm_operator}   # each operator split
out_dir: ${paths.reports}/metrics/eval   # <planner>-<adaptation>/<split>-{clean,wer_<level>,spoken}.json
plans_dir: ${paths.data}/plans            # the plan files, same layout (.jsonl)
