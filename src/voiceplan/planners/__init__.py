"""Planners: text (or ASR hypotheses) plus the robot's semantic map -> a plan.

The package imports nothing: what every planner offers is voiceplan.planners.base, the planners by name
voiceplan.planners.registry (importing that loads every planner), the planners themselves rule/ and llm.
"""
