"""Experiment tracking: every stage run is an MLflow run; evaluation points are nested runs of one experiment.

The package imports nothing (importing a submodule runs no other code): import from the submodules.
"""
