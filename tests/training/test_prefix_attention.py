"""The shared-prefix pass's causal attention equals SDPA with transformers' explicit mask on the real rows
(outputs and gradients), and is switched on only where its condition (right padding, SDPA) holds."""
from __future__ import annotations

import pytest

torch = pytest.importorskip("torch")


def _explicit_mask(lengths: list[int], queries: int, prefix: int) -> "torch.Tensor":
    """What transformers builds for right-padded rows after a cached prefix: key j for query i iff
    j <= prefix + i and j is a real position of the row."""
    i = torch.arange(queries)[:, None]
    j = torch.arange(prefix + queries)[None, :]
    own = torch.tensor(lengths)[:, None, None]
    return ((j <= prefix + i)[None] & (j[None] < prefix + own))[:, None]


@pytest.mark.parametrize("prefix", [0, 7])
def test_equals_sdpa_with_the_explicit_mask_on_real_rows(prefix):
    import torch.nn.functional as F

    from voiceplan.training.prefix_attention import prefix_causal

    torch.manual_seed(0)
    rows, heads, kv, queries, dim = 3, 6, 2, 11, 8
    lengths = [11, 8, 5]
    q = torch.randn(rows, heads, queries, dim, dtype=torch.float64, requires_grad=True)
    k = torch.randn(rows, kv, prefix + queries, dim, dtype=torch.float64, requires_grad=True)
    v = torch.randn(rows, kv, prefix + queries, dim, dtype=torch.float64, requires_grad=True)
    real = torch.zeros(rows, queries, 1, 1, dtype=torch.float64)
    for r, n in enumerate(lengths):
        real[r, :n] = 1
    upstream = torch.randn(rows, queries, heads, dim, dtype=torch.float64) * real   # padded rows: no loss

    def grads(out):
        for t in (q, k, v):
            t.grad = None
        (out * upstream).sum().backward()
        return [t.grad.clone() for t in (q, k, v)]

    ours, none = prefix_causal(None, q, k, v, attention_mask=None, scaling=dim ** -0.5)
    assert none is None and ours.shape == (rows, queries, heads, dim)
    ours_grads = grads(ours)
    mask = _explicit_mask(lengths, queries, prefix)
    reference = F.scaled_dot_product_attention(q, k.repeat_interleave(heads // kv, dim=1),
                                               v.repeat_interleave(heads // kv, dim=1), attn_mask=mask,
                                               scale=dim ** -0.5).transpose(1, 2)
    reference_grads = grads(reference)
    assert torch.allclose(ours * real, reference * real, atol=1e-12)
    for a, b in zip(ours_grads, reference_grads):
        assert torch.allclose(a, b, atol=1e-12)


def test_right_padding_is_recognised():
    from voiceplan.training.prefix_attention import right_padded

    assert right_padded(torch.tensor([[1, 1, 1], [1, 1, 0], [1, 0, 0]]))
    assert right_padded(None)
    assert not right_padded(torch.tensor([[1, 1, 1], [0, 1, 1]]))      # left padding
    assert not right_padded(torch.tensor([[1, 0, 1]]))                 # a hole


def test_on_for_the_shared_pass_and_restored_after(tiny, monkeypatch):
    from voiceplan.training import prefix_attention

    calls = []
    original = prefix_attention.prefix_causal

    def counting(*args, **kwargs):
        calls.append(args[1].shape)
        return original(*args, **kwargs)

    monkeypatch.setattr(prefix_attention, "prefix_causal", counting)
    model = tiny.model.float()
    body = model.base_model
    before = body.config._attn_implementation
    assert before == "sdpa"
    ids = torch.tensor([[5, 6, 7, 8, 9], [5, 6, 7, 3, 0]])
    mask = torch.tensor([[1, 1, 1, 1, 1], [1, 1, 1, 1, 0]])
    with prefix_attention.prefix_causal_attention(body, mask) as on:
        assert on
        body(input_ids=ids[:, 2:], attention_mask=mask)
    assert calls and body.config._attn_implementation == before
    with prefix_attention.prefix_causal_attention(body, torch.tensor([[0, 1, 1], [1, 1, 1]])) as on:
        assert not on and body.config._attn_implementation == before
