# Which splits each evaluation runs on.
splits: [gpsr_train, egpsr_train, gpsr2024_seen, gpsr2024_unseen, alfred_train, alfred_valid_seen, alfred_valid_unseen]
# stage plan_eval: the trained default model (model + adaptation) on every split's clean commands
llm:
  sample: ${profile.sizes.llm_eval}   # split -> sample size (seeded); a split not named, or null: all
  plans_dir: ${paths.data}/plans
