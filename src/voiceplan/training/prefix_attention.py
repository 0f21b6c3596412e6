"""Attention for the shared-prefix training pass: the rows' own tokens after a repeated prefix cache, run as
plain causal attention so SDPA's CPU flash kernel skips the masked blocks and reads the 3 KV heads in place.

Why: in that pass (training.loss) each row's own queries (L of them) attend to the shared prefix (P keys) and
causally to their own keys. Rows are right-padded, so a real query i sees exactly the keys 0..P+i: a causal
pattern aligned to the bottom right of the (L, P+L) score matrix. transformers hands SDPA that pattern as an
explicit mask, which the kernel must read for every block and cannot use to skip any, and it expands the KV
heads to the query heads first (a copy of K and V per layer). Putting P zero queries in front of the real ones
makes the pattern the kernel's own `is_causal` (top-left aligned, square); the zero rows' outputs are dropped,
so they get no gradient and add none to K and V. Padded queries see padded keys now, but nothing reads them: a
real query never attends to a later position, and padded positions carry no label.

Measured 2026-12-21 on 2 Zen 5 cores, bf16, one layer at the full recipe's shape (8 rows x 9 heads over 3 KV
heads, 390 prefix + 950 own tokens): forward + backward 0.57 s with the mask, 0.45 s this way; the real rows'
outputs are bit for bit equal, the gradients equal to bf16 rounding (the kernel sums in another order).

The implementation is registered with transformers' AttentionInterface and switched on only for that pass
(`prefix_causal_attention`), and only where its condition holds; everything else runs transformers' SDPA.
"""
from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import torch
import torch.nn.functional as F

NAME = "voiceplan_prefix_causal"


def right_padded(attention_mask: torch.Tensor | None) -> bool:
    """Whether every row of a 2D attention mask is ones followed only by zeros (trl's collator pads right)."""
    if attention_mask is None:
        return True
    ones = attention_mask.bool()
    # once a row has seen a zero, it must see no more ones: the running minimum equals the row itself
    return bool((ones.cummin(dim=-1).values == ones).all())


def prefix_causal(module: Any, query: torch.Tensor, key: torch.Tensor, value: torch.Tensor,
                  attention_mask: torch.Tensor | None, dropout: float = 0.0, scaling: float | None = None,
                  is_causal: bool | None = None, **kwargs: Any) -> tuple[torch.Tensor, None]:
    """An AttentionInterface function: query (b, h, L, d) after P = S - L cached keys (b, kv, S, d); returns
    (b, L, h, d) as transformers expects. Falls back to transformers' SDPA where the trick does not apply."""
    from transformers.integrations.sdpa_attention import sdpa_attention_forward

    queries, keys = query.shape[2], key.shape[2]
    plain = (dropout == 0.0 and queries <= keys and kwargs.get("softcap") is None
             and kwargs.get("position_bias") is None and kwargs.get("sliding_window") is None
             and key.shape[-1] == value.shape[-1] and query.shape[1] % key.shape[1] == 0)
    if not plain:
        return sdpa_attention_forward(module, query, key, value, attention_mask, dropout=dropout,
                                      scaling=scaling, is_causal=is_causal, **kwargs)
    prefix = keys - queries
    if prefix:
        query = torch.cat([query.new_zeros(*query.shape[:2], prefix, query.shape[-1]), query], dim=2)
    out = F.scaled_dot_product_attention(query, key, value, is_causal=True, scale=scaling,
                                         enable_gqa=query.shape[1] != key.shape[1])
    return out[:, :, prefix:].transpose(1, 2).contiguous(), None


def _register() -> None:
    from transformers import AttentionInterface
    from transformers.masking_utils import ALL_MASK_ATTENTION_FUNCTIONS, sdpa_mask

    AttentionInterface.register(NAME, prefix_causal)
    ALL_MASK_ATTENTION_FUNCTIONS.register(NAME, sdpa_mask)   # the fallback's masks, as SDPA builds them


@contextmanager
def prefix_causal_attention(model: Any, attention_mask: torch.Tensor | None) -> Iterator[bool]:
    """Run `prefix_causal` inside the block where the model uses SDPA and the rows are right-padded; yields
    whether it is on. The model's own implementation is restored afterwards."""
    config = getattr(model, "config", None)
    current = getattr(config, "_attn_implementation", None)
    if current != "sdpa" or not hasattr(model, "set_attn_implementation") or not right_padded(attention_mask):
        yield False
        return
    _register()
    model.set_attn_implementation(NAME)
    try:
        yield True
    finally:
        model.set_attn_implementation(current)
