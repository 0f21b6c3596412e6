"""DVC stage: the number of examples per split (reports/metrics/datasets.json) and its figure."""
from voiceplan.pipeline import summarize_datasets
from voiceplan.runner.stage import run_stage

if __name__ == "__main__":
    run_stage(summarize_datasets.run)
