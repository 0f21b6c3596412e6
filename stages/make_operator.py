"""DVC stage: the held-out operator eval splits and the operator_train paraphrase set."""
from voiceplan.pipeline import make_operator
from voiceplan.runner.stage import run_stage

if __name__ == "__main__":
    run_stage(make_operator.run)
