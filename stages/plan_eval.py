"""DVC stage: the trained LLM planner on every eval split, scored in the simulator (voiceplan.pipeline.plan_eval)."""
from voiceplan.pipeline import plan_eval
from voiceplan.runner.stage import run_stage

if __name__ == "__main__":
    run_stage(plan_eval.run)
