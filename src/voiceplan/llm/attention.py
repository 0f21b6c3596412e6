"""Attention for greedy decoding on the CPU: what SDPA's CPU kernel is slow at, done the plain way.

Why (measured 2026-12-20 on 2 Zen 5 cores, bf16, SmolLM2-135M's 9 query heads over 3 KV heads, head dim 64,
900 cached tokens, one layer):
- A decode step asks one query per row. SDPA's CPU flash kernel takes 0.57 ms for it at batch 1 and 8.7 ms at
  batch 16, where two fp32 matmuls and a softmax take 0.17 and 1.96 ms: the kernel is built for long query
  blocks. Every row's 3 query heads per KV head are folded into one matmul against that head's keys, so no KV is
  expanded. The scores and softmax are fp32 and the weights times the values run in the cache's format, as inside
  the flash kernel (bf16: 0.58 ms against 0.72 ms with fp32 values at batch 16, 2026-12-21): outputs agree with
  it to the bf16 rounding of the result (at most 1e-2 on unit-scale values, the test's bound).
- A pass of several queries with a mask (a prompt after a cached prefix, a fast-forwarded run of forced tokens)
  made transformers expand the 3 KV heads to 9 before SDPA (a copy of the whole cache per layer). SDPA's own
  `enable_gqa` reads them in place, bit for bit the same output.
Everything else (no mask, training, other devices) goes to transformers' own SDPA path unchanged.

The implementation is registered with transformers' AttentionInterface and switched on only while the decoder
runs (`decoding_attention`), so training's forward and backward never see it.
"""
from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import torch
import torch.nn.functional as F

NAME = "voiceplan_cpu_decode"


def _one_query(query: torch.Tensor, key: torch.Tensor, value: torch.Tensor, mask: torch.Tensor | None,
               scale: float) -> torch.Tensor:
    """Attention of one query per row: query (b, h, 1, d), key/value (b, kv, L, d), mask (b, 1, 1, L) bool
    (True: attend) or additive float; returns (b, 1, h, d)."""
    b, heads, _, d = query.shape
    kv, length = key.shape[1], key.shape[2]
    q = query.reshape(b, kv, heads // kv, d).float()           # head i reads KV head i // (heads // kv)
    scores = torch.matmul(q, key.float().transpose(-1, -2)) * scale   # (b, kv, groups, L)
    if mask is not None:
        mask = mask.reshape(b, 1, 1, length)
        scores = scores.masked_fill(~mask, float("-inf")) if mask.dtype == torch.bool else scores + mask.float()
    probs = scores.softmax(dim=-1)
    if value.dtype != torch.float32:   # weights times values in the cache's format, as the flash kernel does
        probs = probs.to(value.dtype)   # (no fp32 copy of every cached value per layer and step)
    out = torch.matmul(probs, value)    # (b, kv, groups, d)
    return out.reshape(b, 1, heads, d).to(query.dtype)


def decode_attention(module: Any, query: torch.Tensor, key: torch.Tensor, value: torch.Tensor,
                     attention_mask: torch.Tensor | None, dropout: float = 0.0, scaling: float | None = None,
                     is_causal: bool | None = None, **kwargs: Any) -> tuple[torch.Tensor, None]:
    """An AttentionInterface function (see the module doc); outputs (b, q, h, d) as transformers expects."""
    from transformers.integrations.sdpa_attention import sdpa_attention_forward

    plain = (query.device.type == "cpu" and not module.training and dropout == 0.0
             and kwargs.get("softcap") is None and kwargs.get("position_bias") is None
             and kwargs.get("sliding_window") is None and key.shape[-1] == value.shape[-1]
             and query.shape[1] % key.shape[1] == 0)
    if plain:
        scale = scaling if scaling is not None else query.shape[-1] ** -0.5
        if query.shape[2] == 1:
            return _one_query(query, key, value, attention_mask, scale), None
        if attention_mask is not None and key.shape[1] != query.shape[1]:
            out = F.scaled_dot_product_attention(query, key, value, attn_mask=attention_mask, scale=scale,
                                                 enable_gqa=True)
            return out.transpose(1, 2).contiguous(), None
    return sdpa_attention_forward(module, query, key, value, attention_mask, dropout=dropout, scaling=scaling,
                                  is_causal=is_causal, **kwargs)


def _register() -> None:
    from transformers import AttentionInterface
    from transformers.masking_utils import ALL_MASK_ATTENTION_FUNCTIONS, sdpa_mask

    AttentionInterface.register(NAME, decode_attention)
    ALL_MASK_ATTENTION_FUNCTIONS.register(NAME, sdpa_mask)   # the same masks as SDPA (and its skips)


@contextmanager
def decoding_attention(model: Any) -> Iterator[None]:
    """Decode with `decode_attention` where the model runs SDPA on the CPU; restore its own afterwards."""
    config = getattr(model, "config", None)
    current = getattr(config, "_attn_implementation", None)
    on_cpu = next(model.parameters()).device.type == "cpu"
    if current != "sdpa" or not on_cpu or not hasattr(model, "set_attn_implementation"):
        yield
        return
    _register()
    model.set_attn_implementation(NAME)
    try:
        yield
    finally:
        model.set_attn_implementation(current)
