"""Dataset records shared by every source (generated commands, ALFRED) and every consumer.

The package imports nothing (importing a submodule runs no other code): import from the submodules.
"""
