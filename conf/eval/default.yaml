# Which splits each evaluation runs on.
splits: [gpsr_train, egpsr_train, gpsr2024_seen, gpsr2024_unseen, alfred_train, alfred_valid_seen, alfred_valid_unseen]
