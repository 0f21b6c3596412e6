"""DVC stage: generate the GPSR / EGPSR / GPSR-2024 command splits with ground truth."""
from voiceplan.pipeline import generate_commands
from voiceplan.runner.stage import run_stage

if __name__ == "__main__":
    run_stage(generate_commands.run)
