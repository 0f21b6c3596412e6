# @package _global_
# A handful of everything: the same code paths as `quick`, in seconds (used by `make test`).
defaults:
  - override /asr: tiny   # the small recogniser, plain beam search: seconds, not minutes

profile:
  name: smoke
  sizes:
    gpsr_train: 20
    egpsr_train: 20
    gpsr2024_seen: 15
    gpsr2024_unseen: 15
    alfred_max_per_split: 12     # null: every trajectory
    catastrophic_train: 6
    spoken_per_split: 2
