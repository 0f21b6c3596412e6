"""The cheaper-retrain levers of issue 37 (docs/training.md): a warm start from a trained adapter, and LoRA on
the top layers only with the backward pass stopped below them."""
from __future__ import annotations

from pathlib import Path

import pytest
from safetensors.torch import load_file

from voiceplan.training.data import split_training_data, to_records
from voiceplan.training.sft import TrainSpec, top_layers, train_adapter


@pytest.fixture(scope="module")
def records(noisy_train, tiny_model_cfg, prompt_cfg):
    from voiceplan.llm.models import load_model

    tokenizer = load_model(tiny_model_cfg, dtype="fp32").tokenizer
    return to_records(split_training_data(noisy_train, dev_per_split=2, seed=0).train, tokenizer, prompt_cfg)


def _fixed(model):
    return {"n": 1, "action_success": 0.5, "sr": 0.5, "gc": 0.0, "ec": 0.0, "empty": 0.0, "invalid": 0.0}


def _layers(adapter: Path) -> set[int]:
    names = load_file(str(adapter / "adapter_model.safetensors"))
    return {int(n.split(".layers.")[1].split(".")[0]) for n in names if ".layers." in n}


def test_top_layers_are_the_last_n():
    assert top_layers(30, None) is None
    assert top_layers(30, 2) == [28, 29]
    with pytest.raises(ValueError, match="between 1 and"):
        top_layers(4, 5)


def test_lora_on_the_top_layer_trains_only_that_layer(tiny, records, tmp_path):
    n_layers = int(tiny.model.config.num_hidden_layers)
    spec = TrainSpec(max_steps=2, eval_every=2, patience=1, grad_accum=1, lora_layers=1)
    train_adapter(tiny, records, spec, work_dir=tmp_path / "work", evaluate=_fixed, seed=0)
    assert _layers((tmp_path / "work" / "best").resolve()) == {n_layers - 1}


def test_a_warm_start_begins_from_the_adapter(tiny_model_cfg, records, tmp_path):
    import torch
    from voiceplan.llm.models import load_model

    first = load_model(tiny_model_cfg, dtype="fp32")
    train_adapter(first, records, TrainSpec(max_steps=3, eval_every=3, patience=1, grad_accum=1, learning_rate=1e-2),
                  work_dir=tmp_path / "a", evaluate=_fixed, seed=0)
    start = (tmp_path / "a" / "best").resolve()
    warm = TrainSpec(max_steps=1, eval_every=1, patience=1, grad_accum=1, learning_rate=1e-9, init_adapter=str(start))
    train_adapter(load_model(tiny_model_cfg, dtype="fp32"), records, warm, work_dir=tmp_path / "b", evaluate=_fixed,
                  seed=0)
    before, after = (load_file(str(p / "adapter_model.safetensors")) for p in (start, (tmp_path / "b" / "best").resolve()))
    assert set(before) == set(after)
    # one step at lr 1e-9 leaves the warm start's weights where they were: not at zero (a fresh LoRA B is zero)
    lora_b = [n for n in before if "lora_B" in n]
    assert lora_b and all(before[n].abs().sum() > 0 for n in lora_b)
    assert all(torch.allclose(before[n].float(), after[n].float(), atol=1e-5) for n in before)


def test_a_warm_start_names_a_missing_adapter(tiny, records, tmp_path):
    spec = TrainSpec(max_steps=1, eval_every=1, patience=1, grad_accum=1, init_adapter=str(tmp_path / "nowhere"))
    with pytest.raises(FileNotFoundError, match="train.init_adapter: no adapter at"):
        train_adapter(tiny, records, spec, work_dir=tmp_path / "work", evaluate=_fixed, seed=0)
