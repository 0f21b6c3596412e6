"""ALFRED -> voiceplan examples: locating the data, and converting trajectories into plans, goals and worlds.

The package imports nothing (importing a submodule runs no other code): import from the submodules.
"""
