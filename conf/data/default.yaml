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
