"""DVC stage: recogniser variants (arena bias, diverse beam, sampling) on the spoken sample, both planners."""
from voiceplan.pipeline import asr_study
from voiceplan.runner.stage import run_stage

if __name__ == "__main__":
    run_stage(asr_study.run)
