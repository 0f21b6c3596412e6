"""DVC stage (matrix) / Hydra app: one evaluation point, e.g. `python stages/evaluate.py -m eval.wer=0.0,0.1,0.3`."""
from voiceplan.pipeline import evaluate
from voiceplan.runner.stage import run_stage

if __name__ == "__main__":
    run_stage(evaluate.run)
