"""Arenas: the competition environments (rooms, locations, objects, people) and semantic maps of them.

The package imports nothing (importing a submodule runs no other code): import from the submodules.
"""
