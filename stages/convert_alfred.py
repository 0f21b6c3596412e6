"""DVC stage: convert real ALFRED trajectories into voiceplan examples."""
from voiceplan.pipeline import convert_alfred
from voiceplan.runner.stage import run_stage

if __name__ == "__main__":
    run_stage(convert_alfred.run)
