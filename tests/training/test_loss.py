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


@pytest.fixture()
def shared_batch(tiny):
    """Three examples with one long common start (an arena's system text and map), their own hypotheses and
    plans of different lengths, right-padded as trl's collator pads."""
    import torch

    tok = tiny.tokenizer
    head = tok("You are a robot. Map: kitchen: table ~1.5 [cup, bowl]; bedroom: bed ~3.2 [pillow]. Hypotheses:",
               add_special_tokens=False)["input_ids"]
    own = [("0. bring me a cup", '{"actions":[{"action":"go","location":"table"}]}'),
           ("0. go to the bedroom now please", '{"actions":[]}'),
           ("0. find the pillow", '{"actions":[{"action":"find","object":"pillow"},{"action":"say"}]}')]
    rows = [(head + tok(" " + h, add_special_tokens=False)["input_ids"], tok(c, add_special_tokens=False)["input_ids"])
            for h, c in own]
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


def test_shared_prefix_stops_before_the_first_label(shared_batch):
    from voiceplan.training.loss import shared_prefix_length

    p = shared_prefix_length(shared_batch["input_ids"], shared_batch["labels"], shared_batch["attention_mask"])
    first_label = int((shared_batch["labels"] != IGNORE).any(dim=0).nonzero()[0])
    assert 16 <= p < first_label
    assert (shared_batch["input_ids"][:, :p] == shared_batch["input_ids"][:1, :p]).all()


def test_one_row_shares_nothing(shared_batch):
    from voiceplan.training.loss import shared_prefix_length

    one = {k: v[:1] for k, v in shared_batch.items()}
    assert shared_prefix_length(one["input_ids"], one["labels"], one["attention_mask"]) == 0


@pytest.mark.parametrize("causal", [True, False], ids=["causal_attention", "explicit_mask"])
def test_shared_prefix_gives_the_same_loss_and_lora_gradients(tiny, shared_batch, causal):
    """The prefix run once and its KV cache repeated to the batch: same loss, same LoRA gradients (the
    gradient flows back through the repeated cache into the prefix's activations), with the rows' pass as
    plain causal attention (the default) or with transformers' explicit mask (the benchmark's earlier row)."""
    import torch
    from peft import LoraConfig, get_peft_model

    torch.manual_seed(0)
    model = get_peft_model(tiny.model.float(), LoraConfig(r=4, lora_alpha=8, target_modules="all-linear",
                                                          init_lora_weights=False))
    model.train()

    def run(share: bool):
        model.zero_grad()
        loss, count, _ = completion_loss(model, shared_batch, share_prefix=share, min_prefix=1,
                                         causal_prefix=causal)
        loss.backward()
        grads = {n: p.grad.detach().clone() for n, p in model.named_parameters() if p.requires_grad}
        return float(loss.detach()), int(count), grads

    whole_loss, whole_count, whole = run(False)
    shared_loss, shared_count, shared = run(True)
    assert shared_count == whole_count
    assert abs(shared_loss - whole_loss) < 1e-5, (shared_loss, whole_loss)
    worst = max(float((shared[n] - whole[n]).norm() / whole[n].norm().clamp(min=1e-12)) for n in whole)
    assert worst < 1e-4, worst
    prefix_only = [n for n in whole if "layers.0." in n and "q_proj.lora_A" in n]
    assert prefix_only and all(float(whole[n].abs().sum()) > 0 for n in prefix_only)
