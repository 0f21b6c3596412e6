"""LoRA SFT on the tiny random Llama: the loss falls; the early-stopping callback evaluates, logs, keeps the
best adapter (atomically) and stops on patience; an already finished run is not trained again."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from voiceplan.training.callback import STATE_FILE
from voiceplan.training.data import split_training_data, to_records
from voiceplan.training.sft import TrainSpec, train_adapter


@pytest.fixture(scope="module")
def records(noisy_train, tiny_model_cfg, prompt_cfg):
    from voiceplan.llm.models import load_model

    tokenizer = load_model(tiny_model_cfg, dtype="fp32").tokenizer
    return to_records(split_training_data(noisy_train, dev_per_split=2, seed=0).train, tokenizer, prompt_cfg)


class Scripted:
    """A dev evaluator with fixed scores (the callback's decisions, isolated from planning)."""

    def __init__(self, scores: list[float]) -> None:
        self.scores = list(scores)
        self.calls = 0

    def __call__(self, model):
        score = self.scores[min(self.calls, len(self.scores) - 1)]
        self.calls += 1
        return {"n": 4, "action_success": score, "sr": score / 2, "gc": 0.0, "ec": 0.0, "empty": 0.0, "invalid": 0.0}


def test_a_few_steps_lower_the_loss(tiny, records, tmp_path):
    spec = TrainSpec(max_steps=6, eval_every=100, patience=5, grad_accum=1, learning_rate=1e-3)
    out = train_adapter(tiny, records, spec, work_dir=tmp_path / "work", evaluate=Scripted([0.0]), seed=0)
    losses = [entry["loss"] for entry in out.losses]
    assert out.steps == 6 and len(losses) == 6
    assert losses[-1] < losses[0]
    assert out.stopped == "max_steps" and out.trainable_params > 0


def test_callback_logs_keeps_the_best_adapter_and_stops_on_patience(tiny, records, tmp_path):
    logged: list[tuple[dict, int]] = []
    spec = TrainSpec(max_steps=40, eval_every=2, patience=2, grad_accum=1, learning_rate=1e-3)
    out = train_adapter(tiny, records, spec, work_dir=tmp_path / "work", evaluate=Scripted([0.1, 0.5, 0.4, 0.5]),
                        seed=0, log_metrics=lambda metrics, step: logged.append((dict(metrics), step)))
    # evaluations at steps 2, 4 (best), 6 and 8 (no gain twice: patience 2) -> stopped at step 8
    assert out.stopped == "patience" and out.steps == 8
    assert [e["step"] for e in out.curve] == [2, 4, 6, 8]
    assert out.best_step == 4 and out.best_action_success == 0.5
    best = tmp_path / "work" / "best"
    assert best.is_symlink() and (best / "adapter_config.json").exists()
    assert json.loads((tmp_path / "work" / "best.json").read_text()) == {"step": 4, "action_success": 0.5}
    assert len([p for p in best.parent.glob("best.*") if p.is_dir()]) == 1     # older kept adapters are gone
    dev_steps = [step for metrics, step in logged if "dev_action_success" in metrics]
    assert dev_steps == [2, 4, 6, 8]
    assert {step for metrics, step in logged if "loss" in metrics} == set(range(1, 9))
    # the checkpoint of the last evaluation holds the callback's state: a rerun does not train again
    assert (tmp_path / "work" / "checkpoint-8" / STATE_FILE).exists()
    again = train_adapter(tiny, records, spec, work_dir=tmp_path / "work", evaluate=Scripted([1.0]), seed=0)
    assert again.stopped == "patience" and again.steps == 8 and again.best_step == 4


def test_the_kept_adapter_loads_for_planning(tiny, tiny_model_cfg, records, tmp_path):
    from voiceplan.llm.models import load_model

    spec = TrainSpec(max_steps=2, eval_every=2, patience=1, grad_accum=1)
    train_adapter(tiny, records, spec, work_dir=tmp_path / "work", evaluate=Scripted([0.2]), seed=0)
    loaded = load_model(tiny_model_cfg, adapter=Path(tmp_path / "work" / "best").resolve())
    assert loaded.model is not None


def test_budget_stops_training(tiny, records, tmp_path):
    spec = TrainSpec(max_steps=500, eval_every=1000, patience=5, grad_accum=1, budget_minutes=1e-4)
    out = train_adapter(tiny, records, spec, work_dir=tmp_path / "work", evaluate=Scripted([0.3]), seed=0)
    assert out.stopped == "budget" and out.steps == 1 and [e["step"] for e in out.curve] == [1]


def test_dev_evaluator_plans_with_the_llm_planner_and_scores(tiny, noisy_train, prompt_cfg):
    """The real dev evaluation: LLMPlanner (with GCD) on the model in training, scored in the simulator."""
    from voiceplan.arenas.model import load_arena
    from voiceplan.planners.llm.planner import LLMPlanner
    from voiceplan.training.callback import DevEvaluator

    dev = split_training_data(noisy_train, dev_per_split=2, seed=0).dev
    built: list[str] = []

    def planner_for(key, model):
        built.append(key)
        return LLMPlanner(load_arena("gpsr2018"), loaded=tiny, gcd=True, prompt_cfg=prompt_cfg, max_new_tokens=24)

    evaluate = DevEvaluator(dev, lambda e: "seen", planner_for)
    tiny.model.train()
    metrics = evaluate(tiny.model)
    assert metrics["n"] == len(dev) and 0.0 <= metrics["action_success"] <= 1.0
    assert set(metrics) >= {"action_success", "sr", "gc", "ec", "empty", "invalid"}
    assert tiny.model.training                       # back in training mode afterwards
    evaluate(tiny.model)
    assert built == ["seen", "seen"]                 # rebuilt each time: the prefix KV cache goes stale in training


def test_checkpoints_between_evaluations_resume_the_same_run(tiny, records, tmp_path):
    """`save_every` < `eval_every`: a sitting that ends between evaluations loses less, and the resumed run
    is the same run (curve, best step, step count) as one trained without a stop."""
    import shutil

    spec = TrainSpec(max_steps=8, eval_every=4, save_every=2, patience=5, grad_accum=1, learning_rate=1e-3,
                     save_total_limit=3)
    whole = train_adapter(tiny, records, spec, work_dir=tmp_path / "whole", evaluate=Scripted([0.1, 0.2]), seed=0)
    work = tmp_path / "stopped"
    train_adapter(tiny, records, spec, work_dir=work, evaluate=Scripted([0.1, 0.2]), seed=0)
    assert (work / "checkpoint-6" / STATE_FILE).exists()      # saved between the evaluations at 4 and 8
    shutil.rmtree(work / "checkpoint-8")                      # as if the sitting ended at step 7
    resumed = train_adapter(tiny, records, spec, work_dir=work, evaluate=Scripted([0.2]), seed=0)
    assert resumed.resumed_from == 6 and resumed.steps == 8
    assert [e["step"] for e in resumed.curve] == [e["step"] for e in whole.curve] == [4, 8]
    assert resumed.best_step == whole.best_step == 8
    assert [e["loss"] for e in resumed.losses] == pytest.approx([e["loss"] for e in whole.losses])


def test_a_resumed_run_takes_the_current_checkpoint_interval(tiny, records, tmp_path):
    """A run checkpointed only at its evaluations, resumed with `save_every`, saves between them from then on
    (transformers alone would keep the interval stored in the checkpoint)."""
    import dataclasses
    import shutil

    spec = TrainSpec(max_steps=8, eval_every=4, patience=5, grad_accum=1, learning_rate=1e-3, save_total_limit=5)
    work = tmp_path / "work"
    train_adapter(tiny, records, spec, work_dir=work, evaluate=Scripted([0.1, 0.2]), seed=0)
    shutil.rmtree(work / "checkpoint-8")                      # the sitting ended after step 4's checkpoint
    out = train_adapter(tiny, records, dataclasses.replace(spec, save_every=2), work_dir=work,
                        evaluate=Scripted([0.2]), seed=0)
    assert out.resumed_from == 4 and out.steps == 8
    assert (work / "checkpoint-6" / STATE_FILE).exists()
