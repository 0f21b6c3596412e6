# voiceplan's Hydra root config. DVC composes it into params.yaml (`dvc exp run`, or `make params`);
# stages read params.yaml when DVC runs them and this folder when you run them directly.
defaults:
  - env@arenas.seen: gpsr2018        # training arena
  - env@arenas.unseen: robocup2024   # generalisation arena
  - data: default
  - noise: default
  - model: smollm2
  - adaptation: lora_gcd
  - prompt: paper                    # the paper's Fig. 2 prompt | compact (a shorter map)
  - decoding: default                # how the LLM planner decodes (batching, prefix cache, grammar bounds)
  - train: default
  - eval: default
  - _self_
  # last, so a profile may also set other groups' knobs: smoke (tests) | quick (CPU default, `make repro`)
  # | paper (Table I sizes, full budget)
  - profile: quick

seed: 0

paths:
  data: data
  reports: reports

tracking:
  # null: a sqlite store at the repository root (absolute, so queued DVC experiments log there too)
  uri: null
  experiment_prefix: voiceplan
