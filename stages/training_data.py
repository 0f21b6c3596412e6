"""DVC stage: the generalisation training file (renamed arenas, phrasings, a WER ladder, recognised speech)."""
from voiceplan.pipeline import training_data
from voiceplan.runner.stage import run_stage

if __name__ == "__main__":
    run_stage(training_data.run)
