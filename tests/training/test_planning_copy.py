"""The dev evaluation plans with a merged copy of the model in training (voiceplan.llm.models.planning_copy):
the same function as the peft model, and the model in training is left as it was."""
from __future__ import annotations

import torch
from peft import get_peft_model

from voiceplan.llm.models import planning_copy
from voiceplan.training.callback import DEV_METRICS, DevEvaluator
from voiceplan.training.sft import TrainSpec, lora_config


def _peft(tiny):
    model = get_peft_model(tiny.model, lora_config(TrainSpec(lora_r=4, lora_alpha=8, lora_dropout=0.0)))
    with torch.no_grad():                       # a trained-looking adapter: B is zero at initialisation
        for name, param in model.named_parameters():
            if "lora_B" in name:
                param.normal_(0, 0.05, generator=torch.Generator().manual_seed(0))
    return model


def test_same_logits_and_the_model_in_training_untouched(tiny) -> None:
    model = _peft(tiny)
    model.train()
    before = {n: p.detach().clone() for n, p in model.named_parameters() if p.requires_grad}
    ids = torch.tensor([tiny.tokenizer("go to the kitchen and bring me the apple").input_ids])
    copy = planning_copy(model, torch.float32)
    assert not hasattr(copy, "peft_config") and not copy.training
    model.eval()
    with torch.no_grad():
        torch.testing.assert_close(copy(ids).logits, model(ids).logits, atol=1e-5, rtol=1e-5)
    assert hasattr(model, "peft_config")
    assert all(torch.equal(before[n], p) for n, p in model.named_parameters() if n in before)
    assert all(p.requires_grad for n, p in model.named_parameters() if n in before)
    assert planning_copy(model, torch.bfloat16).dtype == torch.bfloat16


def test_the_dev_evaluator_plans_with_the_copy(tiny, monkeypatch) -> None:
    seen: list = []
    monkeypatch.setattr("voiceplan.evaluation.run.evaluate_planner",
                        lambda planner, examples, desc="": (None, {"overall": {"n": 1, **dict.fromkeys(DEV_METRICS, 1.0)}}))
    model = _peft(tiny)
    marker = object()
    evaluator = DevEvaluator([object()], lambda e: "seen", lambda key, m: seen.append(m),
                             planning_copy=lambda m: marker)
    evaluator(model)
    assert seen == [marker]
