# Which splits each evaluation runs on.
splits: [gpsr_train, egpsr_train, gpsr2024_seen, gpsr2024_unseen, alfred_train, alfred_valid_seen, alfred_valid_unseen]
# The held-out operator splits (data.operator): check_ground_truth checks them with the splits above;
# evaluate_operator runs each planner named here on them (add `llm` once that planner exists).
operator_splits: [operator_gpsr2018, operator_robocup2024]
operator_planners: [rule]
