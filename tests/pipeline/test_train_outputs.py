"""Stage train's output is the adapter as it ships in git: peft's config and bf16 weights, nothing else of the
checkpoint (the smoke repro checks the whole output folder, tests/pipeline/test_pipeline_smoke.py)."""
import json

import torch
from safetensors.torch import load_file, save_file

from voiceplan.pipeline.train import publish_adapter


def test_the_published_adapter_is_its_config_and_bf16_weights(tmp_path):
    checkpoint, target = tmp_path / "best", tmp_path / "out"
    checkpoint.mkdir()
    target.mkdir()
    config = {"peft_type": "LORA", "r": 16, "lora_alpha": 16}
    (checkpoint / "adapter_config.json").write_text(json.dumps(config))
    weights = {"a.lora_A.weight": torch.randn(16, 64), "a.lora_B.weight": torch.randn(64, 16) / 7,
               "steps": torch.tensor([3])}
    save_file(weights, str(checkpoint / "adapter_model.safetensors"))
    for extra in ("README.md", "tokenizer.json", "chat_template.jinja"):
        (checkpoint / extra).write_text("not shipped")

    publish_adapter(checkpoint, target)

    assert sorted(p.name for p in target.iterdir()) == ["adapter_config.json", "adapter_model.safetensors"]
    assert json.loads((target / "adapter_config.json").read_text()) == config
    shipped = load_file(str(target / "adapter_model.safetensors"))
    assert shipped.keys() == weights.keys()
    assert shipped["steps"].dtype == torch.int64 and shipped["steps"].tolist() == [3]   # only floats are cast
    for name in ("a.lora_A.weight", "a.lora_B.weight"):
        assert shipped[name].dtype == torch.bfloat16
        assert torch.equal(shipped[name], weights[name].to(torch.bfloat16))
