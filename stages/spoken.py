"""DVC stage: synthesize commands with espeak-ng and transcribe them with Whisper (four hypotheses)."""
from voiceplan.pipeline import spoken
from voiceplan.runner.stage import run_stage

if __name__ == "__main__":
    run_stage(spoken.run)
