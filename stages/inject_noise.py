"""DVC stage: simulated ASR errors (eval copies at each WER level, noisy training set)."""
from voiceplan.pipeline import inject_noise
from voiceplan.runner.stage import run_stage

if __name__ == "__main__":
    run_stage(inject_noise.run)
