"""DVC stage: LoRA fine-tuning with early stopping on dev action success (voiceplan.pipeline.train)."""
from voiceplan.pipeline import train
from voiceplan.runner.stage import run_stage

if __name__ == "__main__":
    run_stage(train.run)
