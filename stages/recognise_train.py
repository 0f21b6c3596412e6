"""DVC stage: training commands in several espeak-ng voices and rates, recognised by Whisper (issue 37)."""
from voiceplan.pipeline import recognise_train
from voiceplan.runner.stage import run_stage

if __name__ == "__main__":
    run_stage(recognise_train.run)
