# Which split plays which role, defined once: eval.splits, noise.eval_splits, noise.train_splits and
# noise.spoken.splits interpolate these lists (a split's file: voiceplan.datasets.splits).
all: [gpsr_train, egpsr_train, gpsr2024_seen, gpsr2024_unseen, alfred_train, alfred_valid_seen, alfred_valid_unseen]  # Table I's order
train: [gpsr_train, egpsr_train, alfred_train]   # what a planner learns from (noisy copy: inject_noise)
test: [gpsr2024_seen, gpsr2024_unseen]           # held-out commands: the WER sweep and the spoken sample
operator: [operator_gpsr2018, operator_robocup2024]  # held-out commands as people say them (data.operator)
augment: [operator_train]                        # paraphrases of training commands (data.operator.train): training only
