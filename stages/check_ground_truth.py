"""DVC stage: every ground-truth plan must reach SR = 1 in the simulator."""
from voiceplan.pipeline import check_ground_truth
from voiceplan.runner.stage import run_stage

if __name__ == "__main__":
    run_stage(check_ground_truth.run)
