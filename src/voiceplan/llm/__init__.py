"""The LLM planner's parts: models (loading, number format), prompt (the paper's Fig. 2), grammar (per-arena
constrained decoding) and decoding (batched greedy generation with a shared prompt prefix).

The package imports nothing (importing a submodule runs no other code): import from the submodules.
"""
