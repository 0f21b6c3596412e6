"""DVC stage: the planners named in eval.operator_planners on the held-out operator splits."""
from voiceplan.pipeline import evaluate_operator
from voiceplan.runner.stage import run_stage

if __name__ == "__main__":
    run_stage(evaluate_operator.run)
