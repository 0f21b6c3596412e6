"""DVC stage: the configured model as a safetensors checkpoint + tokenizer under models/<model.name>."""
from voiceplan.pipeline import prepare_model
from voiceplan.runner.stage import run_stage

if __name__ == "__main__":
    run_stage(prepare_model.run)
