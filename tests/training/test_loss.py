"""The completion-only loss equals the plain causal-LM loss with the prompt masked (transformers' own
`labels` loss), on a padded batch; and the prompt's tokens get no gradient signal from it."""
from __future__ import annotations

import pytest

from voiceplan.training.loss import IGNORE, completion_loss


@pytest.fixture()
def batch(tiny):
    import torch

    tok = tiny.tokenizer
    texts = [("Bring me a cup", '{"actions":[]}'), ("Go to the kitchen table please", '{"actions":[{"action":"go"}]}')]
    rows = [(tok(p, add_special_tokens=False)["input_ids"], tok(c, add_special_tokens=False)["input_ids"])
            for p, c in texts]
    width = max(len(p) + len(c) for p, c in rows)
    pad = tok.pad_token_id if tok.pad_token_id is not None else 0
    ids, mask, labels = [], [], []
    for prompt, completion in rows:
        seq = prompt + completion
        fill = width - len(seq)
        ids.append(seq + [pad] * fill)
        mask.append([1] * len(seq) + [0] * fill)
        labels.append([IGNORE] * len(prompt) + completion + [IGNORE] * fill)
    return {"input_ids": torch.tensor(ids), "attention_mask": torch.tensor(mask), "labels": torch.tensor(labels)}


def test_equals_the_models_own_masked_loss(tiny, batch):
    import torch

    model = tiny.model.float().eval()
    with torch.no_grad():
        reference = model(**batch).loss
        ours, count, correct = completion_loss(model, batch)
    assert int(count) == int((batch["labels"][:, 1:] != IGNORE).sum())
    assert 0 <= int(correct) <= int(count)
    assert torch.allclose(ours, reference, atol=1e-5), (float(ours), float(reference))


def test_num_items_in_batch_is_the_denominator(tiny, batch):
    import torch

    model = tiny.model.float().eval()
    with torch.no_grad():
        mean, count, _ = completion_loss(model, batch)
        summed, _, _ = completion_loss(model, batch, num_items_in_batch=1)
    assert torch.allclose(summed, mean * count, rtol=1e-5)


def test_bf16_autocast_stays_close(tiny, batch):
    import torch

    model = tiny.model.float().eval()
    with torch.no_grad():
        fp32, _, _ = completion_loss(model, batch)
        bf16, _, _ = completion_loss(model, batch, autocast_dtype=torch.bfloat16)
    assert bf16.dtype == torch.float32 and abs(float(bf16) - float(fp32)) < 0.05 * float(fp32) + 0.05
