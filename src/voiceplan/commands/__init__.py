"""Our own RoboCup@Home command generators (GPSR, EGPSR, the 2024 task types) with ground truth.

Which module holds what, the template syntax and the scene builder: README.md in this folder.

The package imports nothing (importing a submodule runs no other code): import from the submodules.
"""
