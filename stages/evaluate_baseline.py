"""DVC stage: the rule-based baseline on every split and every simulated WER level."""
from voiceplan.pipeline import evaluate_baseline
from voiceplan.runner.stage import run_stage

if __name__ == "__main__":
    run_stage(evaluate_baseline.run)
