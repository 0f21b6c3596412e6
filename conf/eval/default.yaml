# What the evaluation stages score (voiceplan.evaluation): the clean splits listed here, the WER sweep of
# noise.eval_splits, the spoken sample of noise.spoken.splits.
splits: ${splits.all}
baseline:                        # the evaluate_baseline stage
  planner: rule                  # a name in voiceplan.planners.PLANNERS
  title: Rule-based baseline     # heads reports/tables/baseline.md and the WER figure
# The held-out operator splits (data.operator): check_ground_truth checks them with the splits above;
# evaluate_operator runs each planner named here on them (add `llm` once that planner exists).
operator_splits: ${splits.operator}
operator_planners: [rule]
