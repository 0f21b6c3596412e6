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


def test_the_copy_runs_its_own_weights_under_trls_patched_forward(tiny) -> None:
    """trl's SFTTrainer patches the model's forward with a closure over the original's bound forward: the copy
    must not run the model in training through it (it did, until 2026-12-21)."""
    from trl.trainer.utils import add_fused_lm_head

    add_fused_lm_head(tiny.model)                 # what SFTTrainer does before wrapping the model with peft
    model = _peft(tiny)
    model.train()
    copy = planning_copy(model, torch.float32)
    calls: list[str] = []                          # hooked after copying (a deep copy would copy the hooks)
    hooks = [m.register_forward_hook(lambda mod, args, out, name=n: calls.append(name))
             for n, m in model.named_modules() if n.endswith("mlp")]
    ids = torch.tensor([tiny.tokenizer("go to the kitchen and bring me the apple").input_ids])
    with torch.no_grad():
        logits = copy(ids).logits
    assert calls == [], calls[:3]                  # no module of the model in training ran
    for hook in hooks:
        hook.remove()
    model.eval()
    with torch.no_grad():
        torch.testing.assert_close(logits, model(ids).logits, atol=1e-5, rtol=1e-5)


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
