# voiceplan's Hydra root config. DVC composes it into params.yaml (`dvc exp run`, or `make params`);
# stages read params.yaml when DVC runs them and this folder when you run them directly.
defaults:
  - env@arenas.seen: gpsr2018        # training arena
  - env@arenas.unseen: robocup2024   # generalisation arena
  - splits: default
  - data: default
  - noise: default
  - asr: base                         # the recogniser: base | tiny
  - asr_study: default               # recogniser variants compared on the spoken sample
  - recognised: default              # training commands through the real recogniser (stage recognise_train)
  - training_data: default           # the generalisation training file (stage training_data)
  - model: smollm2
  - adaptation: lora_gcd
  - prompt: paper                    # the paper's Fig. 2 prompt | compact (a shorter map)
  - decoding: default                # how the LLM planner decodes (batching, prefix cache, grammar bounds)
  - train: default
  - eval: default
  - report: default
  - limits: default                 # bounds on one input's work in the CLI tools
  - _self_
  # last, so a profile may also set other groups' knobs: smoke (tests) | full (the default, `make repro`:
  # the shipped adapter's recipe, evaluated at issue 19's sizes) | quick (a 30-minute demonstration of the
  # recipe) | cpu_full | paper (Table I sizes, full budget) | gpu
  - profile: full
  # Hydra's launcher runs the points of a multirun (-m): basic (one after another, here) by default;
  # hydra/launcher=joblib (parallel on this machine), submitit_local, submitit_slurm or slurm_example (a cluster)
  - override hydra/launcher: basic

seed: 0

paths:
  data: data
  reports: reports

tracking:
  # null: a sqlite store at the repository root (absolute, so queued DVC experiments log there too)
  uri: null
  experiment_prefix: voiceplan
