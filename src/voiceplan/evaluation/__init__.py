"""Scoring a planner on evaluation points; the `evaluate` stage (voiceplan.pipeline.evaluate) is its one caller
that writes reports.

Import from the submodules: `voiceplan.evaluation.run.evaluate_planner` (plan and score one list of examples: the stage and training's
dev evaluation)
and `voiceplan.evaluation.points` (`EvalPoint`: which copy of which split, its file, its sample size). This
package imports nothing, so a caller of one of them loads neither the other nor the reporting figures.
"""
