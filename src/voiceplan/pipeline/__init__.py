"""The stage bodies: one module per DVC stage (`run(cfg)`), called by `stages/<stage>.py`.

Only stage bodies live here; the plumbing they run on is `voiceplan.runner` (stage runner, params
composition), and split paths and loading are `voiceplan.datasets.splits`. Nothing imports this package
but the stage scripts and the benchmarks (the layers contract in pyproject.toml says so).
"""
