# Which splits each evaluation runs on.
splits: [gpsr_train, egpsr_train, gpsr2024_seen, gpsr2024_unseen, alfred_train, alfred_valid_seen, alfred_valid_unseen]
# The `evaluate` stage plans one point: planner x adaptation x WER x split. dvc.yaml's `evaluate` matrix and
# Hydra multirun (`python stages/evaluate.py -m eval.wer=0.0,0.1,0.3 adaptation=none,gcd`) sweep these.
planner: rule                    # a voiceplan.planners.base.PLANNERS name: rule | llm
adaptation: ${adaptation.name}   # by name (conf/adaptation/<name>.yaml), so dvc.yaml's matrix can set it
split: gpsr2024_seen
wer: 0.0                         # the noisy eval copy at this level (one of noise.wer_levels); null: the clean split
out_dir: ${paths.reports}/metrics/eval   # <planner>-<adaptation>/<split>-wer_<level>.json
plans_dir: ${paths.data}/plans            # the plan files, same layout (.jsonl)
