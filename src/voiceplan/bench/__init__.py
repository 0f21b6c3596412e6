"""The benchmarks of `make bench`, one module each (simulator, noise, asr, planner, grammar, train, robot), and
their command line (`run`, `python -m voiceplan.bench`). Benchmark-only code lives here, never in the
modules it measures. The package imports nothing: import from the submodules."""
