"""The decoding attention (voiceplan.llm.attention) computes what transformers' SDPA path computes, and is on
only while the decoder runs."""
from __future__ import annotations

from types import SimpleNamespace

import pytest
import torch
from transformers.integrations.sdpa_attention import sdpa_attention_forward

from voiceplan.llm.attention import NAME, decode_attention, decoding_attention
from voiceplan.llm.decoding import Decoder
from voiceplan.planners.llm.planner import stop_ids

MODULE = SimpleNamespace(training=False, num_key_value_groups=3, is_causal=True)


def _inputs(batch: int, queries: int, length: int, dtype: torch.dtype, padded: bool):
    gen = torch.Generator().manual_seed(batch * 100 + queries)
    q = torch.randn(batch, 9, queries, 64, generator=gen).to(dtype)
    k = torch.randn(batch, 3, length, 64, generator=gen).to(dtype)
    v = torch.randn(batch, 3, length, 64, generator=gen).to(dtype)
    mask = torch.ones(batch, 1, queries, length, dtype=torch.bool).tril(length - queries)
    if padded:
        mask[1:, :, :, 20:30] = False          # the padding between a cached prefix and a row's own part
    return q, k, v, mask


@pytest.mark.parametrize("dtype, tol", [(torch.float32, 1e-5), (torch.bfloat16, 1e-2)])
@pytest.mark.parametrize("batch, queries, padded", [(1, 1, False), (4, 1, True), (1, 5, False), (4, 5, True)])
def test_same_output_as_sdpa(dtype, tol, batch, queries, padded) -> None:
    q, k, v, mask = _inputs(batch, queries, 90, dtype, padded)
    ours, _ = decode_attention(MODULE, q, k, v, mask, scaling=0.125)
    theirs, _ = sdpa_attention_forward(MODULE, q, k, v, mask, scaling=0.125)
    assert ours.shape == theirs.shape == (batch, queries, 9, 64)
    assert ours.dtype == dtype
    torch.testing.assert_close(ours.float(), theirs.float(), atol=tol, rtol=tol)


def test_no_mask_and_training_go_to_sdpa() -> None:
    q, k, v, _ = _inputs(2, 1, 40, torch.float32, False)
    ours, _ = decode_attention(MODULE, q, k, v, None, scaling=0.125)
    theirs, _ = sdpa_attention_forward(MODULE, q, k, v, None, scaling=0.125)
    torch.testing.assert_close(ours, theirs)
    q, k, v, mask = _inputs(2, 6, 40, torch.float32, True)
    training = SimpleNamespace(**{**vars(MODULE), "training": True})
    ours, _ = decode_attention(training, q, k, v, mask, scaling=0.125)
    theirs, _ = sdpa_attention_forward(training, q, k, v, mask, scaling=0.125)
    assert torch.equal(ours, theirs)


def test_switched_on_only_while_decoding(tiny, monkeypatch) -> None:
    assert tiny.model.config._attn_implementation == "sdpa"
    seen: list[str] = []
    real = decode_attention

    def spy(module, *args, **kwargs):
        seen.append(module.config._attn_implementation)
        return real(module, *args, **kwargs)

    monkeypatch.setattr("voiceplan.llm.attention.decode_attention", spy)
    dec = Decoder(tiny.model, tiny.tokenizer, stop_ids=stop_ids(tiny.tokenizer), max_new_tokens=4)
    ids = tiny.tokenizer("go to the kitchen and find the apple").input_ids
    dec.generate([ids, ids[:-2]])
    assert seen and set(seen) == {NAME}
    assert tiny.model.config._attn_implementation == "sdpa"   # training's forward is transformers' own
    with decoding_attention(tiny.model):
        assert tiny.model.config._attn_implementation == NAME
    assert tiny.model.config._attn_implementation == "sdpa"
