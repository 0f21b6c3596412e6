"""Plans: the executor's action vocabulary, its schema, parsing/validation, and the plan conventions
(`steps`) that the generators and the planners share.

The package imports nothing (importing a submodule runs no other code): import from the submodules.
"""
