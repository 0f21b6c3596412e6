# What the evaluation stages score (voiceplan.evaluation): the clean splits listed here, the WER sweep of
# noise.eval_splits, the spoken sample of noise.spoken.splits.
splits: ${splits.all}
baseline:                        # the evaluate_baseline stage
  planner: rule                  # a name in voiceplan.planners.PLANNERS
  title: Rule-based baseline     # heads reports/tables/baseline.md and the WER figure
# The held-out operator splits (data.operator): check_ground_truth checks them with the splits above;
# evaluate_operator runs each planner named here on them (the LLM: the trained default, model + adaptation).
operator_splits: ${splits.operator}
operator_planners: [rule, llm]
operator_llm_sample: ${profile.sizes.llm_operator}   # operator commands the LLM plans per split (seeded); null: all
# The `evaluate` stage plans one point: planner x adaptation x WER x split. dvc.yaml's `evaluate` matrix and
# Hydra multirun (`python stages/evaluate.py -m eval.wer=0.0,0.1,0.3 adaptation=none,gcd`) sweep these.
planner: rule                    # a voiceplan.planners.base.PLANNERS name: rule | llm
untrained_adaptations: [none, gcd, fewshot, fewshot_gcd]   # dvc.yaml's evaluate_untrained matrix (WER 0)
trained_adaptations: [lora, lora_gcd]                      # evaluate_trained: the adapter, every WER level
spoken_adaptations: [lora_gcd]                             # evaluate_spoken: the spoken sample (Fig. 4's star)
adaptation: ${adaptation.name}   # by name (conf/adaptation/<name>.yaml), so dvc.yaml's matrix can set it
split: gpsr2024_seen
wer: 0.0                         # the noisy eval copy at this level (one of noise.wer_levels); null: the clean split
spoken: false                    # true: the spoken sample of eval.split (stage spoken) instead; eval.wer is ignored
llm_point_sample: ${profile.sizes.llm_point}   # commands an LLM point plans (seeded, plan_eval's draw); null: all
out_dir: ${paths.reports}/metrics/eval   # <planner>-<adaptation>/<split>-wer_<level>.json
plans_dir: ${paths.data}/plans            # the plan files, same layout (.jsonl)
# stage plan_eval: the trained default model (model + adaptation) on every split's clean commands
llm:
  sample: ${profile.sizes.llm_eval}   # split -> sample size (seeded); a split not named, or null: all
  plans_dir: ${paths.data}/llm_plans   # <split>.jsonl (apart from the evaluate points' data/plans/)
