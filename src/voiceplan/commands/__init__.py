"""Our own RoboCup@Home command generators (GPSR, EGPSR, the 2024 task types) with ground truth.

Which module holds what, the template syntax and the scene builder: README.md in this folder.
"""
from voiceplan.commands.builder import NotExecutable, WorldBuilder
from voiceplan.commands.generate import generate_split
from voiceplan.commands.registry import Sample, TaskContext, task, task_kinds

__all__ = ["NotExecutable", "Sample", "TaskContext", "WorldBuilder", "generate_split", "task", "task_kinds"]
