commands:
  # split -> which family, in which arena (arenas.seen / arenas.unseen), how many examples (size)
  splits:
    gpsr_train: {family: gpsr, arena: seen, size: "${profile.sizes.gpsr_train}"}
    egpsr_train: {family: egpsr, arena: seen, size: "${profile.sizes.egpsr_train}"}
    gpsr2024_seen: {family: gpsr2024, arena: seen, size: "${profile.sizes.gpsr2024_seen}"}
    gpsr2024_unseen: {family: gpsr2024, arena: unseen, size: "${profile.sizes.gpsr2024_unseen}"}
  # share of objects the robot's semantic map leaves out (the world state keeps them all)
  map_omit_share: 0.1
  out_dir: ${paths.data}/commands

alfred:
  # null: use $ALFRED_ROOT, else download the official json_2.1.0.7z into raw_dir
  root: null
  url: https://ai2-vision-alfred.s3-us-west-2.amazonaws.com/json_2.1.0.7z
  raw_dir: ${paths.data}/raw
  # ALFRED's gen/layouts (FloorPlan*-openable.json, -objects.json); null: $ALFRED_LAYOUTS, else receptacles from trajectories only
  layouts: null
  splits: [train, valid_seen, valid_unseen]
  annotations: first          # first | all
  max_per_split: ${profile.sizes.alfred_max_per_split}
  map_omit_share: 0.0
  out_dir: ${paths.data}/alfred

operator:
  # Commands as people say them (src/voiceplan/operator, docs/data.md "Operator splits"): fresh generated
  # examples re-said with the held-out templates (templates_eval.yaml) make the eval splits; the training
  # splits re-said with the disjoint templates_train.yaml make operator_train (LLM augmentation).
  out_dir: ${paths.data}/operator
  # the eval splits' source examples come from their own seed, so they are not the generated eval splits'
  source_seed: 1
  eval_splits:
    # split -> arena (arenas.seen / arenas.unseen) and how many source examples per family
    operator_gpsr2018:
      arena: seen
      families: {gpsr: "${profile.sizes.operator_gpsr}", egpsr: "${profile.sizes.operator_egpsr}",
                 gpsr2024: "${profile.sizes.operator_gpsr2024_seen}"}
    operator_robocup2024:
      arena: unseen
      families: {gpsr2024: "${profile.sizes.operator_gpsr2024_unseen}"}
  train:
    split: operator_train
    arena: seen
    sources: [gpsr_train, egpsr_train]
  # no eval command (normalised) may equal a command of these splits or of operator_train
  leak_check: [gpsr_train, egpsr_train, alfred_train]
  # renderings tried per example before it is dropped (a leak, or no template says its meaning)
  max_tries: 5
