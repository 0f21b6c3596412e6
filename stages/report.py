"""DVC stage: the paper's result figures and reports/results.md from the metrics files."""
from voiceplan.pipeline import report
from voiceplan.runner.stage import run_stage

if __name__ == "__main__":
    run_stage(report.run)
