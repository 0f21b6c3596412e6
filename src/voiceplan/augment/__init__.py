"""Training-data augmentation that changes the world a command is said in: renamed arenas (`arenas`,
`pools`, `training_file`; docs/data.md, "Renamed arenas").

It sits beside `operator` (layer 5): it reads the generated examples and the arena configs, and draws ASR
hypotheses with `voiceplan.asr.noise`, but never imports the generators, the planners or the simulator
that judges the result (import-linter's judge-apart contract).

The package imports nothing (importing a submodule runs no other code): import from the submodules.
"""
